"""Navigation sensor models with datasheet parameters: IMU (gyro, accelerometer, magnetometer
heading), DVL, depth sensor, GPS (at the surface only) and USBL.

The parameters live in ``auvlib/hardware/data/navigation_sensors.csv`` beside the component
catalogue, one row per parameter: ``name, kind, parameter, value, unit, source``. Values are
written in the unit of the datasheet (``deg/h``, ``ug/rtHz``, ``%`` ...) and converted here to SI
(rad, rad/s, m/s^2, m, m/s, s, Hz, fractions); the ``source`` column says where each figure comes
from (a datasheet, the thesis sec. 5.5.2, or "estimate" with its basis).

Noise conventions (the ones Allan-variance datasheets use):

- a white-noise *density* N [unit/sqrt(Hz)] sampled every dt seconds gives a sample standard
  deviation N / sqrt(dt); integrated, it is a random walk of variance N^2 t (gyro angle random
  walk, DVL position random walk);
- a *bias instability* sigma_b is the steady-state standard deviation of a first-order
  Gauss-Markov bias with correlation time tau, discretised exactly:
  b[k+1] = a b[k] + w[k], a = exp(-dt/tau), var(w) = sigma_b^2 (1 - a^2);
- a DVL's single-ping noise sigma_p at ping rate f_p is turned into the density sigma_p/sqrt(f_p),
  so that reading it at another rate keeps the same position random walk;
- a GPS CEP (50 % circle) of a circular Gaussian is sqrt(2 ln 2) sigma = 1.1774 sigma per axis;
- a USBL's horizontal error per axis is hypot(floor, fraction x slant range).
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from ..validate import choice, nonnegative, positive, real

__all__ = [
    "KINDS",
    "PARAMETERS",
    "IMUSpec",
    "DVLSpec",
    "DepthSpec",
    "GPSSpec",
    "USBLSpec",
    "SensorCatalog",
    "parse_navigation_sensors",
    "load_navigation_sensors",
    "sample_sigma",
    "gauss_markov",
    "dvl_sigma_at_rate",
    "gps_sigma_from_cep",
    "usbl_sigma",
    "bottom_lock",
    "gauss_markov_bias",
]

_DEG = math.pi / 180.0
_G0 = 9.80665

#: kind -> parameter -> (SI unit, {catalogue unit: factor to SI}, SI range lo, hi).
PARAMETERS = {
    "imu": {
        "gyro_noise_density": (
            "rad/s/rtHz",
            {"deg/s/rtHz": _DEG, "deg/rth": _DEG / 60.0, "rad/s/rtHz": 1.0},
            0.0,
            1.0,
        ),
        "gyro_bias_instability": (
            "rad/s",
            {"deg/h": _DEG / 3600.0, "deg/s": _DEG, "rad/s": 1.0},
            0.0,
            1.0,
        ),
        "gyro_bias_tau": ("s", {"s": 1.0, "h": 3600.0}, 1e-3, 1e7),
        "accel_noise_density": (
            "m/s^2/rtHz",
            {"ug/rtHz": 1e-6 * _G0, "mg/rtHz": 1e-3 * _G0, "m/s^2/rtHz": 1.0},
            0.0,
            10.0,
        ),
        "accel_bias_instability": (
            "m/s^2",
            {"ug": 1e-6 * _G0, "mg": 1e-3 * _G0, "m/s^2": 1.0},
            0.0,
            10.0,
        ),
        "heading_bias": ("rad", {"deg": _DEG, "rad": 1.0}, 0.0, 0.5),
        "heading_noise": ("rad", {"deg": _DEG, "rad": 1.0}, 0.0, 0.5),
    },
    "dvl": {
        "scale_factor": ("-", {"%": 0.01, "-": 1.0}, 0.0, 0.2),
        "bias": ("m/s", {"mm/s": 1e-3, "cm/s": 1e-2, "m/s": 1.0}, 0.0, 1.0),
        "noise": ("m/s", {"mm/s": 1e-3, "cm/s": 1e-2, "m/s": 1.0}, 0.0, 1.0),
        "ping_rate": ("Hz", {"Hz": 1.0}, 1e-3, 1e3),
        "min_altitude": ("m", {"m": 1.0}, 0.0, 1e4),
        "max_altitude": ("m", {"m": 1.0}, 1e-3, 1e4),
    },
    "depth": {
        "noise": ("m", {"m": 1.0, "cm": 0.01}, 0.0, 100.0),
        "rate": ("Hz", {"Hz": 1.0}, 1e-3, 1e3),
    },
    "gps": {
        "cep": ("m", {"m": 1.0}, 0.0, 1e3),
        "fix_rate": ("Hz", {"Hz": 1.0}, 1e-3, 100.0),
        "max_fix_depth": ("m", {"m": 1.0}, 0.0, 10.0),
    },
    "usbl": {
        "accuracy_fraction": ("-", {"%": 0.01, "-": 1.0}, 0.0, 1.0),
        "accuracy_floor": ("m", {"m": 1.0}, 0.0, 1e3),
        "max_range": ("m", {"m": 1.0, "km": 1e3}, 1.0, 1e5),
        "fix_interval": ("s", {"s": 1.0}, 1e-2, 1e4),
    },
}
KINDS = tuple(PARAMETERS)
_COLUMNS = ("name", "kind", "parameter", "value", "unit", "source")
_MAX_BYTES = 1_000_000


@dataclass(frozen=True)
class IMUSpec:
    """An IMU (gyro, accelerometer) with its magnetometer heading, in SI.

    Attributes
    ----------
    name : str
        Catalogue name.
    gyro_noise_density : float
        Gyro white-noise density N_g (angle random walk) [rad/s/sqrt(Hz)].
    gyro_bias_instability : float
        Steady-state standard deviation of the in-run gyro bias [rad/s].
    gyro_bias_tau : float
        Correlation time of the Gauss-Markov gyro bias [s].
    accel_noise_density : float
        Accelerometer white-noise density [m/s^2/sqrt(Hz)].
    accel_bias_instability : float
        In-run accelerometer bias standard deviation [m/s^2].
    heading_bias : float
        1-sigma magnetometer heading deviation left after calibration, constant in a run [rad].
    heading_noise : float
        1-sigma white noise of one magnetometer heading sample [rad].
    sources : dict
        Parameter -> source text.
    """

    name: str
    gyro_noise_density: float
    gyro_bias_instability: float
    gyro_bias_tau: float
    accel_noise_density: float
    accel_bias_instability: float
    heading_bias: float
    heading_noise: float
    sources: dict = field(default_factory=dict, compare=False, repr=False)


@dataclass(frozen=True)
class DVLSpec:
    """A Doppler velocity log, in SI.

    Attributes
    ----------
    name : str
        Catalogue name.
    scale_factor : float
        1-sigma scale-factor error [-] (constant in a run): v_m = (1 + k) v + b + n.
    bias : float
        1-sigma velocity bias per horizontal body axis [m/s] (constant in a run).
    noise : float
        Single-ping velocity standard deviation per axis [m/s].
    ping_rate : float
        Ping rate [Hz] at which ``noise`` holds.
    min_altitude, max_altitude : float
        Bottom-lock window: altitude above the sea floor [m].
    sources : dict
        Parameter -> source text.
    """

    name: str
    scale_factor: float
    bias: float
    noise: float
    ping_rate: float
    min_altitude: float
    max_altitude: float
    sources: dict = field(default_factory=dict, compare=False, repr=False)


@dataclass(frozen=True)
class DepthSpec:
    """A depth (pressure) sensor.

    Attributes
    ----------
    name : str
        Catalogue name.
    noise : float
        1-sigma depth error of one sample [m].
    rate : float
        Sample rate [Hz].
    sources : dict
        Parameter -> source text.
    """

    name: str
    noise: float
    rate: float
    sources: dict = field(default_factory=dict, compare=False, repr=False)


@dataclass(frozen=True)
class GPSSpec:
    """A GPS receiver: a fix only when the antenna is out of the water.

    Attributes
    ----------
    name : str
        Catalogue name.
    cep : float
        Horizontal circular error probable (50 %) [m].
    fix_rate : float
        Independent fixes per second at the surface [Hz].
    max_fix_depth : float
        Deepest depth at which a fix is obtained [m].
    sources : dict
        Parameter -> source text.
    """

    name: str
    cep: float
    fix_rate: float
    max_fix_depth: float
    sources: dict = field(default_factory=dict, compare=False, repr=False)


@dataclass(frozen=True)
class USBLSpec:
    """A USBL tracking system (transceiver on a ship, transponder on the vehicle).

    Attributes
    ----------
    name : str
        Catalogue name.
    accuracy_fraction : float
        1-sigma horizontal error per axis as a share of slant range [-].
    accuracy_floor : float
        Error floor at short range [m].
    max_range : float
        Tracking range [m]; no fix beyond it.
    fix_interval : float
        Time between fixes [s].
    sources : dict
        Parameter -> source text.
    """

    name: str
    accuracy_fraction: float
    accuracy_floor: float
    max_range: float
    fix_interval: float
    sources: dict = field(default_factory=dict, compare=False, repr=False)


_SPEC = {"imu": IMUSpec, "dvl": DVLSpec, "depth": DepthSpec, "gps": GPSSpec, "usbl": USBLSpec}


@dataclass(frozen=True)
class SensorCatalog:
    """The navigation sensors by kind.

    Attributes
    ----------
    imu, dvl, depth, gps, usbl : dict
        Name -> spec of that kind, in file order.
    """

    imu: dict
    dvl: dict
    depth: dict
    gps: dict
    usbl: dict

    def get(self, kind: str, name: str):
        """The spec of one sensor.

        Parameters
        ----------
        kind : str
            One of :data:`KINDS`.
        name : str
            Its catalogue name.

        Returns
        -------
        IMUSpec or DVLSpec or DepthSpec or GPSSpec or USBLSpec

        Raises
        ------
        ValueError
            Naming the kind and the names the catalogue holds.
        """
        choice("kind", kind, KINDS)
        table = getattr(self, kind)
        if not isinstance(name, str):
            raise TypeError(f"{kind} must be a catalogue name (str), got {name!r}")
        if name not in table:
            raise ValueError(f"{kind} must be one of {', '.join(map(repr, table))}, got {name!r}")
        return table[name]


def parse_navigation_sensors(text: str, label: str = "<text>") -> SensorCatalog:
    """Parse the navigation-sensor CSV (``name, kind, parameter, value, unit, source``).

    Every sensor must give every parameter of its kind (:data:`PARAMETERS`) once, in one of the
    units listed there, within range; every row must say its source.

    Parameters
    ----------
    text : str
        The CSV text, at most 1 MB.
    label : str
        Names the source in error messages.

    Returns
    -------
    SensorCatalog
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be str, got {type(text).__name__}")
    if len(text.encode("utf-8")) > _MAX_BYTES:
        raise ValueError(f"{label}: file must be at most {_MAX_BYTES} bytes")
    reader = csv.DictReader(io.StringIO(text), strict=True)
    if tuple(reader.fieldnames or ()) != _COLUMNS:
        raise ValueError(f"{label}: header must be {','.join(_COLUMNS)}")
    values: dict = {}
    kinds: dict = {}
    try:
        rows = list(reader)
    except csv.Error as exc:
        raise ValueError(f"{label}: malformed CSV ({exc})") from None
    for i, row in enumerate(rows, start=2):
        where = f"{label} row {i}"
        if None in row or any(v is None for v in row.values()):
            raise ValueError(f"{where}: must have exactly {len(_COLUMNS)} fields")
        row = {k: v.strip() for k, v in row.items()}
        name, kind, par = row["name"], row["kind"], row["parameter"]
        if not name:
            raise ValueError(f"{where}: name must not be empty")
        if kind not in PARAMETERS:
            raise ValueError(f"{where}: kind must be one of {', '.join(KINDS)}, got {kind!r}")
        if kinds.setdefault(name, kind) != kind:
            raise ValueError(f"{where}: {name!r} is already a {kinds[name]}, not a {kind}")
        if par not in PARAMETERS[kind]:
            raise ValueError(
                f"{where}: parameter of a {kind} must be one of "
                f"{', '.join(PARAMETERS[kind])}, got {par!r}"
            )
        si, units, lo, hi = PARAMETERS[kind][par]
        if row["unit"] not in units:
            raise ValueError(
                f"{where}: unit of {par} must be one of {', '.join(units)}, got {row['unit']!r}"
            )
        try:
            v = float(row["value"]) * units[row["unit"]]
        except ValueError:
            raise ValueError(f"{where}: value must be a number, got {row['value']!r}") from None
        if not math.isfinite(v) or not lo <= v <= hi:
            raise ValueError(f"{where}: {par} must be in [{lo:g}, {hi:g}] {si}, got {v:g} {si}")
        if not row["source"]:
            raise ValueError(f"{where}: source must say where the number comes from")
        if par in values.setdefault(name, {}):
            raise ValueError(f"{where}: {name!r} gives {par} twice")
        values[name][par] = (v, row["source"])
    tables: dict = {k: {} for k in KINDS}
    for name, pars in values.items():
        kind = kinds[name]
        missing = [p for p in PARAMETERS[kind] if p not in pars]
        if missing:
            raise ValueError(f"{label}: {kind} {name!r} must give {', '.join(missing)}")
        spec = _SPEC[kind](
            name=name,
            **{p: v for p, (v, _) in pars.items()},
            sources={p: s for p, (_, s) in pars.items()},
        )
        if kind == "dvl" and not spec.min_altitude < spec.max_altitude:
            raise ValueError(f"{label}: dvl {name!r}: min_altitude must be < max_altitude")
        tables[kind][name] = spec
    return SensorCatalog(**tables)


def load_navigation_sensors(path: str | Path | None = None) -> SensorCatalog:
    """Load the navigation-sensor catalogue.

    Parameters
    ----------
    path : str or pathlib.Path or None
        A designer's CSV; None loads ``auvlib/hardware/data/navigation_sensors.csv``.

    Returns
    -------
    SensorCatalog
    """
    if path is None:
        ref = resources.files("auvlib.hardware") / "data" / "navigation_sensors.csv"
        return parse_navigation_sensors(ref.read_text(encoding="utf-8"), "navigation_sensors.csv")
    if not isinstance(path, (str, Path)):
        raise TypeError(f"path must be a str or Path, got {type(path).__name__}")
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"path must be an existing file, got {str(p)!r}")
    return parse_navigation_sensors(p.read_text(encoding="utf-8"), p.name)


def sample_sigma(density: float, dt: float) -> float:
    """Standard deviation of one sample of white noise of density N averaged over dt: N/sqrt(dt).

    Parameters
    ----------
    density : float
        Noise density [unit/sqrt(Hz)], >= 0.
    dt : float
        Sample interval [s], in (0, 1e4].

    Returns
    -------
    float
        [unit].
    """
    density = nonnegative("density", density)
    dt = positive("dt", dt, "s", hi=1e4)
    return density / math.sqrt(dt)


def gauss_markov(sigma: float, tau: float, dt: float) -> tuple[float, float]:
    """Exact discretisation of a first-order Gauss-Markov process of steady deviation sigma.

    b[k+1] = a b[k] + w[k], a = exp(-dt/tau), var(w) = sigma^2 (1 - a^2).

    Parameters
    ----------
    sigma : float
        Steady-state standard deviation [unit], >= 0.
    tau : float
        Correlation time [s], > 0.
    dt : float
        Step [s], in (0, 1e4].

    Returns
    -------
    a : float
        Transition coefficient [-].
    q : float
        Driving-noise variance per step [unit^2].
    """
    sigma = nonnegative("sigma", sigma)
    tau = positive("tau", tau, "s")
    dt = positive("dt", dt, "s", hi=1e4)
    a = math.exp(-dt / tau)
    return a, sigma**2 * -math.expm1(-2.0 * dt / tau)


def dvl_sigma_at_rate(dvl: DVLSpec, rate_Hz: float) -> float:
    """Per-axis velocity noise [m/s] of the DVL read at ``rate_Hz``, keeping its density.

    sigma = noise sqrt(rate / ping_rate): the same position random walk, noise^2 / ping_rate
    m^2/s, whatever rate the navigation reads it at.

    Parameters
    ----------
    dvl : DVLSpec
        The DVL.
    rate_Hz : float
        Read rate [Hz], in (0, 1e3].

    Returns
    -------
    float
    """
    if not isinstance(dvl, DVLSpec):
        raise TypeError(f"dvl must be a DVLSpec, got {type(dvl).__name__}")
    rate_Hz = positive("rate_Hz", rate_Hz, "Hz", hi=1e3)
    return dvl.noise * math.sqrt(rate_Hz / dvl.ping_rate)


def gps_sigma_from_cep(cep: float) -> float:
    """Per-axis standard deviation [m] of a circular Gaussian fix: sigma = CEP / sqrt(2 ln 2).

    Parameters
    ----------
    cep : float
        Circular error probable (radius holding 50 % of fixes) [m], in [0, 1e3].

    Returns
    -------
    float
    """
    cep = real("cep", cep, 0.0, 1e3, unit="m")
    return cep / math.sqrt(2.0 * math.log(2.0))


def usbl_sigma(usbl: USBLSpec, slant_range_m):
    """Per-axis horizontal USBL error [m]: hypot(floor, fraction x slant range).

    Parameters
    ----------
    usbl : USBLSpec
        The USBL.
    slant_range_m : float or array_like
        Slant range from the transceiver [m], >= 0.

    Returns
    -------
    float or numpy.ndarray
    """
    if not isinstance(usbl, USBLSpec):
        raise TypeError(f"usbl must be a USBLSpec, got {type(usbl).__name__}")
    rho = np.asarray(slant_range_m, dtype=float)
    if not np.all(np.isfinite(rho)) or np.any(rho < 0):
        raise ValueError("slant_range_m must be finite and >= 0 m")
    return np.hypot(usbl.accuracy_floor, usbl.accuracy_fraction * rho)


def bottom_lock(dvl: DVLSpec, altitude_m):
    """Whether the DVL holds bottom lock: min_altitude <= altitude <= max_altitude.

    Parameters
    ----------
    dvl : DVLSpec
        The DVL.
    altitude_m : float or array_like
        Altitude above the sea floor [m].

    Returns
    -------
    bool or numpy.ndarray of bool
    """
    if not isinstance(dvl, DVLSpec):
        raise TypeError(f"dvl must be a DVLSpec, got {type(dvl).__name__}")
    h = np.asarray(altitude_m, dtype=float)
    if not np.all(np.isfinite(h)):
        raise ValueError("altitude_m must be finite")
    return (h >= dvl.min_altitude) & (h <= dvl.max_altitude)


def gauss_markov_bias(b0, a: float, q: float, steps: int, rng: np.random.Generator):
    """Realisations of a discrete Gauss-Markov bias b[k+1] = a b[k] + w[k], var(w) = q.

    Parameters
    ----------
    b0 : array_like
        Initial bias of each run, shape (R,).
    a : float
        Transition coefficient [-], in [0, 1].
    q : float
        Driving-noise variance per step, >= 0.
    steps : int
        Number of samples K (b[0] .. b[K-1]), >= 1.
    rng : numpy.random.Generator
        The random source.

    Returns
    -------
    numpy.ndarray
        Shape (K, R).
    """
    from scipy.signal import lfilter

    a = real("a", a, 0.0, 1.0)
    q = nonnegative("q", q)
    if not isinstance(steps, int) or steps < 1:
        raise ValueError(f"steps must be an integer >= 1, got {steps!r}")
    b0 = np.atleast_1d(np.asarray(b0, dtype=float))
    x = np.empty((steps, b0.size))
    x[0] = b0  # lfilter: y[k] = x[k] + a y[k-1], so x = (b0, w[0], w[1], ...)
    x[1:] = rng.standard_normal((steps - 1, b0.size)) * math.sqrt(q)
    # lfilter runs the recursion in compiled code (a Python loop over 36000 steps is 100x slower)
    return lfilter([1.0], [1.0, -a], x, axis=0)
