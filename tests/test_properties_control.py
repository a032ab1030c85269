"""Property tests (Hypothesis) of the laws' gains and builders, the formations, the X3D scene
and the navigation toolkit: the public entry points that ``tests/test_properties.py`` does not
reach. Whatever they are given (any float: NaN, +-inf, huge, tiny; a huge int; a wrong type),
they return finite values or raise ValueError / TypeError with a one-line message naming the
parameter (the helpers ``check`` and ``finite`` are shared with that module)."""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from test_properties import ANY, FEW, SETTINGS, check, finite

from auvlib import formation as F
from auvlib import paths as P
from auvlib import x3d as X
from auvlib.control import path_following as pf
from auvlib.models import ActuatorLimits
from auvlib.navigation import ekf, monte_carlo, tracks
from auvlib.navigation import measurements as nm
from auvlib.open_loop import open_loop
from auvlib.sim import simulate

#: A number token that is not finite, in an X3D attribute.
NONFINITE = re.compile(r"(?<![A-Za-z])(nan|inf)(?![A-Za-z])", re.IGNORECASE)
LAWS = ("corrected", "thesis", "baseline", "corrected-current", "los", "ilos", "alos")


@pytest.fixture(scope="module")
def short_run():
    """A 20-s open-loop turn, the input of the scene tests."""
    return simulate(open_loop(35.4, 0.1), [0, 0, 0, 1.0, 0, 0], 20.0, sample_dt=0.5)


@SETTINGS
@given(law=st.one_of(st.sampled_from(LAWS), ANY), u_d=ANY)
def test_default_gains(law, u_d):
    g = check(lambda: pf.default_gains(law, u_d=u_d), ("law", "u_d"))
    if g is not None:
        values = [v for v in dataclasses.asdict(g).values() if not isinstance(v, (bool, str))]
        assert finite(values)


@FEW
@given(
    law=st.sampled_from(LAWS),
    field=st.sampled_from(("u_d", "k_delta", "tau", "theta_a", "K_s0", "K_psi0", "gamma")),
    value=ANY,
)
def test_gain_fields(law, field, value):
    """Replacing one field of a law's default gains: a clear error or finite gains."""
    g = pf.default_gains(law)
    if field not in {f.name for f in dataclasses.fields(g)}:
        return
    new = check(lambda: dataclasses.replace(g, **{field: value}), (field,))
    if new is not None:
        assert finite([getattr(new, field)])


@FEW
@given(law=st.sampled_from(LAWS), rudder_max=ANY, radius=st.floats(1.0, 1e4))
def test_build_and_initial_state(law, rudder_max, radius):
    limits = check(lambda: ActuatorLimits(rudder_max=rudder_max), ("rudder_max",))
    if limits is None:
        return
    loop = check(
        lambda: pf.build(law, P.Circle(radius=radius), pf.default_gains(law), limits=limits),
        ("rudder", "limit", "radius"),
    )
    if loop is not None:
        assert finite(pf.initial_state(loop, (0.0, 0.0, 0.0, 0.5, 0.0, 0.0)))


@SETTINGS
@given(
    shape=st.one_of(st.sampled_from(F.SHAPES), ANY),
    n=ANY,
    spacing=ANY,
    topology=st.one_of(st.sampled_from(("chain", "star")), ANY),
)
def test_make_formation(shape, n, spacing, topology):
    form = check(
        lambda: F.make_formation(shape, n, spacing, topology=topology),
        ("shape", "n_followers", "spacing", "topology"),
    )
    if form is not None:
        assert 1 <= len(form.slots) <= F.MAX_FOLLOWERS
        assert finite([(s.d, s.theta_delta) for s in form.slots])


@SETTINGS
@given(half_angle=ANY)
def test_wedge_half_angle(half_angle):
    form = check(lambda: F.make_formation("wedge", 4, 10.0, half_angle=half_angle), ("half_angle",))
    if form is not None:
        assert finite([(s.d, s.theta_delta) for s in form.slots])


@SETTINGS
@given(d=ANY, theta=ANY)
def test_offset_vector(d, theta):
    out = check(lambda: F.offset_vector(d, theta), ("d", "theta_delta"))
    if out is not None:
        assert finite(out)


@FEW
@given(
    field=st.sampled_from(
        ("length", "depth", "floor_depth", "speedup", "max_keys", "max_turn", "leader")
    ),
    value=ANY,
)
def test_x3d_scene(short_run, field, value):
    text = check(lambda: X.to_string(short_run, **{field: value}), (field,))
    if text is not None:
        assert not NONFINITE.search(text)
        (trk,) = X.read_tracks(text)
        assert finite([trk.x, trk.y, trk.psi])


@FEW
@given(mesh=st.tuples(ANY, ANY))
def test_x3d_mesh_resolution(short_run, mesh):
    text = check(lambda: X.to_string(short_run, mesh_resolution=mesh), ("mesh_resolution",))
    if text is not None:
        assert not NONFINITE.search(text)


@SETTINGS
@given(
    kind=st.one_of(st.sampled_from(("straight", "lawnmower", "circle")), ANY),
    t_final=ANY,
    rate=ANY,
    speed=ANY,
)
def test_make_track(kind, t_final, rate, speed):
    names = ("kind", "t_final", "rate_Hz", "speed", "samples")
    trk = check(lambda: tracks.make_track(kind, t_final, rate_Hz=rate, speed=speed), names)
    if trk is not None:
        assert finite([trk.t, trk.x, trk.y, trk.z, trk.psi])


@SETTINGS
@given(
    field=st.sampled_from(
        ("gps_interval_s", "survey_depth", "seabed_depth", "leg_length", "line_spacing", "radius")
    ),
    value=ANY,
)
def test_make_track_geometry(field, value):
    trk = check(lambda: tracks.make_track("lawnmower", 120.0, **{field: value}), (field,))
    if trk is not None:
        assert finite([trk.x, trk.y, trk.z])


@SETTINGS
@given(kind=st.sampled_from(("imu", "dvl", "depth", "gps", "usbl")), name=ANY)
def test_sensor_suite_names(kind, name):
    check(lambda: nm.sensor_suite(**{kind: name}), (kind, "name", "catalogue", "catalog"))


@SETTINGS
@given(dof=ANY, runs=ANY, confidence=ANY)
def test_chi2_interval(dof, runs, confidence):
    out = check(lambda: monte_carlo.chi2_interval(dof, runs, confidence), ("dof", "runs", "conf"))
    if out is not None:
        lo, hi = out
        assert finite(out) and 0 <= lo < hi


@SETTINGS
@given(angle=st.lists(st.floats(-1e12, 1e12), max_size=5))
def test_wrap_angle(angle):
    """A vectorised primitive of the filter's inner loop (no validation, on purpose): finite
    angles in, angles in [-pi, pi] out, each a whole number of turns away from its input."""
    out = ekf.wrap_angle(angle)
    assert out.shape == (len(angle),)
    assert np.all((-math.pi <= out) & (out <= math.pi))
    turns = (np.asarray(angle) - out) / (2 * math.pi)
    assert np.allclose(turns, np.round(turns), atol=1e-9 * (1 + np.abs(turns)))


@FEW
@given(
    field=st.sampled_from(
        ("runs", "seed", "record_interval_s", "tau_c", "initial_heading_sigma", "gyro_bias")
    ),
    value=ANY,
)
def test_simulate_navigation(field, value):
    trk = tracks.make_track("straight", 60.0, rate_Hz=5.0)
    suite = nm.sensor_suite()
    kw = {"runs": 2, "record_interval_s": 10.0, field: value}
    res = check(lambda: monte_carlo.simulate_navigation(trk, suite, **kw), (field,))
    if res is not None:
        assert finite([res.true_xy, res.est_xy, res.distance])
