"""python -m auvlib simulate formation: JSON keys, failures, shapes and bad arguments."""

import json
import subprocess
import sys

import pytest

KEYS = {"diverged", "min_separation_m", "vehicles", "time_to_form_s", "safety_radius_m"}
VEHICLE_KEYS = {
    "id",
    "role",
    "formation_error_final_m",
    "formation_error_max_after_formed_m",
    "time_to_form_s",
    "surge_max_mps",
    "yaw_rate_min_radps",
    "yaw_rate_max_radps",
    "yaw_rate_total_variation_rad",
}


def run_cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "auvlib", "simulate", "formation", *args],
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_issue_example_forms_and_reports_every_vehicle():
    out = run_cli(
        "--shape", "triangle", "--followers", "2", "--spacing", "20", "--path", "circle",
        "--radius", "50", "--law", "backstepping", "--t-final", "900", "--json",
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    obj = json.loads(out.stdout)
    assert KEYS <= set(obj) and obj["diverged"] is False
    assert obj["min_separation_m"] >= obj["safety_radius_m"] == 1.2 * 4.215
    assert obj["safety"] == "cbf" and obj["separation_violations"] == 0
    assert [v["id"] for v in obj["vehicles"]] == [0, 1, 2]
    for v in obj["vehicles"]:
        assert VEHICLE_KEYS <= set(v)
    roles = [v["role"] for v in obj["vehicles"]]
    assert roles == ["leader", "follower", "follower"]
    for v in obj["vehicles"][1:]:
        assert 0 < v["time_to_form_s"] <= 600
        assert v["formation_error_final_m"] < 0.05
        assert v["yaw_rate_min_radps"] <= v["yaw_rate_max_radps"]
    assert obj["vehicles"][0]["time_to_form_s"] is None
    assert obj["rudder"]["applied"] <= 0.4


def test_failure_reattaches_and_is_reported():
    out = run_cli(
        "--shape", "wedge", "--followers", "4", "--path", "line", "--t-final", "700",
        "--fail", "1@300", "--safety", "heuristic", "--json",
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    obj = json.loads(out.stdout)
    roles = [v["role"] for v in obj["vehicles"]]
    assert roles == ["leader", "failed", "follower", "follower", "follower"]
    assert obj["vehicles"][3]["time_to_form_s"] > 300  # re-formed after its leader failed
    assert obj["vehicles"][2]["time_to_form_s"] < 300  # the other arm held on
    assert obj["formed"] is True and obj["min_separation_m"] >= 5.0


def test_form_tolerance_and_fuzzy_law():
    out = run_cli("--law", "fuzzy", "--t-final", "600", "--form-tolerance", "5", "--json")
    assert out.returncode == 0, out.stderr
    obj = json.loads(out.stdout)
    assert obj["form_tolerance_m"] == 5.0 and obj["law"] == "fuzzy"
    assert all(v["time_to_form_s"] is not None for v in obj["vehicles"][1:])


def test_text_output_lists_the_keys():
    out = run_cli("--shape", "column", "--followers", "1", "--t-final", "100")
    assert out.returncode == 0, out.stderr
    assert "min_separation_m" in out.stdout and "vehicles" in out.stdout


@pytest.mark.parametrize(
    "args, words",
    [
        (["--shape", "hexagon"], "invalid choice"),
        (["--followers", "0"], "--followers"),
        (["--spacing", "-3"], "--spacing"),
        (["--fail", "1"], "VEHICLE@TIME"),
        (["--fail", "9@10"], "--fail"),
        (["--spacing", "5"], "spacing too small"),
        (["--form-tolerance", "0"], "--form-tolerance"),
        (["--safety", "magic"], "--safety"),
        (["--safety-radius", "0.5"], "--safety-radius"),
        (["--safety-radius", "nan"], "--safety-radius"),
        (["--safety-radius", "4", "--spacing", "12"], "--spacing"),
        (["--safety", "cbf", "--no-avoidance"], "--no-avoidance"),
    ],
)
def test_bad_arguments_exit_2_with_one_line(args, words):
    out = run_cli(*args, "--t-final", "10")
    assert out.returncode == 2
    assert words in out.stderr and out.stderr.count("\n") == 1


# Main's behaviour before the safety filter existed (computed on main at 29289d7 with
# `simulate formation --shape diamond --followers 3 --radius 60 --seed 0 --t-final 300 --json`):
# its default was the avoid-robot heuristic, which --safety heuristic must reproduce exactly.
MAIN_DIAMOND_SEED0 = {
    "min_separation_m": 3.2919632486496866,
    "time_to_form_s": 266.0,
    "yaw_rate_total_variation_rad_1": 1.2039601476362778,
}
DIAMOND = ("--shape", "diamond", "--followers", "3", "--radius", "60", "--seed", "0")


def test_heuristic_reproduces_mains_default_exactly():
    out = run_cli(*DIAMOND, "--t-final", "300", "--safety", "heuristic", "--json")
    assert out.returncode == 0, out.stderr
    obj = json.loads(out.stdout)
    assert obj["min_separation_m"] == MAIN_DIAMOND_SEED0["min_separation_m"]
    assert obj["time_to_form_s"] == MAIN_DIAMOND_SEED0["time_to_form_s"]
    tv = obj["vehicles"][1]["yaw_rate_total_variation_rad"]
    assert tv == MAIN_DIAMOND_SEED0["yaw_rate_total_variation_rad_1"]
    # the heuristic lets this start pass closer than the safety radius: counted, not hidden
    assert obj["min_separation_m"] < obj["safety_radius_m"]
    assert obj["separation_violations"] > 0 and obj["cbf_active_samples"] == 0


def test_cbf_keeps_the_radius_where_the_heuristic_does_not():
    out = run_cli(*DIAMOND, "--t-final", "300", "--json")
    assert out.returncode == 0, out.stderr
    obj = json.loads(out.stdout)
    assert obj["safety"] == "cbf" and obj["safety_radius_hulls"] == 1.2
    assert obj["separation_violations"] == 0
    assert obj["min_separation_m"] >= obj["safety_radius_m"]
    assert obj["cbf_active_samples"] > 0 and obj["formed"] is True


def test_safety_off_equals_no_avoidance_and_radius_in_hull_lengths():
    a = run_cli(*DIAMOND, "--t-final", "200", "--safety", "off", "--json")
    b = run_cli(*DIAMOND, "--t-final", "200", "--no-avoidance", "--json")
    assert a.returncode == b.returncode == 0, a.stderr + b.stderr
    oa, ob = json.loads(a.stdout), json.loads(b.stdout)
    assert oa["min_separation_m"] == ob["min_separation_m"] and oa["safety"] == ob["safety"]
    c = run_cli(*DIAMOND, "--t-final", "200", "--safety", "off", "--safety-radius", "2", "--json")
    oc = json.loads(c.stdout)
    assert oc["safety_radius_m"] == 2 * 4.215 and oc["min_separation_m"] == oa["min_separation_m"]
    assert oc["separation_violations"] >= oa["separation_violations"]
