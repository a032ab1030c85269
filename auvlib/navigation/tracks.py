"""Survey tracks for the navigation experiments: straight, lawnmower and circle, with a depth
profile that surfaces every GPS interval.

The true motion is defined by the *discrete* planar kinematics of the 3-DOF model (thesis (3.1))
at the navigation rate, with the Euler step the filter also uses:

    x[k+1] = x[k] + dt (u cos psi - v sin psi),   y[k+1] = y[k] + dt (u sin psi + v cos psi),
    psi[k+1] = psi[k] + dt r[k],                   z[k+1] = z[k] + dt w[k].

So the filter's process model is exact and the consistency tests test the filter, not a
discretisation error. The body velocity (u, v = 0, w) is what the DVL sees and r what the gyro
sees; the vehicle flies the track at constant surge (no dynamics, no current: navigation error,
not control error, is the subject here).

Depth: the vehicle starts at the surface, dwells there for ``dwell_s`` (GPS fixes), dives at
``vertical_speed`` to ``survey_depth``, and every ``gps_interval_s`` is back at the surface:
with tau the time since the last surfacing, z = clip(min(w_v (tau - dwell), w_v (T - tau)), 0,
z_s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..validate import choice, positive, real

__all__ = ["TRACKS", "MAX_TRACK_SAMPLES", "Track", "make_track", "depth_profile"]

TRACKS = ("straight", "lawnmower", "circle")
#: Most samples a track may have (t_final x rate_Hz): 4 h at 100 Hz is 1.44 million; the cap
#: keeps its ten arrays under half a gigabyte.
MAX_TRACK_SAMPLES = 5_000_000


@dataclass(frozen=True)
class Track:
    """A true trajectory sampled at the navigation rate (SI units, NED: z down).

    Attributes
    ----------
    kind : str
        One of :data:`TRACKS`.
    dt : float
        Step [s].
    t : numpy.ndarray
        Times [s], shape (K,).
    x, y, z, psi : numpy.ndarray
        True north, east, depth [m] and heading [rad], shape (K,).
    u, v, w, r : numpy.ndarray
        Body velocities [m/s] and yaw rate [rad/s] applied from step k to k+1, shape (K,).
    seabed_depth : float
        Depth of the flat sea floor [m] (the DVL's altitude is seabed_depth - z).
    """

    kind: str
    dt: float
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    psi: np.ndarray
    u: np.ndarray
    v: np.ndarray
    w: np.ndarray
    r: np.ndarray
    seabed_depth: float

    @property
    def distance(self) -> np.ndarray:
        """Horizontal distance travelled up to each sample [m], shape (K,)."""
        step = self.dt * np.hypot(self.u, self.v)
        return np.concatenate(([0.0], np.cumsum(step[:-1])))

    @property
    def altitude(self) -> np.ndarray:
        """Altitude above the sea floor [m], shape (K,)."""
        return self.seabed_depth - self.z


def depth_profile(
    t,
    survey_depth: float = 10.0,
    gps_interval_s: float | None = None,
    vertical_speed: float = 0.5,
    dwell_s: float = 30.0,
) -> np.ndarray:
    """Depth [m] of the surfacing profile at times t (see the module docstring).

    Parameters
    ----------
    t : array_like
        Times [s], >= 0.
    survey_depth : float
        Depth of the survey legs [m], in [0, 6000] (thesis sec. 5.5.2: 10 m).
    gps_interval_s : float or None
        Time between surfacings [s]; None stays down after the first dive. Must leave room for
        the dwell and the ascent and descent: > dwell_s + 2 survey_depth / vertical_speed.
    vertical_speed : float
        Ascent and descent rate [m/s], in (0, 5].
    dwell_s : float
        Time at the surface each time [s], in [0, 1e4].

    Returns
    -------
    numpy.ndarray
    """
    t = np.asarray(t, dtype=float)
    zs = real("survey_depth", survey_depth, 0.0, 6000.0, unit="m")
    wv = positive("vertical_speed", vertical_speed, "m/s", hi=5.0)
    dwell = real("dwell_s", dwell_s, 0.0, 1e4, unit="s")
    if gps_interval_s is None:
        return np.clip(wv * (t - dwell), 0.0, zs)
    need = dwell + 2.0 * zs / wv
    T = real("gps_interval_s", gps_interval_s, need, 1e7, lo_open=True, unit="s")
    tau = np.mod(t, T)
    return np.clip(np.minimum(wv * (tau - dwell), wv * (T - tau)), 0.0, zs)


def make_track(
    kind: str,
    t_final: float,
    rate_Hz: float = 10.0,
    speed: float = 1.0,
    gps_interval_s: float | None = None,
    survey_depth: float = 10.0,
    seabed_depth: float = 40.0,
    leg_length: float = 500.0,
    line_spacing: float = 50.0,
    radius: float = 100.0,
    vertical_speed: float = 0.5,
    dwell_s: float = 30.0,
) -> Track:
    """A straight, lawnmower or circle track with the surfacing depth profile.

    Parameters
    ----------
    kind : str
        ``"straight"`` (due north), ``"lawnmower"`` (north-south legs of ``leg_length``, joined
        by half circles of radius line_spacing / 2, turning alternately right and left) or
        ``"circle"`` (radius ``radius``, turning right).
    t_final : float
        Duration [s], in (0, 1e6].
    rate_Hz : float
        Navigation (IMU) rate [Hz], in (0, 1000]; t_final x rate_Hz at most
        :data:`MAX_TRACK_SAMPLES`.
    speed : float
        Surge speed u [m/s], in [0.01, 5] (default 1 m/s, the workbench's u_d).
    gps_interval_s : float or None
        Time between surfacings [s] (see :func:`depth_profile`); None surfaces only at the start.
    survey_depth : float
        Depth of the legs [m], in [0, 6000].
    seabed_depth : float
        Depth of the flat sea floor [m], in (survey_depth, 11000].
    leg_length : float
        Lawnmower leg length [m], in [1, 1e5].
    line_spacing : float
        Lawnmower line spacing [m], in [1, 1e4].
    radius : float
        Circle radius [m], in [1, 1e5].
    vertical_speed : float
        Ascent/descent rate [m/s], in (0, 5].
    dwell_s : float
        Time at the surface per surfacing [s], in [0, 1e4].

    Returns
    -------
    Track
    """
    choice("kind", kind, TRACKS)
    t_final = positive("t_final", t_final, "s", hi=1e6)
    rate = positive("rate_Hz", rate_Hz, "Hz", hi=1000.0)
    u0 = real("speed", speed, 0.01, 5.0, unit="m/s")
    zs = real("survey_depth", survey_depth, 0.0, 6000.0, unit="m")
    # the floor must lie below the survey depth; the message names both
    seabed = real(
        f"seabed_depth (below survey_depth = {zs:g} m)",
        seabed_depth,
        zs,
        11000.0,
        lo_open=True,
        unit="m",
    )
    dt = 1.0 / rate
    K = int(round(t_final * rate)) + 1
    if K > MAX_TRACK_SAMPLES:
        raise ValueError(
            f"t_final x rate_Hz must be at most {MAX_TRACK_SAMPLES} samples, got {K} "
            f"({t_final:g} s at {rate:g} Hz): lower rate_Hz or t_final"
        )
    t = np.arange(K) * dt
    u = np.full(K, u0)
    v = np.zeros(K)
    if kind == "straight":
        r = np.zeros(K)
    elif kind == "circle":
        R = real("radius", radius, 1.0, 1e5, unit="m")
        r = np.full(K, u0 / R)
    else:
        L = real("leg_length", leg_length, 1.0, 1e5, unit="m")
        s = real("line_spacing", line_spacing, 1.0, 1e4, unit="m")
        t_leg, t_turn = L / u0, math.pi * (s / 2.0) / u0
        period = 2.0 * (t_leg + t_turn)
        tau = np.mod(t, period)
        turn = u0 / (s / 2.0)
        r = np.where(
            (tau >= t_leg) & (tau < t_leg + t_turn),
            turn,
            np.where(tau >= 2.0 * t_leg + t_turn, -turn, 0.0),
        )
    zt = depth_profile(t, zs, gps_interval_s, vertical_speed, dwell_s)
    w = np.append(np.diff(zt) / dt, 0.0)
    psi = np.concatenate(([0.0], np.cumsum(dt * r[:-1])))
    step_x = dt * (u * np.cos(psi) - v * np.sin(psi))
    step_y = dt * (u * np.sin(psi) + v * np.cos(psi))
    x = np.concatenate(([0.0], np.cumsum(step_x[:-1])))
    y = np.concatenate(([0.0], np.cumsum(step_y[:-1])))
    return Track(kind, dt, t, x, y, zt, psi, u, v, w, r, seabed)
