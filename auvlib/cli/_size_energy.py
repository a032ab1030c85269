"""``size drag``, ``power``, ``battery``, ``endurance``, ``sensors`` and ``coefficients``."""

from __future__ import annotations

import argparse

from ._common import UsageError, real
from ._size_base import call_library, compute, design_of, emit_result, flag_name, merged, section_of
from ._size_hull import hull_of, site_of


# ---- drag ---------------------------------------------------------------------------------------
def add_drag_flags(p, speed=True) -> None:
    g = p.add_argument_group("axial drag and propulsion")
    g.add_argument(
        "--method",
        choices=("ittc57", "prestero", "constant"),
        default=None,
        help="drag method: ITTC-57 friction x Hoerner form factor (default), Prestero's "
        "constant C_D, or the --cd you give",
    )
    g.add_argument(
        "--cd",
        type=real(0.0, 2.0, lo_open=True),
        default=None,
        metavar="CD",
        help="drag coefficient on the frontal area [-], in (0, 2] (implies --method constant)",
    )
    g.add_argument(
        "--appendage-factor",
        dest="appendage_factor",
        type=real(1.0, 5.0),
        default=None,
        metavar="F",
        help="multiplier on C_D for fins, sensors and roughness [-], in [1, 5]",
    )
    g.add_argument(
        "--eta-propeller",
        dest="eta_propeller",
        type=real(0.0, 1.0, lo_open=True),
        default=None,
        metavar="ETA",
        help="open-water propeller efficiency [-], in (0, 1] (default 0.6)",
    )
    g.add_argument(
        "--eta-motor",
        dest="eta_motor",
        type=real(0.0, 1.0, lo_open=True),
        default=None,
        metavar="ETA",
        help="motor and drive efficiency [-], in (0, 1] (default 0.7)",
    )
    if speed:
        g.add_argument(
            "--speed",
            type=real(0.0, 20.0, lo_open=True, unit="m/s"),
            default=None,
            metavar="M_S",
            help="speed [m/s], in (0, 20] (default 1.5)",
        )


DRAG_KEYS = ("method", "cd", "appendage_factor", "eta_propeller", "eta_motor", "speed")


def _drag(args, design, hull, water):
    from auvlib.hardware.propulsion import AxialDrag, Efficiency

    p = merged(args, design, "propulsion", DRAG_KEYS)
    method = p.get("method", "constant" if p.get("cd") is not None else "ittc57")
    flagmap = {k: flag_name(k) for k in DRAG_KEYS}
    drag = call_library(
        lambda: AxialDrag(hull, method, water, p.get("appendage_factor", 1.0), p.get("cd")),
        flagmap,
    )
    eff = call_library(
        lambda: Efficiency(p.get("eta_propeller", 0.6), p.get("eta_motor", 0.7)), flagmap
    )
    return drag, eff, p


def cmd_drag(args) -> int:
    from auvlib.hardware import propulsion as P

    design = design_of(args)
    hull = hull_of(args, design)
    water = site_of(args, design).water()
    drag, eff, p = _drag(args, design, hull, water)
    U = p.get("speed", 1.5)
    out = call_library(
        lambda: {
            "method": drag.method,
            "speed_m_s": U,
            "reynolds": drag.reynolds(U),
            "drag_coefficient": drag.drag_coefficient(U),
            "drag_N": drag.drag(U),
            "X_uu_kg_m": drag.X_uu(U),
            "tow_power_W": drag.tow_power(U),
            "propulsive_power_W": drag.propulsive_power(U, eff),
            "eta_total": eff.total,
            "water": {"rho_kg_m3": water.rho, "nu_m2_s": water.nu},
        },
        {"U": "--speed"},
    )
    if args.thrust_kgf is not None:
        T = args.thrust_kgf * 9.80665
        out["max_speed_m_s"] = compute(lambda: P.max_speed(drag, T), "--thrust-kgf: ")
    return emit_result(out, args)


# ---- power --------------------------------------------------------------------------------------
def cmd_power(args) -> int:
    from auvlib.hardware import catalog, power

    entries = call_library(lambda: catalog.load_components(args.catalog), where="--catalog: ")
    budget = power.power_budget(entries)
    conv = call_library(
        lambda: power.Converter(
            "converter", args.converter_w, args.v_in, args.v_out, args.i_out_max, args.efficiency
        ),
        {
            "rated_power_W": "--converter-w",
            "V_in": "--v-in",
            "V_out": "--v-out",
            "I_out_max": "--i-out-max",
            "efficiency": "--efficiency",
        },
    )
    worst = max(b.peak_W for b in budget.values())
    check = power.check_converter(conv, worst) if worst > 0 else None
    out = {
        "phases": {
            ph: {
                "hotel_W": b.hotel_W,
                "peak_W": b.peak_W,
                "battery_W": power.battery_power(b.hotel_W, 0.0, conv),
            }
            for ph, b in budget.items()
        },
        "mass_kg": sum(e.total_mass_kg for e in entries),
        "volume_L": sum(e.total_volume_L for e in entries),
        "converter": check.as_dict() if check else None,
    }
    return emit_result(out, args)


# ---- battery and endurance ----------------------------------------------------------------------
BATTERY_KEYS = ("chemistry", "usable_energy_wh", "nominal_energy_wh", "dod", "reserve")


def add_battery_flags(p) -> None:
    from auvlib.hardware.battery import CHEMISTRIES

    g = p.add_argument_group("battery pack")
    g.add_argument(
        "--chemistry",
        choices=tuple(CHEMISTRIES),
        default=None,
        help="cell chemistry (sourced Wh/kg and Wh/L ranges in auvlib.hardware.battery)",
    )
    e = real(0.0, 1e7, lo_open=True, unit="Wh")
    g.add_argument(
        "--usable-energy-wh",
        dest="usable_energy_wh",
        type=e,
        default=None,
        metavar="WH",
        help="energy the mission may use [Wh], in (0, 1e7]; the pack is sized for it",
    )
    g.add_argument(
        "--nominal-energy-wh",
        dest="nominal_energy_wh",
        type=e,
        default=None,
        metavar="WH",
        help="instead: the pack's nameplate energy [Wh], in (0, 1e7]; usable = nominal x DoD "
        "x (1 - reserve)",
    )
    g.add_argument(
        "--dod",
        type=real(0.0, 1.0, lo_open=True),
        default=None,
        metavar="F",
        help="depth of discharge [-], in (0, 1] (default: the chemistry's)",
    )
    g.add_argument(
        "--reserve",
        type=real(0.0, 0.9),
        default=None,
        metavar="F",
        help="fraction of the energy kept for recovery [-], in [0, 0.9] (default 0.2)",
    )


def _pack(args, design):
    from auvlib.hardware import battery

    b = merged(args, design, "battery", BATTERY_KEYS)
    if "chemistry" not in b:
        raise UsageError("--chemistry (or battery.chemistry in --design) is required")
    if ("usable_energy_wh" in b) == ("nominal_energy_wh" in b):
        raise UsageError("give exactly one of --usable-energy-wh and --nominal-energy-wh")
    flagmap = {
        "chemistry": "--chemistry",
        "usable_energy_Wh": "--usable-energy-wh",
        "nominal_energy_Wh": "--nominal-energy-wh",
        "dod": "--dod",
        "reserve": "--reserve",
    }
    chem = call_library(lambda: battery.chemistry(b["chemistry"]), flagmap)
    dod, reserve = b.get("dod"), b.get("reserve", 0.2)
    if "nominal_energy_wh" in b:
        return call_library(
            lambda: battery.pack_from_nominal(b["nominal_energy_wh"], chem, dod, reserve), flagmap
        )
    return call_library(
        lambda: battery.size_pack(b["usable_energy_wh"], chem, dod, reserve), flagmap
    )


def _pack_dict(pack) -> dict:
    return {
        "chemistry": pack.chemistry,
        "nominal_energy_Wh": pack.nominal_energy_Wh,
        "usable_energy_Wh": pack.usable_energy_Wh,
        "mass_kg": pack.mass_kg,
        "volume_L": pack.volume_L,
        "mass_range_kg": list(pack.mass_range_kg),
        "volume_range_L": list(pack.volume_range_L),
    }


def cmd_battery(args) -> int:
    return emit_result({"pack": _pack_dict(_pack(args, design_of(args)))}, args)


def cmd_endurance(args) -> int:
    from auvlib.hardware import battery

    design = design_of(args)
    hull = hull_of(args, design)
    water = site_of(args, design).water()
    pack = _pack(args, design)
    drag, eff, p = _drag(args, design, hull, water)
    hotel = args.hotel_w if args.hotel_w is not None else section_of(design, "power").get("hotel_w")
    if hotel is None:
        raise UsageError("--hotel-w (or power.hotel_w in --design) is required")
    model = call_library(
        lambda: battery.Endurance(pack.usable_energy_Wh, hotel, drag, eff), {"hotel_W": "--hotel-w"}
    )
    best = call_library(
        lambda: compute(lambda: battery.range_optimal_speed(model, args.max_speed)),
        {"max_speed": "--max-speed"},
    )
    out = {
        "pack": _pack_dict(pack),
        "range_optimal": {
            "speed_m_s": best.speed,
            "range_m": best.range_m,
            "endurance_h": best.endurance_h,
            "propulsion_W": best.propulsion_W,
            "propulsion_to_hotel": best.propulsion_to_hotel,
        },
    }
    if "speed" in p:
        U = p["speed"]
        out["at_speed"] = call_library(
            lambda: {
                "speed_m_s": U,
                "power_W": float(model.power_W(U)),
                "endurance_h": float(model.endurance_h(U)),
                "range_m": float(model.range_m(U)),
            },
            {"U": "--speed"},
        )
    return emit_result(out, args)


# ---- sensors ------------------------------------------------------------------------------------
SENSOR_KEYS = (
    "max_depth",
    "pressure_rating_psi",
    "pressure_kind",
    "altitude",
    "bits_per_message",
    "messages_per_hour",
    "modem_rate",
    "mission_radius",
)


def cmd_sensors(args) -> int:
    from auvlib.hardware import sensors

    design = design_of(args)
    s = merged(args, design, "sensors", SENSOR_KEYS)
    water = site_of(args, design).water()
    flagmap = {
        "max_depth_m": "--max-depth",
        "depth_m": "--max-depth",
        "rating_psi": "--pressure-rating-psi",
        "mission_altitude_m": "--altitude",
        "bits_per_message": "--bits-per-message",
        "messages_per_hour": "--messages-per-hour",
        "modem_rate_bps": "--modem-rate",
        "mission_radius_m": "--mission-radius",
    }
    checks = []
    if "max_depth" in s or "pressure_rating_psi" in s:
        if "max_depth" not in s or "pressure_rating_psi" not in s:
            raise UsageError("--max-depth and --pressure-rating-psi go together")
        checks.append(
            call_library(
                lambda: sensors.check_pressure_sensor(
                    s["max_depth"],
                    s["pressure_rating_psi"],
                    s.get("pressure_kind", "absolute"),
                    water,
                ),
                flagmap,
            )
        )
    if "altitude" in s:
        checks.append(call_library(lambda: sensors.check_dvl_altitude(s["altitude"]), flagmap))
    if "bits_per_message" in s or "messages_per_hour" in s:
        if "bits_per_message" not in s or "messages_per_hour" not in s:
            raise UsageError("--bits-per-message and --messages-per-hour go together")
        checks.append(
            call_library(
                lambda: sensors.check_modem_budget(
                    s["bits_per_message"], s["messages_per_hour"], s.get("modem_rate", 40.0)
                ),
                flagmap,
            )
        )
    if "mission_radius" in s:
        checks.append(
            call_library(
                lambda: sensors.check_usbl_range(s["mission_radius"], s.get("max_depth", 0.0)),
                flagmap,
            )
        )
    if not checks:
        raise UsageError(
            "give at least one of --max-depth/--pressure-rating-psi, --altitude, "
            "--bits-per-message/--messages-per-hour, --mission-radius"
        )
    out = {"all_passed": all(c.passed for c in checks), "checks": [c.as_dict() for c in checks]}
    return emit_result(out, args)


def add_sensor_flags(p) -> None:
    g = p.add_argument_group("sensor checks (thesis sec. 5.5.2 defaults)")
    g.add_argument(
        "--max-depth",
        dest="max_depth",
        type=real(0.0, 11000.0, unit="m"),
        default=None,
        metavar="M",
        help="deepest mission depth [m], in [0, 11000]",
    )
    g.add_argument(
        "--pressure-rating-psi",
        dest="pressure_rating_psi",
        type=real(0.0, 1e5, lo_open=True, unit="psi"),
        default=None,
        metavar="PSI",
        help="depth sensor's full-scale rating [psi], in (0, 1e5]",
    )
    g.add_argument(
        "--pressure-kind",
        dest="pressure_kind",
        choices=("gauge", "absolute"),
        default=None,
        help="the sensor reads gauge or absolute pressure (default absolute)",
    )
    g.add_argument(
        "--altitude",
        type=real(0.0, 1e4, unit="m"),
        default=None,
        metavar="M",
        help="mission altitude above the sea floor for the DVL window [m], in [0, 1e4]",
    )
    g.add_argument(
        "--bits-per-message",
        dest="bits_per_message",
        type=real(0.0, 1e9, lo_open=True, unit="bit"),
        default=None,
        metavar="BITS",
        help="status-message size [bit], in (0, 1e9]",
    )
    g.add_argument(
        "--messages-per-hour",
        dest="messages_per_hour",
        type=real(0.0, 1e6, lo_open=True, unit="1/h"),
        default=None,
        metavar="N",
        help="status messages per hour, in (0, 1e6]",
    )
    g.add_argument(
        "--modem-rate",
        dest="modem_rate",
        type=real(0.0, 1e9, lo_open=True, unit="bit/s"),
        default=None,
        metavar="BPS",
        help="acoustic modem bit rate [bit/s] (default 40)",
    )
    g.add_argument(
        "--mission-radius",
        dest="mission_radius",
        type=real(0.0, 1e6, unit="m"),
        default=None,
        metavar="M",
        help="largest horizontal distance from the ship for the USBL [m]",
    )


# ---- coefficients -------------------------------------------------------------------------------
def cmd_coefficients(args) -> int:
    from auvlib.hardware import estimate as E
    from auvlib.hardware import hydro
    from auvlib.hardware.reference import FinSet

    design = design_of(args)
    hull = hull_of(args, design)
    water = site_of(args, design).water()
    f = section_of(design, "fins")
    for key, flag in (
        ("area", "fin_area"),
        ("span", "fin_span"),
        ("x", "fin_x"),
        ("count", "fin_count"),
        ("effectiveness", "fin_effectiveness"),
    ):
        v = getattr(args, flag)
        if v is not None:
            f[key] = v
    for k in ("area", "span", "x"):
        if k not in f:
            raise UsageError(f"--fin-{k} (or fins.{k} in --design) is required")
    fins = call_library(
        lambda: FinSet(f["area"], f["span"], f["x"], f.get("count", 2)),
        {
            "area": "--fin-area",
            "span": "--fin-span",
            "x_from_nose": "--fin-x",
            "count": "--fin-count",
        },
    )
    mass = args.mass if args.mass is not None else water.rho * hull.volume
    I_z = (
        args.I_z
        if args.I_z is not None
        else call_library(lambda: hydro.solid_yaw_inertia(hull, mass), {"mass": "--mass"})
    )
    opts = call_library(
        lambda: E.EstimateOptions(
            drag_speed=args.drag_speed, fin_effectiveness=f.get("effectiveness", 1.0)
        ),
        {"drag_speed": "--drag-speed", "fin_effectiveness": "--fin-effectiveness"},
    )
    est = call_library(
        lambda: E.estimate_coefficients(hull, fins, mass, I_z, water, opts),
        {"mass": "--mass", "I_z": "--I-z", "fins.x_from_nose": "--fin-x"},
    )
    out = {
        "values": est.values,
        "methods": est.methods,
        "x_origin_m": est.x_origin,
        "mass_kg": mass,
        "I_z_kg_m2": I_z,
    }
    return emit_result(out, args)


def add_coefficient_flags(p) -> None:
    g = p.add_argument_group("fins (NACA 0012 rudders) and mass")
    pos = real(0.0, 100.0, lo_open=True, unit="m")
    g.add_argument(
        "--fin-area",
        dest="fin_area",
        type=real(0.0, 100.0, lo_open=True, unit="m^2"),
        default=None,
        metavar="M2",
        help="planform area of one fin [m^2] > 0",
    )
    g.add_argument(
        "--fin-span",
        dest="fin_span",
        type=pos,
        default=None,
        metavar="M",
        help="span of one fin, root to tip [m] > 0",
    )
    g.add_argument(
        "--fin-x",
        dest="fin_x",
        type=pos,
        default=None,
        metavar="M",
        help="fins' centre of pressure aft of the nose tip [m], aft of the CB, on the hull",
    )

    def count(text):
        try:
            n = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected an integer in [1, 8], got {text!r}"
            ) from None
        if not 1 <= n <= 8:
            raise argparse.ArgumentTypeError(f"must be in [1, 8], got {text}")
        return n

    g.add_argument(
        "--fin-count",
        dest="fin_count",
        type=count,
        default=None,
        metavar="N",
        help="fins producing side force, in [1, 8] (default 2: upper and lower rudder)",
    )
    g.add_argument(
        "--fin-effectiveness",
        dest="fin_effectiveness",
        type=real(0.0, 1.0, lo_open=True),
        default=None,
        metavar="F",
        help="lift factor for the hull's boundary layer [-], in (0, 1] (default 1)",
    )
    g.add_argument(
        "--mass",
        type=real(0.0, 1e6, lo_open=True, unit="kg"),
        default=None,
        metavar="KG",
        help="vehicle mass [kg] (default: the neutrally buoyant envelope, rho V)",
    )
    g.add_argument(
        "--I-z",
        dest="I_z",
        type=real(0.0, 1e8, lo_open=True, unit="kg m^2"),
        default=None,
        metavar="KG_M2",
        help="yaw inertia about the CB [kg m^2] (default: uniformly filled hull)",
    )
    g.add_argument(
        "--drag-speed",
        dest="drag_speed",
        type=real(0.0, 20.0, lo_open=True, unit="m/s"),
        default=1.5,
        metavar="M_S",
        help="speed at which X_uu is taken [m/s] (default 1.5)",
    )
