"""Settings and commands of the 6-DOF autopilots of :mod:`auvlib.control.autopilot6`:
the gains (scaled to a vehicle's pitch response time) and what the autopilot is asked to hold."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import validate
from ..layout import Block, Field
from ..sixdof.params import SixDofParams

__all__ = [
    "AutopilotGains6",
    "GAINS6",
    "Command6",
    "COMMAND",
]


@dataclass(frozen=True)
class AutopilotGains6:
    """Settings of the 6-DOF autopilots (module docstring).

    Parameters
    ----------
    Delta : depth guidance length [m], > 0: the depth error at which the flight path reaches
        76 % (tanh 1) of gamma_max
    k_I : depth integral gain [1/s], >= 0: the guidance uses e_z + k_I xi_z, xi_z_dot = e_z
        while abs(e_z) < Delta, with abs(k_I xi_z) <= Delta (no wind-up); it removes the steady
        depth error a model error leaves (0 turns it off)
    gamma_max : largest commanded flight-path angle [rad], in (0, pi/3]
    theta_max : largest pitch command [rad], in (0, pi/3]
    omega_theta : pitch command filter natural frequency [rad/s], > 0
    zeta_theta : its damping ratio [-], > 0
    q_max : its rate bound [rad/s], > 0
    k_theta : pitch gain [1/s], > 0
    k_q : pitch-rate gain [1/s], > 0
    omega_psi : heading command filter natural frequency [rad/s], > 0
    zeta_psi : its damping ratio [-], > 0
    r_max : its rate bound [rad/s], > 0
    k_psi : heading gain [1/s], > 0
    k_r : yaw-rate gain [1/s], > 0
    K_u : surge-speed gain [1/s], > 0
    a_u : bound on the commanded surge acceleration [m/s^2], > 0
    u_min : speed guard [m/s], > 0: the fins' authority is computed with max(u, u_min)
    c_phi_min : guard on cos(phi), in (0, 1): beyond it the rudder and planes are swapped in
        role and the inversion is not attempted
    """

    Delta: float = 4.0
    k_I: float = 0.02
    gamma_max: float = 0.35
    theta_max: float = 0.6
    omega_theta: float = 0.5
    zeta_theta: float = 0.9
    q_max: float = 0.15
    k_theta: float = 0.6
    k_q: float = 1.5
    omega_psi: float = 0.4
    zeta_psi: float = 0.9
    r_max: float = 0.15
    k_psi: float = 0.5
    k_r: float = 1.5
    K_u: float = 0.2
    a_u: float = 0.1
    u_min: float = 0.3
    c_phi_min: float = 0.3

    def __post_init__(self):
        units = {
            "Delta": "m",
            "omega_theta": "rad/s",
            "zeta_theta": "",
            "q_max": "rad/s",
            "k_theta": "1/s",
            "k_q": "1/s",
            "omega_psi": "rad/s",
            "zeta_psi": "",
            "r_max": "rad/s",
            "k_psi": "1/s",
            "k_r": "1/s",
            "K_u": "1/s",
            "a_u": "m/s^2",
            "u_min": "m/s",
        }
        for n, unit in units.items():
            object.__setattr__(self, n, validate.positive(n, getattr(self, n), unit, hi=1e3))
        object.__setattr__(self, "k_I", validate.nonnegative("k_I", self.k_I, "1/s", hi=1e3))
        for n in ("gamma_max", "theta_max"):
            value = validate.real(n, getattr(self, n), 0.0, math.pi / 3, lo_open=True, unit="rad")
            object.__setattr__(self, n, value)
        object.__setattr__(
            self, "c_phi_min", validate.fraction("c_phi_min", self.c_phi_min, lo_open=True)
        )

    @classmethod
    def for_vehicle(cls, params: SixDofParams, **changes) -> AutopilotGains6:
        """Recommended gains for a vehicle: the defaults (tuned on REMUS 100), slowed down for
        a vehicle whose fins turn it more slowly.

        With s = t_v / t_REMUS >= 1, where t = sqrt(I_y / (abs(M_uuds) delta_s_max)) is the
        time a full stern deflection at 1 m/s needs to pitch the vehicle by a radian, the
        rates and gains in 1/s are divided by s and Delta is multiplied by it (INFANTE:
        s = 2.3).

        Parameters
        ----------
        params : SixDofParams
            The vehicle.
        **changes
            Fields to override.

        Returns
        -------
        AutopilotGains6
        """
        s = _time_scale(params)
        base = cls()
        scaled = {
            n: getattr(base, n) / s
            for n in (
                "omega_theta",
                "q_max",
                "k_theta",
                "k_q",
                "omega_psi",
                "r_max",
                "k_psi",
                "k_r",
                "k_I",
            )
        }
        scaled["Delta"] = base.Delta * s
        scaled.update(changes)
        return cls(**scaled)

    def as_array(self) -> np.ndarray:
        """The :data:`GAINS6` block.

        Returns
        -------
        numpy.ndarray
        """
        return GAINS6.pack(self)


def _time_scale(params: SixDofParams) -> float:
    """The pitch response time of a vehicle relative to REMUS 100's (>= 1 for a slower one)."""
    from ..sixdof.vehicles import REMUS100

    def t_pitch(d):
        M_uuds = abs(d.M_uuds) or 1e-9
        return math.sqrt(d.I_y / (M_uuds * max(d.stern_max, 1e-3)))

    return max(1.0, t_pitch(params) / t_pitch(REMUS100))


#: The gains block (the fields of :class:`AutopilotGains6`).
GAINS6 = Block(
    "autopilot6",
    [
        "Delta",
        "k_I",
        "gamma_max",
        "theta_max",
        "omega_theta",
        "zeta_theta",
        "q_max",
        "k_theta",
        "k_q",
        "omega_psi",
        "zeta_psi",
        "r_max",
        "k_psi",
        "k_r",
        "K_u",
        "a_u",
        "u_min",
        "c_phi_min",
    ],
)


@dataclass(frozen=True)
class Command6:
    """What the autopilots are asked to hold.

    Parameters
    ----------
    depth : commanded depth at t = 0 [m] (down), in [0, 1e4]
    depth_rate : its rate [m/s] (a ramp: 0 holds the depth), in [-5, 5]
    heading : commanded heading at t = 0 [rad]
    heading_rate : its rate [rad/s] (0 holds the heading, != 0 turns at that rate), in [-1, 1]
    speed : commanded surge speed [m/s] (``speed_mode`` "hold"), in (0, 10]
    thrust : constant thrust [N] (``speed_mode`` "thrust")
    speed_mode : "hold" (the surge loop holds ``speed``) or "thrust" (constant ``thrust``)
    """

    depth: float = 10.0
    depth_rate: float = 0.0
    heading: float = 0.0
    heading_rate: float = 0.0
    speed: float = 1.0
    thrust: float = 0.0
    speed_mode: str = "hold"

    def __post_init__(self):
        object.__setattr__(self, "depth", validate.real("depth", self.depth, 0.0, 1e4, unit="m"))
        object.__setattr__(
            self, "depth_rate", validate.real("depth_rate", self.depth_rate, -5, 5, unit="m/s")
        )
        object.__setattr__(self, "heading", validate.real("heading", self.heading, unit="rad"))
        object.__setattr__(
            self,
            "heading_rate",
            validate.real("heading_rate", self.heading_rate, -1, 1, unit="rad/s"),
        )
        object.__setattr__(
            self, "speed", validate.real("speed", self.speed, 0, 10, lo_open=True, unit="m/s")
        )
        object.__setattr__(self, "thrust", validate.real("thrust", self.thrust, unit="N"))
        validate.choice("speed_mode", self.speed_mode, ("hold", "thrust"))


#: The command block.
COMMAND = Block(
    "command6",
    [
        Field("z_d0", doc="commanded depth at t = 0 [m]"),
        Field("z_rate", doc="its rate [m/s]"),
        Field("psi_d0", doc="commanded heading at t = 0 [rad]"),
        Field("psi_rate", doc="its rate [rad/s]"),
        Field("u_d", doc="commanded surge speed [m/s]"),
        Field("T0", doc="constant thrust [N] (speed_mode 0)"),
        Field("speed_mode", doc="0: constant thrust T0; 1: hold u_d"),
    ],
)
