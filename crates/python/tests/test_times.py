"""Kinematics and inverse dynamics at a list of times (any ascending
times, not a grid): positions against the slider-crank's closed form, and
the rows of a listed time against the uniform grid's row at that time."""

import math

import numpy as np
import pytest

import mechanisms as m
import ranotor as rt

PERIOD = 2 * math.pi / m.OMEGA


def irregular_times(n=17, seed=7):
    """Times over a revolution, unevenly spaced (gaps from 1e-5 s to a tenth of a turn)."""
    rng = np.random.default_rng(seed)
    gaps = rng.uniform(0.0, 1.0, n) ** 3 * PERIOD / 5 + 1e-5
    return np.cumsum(gaps)


def test_kinematics_at_irregular_times_follows_the_closed_form():
    t = irregular_times()
    table = m.slider_crank().outputs(body_poses=["slider"]).kinematics(times=t)
    assert table.columns[0] == "time_s"
    assert np.array_equal(table["time_s"], t)
    x = np.array([m.slider_x(m.OMEGA * ti) for ti in t])
    assert np.max(np.abs(table["slider.position_world_x_m"] - x)) < 1e-9 * (m.R + m.L)


def test_a_list_of_times_gives_the_grids_rows_at_those_times():
    # Every fifth time of a 360-step grid and a few others of it, out of step
    # with any uniform spacing: each row is the grid's row at that time.
    steps = 360
    model = m.slider_crank().outputs(body_poses=["slider"], reactions=["crank_pin"], driver_efforts=["motor"],
                                     energies=True)
    grid = model.inverse_dynamics(PERIOD, steps)
    picks = np.array(sorted(set(range(0, steps + 1, 5)) | {1, 2, 3, 7, 181, 359}))
    times = PERIOD * picks / steps
    listed = model.inverse_dynamics(times=list(times))
    assert listed.columns == grid.columns
    assert listed.values.shape == (len(picks), len(grid.columns))
    expected = grid.values[picks]
    # Both assemble to the library's tolerance (1e-10 of the size) from
    # other warm starts: each column within 1e-7 of the largest value of its
    # unit (a column that is 0 has the noise of its kind).
    units = [c.rsplit("_", 1)[-1] if not c.endswith("_rad_s") else "rad_s" for c in grid.columns]
    peak = {u: max(np.max(np.abs(grid.values[:, k])) for k, v in enumerate(units) if v == u) for u in units}
    # A unit that is 0 throughout (the slider's rotation) against 1 (rad).
    scale = np.array([peak[u] if peak[u] > 0 else 1.0 for u in units])
    assert np.max(np.abs(listed.values - expected) / scale) < 1e-7
    assert listed.facts["newton_iterations"] > 0


def test_one_time_is_one_row():
    table = m.slider_crank().outputs(body_poses=["slider"]).inverse_dynamics(times=[0.25 * PERIOD])
    assert len(table) == 1
    assert table["slider.position_world_x_m"][0] == pytest.approx(m.slider_x(math.pi / 2), abs=1e-10)


@pytest.mark.parametrize("times,match", [
    ([0.0, 0.02, 0.01], r"times\[2\]: must be after times\[1\]"),
    ([0.0, 0.01, 0.01], r"times\[2\]: must be after"),
    ([0.0, float("nan")], r"times\[1\]: must be finite"),
    ([], "at least one time"),
])
def test_bad_times_are_parameter_errors_naming_the_time(times, match):
    with pytest.raises(rt.ParameterError, match=match):
        m.slider_crank().inverse_dynamics(times=times)


def test_times_and_a_grid_together_are_refused():
    with pytest.raises(TypeError, match="either times or end and steps"):
        m.slider_crank().kinematics(0.1, 10, times=[0.0, 0.1])
    with pytest.raises(TypeError, match="times must be a sequence"):
        m.slider_crank().kinematics(times="0.1")


def test_kinematics_of_a_free_mechanism_at_times_is_refused():
    with pytest.raises(rt.ParameterError, match="1 degree\\(s\\) of freedom"):
        m.slider_crank(driven=False).kinematics(times=[0.0, 0.01])
