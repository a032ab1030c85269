"""python -m auvlib simulate path-following: JSON keys, laws, paths and bad arguments."""

import json
import subprocess
import sys

import pytest

KEYS = {
    "law",
    "diverged",
    "diverged_at_s",
    "diverged_signal",
    "reaching_time_s",
    "rudder_min_rad",
    "rudder_max_rad",
    "thrust_min_N",
    "thrust_max_N",
    "cross_track_steady_m",
    "surge_error_rms_mps",
    "rudder_total_variation_rad",
}


def run_cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "auvlib", "simulate", "path-following", *args],
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_issue_example_corrected_law_reaches_the_circle():
    out = run_cli(
        "--path", "circle", "--radius", "20", "--center", "0", "0", "--x0", "0", "--y0", "-30",
        "--psi0", "0", "--law", "corrected", "--t-final", "1000", "--rudder-limit", "0.4",
        "--json",
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    obj = json.loads(out.stdout)
    assert KEYS <= set(obj)
    assert obj["law"] == "corrected" and obj["diverged"] is False
    assert obj["diverged_at_s"] is None and obj["diverged_signal"] is None
    assert 0 < obj["reaching_time_s"] < 1000
    assert -0.4 <= obj["rudder_min_rad"] <= obj["rudder_max_rad"] <= 0.4
    assert obj["cross_track_steady_m"] < 0.05


def test_printed_law_reports_its_divergence():
    out = run_cli("--law", "thesis", "--t-final", "200", "--json")
    assert out.returncode == 0, out.stderr
    obj = json.loads(out.stdout)
    assert obj["law"] == "thesis" and obj["diverged"] is True
    assert obj["diverged_at_s"] < 200 and isinstance(obj["diverged_signal"], str)
    assert obj["reaching_time_s"] is None


@pytest.mark.parametrize(
    "args",
    [
        ["--path", "line", "--y0", "30", "--psi0", "1.5707963"],
        ["--path", "lemniscate"],
        ["--path", "waypoints"],
        ["--path", "waypoints", "--waypoints", "0,0;100,0;150,60"],
        ["--path", "circle", "--direction", "cw", "--radius", "50", "--y0", "-75"],
    ],
)
def test_defaults_reach_other_paths(args):
    out = run_cli(*args, "--json")
    assert out.returncode == 0, out.stderr
    obj = json.loads(out.stdout)
    assert obj["diverged"] is False and obj["reaching_time_s"] is not None


def test_reach_tolerance_and_baseline_law():
    loose = json.loads(run_cli("--reach-tolerance", "1.0", "--json").stdout)
    tight = json.loads(run_cli("--reach-tolerance", "0.01", "--json").stdout)
    assert loose["reaching_time_s"] < tight["reaching_time_s"]
    base = json.loads(run_cli("--law", "baseline", "--t-final", "300", "--json").stdout)
    assert base["law"] == "baseline" and KEYS <= set(base)


def test_text_output_is_readable():
    out = run_cli("--t-final", "300")
    assert out.returncode == 0, out.stderr
    assert "reaching_time_s" in out.stdout or "reaching" in out.stdout


@pytest.mark.parametrize(
    ("args", "name"),
    [
        (["--radius", "-3"], "--radius"),
        (["--radius", "nan"], "--radius"),
        (["--rudder-limit", "2"], "--rudder-limit"),
        (["--law", "pid"], "--law"),
        (["--path", "spiral"], "--path"),
        (["--t-final", "0"], "--t-final"),
        (["--u-d", "0"], "--u-d"),
        (["--path", "waypoints", "--waypoints", "0,0"], "--waypoints"),
        (["--waypoints", "0,0;10,0"], "--waypoints"),
        (["--path", "waypoints", "--waypoints", "a,b;c,d"], "--waypoints"),
        (["--closed"], "--closed"),
        (["--reach-tolerance", "0"], "--reach-tolerance"),
    ],
)
def test_bad_arguments_exit_2_with_one_line(args, name):
    out = run_cli(*args)
    assert out.returncode == 2, out.stdout
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and name in lines[0], out.stderr


# --- guidance, initial gains and fixes (issue 9) ---------------------------------------------


def test_issue_9_printed_law_with_3_30_and_3_40_fixed_converges_under_the_rudder_limit():
    # Issue 9 item 1: (3.30) and (3.40) fixed, zero initial gains, k_delta = 0.05 1/m,
    # tau = 50 s, rudder +-0.4 rad; circle R = 50 m, start 25 m outside heading 0.
    out = run_cli(
        "--law", "thesis", "--fixes", "3.30,3.40", "--k-delta", "0.05", "--tau", "50",
        "--y0", "-75", "--rudder-limit", "0.4", "--json",
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    obj = json.loads(out.stdout)
    assert obj["diverged"] is False and obj["stop_reason"]["reason"] == "completed"
    assert 0 < obj["reaching_time_s"] < 1000 and obj["cross_track_steady_m"] < 0.15
    assert -0.4 <= obj["rudder_min_rad"] <= obj["rudder_max_rad"] <= 0.4
    st = obj["settings"]
    assert st["guidance"] == {
        "approach_angle_deg": 28.647889757,
        "approach_angle_rad": 0.5,
        "k_delta_per_m": 0.05,
        "tau_s": 50.0,
    }
    assert st["initial_gains_per_s"] == {"K_psi": 0.0, "K_u": 0.0, "K_r": 0.0, "K_s": 0.0}
    assert st["fixes"] == ["3.30", "3.40"] and st["fixes_bits"] == 2 | 8 | 4
    assert "F5" in st["fixes_repair"]["3.30"] and "(3.40)" in st["fixes_repair"]["3.40"]


def test_same_run_without_the_fixes_diverges_and_says_what_it_used():
    out = run_cli(
        "--law", "thesis", "--fixes", "none", "--k-delta", "0.05", "--tau", "50",
        "--y0", "-75", "--t-final", "300", "--json",
    )  # fmt: skip
    obj = json.loads(out.stdout)
    assert obj["diverged"] is True and obj["settings"]["fixes"] == []


def test_baseline_takes_the_guidance_flags_and_initial_gains():
    out = run_cli(
        "--law", "baseline", "--k-delta", "0.05", "--tau", "5", "--approach-angle-deg", "30",
        "--initial-gains", "0.2", "0.1", "0.6", "0.3", "--t-final", "200", "--json",
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    st = json.loads(out.stdout)["settings"]
    assert st["guidance"]["approach_angle_deg"] == 30.0
    assert st["guidance"]["k_delta_per_m"] == 0.05 and st["guidance"]["tau_s"] == 5.0
    assert st["initial_gains_per_s"] == {"K_psi": 0.2, "K_u": 0.1, "K_r": 0.6, "K_s": 0.3}
    assert "fixes" not in st


def test_default_settings_are_reported():
    st = json.loads(run_cli("--t-final", "50", "--json").stdout)["settings"]
    assert st["law"] == "corrected" and st["guidance"]["k_delta_per_m"] == 0.1
    th = json.loads(run_cli("--law", "thesis", "--t-final", "5", "--json").stdout)["settings"]
    assert th["initial_gains_per_s"] == {"K_psi": 0.0, "K_u": 0.0, "K_r": 0.0, "K_s": 0.0}
    assert th["fixes"] == [] and th["guidance"]["tau_s"] == 1.0


@pytest.mark.parametrize(
    ("text", "names"),
    [
        ("3.30,3.40", ("3.30", "3.40")),
        ("all", ("F3", "F5_F6", "gain_law")),
        ("none", ()),
        ("F5, F6,F5", ("F5", "F6")),
        ("3.22", ("3.22",)),
    ],
)
def test_parse_fixes(text, names):
    from auvlib.cli.path_following import parse_fixes
    from auvlib.control import printed_law as pl

    assert parse_fixes(text) == names
    # the equation numbers are the errata fixes under another name
    assert pl.fix_bits(parse_fixes("3.30,3.40")) == pl.fix_bits(("F5_F6", "gain_law"))
    assert pl.fix_bits(parse_fixes("all")) == pl.fix_bits(("3.22", "3.30", "3.40")) == 15


@pytest.mark.parametrize(
    ("args", "name", "also"),
    [
        (["--law", "thesis", "--fixes", "3.31"], "--fixes", "3.30"),
        (["--law", "thesis", "--fixes", "3.30,"], "--fixes", "gain_law"),
        (["--fixes", "3.30"], "--fixes", "thesis"),
        (["--law", "baseline", "--fixes", "all"], "--fixes", "thesis"),
        (["--law", "los", "--k-delta", "0.1"], "--k-delta", "apply"),
        (["--law", "ilos", "--tau", "1"], "--tau", "apply"),
        (["--law", "alos", "--initial-gains", "1", "1", "1", "1"], "--initial-gains", "apply"),
        (["--law", "los", "--approach-angle-deg", "30"], "--approach-angle-deg", "apply"),
        (["--k-delta", "0"], "--k-delta", "(0, 100]"),
        (["--k-delta", "abc"], "--k-delta", "number"),
        (["--tau", "-1"], "--tau", "[0, 10000]"),
        (["--approach-angle-deg", "0"], "--approach-angle-deg", "(0, 90]"),
        (["--approach-angle-deg", "91"], "--approach-angle-deg", "(0, 90]"),
        (["--initial-gains", "0.1", "0.1", "0.1"], "--initial-gains", "4"),
        (["--initial-gains", "-1", "0", "0", "0"], "--initial-gains", "[0, 100]"),
        (["--law", "baseline", "--initial-gains", "0", "0.1", "0.1", "0.1"], "--initial-gains",
         "K_psi0"),
        (["--law", "corrected", "--initial-gains", "0.1", "0.1", "0", "0.1"], "--initial-gains",
         "K_r0"),
    ],
)  # fmt: skip
def test_bad_guidance_and_fix_arguments_exit_2_with_one_line(args, name, also):
    out = run_cli(*args, "--t-final", "5")
    assert out.returncode == 2, out.stdout
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and name in lines[0] and also in lines[0], out.stderr
