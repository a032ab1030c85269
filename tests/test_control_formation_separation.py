"""auvlib.control.formation.separation: the table's columns, seeds, and chunk independence."""

import pytest

from auvlib.control.formation.separation import SeparationSpec, run_chunk, run_separation


def test_rows_depend_on_the_seed_alone_and_modes_share_starts():
    spec = SeparationSpec(scenarios=("failure",), modes=("cbf", "off"), runs=3, seed=5, chunk=2)
    res = run_separation(spec)
    assert [(r["mode"], r["seed"]) for r in res.rows] == [
        ("cbf", 5), ("cbf", 6), ("cbf", 7), ("off", 5), ("off", 6), ("off", 7),
    ]  # fmt: skip
    one = run_chunk(spec, "failure", "cbf", [6])[0]
    two = res.rows[1]
    for key in ("min_separation_m", "violations", "time_to_form_s", "steps"):
        assert one[key] == two[key]
    for r in res.rows:
        assert r["closer"] == (r["violations"] > 0)
        assert r["stop_reason"] == "completed"
        if r["mode"] == "cbf":
            assert not r["closer"]
        else:
            assert r["cbf_active_samples"] == 0 and not r["start_outside_C"]
    (s_cbf, s_off) = res.summary()
    assert s_cbf["runs"] == s_off["runs"] == 3 and s_cbf["closer"] == 0
    assert 0.0 <= s_off["formed_within"] <= 1.0 and res.workers == 1
    assert s_cbf["outside_C_starts"] == sum(r["start_outside_C"] for r in res.rows[:3])


def test_start_outside_the_safe_set_is_flagged():
    # seed 24 of the failure scenario starts with a pair closing inside the barrier's reach
    spec = SeparationSpec(scenarios=("failure",), runs=1, seed=24)
    (row,) = run_chunk(spec, "failure", "cbf", [24])
    assert row["start_outside_C"] is True


@pytest.mark.parametrize(
    "kw, word",
    [
        ({"scenarios": ("nowhere",)}, "scenarios"),
        ({"modes": ("magic",)}, "modes"),
        ({"runs": 0}, "runs"),
        ({"radius_hulls": 0.5}, "radius_hulls"),
        ({"form_within": -1.0}, "form_within"),
    ],
)
def test_bad_specs_name_the_parameter(kw, word):
    with pytest.raises(ValueError, match=word):
        SeparationSpec(**kw)


def test_run_separation_checks_its_arguments():
    with pytest.raises(TypeError, match="spec"):
        run_separation({"runs": 1})
    with pytest.raises(ValueError, match="workers"):
        run_separation(SeparationSpec(runs=1), "in-process", workers=2)
