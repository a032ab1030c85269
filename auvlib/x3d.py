"""Export simulation results to an X3D scene (ISO/IEC 19775, VRML's successor), XML encoding.

The thesis animated its AUVs in VRML with Simulink 3D (sec. 5.3-5.4): a Transform node per
vehicle whose translation and rotation the simulation drove. An X3D file does the same without
Simulink: per vehicle a ``TimeSensor`` drives a ``PositionInterpolator`` and an
``OrientationInterpolator`` whose outputs are routed to the vehicle's ``Transform``, so the
recorded motion plays in any X3D/VRML viewer (view3dscene, FreeWRL, X_ITE, Blender's importer).

Frames
------
Ours is north-east-down; X3D is right-handed with y up. :mod:`auvlib.x3d_frames` holds the
map (:data:`~auvlib.x3d_frames.NED_TO_X3D`: X3D (X, Y, Z) = (x, -z, y)) and the rotations.

Scene
-----
- a sea-floor rectangle with a 2-D grid on it (scale cue), under the whole run; for runs with
  their own depth (6-DOF), a translucent sea surface at z = 0 above it;
- one ``Transform`` per vehicle holding its hull: a surface of revolution of the Myring profile
  (:class:`auvlib.hardware.hull.MyringHull`) as an ``IndexedFaceSet``, DEF'd once and USE'd by
  every vehicle; the body origin is placed at the hull's centre of buoyancy;
- a static trail per vehicle (``IndexedLineSet`` of the whole path);
- a ``TimeSensor`` (looping, ``cycleInterval`` = simulated duration / ``speedup``) with the two
  interpolators per vehicle and the four ROUTEs;
- viewpoints "top", "side" (from the east, north to the right) and "follow" (behind and above the
  leader, inside its Transform so it moves with it).

The builder uses :mod:`xml.etree.ElementTree` only; this module imports no plotting library.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import validate
from .hardware.hull import MyringHull
from .hardware.reference import THESIS_DESIGN_HULL
from .kinematics import J1
from .sim import SimResult
from .x3d_frames import (  # noqa: F401 (also reached as auvlib.x3d.<name>)
    NED_TO_X3D,
    axis_angle_to_matrix,
    look_at_orientation,
    matrix_to_axis_angle,
    matrix_to_quaternion,
    ned_rotation_to_x3d,
    ned_to_x3d,
    x3d_to_ned,
)

X3D_VERSION = "3.3"
X3D_PROFILE = "Immersive"
_XSI = "http://www.w3.org/2001/XMLSchema-instance"
_SCHEMA = f"http://www.web3d.org/specifications/x3d-{X3D_VERSION}.xsd"
_DOCTYPE = (
    f'<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D {X3D_VERSION}//EN" '
    f'"http://www.web3d.org/specifications/x3d-{X3D_VERSION}.dtd">'
)

#: Default vehicle colours (RGB in [0, 1]), cycled: orange, blue, red, green, magenta, yellow
#: (each stands out on the sand-coloured sea floor of both scenes).
DEFAULT_COLORS = (
    (0.95, 0.45, 0.10),
    (0.15, 0.40, 0.85),
    (0.85, 0.15, 0.15),
    (0.15, 0.65, 0.30),
    (0.70, 0.25, 0.70),
    (0.95, 0.80, 0.10),
)

#: Name of the metadata entry on each TimeSensor holding the simulated time span (t0, t1) [s].
TIME_SPAN_METADATA = "simulation_time_span_s"
#: Range [m] of the overall length a hull is drawn at (``length`` of :func:`scene`).
MIN_HULL_LENGTH, MAX_HULL_LENGTH = 0.01, 1000.0
#: Range of ``speedup`` (playback over simulated time): 1000x slow motion to 10^4x fast, so the
#: TimeSensor's cycleInterval stays a finite, playable number.
MIN_SPEEDUP, MAX_SPEEDUP = 1e-3, 1e4


# --------------------------------------------------------------------------------------------
# Tracks: any simulation result, normalised
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Track:
    """The pose history of one vehicle, in our NED frame.

    Attributes
    ----------
    t : (n,) sample times [s], strictly increasing
    x, y : (n,) position north and east [m]
    psi : (n,) heading [rad], from x toward y
    z : (n,) depth [m] (down), or None for "the scene's fixed depth" (3-DOF model)
    phi, theta : (n,) roll and pitch [rad], or None for 0 (3-DOF model)
    name : label
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray
    z: np.ndarray | None = None
    phi: np.ndarray | None = None
    theta: np.ndarray | None = None
    name: str = "AUV"

    def __post_init__(self) -> None:
        t = np.asarray(self.t, dtype=float)
        if t.ndim != 1 or t.size < 2:
            raise ValueError(f"t must be 1-D with at least 2 samples, got shape {t.shape}")
        if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
            raise ValueError("t must be finite and strictly increasing [s]")
        object.__setattr__(self, "t", t)
        for f in ("x", "y", "psi", "z", "phi", "theta"):
            a = getattr(self, f)
            if a is None:
                if f in ("x", "y", "psi"):
                    raise ValueError(f"{f} is required")
                continue
            a = np.asarray(a, dtype=float)
            if a.shape != t.shape:
                raise ValueError(f"{f} must have the shape of t {t.shape}, got {a.shape}")
            if not np.all(np.isfinite(a)):
                raise ValueError(f"{f} must be finite (cut a diverged run first)")
            object.__setattr__(self, f, a)

    def depth(self, default: float) -> np.ndarray:
        """z [m] (down), or ``default`` at every sample when the track has none.

        Parameters
        ----------
        default : float
            Depth [m] (down, >= 0 in the scenes) used for a track without a z history.
        """
        return np.full_like(self.t, float(default)) if self.z is None else self.z

    def rotations(self) -> np.ndarray:
        """(n, 3, 3) body-to-NED rotations J1(phi, theta, psi) of (A.1)."""
        zero = np.zeros_like(self.t)
        phi = zero if self.phi is None else self.phi
        theta = zero if self.theta is None else self.theta
        return np.array([J1(a, b, c) for a, b, c in zip(phi, theta, self.psi, strict=True)])


def vehicle_ids(result: SimResult) -> list[int]:
    """Vehicle ids j of a multi-vehicle result: those with states ``x_j``, ``y_j``, ``psi_j``.

    A formation loop (:mod:`auvlib.control.formation`) suffixes every state with its vehicle's
    id; a single-vehicle loop has plain ``x``, ``y``, ``psi`` and no ids (an empty list).

    Parameters
    ----------
    result : SimResult
        A simulation result (only its state names are read).
    """
    names = set(result.state_names)
    ids = []
    for n in result.state_names:
        head, _, tail = n.rpartition("_")
        if head == "x" and tail.isdigit() and {f"y_{tail}", f"psi_{tail}"} <= names:
            ids.append(int(tail))
    return sorted(ids)


def _tracks_of_run(r: SimResult) -> list[Track]:
    """One track per vehicle of a single-run result (several for a formation)."""
    if all(k in r.state_names for k in ("x", "y", "psi")):
        opt = {k: r[k] for k in ("z", "phi", "theta") if k in r}
        return [Track(r.t, r["x"], r["y"], r["psi"], **opt)]
    ids = vehicle_ids(r)
    if not ids:
        raise ValueError(
            "results must have states x, y, psi (one vehicle) or x_j, y_j, psi_j (vehicle j of "
            f"a formation); got states {r.state_names}"
        )
    out = []
    for j in ids:
        opt = {k: r[f"{k}_{j}"] for k in ("z", "phi", "theta") if f"{k}_{j}" in r}
        out.append(Track(r.t, r[f"x_{j}"], r[f"y_{j}"], r[f"psi_{j}"], **opt, name=f"AUV {j}"))
    return out


def as_tracks(results, names=None) -> list[Track]:
    """Normalise simulation results to a list of :class:`Track`.

    Parameters
    ----------
    results : a :class:`auvlib.sim.SimResult` (a single run, or a batch: one track per run, each
        cut at its divergence; a formation result gives one track per vehicle, see
        :func:`vehicle_ids`), a mapping with keys ``t``, ``x``, ``y``, ``psi`` (optionally
        ``z``, ``phi``, ``theta``), a :class:`Track`, or a sequence of these.
    names : labels, one per track (default "AUV 0", "AUV 1", ...)

    Returns
    -------
    list of Track
    """
    items = results if isinstance(results, (list, tuple)) else [results]
    tracks: list[Track] = []
    for item in items:
        if isinstance(item, Track):
            tracks.append(item)
        elif isinstance(item, SimResult):
            runs = [item.run(i) for i in range(len(item.n_valid))] if item.batch else [item]
            for r in runs:
                tracks.extend(_tracks_of_run(r))
        elif isinstance(item, Mapping):
            missing = [k for k in ("t", "x", "y", "psi") if k not in item]
            if missing:
                raise ValueError(f"results mapping lacks the keys {missing}")
            opt = {k: item[k] for k in ("z", "phi", "theta") if k in item}
            tracks.append(Track(item["t"], item["x"], item["y"], item["psi"], **opt))
        else:
            raise ValueError(
                "results must be a SimResult, a Track, a mapping with t, x, y, psi, or a list "
                f"of them; got {type(item).__name__}"
            )
    if not tracks:
        raise ValueError("results must hold at least one run")
    if names is None:
        names = [item.name if item.name != "AUV" else f"AUV {i}" for i, item in enumerate(tracks)]
    names = list(names)
    if len(names) != len(tracks):
        raise ValueError(f"names must have one entry per run ({len(tracks)}), got {len(names)}")
    return [
        Track(k.t, k.x, k.y, k.psi, k.z, k.phi, k.theta, str(n))
        for k, n in zip(tracks, names, strict=True)
    ]


# --------------------------------------------------------------------------------------------
# Geometry: the Myring hull as a mesh
# --------------------------------------------------------------------------------------------
def hull_scale(hull: MyringHull, length: float | None) -> float:
    """Uniform scale factor that gives the hull an overall ``length`` (1 for None).

    Parameters
    ----------
    hull : MyringHull
        The hull (its own overall length is ``hull.length`` [m]).
    length : float or None
        Wanted overall length [m], in [:data:`MIN_HULL_LENGTH`, :data:`MAX_HULL_LENGTH`]; None
        keeps the hull's own.
    """
    if length is None:
        return 1.0
    # a hull below a centimetre has no drawable geometry (its normals and views degenerate)
    length = validate.real("length", length, MIN_HULL_LENGTH, MAX_HULL_LENGTH, unit="m")
    return length / hull.length


def hull_mesh(
    hull: MyringHull = THESIS_DESIGN_HULL,
    n_per_section: int = 12,
    n_phi: int = 20,
    length: float | None = None,
):
    """A closed polygon mesh of the hull's surface of revolution, in body axes.

    Body axes: x forward, y starboard, z down [m], origin at the hull's centre of buoyancy
    (:attr:`MyringHull.x_cb`), so a station s aft of the nose tip sits at x = x_cb - s.

    Parameters
    ----------
    hull : the Myring hull; its :meth:`~MyringHull.profile_points` give the rings
    n_per_section : profile points per section (nose, mid-body, tail), in [2, 200]
    n_phi : points per ring, in [3, 360]
    length : overall length to scale the hull to [m] (e.g. the simulated vehicle's), or None

    Returns
    -------
    vertices : (V, 3) float [m], body axes
    faces : list of vertex-index tuples, counter-clockwise seen from outside (quads on the
        sides, triangles at a pointed tip, an n_phi-gon cap on a truncated end)
    """
    if not (isinstance(n_per_section, int) and 2 <= n_per_section <= 200):
        raise ValueError(f"n_per_section must be an integer in [2, 200], got {n_per_section!r}")
    if not (isinstance(n_phi, int) and 3 <= n_phi <= 360):
        raise ValueError(f"n_phi must be an integer in [3, 360], got {n_phi!r}")
    k = hull_scale(hull, length)
    pts = hull.profile_points(n_per_section)
    phi = 2.0 * math.pi * np.arange(n_phi) / n_phi
    tip_eps = 1e-9 * hull.d
    vertices: list = []
    rings: list = []  # per station: list of vertex indices (one index for a pointed tip)
    for s, r in pts:
        xb = (hull.x_cb - s) * k
        if r <= tip_eps:
            rings.append([len(vertices)])
            vertices.append((xb, 0.0, 0.0))
        else:
            start = len(vertices)
            rk = r * k
            ring = zip(np.cos(phi), np.sin(phi), strict=True)
            vertices.extend((xb, rk * c, rk * sn) for c, sn in ring)
            rings.append(list(range(start, start + n_phi)))
    faces: list = []
    if len(rings[0]) > 1:  # truncated nose: a flat cap facing forward (+x)
        faces.append(tuple(rings[0]))
    for a, b in zip(rings[:-1], rings[1:], strict=True):  # a ahead of b
        for j in range(n_phi):
            jn = (j + 1) % n_phi
            if len(a) == 1 and len(b) == 1:
                continue
            if len(a) == 1:
                faces.append((a[0], b[j], b[jn]))
            elif len(b) == 1:
                faces.append((a[j], b[0], a[jn]))
            else:
                faces.append((a[j], b[j], b[jn], a[jn]))
    if len(rings[-1]) > 1:  # truncated tail: a flat cap facing aft (-x)
        faces.append(tuple(reversed(rings[-1])))
    return np.array(vertices, dtype=float), faces


# --------------------------------------------------------------------------------------------
# Keys: subsample a track for the interpolators
# --------------------------------------------------------------------------------------------
def _quaternions(track: Track) -> np.ndarray:
    """(n, 4) unit quaternions (w, x, y, z) of the track's attitudes, J1(phi, theta, psi) of
    (A.1) as q_z(psi) q_y(theta) q_x(phi); vectorised (the rotation between two is the angle
    2 acos(abs(q1 . q2)), whatever their signs)."""
    zero = np.zeros_like(track.t)
    h = 0.5 * np.asarray(track.phi if track.phi is not None else zero, dtype=float)
    g = 0.5 * np.asarray(track.theta if track.theta is not None else zero, dtype=float)
    f = 0.5 * np.asarray(track.psi, dtype=float)
    cp, sp, ct, st, cs, ss = np.cos(h), np.sin(h), np.cos(g), np.sin(g), np.cos(f), np.sin(f)
    return np.stack(
        (
            cp * ct * cs + sp * st * ss,
            sp * ct * cs - cp * st * ss,
            cp * st * cs + sp * ct * ss,
            cp * ct * ss - sp * st * cs,
        ),
        axis=1,
    )


def key_indices(track: Track, max_keys: int = 500, max_turn: float = 0.25) -> np.ndarray:
    """Sample indices kept as interpolator keys.

    A uniform subsample of at most ``max_keys`` samples, plus every sample needed so that
    consecutive keys differ in attitude by at most ``max_turn`` [rad] (OrientationInterpolator
    takes the shortest arc between keys, so a turn must be resolved well below pi). The first
    and last samples are always kept.

    Parameters
    ----------
    track : Track
        The vehicle's pose history.
    max_keys : int
        Size of the uniform subsample, in [2, 1000000].
    max_turn : float
        Largest attitude change between consecutive keys [rad], in (0, pi/2].

    Raises
    ------
    ValueError
        if two consecutive *samples* already differ by more than pi/2 in attitude: the result
        is sampled too coarsely to be animated unambiguously (re-run with a smaller sample_dt).
    """
    max_keys = validate.integer("max_keys", max_keys, 2, 1_000_000)
    max_turn = validate.real("max_turn", max_turn, 0.0, math.pi / 2, lo_open=True, unit="rad")
    q = _quaternions(track)
    n = len(q)
    step = 2.0 * np.arccos(np.minimum(1.0, np.abs(np.einsum("ij,ij->i", q[:-1], q[1:]))))
    if np.any(step > math.pi / 2):
        i = int(np.argmax(step))
        raise ValueError(
            f"the run turns by {step[i]:.3g} rad between samples {i} and {i + 1} "
            f"(t = {track.t[i]:.4g} s): sample it more finely (sample_dt) before exporting"
        )
    stride = max(1, math.ceil((n - 1) / (max_keys - 1)))
    uniform = np.zeros(n, dtype=bool)
    uniform[::stride] = True
    # The greedy pass depends on the last key kept, so it stays a loop; on plain floats it
    # costs about a microsecond per sample (numpy calls per sample cost ten times that).
    cos_half = math.cos(max_turn / 2.0)
    rows = q.tolist()
    keep = [0]
    last = rows[0]
    for i in range(1, n - 1):
        nxt = rows[i + 1]
        dot = abs(last[0] * nxt[0] + last[1] * nxt[1] + last[2] * nxt[2] + last[3] * nxt[3])
        if uniform[i] or dot < cos_half:
            keep.append(i)
            last = rows[i]
    keep.append(n - 1)
    return np.array(keep)


# --------------------------------------------------------------------------------------------
# XML helpers
# --------------------------------------------------------------------------------------------
def _num(v: float, decimals: int) -> str:
    s = f"{v:.{decimals}f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def _vec(values, decimals: int = 4) -> str:
    return " ".join(_num(float(v), decimals) for v in np.ravel(values))


def _mfvec(rows, decimals: int) -> str:
    return ", ".join(_vec(r, decimals) for r in rows)


def _mfstring(strings) -> str:
    return " ".join('"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"' for s in strings)


def _sub(parent: ET.Element, tag: str, **attrs) -> ET.Element:
    return ET.SubElement(parent, tag, {k.rstrip("_"): str(v) for k, v in attrs.items()})


def _nice_spacing(span: float) -> float:
    """A 1-2-5 grid spacing giving about 10 lines over ``span`` [m]."""
    raw = max(span, 1e-9) / 10.0
    p = 10.0 ** math.floor(math.log10(raw))
    return next(m * p for m in (1.0, 2.0, 5.0, 10.0) if m * p >= raw)


# --------------------------------------------------------------------------------------------
# The scene
# --------------------------------------------------------------------------------------------
def scene(
    results,
    *,
    names=None,
    hull: MyringHull = THESIS_DESIGN_HULL,
    length: float | None = None,
    depth: float = 10.0,
    floor_depth: float | None = None,
    speedup: float = 1.0,
    max_keys: int = 500,
    max_turn: float = 0.25,
    colors=None,
    leader: int = 0,
    title: str = "AUV simulation (auvlib)",
    mesh_resolution: tuple[int, int] = (12, 20),
) -> ET.Element:
    """Build the X3D document of one or many simulated vehicles (an ``X3D`` element).

    Parameters
    ----------
    results : anything :func:`as_tracks` accepts (a SimResult, a batch, a list of results, ...)
    names : labels, one per vehicle
    hull : the Myring hull drawn for every vehicle
    length : overall length to draw the hull at [m] (e.g. the simulated vehicle's), or None
        for the hull's own length
    depth : depth [m] of tracks without a z history (3-DOF model), >= 0
    floor_depth : sea-floor depth [m], > every vehicle's depth plus its radius; default
        the deepest vehicle depth + max(5 m, 3 hull diameters)
    speedup : playback speed over simulated time, in [1e-3, 1e4]: the TimeSensor's cycleInterval
        is the simulated duration / speedup [s]
    max_keys, max_turn : key budget per vehicle and largest attitude change between keys [rad],
        see :func:`key_indices`
    colors : RGB triples in [0, 1], cycled over vehicles (default :data:`DEFAULT_COLORS`)
    leader : index of the vehicle the "follow" viewpoint rides with
    title : the scene's title
    mesh_resolution : (n_per_section, n_phi) of :func:`hull_mesh`

    Returns
    -------
    xml.etree.ElementTree.Element, the ``X3D`` root
    """
    tracks = as_tracks(results, names)
    depth = validate.real("depth", depth, 0.0, 1e5, unit="m")
    speedup = validate.real("speedup", speedup, MIN_SPEEDUP, MAX_SPEEDUP)
    if isinstance(leader, bool) or not isinstance(leader, (int, np.integer)):
        raise ValueError(f"leader must be an integer in [0, {len(tracks) - 1}], got {leader!r}")
    if not 0 <= leader < len(tracks):
        raise ValueError(f"leader must be in [0, {len(tracks) - 1}], got {leader!r}")
    colors = DEFAULT_COLORS if colors is None else colors
    colors = [tuple(float(c) for c in rgb) for rgb in colors]
    if not colors or any(len(c) != 3 or not all(0.0 <= v <= 1.0 for v in c) for c in colors):
        raise ValueError("colors must be a non-empty list of RGB triples in [0, 1]")

    try:
        n_sec, n_phi = mesh_resolution
    except (TypeError, ValueError):
        raise TypeError(
            f"mesh_resolution must be a pair (n_per_section, n_phi), got {mesh_resolution!r}"
        ) from None
    n_sec = validate.integer("mesh_resolution[0] (n_per_section)", n_sec, 2, 200)
    n_phi = validate.integer("mesh_resolution[1] (n_phi)", n_phi, 3, 360)
    verts, faces = hull_mesh(hull, n_sec, n_phi, length=length)
    k = hull_scale(hull, length)
    radius = 0.5 * hull.d * k
    hull_len = hull.length * k

    depths = [trk.depth(depth) for trk in tracks]
    deepest = max(float(np.max(z)) for z in depths)
    if floor_depth is None:
        floor_depth = deepest + max(5.0, 6.0 * radius)
    floor_depth = validate.real("floor_depth", floor_depth, 0.0, 1e5, unit="m")
    if floor_depth <= deepest + radius:
        raise ValueError(
            f"floor_depth must be > {deepest + radius:g} m (the deepest vehicle plus its "
            f"radius), got {floor_depth!r}"
        )

    t0 = min(float(trk.t[0]) for trk in tracks)
    t1 = max(float(trk.t[-1]) for trk in tracks)
    duration = t1 - t0

    # Extent of the scene in the horizontal plane (NED), with a margin.
    xs = np.concatenate([trk.x for trk in tracks])
    ys = np.concatenate([trk.y for trk in tracks])
    margin = max(2.0 * hull_len, 0.1 * max(np.ptp(xs), np.ptp(ys)))
    x_lo, x_hi = float(xs.min() - margin), float(xs.max() + margin)
    y_lo, y_hi = float(ys.min() - margin), float(ys.max() + margin)
    cx, cy = 0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi)
    span = max(x_hi - x_lo, y_hi - y_lo)

    ET.register_namespace("xsd", _XSI)
    root = ET.Element(
        "X3D",
        {
            "profile": X3D_PROFILE,
            "version": X3D_VERSION,
            f"{{{_XSI}}}noNamespaceSchemaLocation": _SCHEMA,
        },
    )
    head = _sub(root, "head")
    frame_note = (
        "Frame: X3D (X, Y, Z) = (x north, -z up, y east) of the simulation's NED frame; "
        "lengths in m, time in s"
    )
    for name, content in (
        ("title", title),
        ("generator", "auvlib.x3d"),
        ("description", frame_note),
    ):
        _sub(head, "meta", name=name, content=content)
    sc = _sub(root, "Scene")
    _sub(sc, "WorldInfo", title=title, info=_mfstring([frame_note]))
    _sub(sc, "NavigationInfo", type=_mfstring(["EXAMINE", "ANY"]), headlight="true")
    _sub(sc, "Background", skyColor="0.02 0.12 0.25")

    # Viewpoints: top (north up, east right), side (from the east, north to the right).
    fov = math.pi / 4
    mid_depth = float(np.mean([np.mean(z) for z in depths]))
    centre = ned_to_x3d([cx, cy, mid_depth])
    dist = 0.5 * span / math.tan(fov / 2) * 1.1
    top_pos = ned_to_x3d([cx, cy, -dist + floor_depth])
    _sub(
        sc,
        "Viewpoint",
        DEF="VP_top",
        description="top (north up, east right)",
        position=_vec(top_pos, 3),
        orientation=_vec(look_at_orientation((0, -1, 0), up=(1, 0, 0)), 6),
        centerOfRotation=_vec(centre, 3),
        fieldOfView=_num(fov, 6),
    )
    side_pos = ned_to_x3d([cx, cy + dist, mid_depth])
    _sub(
        sc,
        "Viewpoint",
        DEF="VP_side",
        description="side (from the east, north to the right)",
        position=_vec(side_pos, 3),
        orientation=_vec(look_at_orientation((0, 0, -1)), 6),
        centerOfRotation=_vec(centre, 3),
        fieldOfView=_num(fov, 6),
    )

    # Sea floor: a rectangle with a grid.
    floor = _sub(sc, "Transform", DEF="SeaFloor")
    corners = ned_to_x3d(
        [
            [x_lo, y_lo, floor_depth],
            [x_hi, y_lo, floor_depth],
            [x_hi, y_hi, floor_depth],
            [x_lo, y_hi, floor_depth],
        ]
    )
    shape = _sub(floor, "Shape")
    app = _sub(shape, "Appearance")
    _sub(app, "Material", diffuseColor="0.55 0.48 0.33")
    # Counter-clockwise seen from above (+Y): corners in X3D are (X north, Z east); going
    # north then east then south is clockwise from above, so list them reversed.
    ifs = _sub(shape, "IndexedFaceSet", solid="false", coordIndex="3 2 1 0 -1")
    _sub(ifs, "Coordinate", point=_mfvec(corners, 3))
    spacing = _nice_spacing(span)
    gx = np.arange(math.ceil(x_lo / spacing), math.floor(x_hi / spacing) + 1) * spacing
    gy = np.arange(math.ceil(y_lo / spacing), math.floor(y_hi / spacing) + 1) * spacing
    lift = floor_depth - 0.01 * max(1.0, radius)
    grid_pts, grid_idx = [], []
    for gxv in gx:
        grid_pts += [[gxv, y_lo, lift], [gxv, y_hi, lift]]
        grid_idx += [len(grid_pts) - 2, len(grid_pts) - 1, -1]
    for gyv in gy:
        grid_pts += [[x_lo, gyv, lift], [x_hi, gyv, lift]]
        grid_idx += [len(grid_pts) - 2, len(grid_pts) - 1, -1]
    if grid_pts:
        gshape = _sub(floor, "Shape")
        gapp = _sub(gshape, "Appearance")
        _sub(gapp, "Material", emissiveColor="0.35 0.30 0.20", diffuseColor="0 0 0")
        ils = _sub(gshape, "IndexedLineSet", coordIndex=" ".join(map(str, grid_idx)))
        _sub(ils, "Coordinate", point=_mfvec(ned_to_x3d(grid_pts), 2))

    # Sea surface (a 6-DOF run has its own depths): a translucent plane at z = 0, the depth
    # reference, seen from below as the water's ceiling.
    if any(trk.z is not None for trk in tracks):
        surf = _sub(sc, "Transform", DEF="SeaSurface")
        sshape = _sub(surf, "Shape")
        sapp = _sub(sshape, "Appearance")
        _sub(sapp, "Material", diffuseColor="0.55 0.75 0.95", transparency="0.75")
        top = ned_to_x3d(
            [[x_lo, y_lo, 0.0], [x_hi, y_lo, 0.0], [x_hi, y_hi, 0.0], [x_lo, y_hi, 0.0]]
        )
        sfs = _sub(sshape, "IndexedFaceSet", solid="false", coordIndex="3 2 1 0 -1")
        _sub(sfs, "Coordinate", point=_mfvec(top, 3))

    # Vehicles.
    hull_verts = ned_to_x3d(verts)
    coord_index = " ".join(" ".join(map(str, f)) + " -1" for f in faces)
    routes = []
    for i, (trk, z) in enumerate(zip(tracks, depths, strict=True)):
        rgb = colors[i % len(colors)]
        idx = key_indices(trk, max_keys, max_turn)
        pos = ned_to_x3d(np.column_stack([trk.x, trk.y, z])[idx])
        rots = np.array([ned_rotation_to_x3d(R) for R in trk.rotations()[idx]])
        keys = (trk.t[idx] - t0) / duration
        keys[0] = max(0.0, keys[0])
        keys = np.clip(keys, 0.0, 1.0)

        tr = _sub(
            sc,
            "Transform",
            DEF=f"AUV_{i}",
            translation=_vec(pos[0], 3),
            rotation=_vec(rots[0], 6),
        )
        _sub(
            tr,
            "MetadataString",
            containerField="metadata",
            name="vehicle",
            value=_mfstring([trk.name]),
        )
        shp = _sub(tr, "Shape")
        ap = _sub(shp, "Appearance")
        _sub(ap, "Material", diffuseColor=_vec(rgb, 3), specularColor="0.3 0.3 0.3")
        if i == 0:
            geo = _sub(
                shp,
                "IndexedFaceSet",
                DEF="MyringHull",
                solid="true",
                ccw="true",
                creaseAngle="0.9",
                coordIndex=coord_index,
            )
            _sub(geo, "Coordinate", point=_mfvec(hull_verts, 4))
        else:
            _sub(shp, "IndexedFaceSet", USE="MyringHull")
        if i == leader:
            back, up = 6.0 * hull_len, 2.5 * hull_len
            # Local X3D frame of the vehicle: X forward, Y up, Z starboard.
            _sub(
                tr,
                "Viewpoint",
                DEF="VP_follow",
                description=f"follow {trk.name}",
                position=_vec([-back, up, 0.0], 3),
                orientation=_vec(look_at_orientation((back, -up, 0.0)), 6),
                fieldOfView=_num(fov, 6),
            )

        trail = _sub(sc, "Shape", DEF=f"Trail_{i}")
        tap = _sub(trail, "Appearance")
        _sub(tap, "Material", emissiveColor=_vec(rgb, 3), diffuseColor="0 0 0")
        tpts = ned_to_x3d(np.column_stack([trk.x, trk.y, z])[idx])
        tls = _sub(trail, "IndexedLineSet", coordIndex=" ".join(map(str, range(len(idx)))) + " -1")
        _sub(tls, "Coordinate", point=_mfvec(tpts, 3))

        clock = _sub(
            sc,
            "TimeSensor",
            DEF=f"Clock_{i}",
            cycleInterval=_num(duration / speedup, 6),
            loop="true",
        )
        _sub(
            clock,
            "MetadataDouble",
            containerField="metadata",
            name=TIME_SPAN_METADATA,
            value=f"{t0!r} {t1!r}",
        )
        _sub(
            sc,
            "PositionInterpolator",
            DEF=f"Position_{i}",
            key=_vec(keys, 7),
            keyValue=_mfvec(pos, 3),
        )
        _sub(
            sc,
            "OrientationInterpolator",
            DEF=f"Orientation_{i}",
            key=_vec(keys, 7),
            keyValue=_mfvec(rots, 6),
        )
        routes += [
            (f"Clock_{i}", "fraction_changed", f"Position_{i}", "set_fraction"),
            (f"Clock_{i}", "fraction_changed", f"Orientation_{i}", "set_fraction"),
            (f"Position_{i}", "value_changed", f"AUV_{i}", "set_translation"),
            (f"Orientation_{i}", "value_changed", f"AUV_{i}", "set_rotation"),
        ]
    for fn, ff, tn, tf in routes:
        _sub(sc, "ROUTE", fromNode=fn, fromField=ff, toNode=tn, toField=tf)
    return root


def to_string(results, **kwargs) -> str:
    """The X3D document of :func:`scene` as text (XML declaration, DOCTYPE, indented).

    Parameters
    ----------
    results : object
        Anything :func:`as_tracks` accepts.
    **kwargs
        The keyword options of :func:`scene` (names, hull, length [m], depth [m], speedup, ...).
    """
    root = scene(results, **kwargs)
    ET.indent(root, space=" ")
    body = ET.tostring(root, encoding="unicode")
    return f'<?xml version="1.0" encoding="UTF-8"?>\n{_DOCTYPE}\n{body}\n'


def export_x3d(results, path, **kwargs) -> Path:
    """Write the X3D scene of :func:`scene` to ``path`` (UTF-8; suffix ``.x3d``); return it.

    Parameters
    ----------
    results : object
        Anything :func:`as_tracks` accepts.
    path : str or pathlib.Path
        Output file, ending in ``.x3d``, in an existing folder (overwritten if present).
    **kwargs
        The keyword options of :func:`scene` (names, hull, length [m], depth [m], speedup, ...).

    Raises
    ------
    ValueError
        if ``path`` does not end in ``.x3d`` or its folder does not exist.
    """
    path = Path(path)
    if path.suffix.lower() != ".x3d":
        raise ValueError(f"path must end in .x3d (the XML encoding), got {str(path)!r}")
    if not path.parent.is_dir():
        raise ValueError(f"path's folder {str(path.parent)!r} does not exist")
    path.write_text(to_string(results, **kwargs), encoding="utf-8")
    return path


# --------------------------------------------------------------------------------------------
# Reading a scene back (for checks and round trips)
# --------------------------------------------------------------------------------------------
def _floats(text: str) -> np.ndarray:
    return np.array(text.replace(",", " ").split(), dtype=float)


def read_tracks(source) -> list[Track]:
    """The vehicle tracks stored in an X3D scene written by :func:`export_x3d`.

    Follows the ROUTEs: for every Transform fed by a PositionInterpolator and an
    OrientationInterpolator, it returns the keyed poses mapped back to NED, with the simulated
    times reconstructed from the TimeSensor's :data:`TIME_SPAN_METADATA` entry.

    Parameters
    ----------
    source : a path to a ``.x3d`` file, or the XML text itself

    Returns
    -------
    list of Track (z, phi and theta filled from the file)
    """
    text = str(source)
    if not text.lstrip().startswith("<"):
        text = Path(source).read_text(encoding="utf-8")
    root = ET.fromstring(text)
    defs = {e.get("DEF"): e for e in root.iter() if e.get("DEF")}
    routes = [r.attrib for r in root.iter("ROUTE")]
    feeds = {(r["toNode"], r["toField"]): r["fromNode"] for r in routes}
    out = []
    for name, node in defs.items():
        if node.tag != "Transform":
            continue
        p_name = feeds.get((name, "set_translation"))
        o_name = feeds.get((name, "set_rotation"))
        if p_name is None or o_name is None:
            continue
        p_node, o_node = defs[p_name], defs[o_name]
        clock = defs[feeds[(p_name, "set_fraction")]]
        span = next(m for m in clock.iter("MetadataDouble") if m.get("name") == TIME_SPAN_METADATA)
        t0, t1 = _floats(span.get("value"))
        key = _floats(p_node.get("key"))
        if not np.array_equal(key, _floats(o_node.get("key"))):
            raise ValueError(f"the interpolators of {name} have different keys")
        pos = x3d_to_ned(_floats(p_node.get("keyValue")).reshape(-1, 3))
        rot = _floats(o_node.get("keyValue")).reshape(-1, 4)
        R = np.array([NED_TO_X3D.T @ axis_angle_to_matrix(r) @ NED_TO_X3D for r in rot])
        psi = np.arctan2(R[:, 1, 0], R[:, 0, 0])
        theta = -np.arcsin(np.clip(R[:, 2, 0], -1.0, 1.0))
        phi = np.arctan2(R[:, 2, 1], R[:, 2, 2])
        label = next(
            (m.get("value") for m in node.iter("MetadataString") if m.get("name") == "vehicle"),
            f'"{name}"',
        )
        t = t0 + key * (t1 - t0)
        keep = np.concatenate([[True], np.diff(t) > 0])  # rounding may repeat a key
        out.append(
            Track(
                t[keep],
                pos[keep, 0],
                pos[keep, 1],
                np.unwrap(psi)[keep],
                z=pos[keep, 2],
                phi=phi[keep],
                theta=theta[keep],
                name=label.strip().strip('"'),
            )
        )
    return out


def file_summary(path) -> dict:
    """Size and content counts of an X3D file written by :func:`export_x3d`.

    Parameters
    ----------
    path : str or pathlib.Path
        The ``.x3d`` file.

    Returns
    -------
    dict
        ``bytes`` (file size), ``vehicles`` (PositionInterpolators), ``keys`` (keys per
        vehicle), ``routes`` (ROUTE count) and ``hull_vertices`` (of the hull mesh).
    """
    path = Path(path)
    root = ET.parse(path).getroot()
    return {
        "bytes": path.stat().st_size,
        "vehicles": sum(1 for _ in root.iter("PositionInterpolator")),
        "keys": [len(_floats(e.get("key"))) for e in root.iter("PositionInterpolator")],
        "routes": sum(1 for _ in root.iter("ROUTE")),
        "hull_vertices": len(
            _floats(root.find(".//IndexedFaceSet[@DEF='MyringHull']/Coordinate").get("point"))
        )
        // 3,
    }


__all__ = [
    "DEFAULT_COLORS",
    "MIN_HULL_LENGTH",
    "MAX_HULL_LENGTH",
    "MIN_SPEEDUP",
    "MAX_SPEEDUP",
    "TIME_SPAN_METADATA",
    "Track",
    "as_tracks",
    "export_x3d",
    "file_summary",
    "hull_mesh",
    "hull_scale",
    "key_indices",
    "read_tracks",
    "scene",
    "to_string",
    "vehicle_ids",
]
