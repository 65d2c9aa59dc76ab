"""The expander's studies from Python equal the `expander` command's files
to the last printed digit: sensitivities (the three tables and the figures'
table), tribology load cycles, free running and optimisation with
counterweights. The CSVs print shortest round-trip numbers, so each field
reads back to the float the command computed; an empty field is NaN."""

import csv
import json
import math
import os
import subprocess

import numpy as np
import pytest

import ranotor as rt

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


@pytest.fixture(scope="module")
def expander_command():
    """The release `expander` binary of this workspace (built if absent)."""
    path = os.path.join(REPO, "target", "release", "expander")
    if not os.path.exists(path):
        subprocess.run(["cargo", "build", "--release", "--bin", "expander"], cwd=REPO, check=True)
    return path


def run(command, *args):
    subprocess.run([command, *args], check=True, capture_output=True)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    values = np.array([[float(x) if x != "" else np.nan for x in r] for r in rows[1:]], dtype=np.float64)
    return rows[0], values


def assert_table_is_the_file(table, path):
    header, values = read_csv(path)
    assert table.columns == header, path
    assert table.values.shape == values.shape, path
    assert np.array_equal(table.values, values, equal_nan=True), path


def test_sensitivities_equal_the_command(tmp_path, expander_command):
    wrt = ["geometry.rod_length_m", "bodies.piston.mass_kg", "operation.speed_rpm"]
    out = tmp_path / "sens"
    run(expander_command, "sensitivity", "--rpm", "2000", "--fill", "45", "--steps", "24", "--wrt", ",".join(wrt),
        "--out", str(out))
    study = rt.expander.sensitivity(2000, 45, steps=24, wrt=wrt, progress=False)
    assert sorted(study.tables) == ["sensitivity_joints", "sensitivity_machine", "sensitivity_pistons"]
    for name, table in study.tables.items():
        assert_table_is_the_file(table, out / (name + ".csv"))
    with open(out / "sensitivity_figures.json") as f:
        assert study.summary == json.load(f)
    # The figures' table names every parameter, in order, for every figure.
    assert [p["path"] for p in study.summary["parameters"]] == wrt
    assert all(len(f["sensitivities"]) == 3 for f in study.summary["figures"])


def test_sensitivity_errors_name_the_path():
    with pytest.raises(rt.ParameterError, match="sped_rpm"):
        rt.expander.sensitivity(2000, 45, steps=8, wrt=["operation.sped_rpm"], progress=False)
    with pytest.raises(rt.ParameterError, match="unknown figure of merit"):
        rt.expander.sensitivity(2000, 45, steps=8, wrt=["geometry.rod_length_m"], tornado="nope", progress=False)


def test_tribology_equals_the_command(tmp_path, expander_command):
    out = tmp_path / "trib"
    run(expander_command, "tribology", "--rpm", "3000", "--fill", "30", "--steps", "36", "--out", str(out))
    study = rt.expander.tribology(3000, 30, steps=36, progress=False)
    files = sorted(p.name[:-4] for p in out.glob("*.csv"))
    assert sorted(study.tables) == files and files
    for name, table in study.tables.items():
        assert_table_is_the_file(table, out / (name + ".csv"))
    with open(out / "summary.json") as f:
        assert study.summary == json.load(f)


def test_free_running_equals_the_command(tmp_path, expander_command):
    out = tmp_path / "free"
    run(expander_command, "free", "--fill", "30", "--revolutions", "2", "--out", str(out))
    table = rt.expander.free(30, revolutions=2, progress=False)
    assert table.name == "free_fill30"
    assert_table_is_the_file(table, out / "free_fill30.csv")
    with open(out / "free_fill30.json") as f:
        assert table.facts == json.load(f)
    assert len(table.facts["revolutions"]) == 2


def test_optimisation_with_a_counterweight_equals_the_command(tmp_path, expander_command):
    out = tmp_path / "opt"
    run(expander_command, "optimize", "--rpm", "6000", "--no-steam", "--steps", "24", "--counterweights", "1",
        "--minimize", "shaft_bearing_moment_peak_nm", "--vary", "bodies.counterweights[0].mass_kg=0:2",
        "--vary", "bodies.counterweights[0].angle_deg=-90:90", "--max-iterations", "4", "--out", str(out))
    opt = rt.expander.optimize("shaft_bearing_moment_peak_nm",
                               {"bodies.counterweights[0].mass_kg": (0, 2), "bodies.counterweights[0].angle_deg": (-90, 90)},
                               rpm=6000, no_steam=True, steps=24, counterweights=1, max_iterations=4, progress=False)
    with open(out / "optimum.toml") as f:
        assert opt.params == f.read()
    assert_table_is_the_file(opt.history, out / "optimize_history.csv")
    with open(out / "optimize.json") as f:
        report = json.load(f)
    for key in ("program", "run_time_s"):
        report.pop(key)
    assert opt.report == report
    # The optimum is below the start (a counterweight balances the plate's moment).
    assert opt.report["objective"]["optimum"] < opt.report["objective"]["start"]
    assert set(opt.x) == {"bodies.counterweights[0].mass_kg", "bodies.counterweights[0].angle_deg"}


def test_optimisation_errors():
    with pytest.raises(rt.ParameterError, match="unknown figure of merit `nope`"):
        rt.expander.optimize("nope", {"bodies.counterweights[0].mass_kg": (0, 2)}, rpm=6000, no_steam=True, steps=8,
                             counterweights=1, progress=False)
    with pytest.raises(rt.ParameterError, match="reversed or empty"):
        rt.expander.optimize("shaft_bearing_moment_peak_nm", {"bodies.counterweights[0].mass_kg": (2, 0)}, rpm=6000,
                             no_steam=True, steps=8, counterweights=1, progress=False)
