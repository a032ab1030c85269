"""``size hull``, ``water``, ``pressure-hull`` and ``trim``: their flags and commands."""

from __future__ import annotations

import argparse
import math

from ._common import UsageError, real
from ._size_base import (
    HULL_KEYS,
    ComputeError,
    call_library,
    compute,
    design_of,
    emit_result,
    flag_name,
    merged,
    section_of,
)

# ---- hull ---------------------------------------------------------------------------------------
HULL_HELP = {
    "a": "nose length of the untruncated Myring profile [m], > 0",
    "b": "mid-body (cylinder) length [m], > 0",
    "c": "tail length of the untruncated profile [m], > 0",
    "d": "maximum diameter [m], > 0",
}


def add_hull_flags(p) -> None:
    g = p.add_argument_group("hull (Myring profile, thesis (5.1)-(5.2) corrected)")
    pos = real(0.0, 1000.0, lo_open=True, unit="m")
    for k in ("a", "b", "c", "d"):
        g.add_argument(f"--{k}", type=pos, default=None, metavar="M", help=HULL_HELP[k])
    g.add_argument(
        "--n",
        type=real(0.0, 20.0, lo_open=True),
        default=None,
        metavar="N",
        help="nose index (2: elliptical) [-], in (0, 20]",
    )
    g.add_argument(
        "--theta-deg",
        dest="theta_deg",
        type=real(0.0, 90.0, lo_open=True, hi_open=True, unit="deg"),
        default=None,
        metavar="DEG",
        help="tail semi-angle at the tip [deg], in (0, 90) and tan(theta) <= 3d/(2c)",
    )
    off = real(0.0, 1000.0, unit="m")
    g.add_argument(
        "--a-offset",
        dest="a_offset",
        type=off,
        default=None,
        metavar="M",
        help="length cut off the nose tip [m], in [0, a) (default 0)",
    )
    g.add_argument(
        "--c-offset",
        dest="c_offset",
        type=off,
        default=None,
        metavar="M",
        help="length cut off the tail tip [m], in [0, c) (default 0)",
    )


def hull_of(args, design):
    from auvlib.hardware.hull import hull_from_degrees

    vals = merged(args, design, "hull", HULL_KEYS)
    missing = [k for k in ("a", "b", "c", "n", "theta_deg", "d") if k not in vals]
    if missing:
        raise UsageError(f"{flag_name(missing[0])} (or hull.{missing[0]} in --design) is required")
    name = design.name if design is not None else "hull"
    return call_library(
        lambda: hull_from_degrees(**vals, name=name), {k: flag_name(k) for k in HULL_KEYS}, "hull: "
    )


def cmd_hull(args) -> int:
    return emit_result(hull_of(args, design_of(args)).summary(), args)


# ---- water --------------------------------------------------------------------------------------
def add_water_flags(p, depth=True) -> None:
    g = p.add_argument_group("seawater (TEOS-10 density, Sharqawy et al. 2010 viscosity)")
    g.add_argument(
        "--site",
        choices=("tropical", "temperate", "arctic"),
        default=None,
        help="preset site (surface values; default temperate: 15 degC, S_P 35, 45 N); "
        "the flags below override its values",
    )
    g.add_argument(
        "--temperature",
        type=real(-2.5, 40.0, unit="degC"),
        default=None,
        metavar="C",
        help="in-situ temperature [degC], in [-2.5, 40]",
    )
    g.add_argument(
        "--salinity",
        type=real(0.0, 42.0, unit="PSU"),
        default=None,
        metavar="PSU",
        help="practical salinity [PSU], in [0, 42]",
    )
    if depth:
        g.add_argument(
            "--depth",
            type=real(0.0, 11000.0, unit="m"),
            default=None,
            metavar="M",
            help="depth at which the water is evaluated [m], in [0, 11000]",
        )
    g.add_argument(
        "--latitude",
        type=real(-90.0, 90.0, unit="deg"),
        default=None,
        metavar="DEG",
        help="latitude [deg], in [-90, 90] (gravity, pressure-depth conversion)",
    )
    g.add_argument(
        "--longitude",
        type=real(-180.0, 360.0, unit="deg"),
        default=None,
        metavar="DEG",
        help="longitude [deg], in [-180, 360]: adds the regional salinity anomaly (optional)",
    )


def site_of(args, design):
    from auvlib.hardware.water import SITES, Site

    sec = section_of(design, "site")
    preset = getattr(args, "site", None) or sec.pop("preset", None) or "temperate"
    base = SITES[preset] if preset in SITES else None
    if base is None:
        raise UsageError(f"--design: site.preset must be one of {', '.join(SITES)}, got {preset!r}")
    kw = {
        "temperature_C": base.temperature_C,
        "salinity_psu": base.salinity_psu,
        "depth_m": base.depth_m,
        "latitude_deg": base.latitude_deg,
        "longitude_deg": None,
    }
    kw.update({k: v for k, v in sec.items() if k in kw})
    given = False
    for flag, key in (
        ("temperature", "temperature_C"),
        ("salinity", "salinity_psu"),
        ("depth", "depth_m"),
        ("latitude", "latitude_deg"),
        ("longitude", "longitude_deg"),
    ):
        v = getattr(args, flag, None)
        if v is not None:
            kw[key], given = v, True
    name = base.name if not (given or sec) else "custom"
    flagmap = {
        "temperature_C": "--temperature",
        "salinity_psu": "--salinity",
        "depth_m": "--depth",
        "latitude_deg": "--latitude",
        "longitude_deg": "--longitude",
    }
    return call_library(lambda: Site(**kw, name=name), flagmap, "site: ")


def cmd_water(args) -> int:
    site = site_of(args, design_of(args))
    out = call_library(site.as_dict)
    out["mu_Pa_s"] = site.dynamic_viscosity
    out["absolute_salinity_g_kg"] = site.absolute_salinity
    return emit_result(out, args)


# ---- pressure hull ------------------------------------------------------------------------------
PH_KEYS = (
    "material",
    "outer_diameter",
    "wall",
    "length",
    "unsupported_length",
    "end_cap",
    "cap_thickness",
    "safety_factor",
)


def cmd_pressure_hull(args) -> int:
    from auvlib.hardware import pressure_hull as ph
    from auvlib.hardware.materials import material
    from auvlib.validate import real as vreal

    design = design_of(args)
    v = merged(args, design, "pressure_hull", PH_KEYS)
    v.pop("x", None)
    for k in ("material", "outer_diameter", "wall", "length"):
        if k not in v:
            raise UsageError(f"{flag_name(k)} (or pressure_hull.{k} in --design) is required")
    flagmap = {k: flag_name(k) for k in PH_KEYS}
    mat = call_library(lambda: material(v.pop("material")), flagmap)
    sf = v.pop("safety_factor", 1.5)
    call_library(lambda: vreal("safety_factor", sf, 1.0, 10.0), flagmap)
    hull = call_library(lambda: ph.PressureHull(mat, **v), flagmap)
    site = site_of(args, design)
    water = site.water()
    rating = call_library(
        lambda: compute(lambda: ph.rate(hull, sf, site.latitude_deg, water)), flagmap
    )
    out = rating.as_dict()
    out["material"] = mat.as_dict()
    return emit_result(out, args)


def add_pressure_hull_flags(p) -> None:
    from auvlib.hardware.materials import MATERIALS
    from auvlib.hardware.pressure_hull import END_CAPS

    g = p.add_argument_group("pressure hull (a cylinder with end caps under external pressure)")
    g.add_argument(
        "--material",
        choices=tuple(MATERIALS),
        default=None,
        help="material from the sourced catalogue (auvlib.hardware.materials)",
    )
    m = real(0.0, 100.0, lo_open=True, unit="m")
    g.add_argument(
        "--outer-diameter",
        dest="outer_diameter",
        type=m,
        default=None,
        metavar="M",
        help="outer diameter D_o [m], in (0, 100]",
    )
    g.add_argument(
        "--wall",
        type=m,
        default=None,
        metavar="M",
        help="cylinder wall thickness t [m], in (0, D_o/2): thinner than the outer radius",
    )
    g.add_argument(
        "--length",
        type=real(0.0, 1e4, lo_open=True, unit="m"),
        default=None,
        metavar="M",
        help="cylinder length between the caps [m], in (0, 1e4]",
    )
    g.add_argument(
        "--unsupported-length",
        dest="unsupported_length",
        type=real(0.0, 1e4, lo_open=True, unit="m"),
        default=None,
        metavar="M",
        help="length between ring stiffeners [m], in (0, length] (default: length)",
    )
    g.add_argument(
        "--end-cap",
        dest="end_cap",
        choices=END_CAPS,
        default=None,
        help="end-cap type (default hemisphere); 'none' skips the caps",
    )
    g.add_argument(
        "--cap-thickness",
        dest="cap_thickness",
        type=m,
        default=None,
        metavar="M",
        help="end-cap thickness [m] > 0 (a hemisphere's < D_o/2; default: the wall)",
    )
    g.add_argument(
        "--safety-factor",
        dest="safety_factor",
        type=real(1.0, 10.0),
        default=None,
        metavar="F",
        help="collapse pressure / rated pressure [-], in [1, 10] (default 1.5)",
    )


# ---- trim ---------------------------------------------------------------------------------------
def _station_or_bay(text: str):
    parts = text.split(",")
    try:
        vals = [float(v) for v in parts]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected a station X or a bay LO,HI in metres, got {text!r}"
        ) from None
    if len(vals) not in (1, 2) or not all(math.isfinite(v) for v in vals):
        raise argparse.ArgumentTypeError(f"expected X or LO,HI (finite, metres), got {text!r}")
    return vals[0] if len(vals) == 1 else tuple(vals)


def _parse_component(text: str):
    parts = text.split(",")
    if not 3 <= len(parts) <= 5:
        raise argparse.ArgumentTypeError(f"expected NAME,MASS,X[,Z[,WET_VOLUME]], got {text!r}")
    try:
        nums = [float(v) for v in parts[1:]]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"MASS, X, Z, WET_VOLUME must be numbers (kg, m, m, m^3): {text!r}"
        ) from None
    return {"name": parts[0], **dict(zip(("mass", "x", "z", "wet_volume"), nums, strict=False))}


def _components(args, design):
    from auvlib.hardware.hydro import Component

    raw = [dict(c) for c in ((design.section("components") if design else None) or [])]
    raw += list(getattr(args, "component", None) or [])
    if not raw:
        raise UsageError("--component (or components in --design) is required")
    out = []
    for i, c in enumerate(raw):
        out.append(call_library(lambda c=c: Component(**c), where=f"--component/components[{i}]: "))
    return out


TRIM_KEYS = (
    "target_pitch_deg",
    "target_net_buoyancy",
    "ballast_x",
    "ballast_z",
    "foam_x",
    "foam_z",
    "ballast_density",
    "foam_density",
    "max_ballast_mass",
    "max_foam_volume",
)


def cmd_trim(args) -> int:
    import math as _m

    from auvlib.hardware import hydro

    design = design_of(args)
    hull = hull_of(args, design)
    comps = _components(args, design)
    water = site_of(args, design).water()
    h = call_library(lambda: hydro.hydrostatics(hull, comps, water), where="--component: ")
    out = {"hull": hull.summary(), "untrimmed": h.as_dict()}
    t = merged(args, design, "trim", TRIM_KEYS)
    t = {k: (tuple(v) if isinstance(v, list) else v) for k, v in t.items()}
    if not t and args.target_bg is None:
        return emit_result(out, args)
    need = [k for k in ("ballast_x", "ballast_z", "foam_x", "foam_z") if k not in t]
    if need:
        raise UsageError(
            f"{flag_name(need[0])} (or trim.{need[0]}) is required for a trim solution"
        )
    flagmap = {k: flag_name(k) for k in TRIM_KEYS}
    flagmap.update({"target_pitch": "--target-pitch-deg", "target_BG": "--target-bg"})
    if args.target_bg is not None:
        if any(isinstance(t[k], tuple) for k in ("ballast_x", "foam_x")):
            raise UsageError("--ballast-x/--foam-x must be single stations with --target-bg")
        kw = {k: t[k] for k in ("ballast_x", "ballast_z", "foam_x", "foam_z")}
        for k in ("ballast_density", "foam_density"):
            if k in t:
                kw[k] = t[k]
        call_library(
            lambda: hydro.trim(
                hull,
                comps,
                target_net_buoyancy=t.get("target_net_buoyancy", 2.0),
                target_BG=args.target_bg,
                water=water,
                max_pitch=None,
                **kw,
            ),
            flagmap,
        )  # validates the inputs; the solve itself may still fail below
        sol = compute(
            lambda: hydro.trim(
                hull,
                comps,
                target_net_buoyancy=t.get("target_net_buoyancy", 2.0),
                target_BG=args.target_bg,
                water=water,
                max_pitch=_m.radians(args.max_pitch_deg),
                **kw,
            ),
            "trim: ",
        )
        out["trim"] = {
            "ballast_mass_kg": sol.ballast_mass,
            "ballast_volume_m3": sol.ballast_volume,
            "foam_volume_m3": sol.foam_volume,
            "foam_mass_kg": sol.foam_mass,
            "trimmed": sol.result.as_dict(),
        }
        return emit_result(out, args)
    kw = dict(t)
    kw["target_pitch"] = _m.radians(kw.pop("target_pitch_deg", 0.0))
    res = call_library(lambda: hydro.trim_fore_aft(hull, comps, water=water, **kw), flagmap)
    if not res.feasible:
        raise ComputeError("trim: " + "; ".join(res.unmet))
    out["trim"] = res.as_dict()
    return emit_result(out, args)


def add_trim_flags(p) -> None:
    p.add_argument(
        "--component",
        action="append",
        type=_parse_component,
        metavar="NAME,MASS,X[,Z[,WET]]",
        help="a part: name, mass [kg], station aft of the nose tip [m], offset below the axis "
        "[m, default 0], wet volume outside the dry envelope [m^3, default 0]; repeatable",
    )
    g = p.add_argument_group("trim (ballast low, foam high)")
    g.add_argument(
        "--target-pitch-deg",
        dest="target_pitch_deg",
        type=real(-45.0, 45.0, lo_open=True, hi_open=True, unit="deg"),
        default=None,
        metavar="DEG",
        help="static pitch target [deg], nose up positive, in (-45, 45) (default 0)",
    )
    g.add_argument(
        "--target-net-buoyancy",
        dest="target_net_buoyancy",
        type=real(-1e4, 1e4, unit="N"),
        default=None,
        metavar="N",
        help="buoyancy minus weight target [N], in [-1e4, 1e4] "
        "(default 0; +2 N surfaces a small AUV if power fails)",
    )
    g.add_argument(
        "--target-bg",
        dest="target_bg",
        type=real(0.0, 10.0, lo_open=True, unit="m"),
        default=None,
        metavar="M",
        help="instead of a pitch target: CG-below-CB target [m] with ballast and foam at fixed "
        "stations (the static pitch is then checked against --max-pitch-deg)",
    )
    g.add_argument(
        "--max-pitch-deg",
        dest="max_pitch_deg",
        type=real(0.0, 90.0, lo_open=True, hi_open=True, unit="deg"),
        default=5.0,
        metavar="DEG",
        help="largest static pitch accepted with --target-bg [deg], in (0, 90) (default 5)",
    )
    for part, what in (("ballast", "lead ballast"), ("foam", "syntactic foam")):
        g.add_argument(
            f"--{part}-x",
            dest=f"{part}_x",
            type=_station_or_bay,
            default=None,
            metavar="X|LO,HI",
            help=f"{what}: a station or a bay LO,HI aft of the nose tip [m], within [0, length]",
        )
        g.add_argument(
            f"--{part}-z",
            dest=f"{part}_z",
            type=real(-10.0, 10.0, unit="m"),
            default=None,
            metavar="M",
            help=f"{what}: offset below the axis [m], within the local radius",
        )
    g.add_argument(
        "--ballast-density",
        dest="ballast_density",
        type=real(0.0, 25000.0, lo_open=True, unit="kg/m^3"),
        default=None,
        metavar="KG_M3",
        help="ballast density [kg/m^3], above the water's, up to 25000 (default lead, 11340)",
    )
    g.add_argument(
        "--foam-density",
        dest="foam_density",
        type=real(0.0, 1100.0, lo_open=True, unit="kg/m^3"),
        default=None,
        metavar="KG_M3",
        help="foam density [kg/m^3], below the water's (default 500, syntactic foam)",
    )
    g.add_argument(
        "--max-ballast-mass",
        dest="max_ballast_mass",
        type=real(0.0, 1e6, lo_open=True, unit="kg"),
        default=None,
        metavar="KG",
        help="largest ballast mass that fits [kg] > 0",
    )
    g.add_argument(
        "--max-foam-volume",
        dest="max_foam_volume",
        type=real(0.0, 1e3, lo_open=True, unit="m^3"),
        default=None,
        metavar="M3",
        help="largest foam volume that fits [m^3] > 0",
    )
