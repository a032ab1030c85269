"""The multi-vehicle closed loop: a leader on its path and N-1 followers, one compiled rhs.

State: the leader's slice first (chapter 3's corrected path-following law: its 16 states ``x, y,
psi, u, v, r, s, K_s, K_psi, K_u, K_r, r_c, r_c_dot, xi_1, xi_2, delta_r_f``; or a virtual
leader: ``x, y, psi, u, v, r, s``), then 11 states per follower
(:data:`~auvlib.control.formation.backstepping.FOLLOWER_STATES`); every name carries the vehicle
id as suffix (``x_0``, ``u_2``, ...).

Parameters: one flat vector (layout ``H_*`` below): a header, the leader's own parameter vector
(chapter 3's layout, its path inside), the follower plant block (the entries of
:func:`auvlib.models.plant_parameters`, with Y_uudr = 0 for the thesis's follower model (4.7)),
the gains, the avoidance settings, one block per follower (state offset, local leader id, offset
(a, b), failure time) and, for the fuzzy law, the tabulated FLCs. One compiled right-hand side
serves every formation, law, gain set, path and failure: numba compiles it once and caches it.

The leader's dynamics are computed first by chapter 3's compiled rhs on its own slices of the
state and parameters; followers are computed in id order, so a follower's local leader (always
a smaller id) has its accelerations ready: the desired point's velocity and acceleration enter
the law exactly (centralised, as in sec. 1.4.1).

**Failure.** From its failure time on, a follower's thrust and rudder are 0 and its controller
states are frozen; its role is "failed". A follower whose local leader has failed re-attaches to
the next vehicle up the chain with the composed offset
(:meth:`auvlib.formation.Formation.effective_slot`), so it keeps its place in the shape.

**Safety.** ``safety`` picks the scheme (:class:`~auvlib.control.formation.safety.SafetyFilter`):
the control-barrier-function filter of :mod:`auvlib.control.formation.safety` on each follower's
(T, delta_r), with the formation law's command as the nominal; or the predictive avoid-robot
heuristic of :mod:`auvlib.control.formation.avoidance`; or neither. Without ``safety`` the loop
is what it was before the filter existed: the heuristic, on or off as ``avoidance`` says. The
signals ``cbf_active`` and ``cbf_infeasible`` count the followers whose filter changed the
command, and those for which no command in the actuator box met every barrier condition.

``printed_angle=True`` computes the r_L d terms of the desired point's velocity with the angle
theta_delta - psi_L - psi_F of (4.17)-(4.20), (4.27) as printed (errata 12), to show what the
slip does in simulation. Alone it is a *hybrid*: the printed angle enters the guidance velocity
of (4.19)/(4.27) only, while the law's error rates (4.17) and the guidance's rate use the true
desired-point velocity and acceleration. With ``printed_everywhere=True`` too, the law is
simulated exactly as printed: the printed velocity, G = V_L + r_L d (sin b, cos b) with
b = theta_delta - psi_L - 2 psi_F in inertial axes, replaces the desired point's velocity in
every term the law computes, and its exact rate (with db/dt = -r_L - 2 r_F) replaces the
acceleration; the formation errors themselves are always the true (4.10).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ... import models, paths, validate
from ..._jit import jit
from ...formation import Formation, Slot
from ...layout import slots
from ...models import PLANT_BOUNDS, ActuatorLimits, Current
from ...params import INFANTE, VehicleParams
from ...sim import ClosedLoop
from .. import corrected_law
from .. import path_following as pf
from .avoidance import Avoidance, avoidance
from .backstepping import (
    FOLLOWER_STATES,
    I_UC,
    N_FOLLOWER_STATES,
    BacksteppingGains,
    backstepping_law,
)
from .fuzzy import FuzzySettings, fuzzy_law
from .safety import SafetyFilter, cbf_filter, compensate
from .vector import (
    AV,
    EXTRA_SIGNALS,
    FOLLOWER_MODELS,
    FOLLOWER_SIGNALS,
    FS,
    LAW_BS,
    LAW_FUZZY,
    LAWS,
    LAYOUT,
    LEADER_CORRECTED,
    LEADER_SIGNALS,
    LEADER_VIRTUAL,
    LEADERS,
    LSIG,
    N_FS,
    N_LSIG,
    N_VEHICLE,
    PL,
    SF,
    VEH,
    VIRTUAL,
    VIRTUAL_LEADER_STATES,
    VIRTUAL_R_TAU,
    VL,
    H,
    min_separation,
    vehicle_kinematics,
    virtual_eval,
)

__all__ = [
    "formation_rhs",
    "formation_signals",
    "formation_loop",
    "FormationSpec",
    "LoopLayout",
    "layout",
    "leader_loop",
    "leader_path",
    "leader_speed",
]

# The chapter-3 law the leader flies (compiled rhs and signals of the corrected law).
_LS = slots("corrected", corrected_law.SIGNALS)
_N_LS = len(corrected_law.SIGNALS)


# --------------------------------------------------------------------------------------------
# Compiled


@jit()
def _eval(t, x, p, dx, sig, want):
    n = int(p[H.n])
    nxl = int(p[H.n_leader_states])
    lp0 = int(p[H.leader_at])
    lpn = int(p[H.leader_n])
    fp = int(p[H.plant_at])
    fm = int(p[H.model_at])
    g = int(p[H.gains_at])
    fz = int(p[H.fuzzy_at])
    vb = int(p[H.vehicles_at])
    av = int(p[H.avoid_at])
    law = int(p[H.law])
    printed = p[H.printed] > 0.0
    sf = int(p[H.safety_at])
    nw = n if p[sf + SF.cbf] != 0.0 else 0
    wa = np.empty((nw, 2))
    wb = np.empty(nw)
    n_active = 0.0
    n_infeasible = 0.0
    everywhere = p[H.printed] > 1.5
    Vcx = p[fp + PL.V_cx]
    Vcy = p[fp + PL.V_cy]
    # ---- the leader
    if int(p[H.leader_kind]) == LEADER_CORRECTED:
        corrected_law.rhs(t, x[0:nxl], p[lp0 : lp0 + lpn], dx[0:nxl])
        if want:
            buf = np.empty(_N_LS)
            corrected_law.signals(t, x[0:nxl], p[lp0 : lp0 + lpn], buf)
            sig[LSIG.T] = buf[_LS.T]
            sig[LSIG.delta_r] = buf[_LS.delta_r]
            sig[LSIG.x_e] = buf[_LS.x_e]
            sig[LSIG.y_e] = buf[_LS.y_e]
    else:
        U = p[lp0 + VL.U]
        xd, yd, psid, cc, dcc = virtual_eval(x, p)
        dx[0] = U * math.cos(psid)
        dx[1] = U * math.sin(psid)
        dx[2] = U * cc
        dx[3] = 0.0
        dx[4] = 0.0
        dx[5] = (U * cc - x[5]) / VIRTUAL_R_TAU
        dx[6] = U
        if want:
            sig[LSIG.T] = 0.0
            sig[LSIG.delta_r] = 0.0
            c = math.cos(psid)
            s = math.sin(psid)
            sig[LSIG.x_e] = c * (x[0] - xd) + s * (x[1] - yd)
            sig[LSIG.y_e] = -s * (x[0] - xd) + c * (x[1] - yd)
    if want:
        sig[LSIG.u_dot] = dx[3]
        sig[LSIG.v_dot] = dx[4]
        sig[LSIG.r_dot] = dx[5]
    # ---- followers, in id order (a local leader always has a smaller id)
    for k in range(1, n):
        blk = vb + (k - 1) * N_VEHICLE
        o = int(p[blk + VEH.state_at])
        xf = x[o : o + N_FOLLOWER_STATES]
        df = dx[o : o + N_FOLLOWER_STATES]
        j = int(p[blk + VEH.leader])
        a = p[blk + VEH.a]
        b = p[blk + VEH.b]
        # re-attach up the chain past failed local leaders (offsets compose)
        while j > 0 and t >= p[vb + (j - 1) * N_VEHICLE + VEH.t_fail]:
            jb = vb + (j - 1) * N_VEHICLE
            a += p[jb + VEH.a]
            b += p[jb + VEH.b]
            j = int(p[jb + VEH.leader])
        lx, ly, lpsi, lr, lrd, lvx, lvy, lax, lay = vehicle_kinematics(j, x, p, dx)
        cl = math.cos(lpsi)
        sl = math.sin(lpsi)
        # desired point (4.9) and its velocity through the water and acceleration
        ra_x = cl * a - sl * b
        ra_y = sl * a + cl * b
        pdx = lx + ra_x
        pdy = ly + ra_y
        Vx = lvx - Vcx - lr * ra_y
        Vy = lvy - Vcy + lr * ra_x
        Ax = lax - lrd * ra_y - lr * lr * ra_x
        Ay = lay + lrd * ra_x - lr * lr * ra_y
        # formation errors (4.10)
        cf = math.cos(xf[2])
        sf = math.sin(xf[2])
        ex = pdx - xf[0]
        ey = pdy - xf[1]
        x_E = cf * ex + sf * ey
        y_E = -sf * ex + cf * ey
        Gx, Gy = Vx, Vy
        if printed:
            # (4.19)/(4.27) as printed: the r_L d terms with theta_delta - psi_L - psi_F, in
            # the follower's axes (errata 12); the true V_d still drives the error rates
            d_ab = math.hypot(a, b)
            th = math.atan2(-b, a)
            ang = th - lpsi - xf[2]
            U_L = math.hypot(lvx - Vcx, lvy - Vcy)
            chi_L = math.atan2(lvy - Vcy, lvx - Vcx)
            gxf = U_L * math.cos(chi_L - xf[2]) + lr * d_ab * math.sin(ang)
            gyf = U_L * math.sin(chi_L - xf[2]) + lr * d_ab * math.cos(ang)
            Gx = cf * gxf - sf * gyf
            Gy = sf * gxf + cf * gyf
            if everywhere:
                # exactly as printed: G = V_L + r_L d (sin b, cos b), b = ang - psi_F, also in
                # the law's error rates (4.17); its rate replaces the acceleration
                bb = ang - xf[2]
                sb = math.sin(bb)
                cb = math.cos(bb)
                b_dot = -lr - 2.0 * xf[5]
                Ax = lax + d_ab * (lrd * sb + lr * b_dot * cb)
                Ay = lay + d_ab * (lrd * cb - lr * b_dot * sb)
                Vx, Vy = Gx, Gy
        du, nux, nuy, lam = avoidance(k, t, x, p, Vcx, Vcy, ex, ey)
        ex1 = ex2 = ex3 = ex4 = ex5 = ex6 = ex7 = ex8 = ex9 = ex10 = ex11 = 0.0
        if law == LAW_BS:
            rb = backstepping_law(
                xf, p, g, fp, fm, x_E, y_E, Vx, Vy, Gx + nux, Gy + nuy, Ax, Ay, du, df
            )
            T0, dr0, dr, u_d, u_d_dot, r_d = rb[0], rb[1], rb[2], rb[3], rb[4], rb[5]
            ex1, ex2, ex3, ex4, ex5, ex6 = rb[6], rb[7], rb[8], rb[9], rb[10], rb[11]
            ex7, ex8, ex9 = rb[12], rb[13], rb[14]
            ex10 = rb[6] - xf[8]  # z1_bar = psi_bar - xi_1
            ex11 = (xf[5] - xf[6]) - xf[9]  # z2_bar = (r - r_c) - xi_2
        else:
            # the FLCs see the desired point moved along the avoidance velocity
            lead = p[av + AV.fuzzy_lead]
            nvx = nux + du * cf
            nvy = nuy + du * sf
            sx = x_E + lead * (cf * nvx + sf * nvy)
            sy = y_E + lead * (-sf * nvx + cf * nvy)
            rf = fuzzy_law(xf, p, g, fz, fp, fm, sx, sy, Vx, Vy, df)
            T0, dr0, dr, u_d, u_d_dot, r_d = rf[0], rf[1], rf[2], rf[3], rf[4], rf[5]
            ex1, ex2, ex3, ex4 = rf[6], rf[7], rf[3], rf[5]
            ex5 = math.hypot(Vx, Vy)
            ex6 = xf[I_UC]
        failed = t >= p[blk + VEH.t_fail]
        T_cmd, dr_cmd = T0, dr0
        if failed:
            T0 = 0.0
            dr = 0.0
            for q in range(6, N_FOLLOWER_STATES):
                df[q] = 0.0
        elif nw > 0:
            Tf, drf, act, infs = cbf_filter(k, t, x, p, dx, fp, fm, T0, dr, wa, wb)
            if act > 0.0:
                if law == LAW_BS:
                    compensate(xf, p, g, fm, df, dr, drf)
                T0, dr = Tf, drf
            n_active += act
            n_infeasible += infs
        Ta, dra = models.plant_rhs(xf, T0, dr, p, fp, df)
        if want:
            so = N_LSIG + (k - 1) * N_FS
            sig[so + FS.e] = math.hypot(x_E, y_E)
            sig[so + FS.x_EF] = x_E
            sig[so + FS.y_EF] = y_E
            sig[so + FS.x_d] = pdx
            sig[so + FS.y_d] = pdy
            sig[so + FS.T] = Ta
            sig[so + FS.delta_r] = dra
            sig[so + FS.T_cmd] = T_cmd
            sig[so + FS.delta_r_cmd] = dr_cmd
            sig[so + FS.u_Fd] = u_d
            sig[so + FS.u_Fd_dot] = u_d_dot
            sig[so + FS.r_d] = r_d
            sig[so + FS.leader] = j
            sig[so + FS.failed] = 1.0 if failed else 0.0
            sig[so + FS.nu] = math.hypot(math.hypot(nux, nuy), du)
            sig[so + FS.u_av] = du
            sig[so + FS.extra_1] = ex1
            sig[so + FS.extra_2] = ex2
            sig[so + FS.extra_3] = ex3
            sig[so + FS.extra_4] = ex4
            sig[so + FS.extra_5] = ex5
            sig[so + FS.extra_6] = ex6
            sig[so + FS.extra_7] = ex7
            sig[so + FS.extra_8] = ex8
            sig[so + FS.extra_9] = ex9
            sig[so + FS.extra_10] = ex10
            sig[so + FS.extra_11] = ex11
    if want:
        sig[N_LSIG + (n - 1) * N_FS] = min_separation(x, p)
        sig[N_LSIG + (n - 1) * N_FS + 1] = n_active
        sig[N_LSIG + (n - 1) * N_FS + 2] = n_infeasible


@jit()
def formation_rhs(t, x, p, dx):
    """The compiled right-hand side of every formation loop.

    Parameters
    ----------
    t : float
        Time [s] (failures and the leader's ramp read it).
    x : numpy.ndarray
        The loop's state: the leader's slice, then 11 states per follower (module docstring).
    p : numpy.ndarray
        The loop's parameter vector (:data:`auvlib.control.formation.vector.LAYOUT`).
    dx : numpy.ndarray
        Output: d/dt of every state.
    """
    _eval(t, x, p, dx, dx, False)


@jit()
def formation_signals(t, x, p, out):
    """The compiled signals of every formation loop (recomputed from the state).

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.ndarray
        The loop's state (module docstring).
    p : numpy.ndarray
        The loop's parameter vector (:data:`auvlib.control.formation.vector.LAYOUT`).
    out : numpy.ndarray
        Output: the leader's signals, then the followers' (the loop's ``signal_names`` order).
    """
    dx = np.empty(x.shape[0])
    _eval(t, x, p, dx, out, True)


# --------------------------------------------------------------------------------------------
# Builder


def _failure_times(failures, n_vehicles) -> np.ndarray:
    tf = np.full(n_vehicles, np.inf)
    if failures is None:
        return tf
    if not isinstance(failures, dict):
        raise TypeError(f"failures must be a dict {{follower id: time [s]}}, got {failures!r}")
    for vid, time in failures.items():
        k = validate.integer("failures: follower id", vid, 1, n_vehicles - 1)
        tf[k] = validate.nonnegative("failures: time", time, "s")
    return tf
    if not isinstance(failures, dict):
        raise ValueError(f"failures must be a dict {{follower id: time [s]}}, got {failures!r}")
    for vid, time in failures.items():
        if (
            isinstance(vid, bool)
            or not isinstance(vid, int | np.integer)
            or not (1 <= vid < n_vehicles)
        ):
            raise ValueError(
                f"failures: vehicle must be a follower id in [1, {n_vehicles - 1}], got {vid!r}"
            )
        try:
            time = float(time)
        except (TypeError, ValueError):
            raise ValueError(f"failures: time must be a number [s], got {time!r}") from None
        if not (math.isfinite(time) and time >= 0):
            raise ValueError(f"failures: time must be finite and >= 0 s, got {time!r}")
        tf[int(vid)] = time
    return tf


def formation_loop(
    formation: Formation,
    path,
    law: str = "backstepping",
    *,
    gains: BacksteppingGains | None = None,
    fuzzy: FuzzySettings | None = None,
    leader: str = "corrected",
    leader_gains: pf.CorrectedGains | None = None,
    leader_speed: float = 1.0,
    avoidance: Avoidance | None = None,
    safety: SafetyFilter | None = None,
    failures: dict | None = None,
    follower_model: str = "thesis",
    printed_angle: bool = False,
    printed_everywhere: bool = False,
    params: VehicleParams = INFANTE,
    limits: ActuatorLimits | None = None,
    current: Current | None = None,
) -> ClosedLoop:
    """The closed loop of a whole formation.

    Parameters
    ----------
    formation : :class:`auvlib.formation.Formation` (vehicle 0 leads)
    path : the leader's path (an :mod:`auvlib.paths` path)
    law : "backstepping" (sec. 4.4, :mod:`auvlib.control.formation.backstepping`) or "fuzzy"
        (sec. 4.5, :mod:`auvlib.control.formation.fuzzy`)
    gains : :class:`BacksteppingGains` (default: the recommended ones); the fuzzy follower's
        inner loop uses its K_u, a_u, K_r and command-filter gains
    fuzzy : :class:`FuzzySettings` for law "fuzzy" (default: the recommended ones)
    leader : "corrected" (chapter 3's corrected law, default) or "virtual" (a kinematic point
        moving along the path at ``leader_speed`` [m/s], for isolating the followers)
    leader_gains : chapter 3's :class:`~auvlib.control.path_following.CorrectedGains` (default:
        its recommended ones; its u_d is the leader's speed)
    leader_speed : speed of a virtual leader [m/s], in (0, 2.5]
    avoidance : :class:`Avoidance` (default: on, safety radius 5 m); its settings serve the
        heuristic; with ``safety`` given, its switch and safety radius follow ``safety``
    safety : :class:`~auvlib.control.formation.safety.SafetyFilter` or None: "cbf", "heuristic"
        or "off", and the safety radius in hull lengths. None (default): the heuristic as
        ``avoidance`` says, exactly as before the filter (so chapter 4's published runs stay
        as they are); the CLI's default is "cbf"
    failures : {follower id: failure time [s]}: thrust and rudder 0 from then on
    follower_model : "thesis": (4.6)-(4.8), no rudder force in sway (default); "full": the
        vehicle model (3.2)-(3.4) with it. The law is designed on the thesis's model either way.
    printed_angle : use the printed angle of (4.17)-(4.20) in the guidance velocity (errata 12
        demo); alone a hybrid (module docstring)
    printed_everywhere : with printed_angle, use the printed velocity in every term of the law
        and its exact rate for the acceleration: the law exactly as printed
    params, limits, current : vehicle (all vehicles alike, sec. 4.3), actuator limits (chapter
        3's defaults), current

    Raises ValueError for a bad argument, if the avoidance clearance is not below the
    closest two places of the shape (the schema would fight the formation), and if the safety
    filter's barrier distance is not below them either.
    """
    if not isinstance(formation, Formation):
        raise TypeError(
            f"formation must be an auvlib.formation.Formation, got {type(formation).__name__}"
        )
    validate.choice("law", law, LAWS)
    validate.choice("leader", leader, LEADERS)
    validate.choice("follower_model", follower_model, FOLLOWER_MODELS)
    if not isinstance(path, paths.Path):
        raise TypeError(f"path must be an auvlib.paths path, got {type(path).__name__}")
    gains = BacksteppingGains() if gains is None else gains
    if not isinstance(gains, BacksteppingGains):
        raise TypeError(f"gains must be a BacksteppingGains, got {type(gains).__name__}")
    avoidance = Avoidance() if avoidance is None else avoidance
    if not isinstance(avoidance, Avoidance):
        raise TypeError(f"avoidance must be an Avoidance, got {type(avoidance).__name__}")
    if safety is None:
        mode = "heuristic" if avoidance.enabled else "off"
        safety_block = {"cbf": 0.0, "radius": avoidance.safety_radius}
        safety_block.update(lookahead=0.0, rate=0.0)
    else:
        if not isinstance(safety, SafetyFilter):
            raise TypeError(f"safety must be a SafetyFilter, got {type(safety).__name__}")
        safety.check_formation(formation)
        mode = safety.mode
        avoidance = dataclasses.replace(
            avoidance, enabled=mode == "heuristic", safety_radius=safety.radius
        )
        safety_block = safety.kernel_params()
    validate.flag("printed_angle", printed_angle)
    validate.flag("printed_everywhere", printed_everywhere)
    if printed_everywhere and not printed_angle:
        raise ValueError("printed_everywhere=True needs printed_angle=True")
    rc = avoidance.clearance_for(formation)
    dmin = formation.min_slot_distance()
    if avoidance.enabled and not (avoidance.safety_radius < rc < dmin):
        raise ValueError(
            f"spacing too small for the avoidance schema: the closest places of the shape are "
            f"{dmin:.3g} m apart; the clearance ({rc:.3g} m) must lie between the safety radius "
            f"({avoidance.safety_radius:g} m) and that distance"
        )
    n = formation.n_vehicles
    tfail = _failure_times(failures, n)
    # leader part
    if leader == "corrected":
        lloop = pf.corrected(path, leader_gains, params, limits, current)
        lpart = np.asarray(lloop.params, dtype=float)
        lnames = tuple(lloop.state_names)
        lbounds = np.asarray(lloop.bounds, dtype=float)
        U = lloop.spec.gains.u_d
    else:
        U = validate.real("leader_speed", leader_speed, 0.0, 2.5, lo_open=True, unit="m/s")
        lpart = VIRTUAL.pack(
            header={"path_kind": float(path.kind)},
            speed={"U": U},
            path=np.asarray(path.kernel_params, dtype=float),
        )
        lnames = VIRTUAL_LEADER_STATES
        lbounds = np.concatenate((PLANT_BOUNDS, [1e7]))
    nxl = len(lnames)
    # follower plant: the thesis's (4.7) drops the rudder force in sway
    fparams = params if follower_model == "full" else params.replace(Y_uudr=0.0)
    vehicles = [
        {
            "state_at": nxl + (sl.id - 1) * N_FOLLOWER_STATES,
            "leader": sl.leader,
            "a": sl.offset[0],
            "b": sl.offset[1],
            "t_fail": tfail[sl.id],
            "d": sl.d,
            "theta_delta": sl.theta_delta,
        }
        for sl in sorted(formation.slots, key=lambda q: q.id)
    ]
    if law == "fuzzy":
        fz = FuzzySettings() if fuzzy is None else fuzzy
        if not isinstance(fz, FuzzySettings):
            raise TypeError(f"fuzzy must be a FuzzySettings, got {type(fz).__name__}")
        fpart = fz.kernel_params()
    else:
        fz = None
        fpart = np.zeros(0)
    p = LAYOUT.pack(
        header={
            "n": n,
            "law": LAW_BS if law == "backstepping" else LAW_FUZZY,
            "leader_kind": LEADER_CORRECTED if leader == "corrected" else LEADER_VIRTUAL,
            "n_leader_states": nxl,
            "printed": (2.0 if printed_everywhere else 1.0) if printed_angle else 0.0,
        },
        leader=lpart,
        plant=models.plant_parameters(fparams, limits, current),
        model=fparams.as_array(),
        gains=gains,
        avoid={
            "safety_radius": avoidance.safety_radius,
            "clearance": rc,
            "t_min": avoidance.t_min,
            "horizon": avoidance.horizon,
            "enabled": avoidance.enabled,
            "fuzzy_lead": avoidance.fuzzy_lead,
        },
        safety=safety_block,
        vehicles=vehicles,
        fuzzy=fpart,
    )
    names = tuple(f"{nm}_0" for nm in lnames)
    fb = np.full(N_FOLLOWER_STATES, 1e6)
    fb[:6] = PLANT_BOUNDS
    bounds = [lbounds]
    for k in range(1, n):
        names += tuple(f"{nm}_{k}" for nm in FOLLOWER_STATES)
        bounds.append(fb)
    sig = tuple(f"{nm}_0" for nm in LEADER_SIGNALS)
    per = FOLLOWER_SIGNALS + EXTRA_SIGNALS[law]
    for k in range(1, n):
        sig += tuple(f"{nm}_{k}" for nm in per)
    sig += ("min_separation", "cbf_active", "cbf_infeasible")
    spec = FormationSpec(
        formation=formation,
        path=path,
        law=law,
        gains=gains,
        fuzzy=fz,
        leader=leader,
        leader_gains=lloop.spec.gains if leader == "corrected" else None,
        leader_speed=U,
        avoidance=avoidance,
        safety=safety,
        safety_mode=mode,
        clearance=rc,
        failure_times=tfail,
        follower_model=follower_model,
        printed_angle=printed_angle,
        printed_everywhere=printed_everywhere,
        params=params,
        limits=ActuatorLimits() if limits is None else limits,
        current=Current() if current is None else current,
        n_leader_states=nxl,
        state_offsets=(0,) + tuple(v["state_at"] for v in vehicles),
    )
    return ClosedLoop(
        name=f"formation {law} ({formation.name})",
        state_names=names,
        rhs=formation_rhs,
        params=p,
        bounds=np.concatenate(bounds),
        signal_names=sig,
        signals=formation_signals,
        spec=spec,
        layout=LAYOUT,
    )


# --------------------------------------------------------------------------------------------
# Reading a loop back, initial states


@dataclass(frozen=True)
class FormationSpec:
    """What a formation :class:`~auvlib.sim.ClosedLoop` was built from (:func:`formation_loop`'s
    arguments, defaults filled in) and where its vehicles' states start.

    Parameters
    ----------
    formation : Formation
        The shape and chain.
    path : auvlib.paths.Path
        The leader's path.
    law : str
        "backstepping" or "fuzzy".
    gains : BacksteppingGains
        The follower gains.
    fuzzy : FuzzySettings or None
        The fuzzy follower's settings (law "fuzzy").
    leader : str
        "corrected" or "virtual".
    leader_gains : CorrectedGains or None
        A corrected leader's gains.
    leader_speed : float
        The leader's cruise speed [m/s].
    avoidance : Avoidance
        The avoidance schema.
    safety : SafetyFilter or None
        The safety scheme as given (None: the heuristic as ``avoidance`` says).
    safety_mode : str
        The scheme flown: "cbf", "heuristic" or "off".
    clearance : float
        Its clearance r_c [m] for this formation.
    failure_times : numpy.ndarray
        (N,) failure time of every vehicle [s] (inf: never; entry 0, the leader, never fails).
    follower_model : str
        "thesis" or "full".
    printed_angle : bool
        Whether the printed angle of (4.17)-(4.20) is used (in the guidance velocity).
    printed_everywhere : bool
        Whether it is used in every term of the law (the law exactly as printed).
    params : VehicleParams
        The vehicle (all alike).
    limits : ActuatorLimits
        Saturation.
    current : Current
        Ocean current.
    n_leader_states : int
        Number of the leader's states.
    state_offsets : tuple of int
        Index of every vehicle's first state.
    """

    formation: Formation
    path: object
    law: str
    gains: BacksteppingGains
    fuzzy: object
    leader: str
    leader_gains: object
    leader_speed: float
    avoidance: Avoidance
    safety: SafetyFilter | None
    safety_mode: str
    clearance: float
    failure_times: np.ndarray
    follower_model: str
    printed_angle: bool
    printed_everywhere: bool
    params: VehicleParams
    limits: ActuatorLimits
    current: Current
    n_leader_states: int
    state_offsets: tuple


@dataclass(frozen=True)
class LoopLayout:
    """A formation loop's structure, as the metrics, plots and initial states need it.

    Parameters
    ----------
    n_vehicles : int
        N, the leader and its followers.
    law : str
        The followers' law, "backstepping" or "fuzzy".
    leader : str
        "corrected" (chapter 3's law) or "virtual".
    n_leader_states : int
        Number of the leader's states (16 corrected, 7 virtual).
    local_leaders : tuple of int
        The designed local leader of follower k at index k - 1.
    offsets : numpy.ndarray
        (N-1, 2) designed offsets (a forward, b to starboard) [m] in the local leader's axes.
    failure_times : numpy.ndarray
        (N,) failure times [s], inf = never; entry 0 is the leader's, which never fails.
    state_offsets : tuple of int
        Index of each vehicle's first state.
    safety_radius : float
        The distance every pair is to stay above [m].
    clearance : float
        The avoidance schema's clearance r_c [m].
    formation : Formation
        The shape and chain (:class:`auvlib.formation.Formation`).
    """

    n_vehicles: int
    law: str
    leader: str
    n_leader_states: int
    local_leaders: tuple
    offsets: np.ndarray
    failure_times: np.ndarray
    state_offsets: tuple
    safety_radius: float
    clearance: float
    formation: Formation


def _spec(loop) -> FormationSpec:
    if not isinstance(loop, ClosedLoop) or not isinstance(loop.spec, FormationSpec):
        raise ValueError("loop must be built by auvlib.control.formation.formation_loop")
    return loop.spec


def layout(loop: ClosedLoop) -> LoopLayout:
    """The structure of a loop built by :func:`formation_loop` (ValueError otherwise).

    Parameters
    ----------
    loop : ClosedLoop
        A formation loop.

    Returns
    -------
    LoopLayout
    """
    sp = _spec(loop)
    slots_ = sorted(sp.formation.slots, key=lambda q: q.id)
    return LoopLayout(
        n_vehicles=sp.formation.n_vehicles,
        law=sp.law,
        leader=sp.leader,
        n_leader_states=sp.n_leader_states,
        local_leaders=tuple(q.leader for q in slots_),
        offsets=np.array([q.offset for q in slots_], dtype=float).reshape(-1, 2),
        failure_times=np.asarray(sp.failure_times, dtype=float).copy(),
        state_offsets=sp.state_offsets,
        safety_radius=sp.avoidance.safety_radius,
        clearance=sp.clearance,
        formation=Formation(
            tuple(Slot(q.id, q.leader, q.d, q.theta_delta) for q in slots_), loop.name
        ),
    )


def leader_loop(loop: ClosedLoop) -> ClosedLoop:
    """The leader's own chapter-3 loop (corrected law) of a formation loop.

    Parameters
    ----------
    loop : ClosedLoop
        A formation loop with a corrected leader.

    Returns
    -------
    ClosedLoop
    """
    sp = _spec(loop)
    return pf.corrected(sp.path, sp.leader_gains, sp.params, sp.limits, sp.current)


def leader_path(loop: ClosedLoop):
    """The leader's path as the kernels see it.

    Parameters
    ----------
    loop : ClosedLoop
        A formation loop.

    Returns
    -------
    tuple
        (kind, kernel_params).
    """
    path = _spec(loop).path
    return int(path.kind), np.asarray(path.kernel_params, dtype=float).copy()


def leader_speed(loop: ClosedLoop) -> float:
    """The leader's cruise speed [m/s]: chapter 3's u_d, or the virtual leader's speed.

    Parameters
    ----------
    loop : ClosedLoop
        A formation loop.

    Returns
    -------
    float
    """
    return float(_spec(loop).leader_speed)
