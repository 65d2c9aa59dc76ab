"""The library's sensitivity analysis from Python, for a model built in
Python and for a model file, against central differences of whole
inverse-dynamics runs of the models at p +- h."""

import math
import os

import numpy as np
import pytest

import mechanisms as m
import ranotor as rt

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
PERIOD = 2 * math.pi / m.OMEGA
TIMES = np.array([0.0, 0.1, 0.23, 0.5, 0.61, 0.9]) * PERIOD
OUTPUTS = dict(body_poses=["slider", "rod"], body_velocities=["rod"], reactions=["crank_pin", "pivot"],
               driver_efforts=["motor"], energies=True)


def slug(path):
    return path.replace(".", "_").replace("[", "_").replace("]", "_").rstrip("_")


UNITS = ("_rad_s", "_mps", "_nm", "_n", "_m", "_rad", "_j")


def unit_of(column):
    return next(u for u in UNITS if column.endswith(u))


def check_against_differences(values, derivatives, name, at):
    """Each derivative column of parameter `name` against the central
    difference (f(p + h) - f(p - h)) / 2h of the runs `at(p +- h)`, h = 1e-4
    of p: truncation h^2 f''' ~ 1e-8 and assembly noise (1e-10 of the size
    over h) ~ 1e-6 of the scale of the quantities of the column's unit per
    unit of p (a column that is 0, a torque about a pin's axis, has the
    noise of its kind)."""
    plus, minus, h = at(+1), at(-1), at(0)
    p = max(abs(at(None)), 1e-3)
    kind = {}
    for c in values.columns[1:]:
        kind[unit_of(c)] = max(kind.get(unit_of(c), 0.0), np.max(np.abs(values[c])) / p)
    checked = 0
    for c in derivatives.columns[1:]:
        if not c.endswith("_d_" + slug(name)):
            continue
        base = c[2:-len("_d_" + slug(name))]
        fd = (plus[base] - minus[base]) / (2 * h)
        exact = derivatives[c]
        scale = max(np.max(np.abs(fd)), kind[unit_of(base)], 1e-12)
        assert np.max(np.abs(exact - fd)) <= 2e-5 * scale, (c, exact, fd)
        checked += 1
    return checked


def slider_crank_with(rod_length=m.L, rod_mass=m.M_ROD, gravity_y=-9.81):
    """The slider-crank with its rod length, rod mass and gravity as arguments."""
    R, L = m.R, rod_length
    b = rt.ModelBuilder("slider-crank")
    b.gravity([0.0, gravity_y, 0.0])
    crank = b.add_body("crank", m.M_CRANK, [m.J_CRANK] * 3, position=[R / 2, 0, 0])
    rod = b.add_body("rod", rod_mass, [m.J_ROD] * 3, position=[R + L / 2, 0, 0])
    slider = b.add_body("slider", m.M_SLIDER, [1e-4] * 3, position=[R + L, 0, 0])
    g = b.ground
    plane = b.add_marker("plane", g)
    crank_plane = b.planar("crank_in_plane", b.add_marker("crank_plane", crank), plane)
    b.planar("rod_in_plane", b.add_marker("rod_plane", rod), plane)
    b.planar("slider_in_plane", b.add_marker("slider_plane", slider), plane)
    b.in_line("pivot", b.add_marker("crank_o", crank, [-R / 2, 0, 0]), b.add_marker("o", g))
    b.in_line("crank_pin", b.add_marker("rod_a", rod, [-L / 2, 0, 0]), b.add_marker("crank_a", crank, [R / 2, 0, 0]))
    b.in_line("wrist_pin", b.add_marker("slider_b", slider), b.add_marker("rod_b", rod, [L / 2, 0, 0]))
    rail = b.add_axis_marker("rail", g, [0, 0, 0], [0, 1, 0])
    slider_rail = b.add_axis_marker("slider_rail", slider, [0, 0, 0], [0, 1, 0])
    b.in_plane("slide", slider_rail, rail)
    b.perpendicular("no_turn", slider_rail, b.add_axis_marker("rail_x", g, [0, 0, 0], [1, 0, 0]))
    b.add_driver("motor", crank_plane, "rotation", rt.constant_velocity(m.OMEGA))
    return b.build().outputs(**OUTPUTS)


def test_path_parameters_of_a_built_model_match_central_differences():
    model = slider_crank_with()
    paths = ["bodies.rod.mass", "markers.crank_a.position[0]", "gravity[1]"]
    values, derivatives = model.sensitivities(paths, TIMES)
    assert values.columns[0] == derivatives.columns[0] == "time_s"
    assert np.array_equal(derivatives["time_s"], TIMES)
    assert derivatives.facts["parameters"] == paths
    base = model.inverse_dynamics(times=TIMES)
    assert np.array_equal(values.values, base.values)
    checked = 0
    for path in paths:
        p = rt.model._path_value(model.to_dict(), path)

        def at(sign, path=path, p=p):
            if sign is None:
                return p
            h = 1e-4 * abs(p)
            if sign == 0:
                return h
            data = rt.model._with_path(model.to_dict(), path, p + sign * h)
            return rt.model.Model(data).inverse_dynamics(times=TIMES)

        checked += check_against_differences(base, derivatives, path, at)
    # Per parameter: 2 bodies x 3 positions, 3 velocities, 2 joints x 6, 1 effort, 1 energy.
    assert checked == 3 * (6 + 3 + 12 + 1 + 1)


def test_a_parameter_built_by_a_function_matches_central_differences():
    # The rod length moves a body's position and two markers at once.
    model = slider_crank_with()
    values, derivatives = model.sensitivities([("rod_length", lambda L: slider_crank_with(rod_length=L), m.L)],
                                              TIMES)
    # d(slider x)/dL = L / sqrt(L^2 - R^2 sin^2 theta) (closed form).
    theta = m.OMEGA * TIMES
    dx = m.L / np.sqrt(m.L ** 2 - (m.R * np.sin(theta)) ** 2)
    assert np.max(np.abs(derivatives["d_slider.position_world_x_m_d_rod_length"] - dx)) < 1e-9

    def at(sign):
        if sign is None:
            return m.L
        h = 1e-4 * m.L
        if sign == 0:
            return h
        return slider_crank_with(rod_length=m.L + sign * h).inverse_dynamics(times=TIMES)

    assert check_against_differences(values, derivatives, "rod_length", at) == 6 + 3 + 12 + 1 + 1


def test_a_model_file_parameter_matches_central_differences():
    model = rt.load(os.path.join(REPO, "examples", "models", "slider_crank.toml")).outputs(
        reactions=["crank_pin"], driver_efforts=["motor"])
    path = "bodies.slider.mass"
    values, derivatives = model.sensitivities([path], TIMES)
    p = rt.model._path_value(model.to_dict(), path)

    def at(sign):
        if sign is None:
            return p
        h = 1e-4 * p
        if sign == 0:
            return h
        return rt.model.Model(rt.model._with_path(model.to_dict(), path, p + sign * h)).inverse_dynamics(times=TIMES)

    assert check_against_differences(values, derivatives, path, at) == 6 + 1


def test_bad_parameters_name_the_path():
    model = slider_crank_with()
    with pytest.raises(rt.ParameterError, match="no element named `bar`; names are: crank, rod, slider"):
        model.sensitivities(["bodies.bar.mass"], TIMES)
    with pytest.raises(rt.ParameterError, match="no field `weight`"):
        model.sensitivities(["bodies.rod.weight"], TIMES)
    with pytest.raises(rt.ParameterError, match="is not a number"):
        model.sensitivities(["bodies.rod.name"], TIMES)
    with pytest.raises(TypeError, match="a path or a \\(name, build, value\\) tuple"):
        model.sensitivities([3], TIMES)
    with pytest.raises(rt.ParameterError, match="world components only"):
        slider_crank_with().outputs(reactions=[("crank_pin", "body_i")]).sensitivities(["bodies.rod.mass"], TIMES)
