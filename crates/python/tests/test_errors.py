"""Bad input raises the package's exception classes with the library's
messages; random arguments never crash the interpreter."""

import math
import random

import numpy as np
import pytest

import mechanisms as m
import ranotor as rt


def test_the_hierarchy():
    for cls in (rt.ModelError, rt.ParameterError, rt.AssemblyError, rt.RedundancyError, rt.IntegrationError,
                rt.SolverError):
        assert issubclass(cls, rt.RanotorError)
    assert issubclass(rt.ParameterError, rt.ModelError)
    assert issubclass(rt.RanotorError, Exception)


def test_wrong_types_are_type_errors():
    b = rt.ModelBuilder("bad")
    with pytest.raises(TypeError, match="mass must be a real number"):
        b.add_body("a", "heavy")
    body = b.add_body("a", 1.0, [1, 1, 1])
    with pytest.raises(TypeError, match="must be a MarkerId"):
        b.revolute("j", body, body)


def test_nan_is_a_parameter_error_naming_the_body():
    b = rt.ModelBuilder("bad")
    with pytest.raises(rt.ParameterError, match="body 'a': mass must be finite"):
        b.add_body("a", float("nan"), [1, 1, 1])


def test_a_duplicate_name_is_a_model_error():
    b = rt.ModelBuilder("bad")
    b.add_body("a", 1.0, [1, 1, 1])
    with pytest.raises(rt.ModelError, match="duplicate body name 'a'"):
        b.add_body("a", 1.0, [1, 1, 1])


def test_a_handle_of_another_model_is_refused():
    b1, b2 = rt.ModelBuilder("one"), rt.ModelBuilder("two")
    a = b1.add_body("a", 1.0, [1, 1, 1])
    with pytest.raises(rt.ModelError, match="belongs to another model than 'two'"):
        b2.add_marker("m", a)


def test_a_negative_inertia_is_the_librarys_parameter_error():
    b = rt.ModelBuilder("bad")
    a = b.add_body("a", 1.0, [-1, 1, 1])
    b.fixed("hold", b.add_marker("ma", a), b.add_marker("mg", b.ground))
    with pytest.raises(rt.ParameterError, match="bodies\\[0\\]"):
        b.build()


def test_an_unknown_output_names_the_joints():
    # A field naming no element is the model file's Invalid error: a
    # ParameterError (a ModelError too), whatever the message's words.
    with pytest.raises(rt.ModelError, match="no joint named \"nope\"") as e:
        m.slider_crank().outputs(reactions=["nope"]).inverse_dynamics(0.01, 2)
    assert type(e.value) is rt.ParameterError


def test_a_loop_that_cannot_close_is_an_assembly_error():
    # A four-bar whose coupler (0.1 m) cannot span its 1 m gap.
    b = rt.ModelBuilder("four-bar")
    g = b.ground
    crank = b.add_body("crank", 1.0, [1e-3] * 3, position=[0, 0.05, 0])
    rocker = b.add_body("rocker", 1.0, [1e-3] * 3, position=[1.0, 0.05, 0])
    coupler = b.add_body("coupler", 1.0, [1e-3] * 3, position=[0.5, 0.1, 0])
    plane = b.add_marker("plane", g)
    for body in (crank, rocker, coupler):
        b.planar(body.name + "_plane", b.add_marker(body.name + "_p", body), plane)
    b.in_line("a", b.add_marker("crank_a", crank, [0, -0.05, 0]), b.add_marker("ga", g, [0, 0, 0]))
    b.in_line("d", b.add_marker("rocker_d", rocker, [0, -0.05, 0]), b.add_marker("gd", g, [1.0, 0, 0]))
    b.in_line("b", b.add_marker("coupler_b", coupler, [-0.05, 0, 0]), b.add_marker("crank_b", crank, [0, 0.05, 0]))
    b.in_line("c", b.add_marker("coupler_c", coupler, [0.05, 0, 0]), b.add_marker("rocker_c", rocker, [0, 0.05, 0]))
    with pytest.raises(rt.AssemblyError, match="did not converge|singular"):
        b.build().assemble()


def test_redundant_revolutes_are_a_redundancy_error_unless_dropped():
    # Two coaxial revolutes on one body: five equations repeat.
    b = rt.ModelBuilder("double-hinge")
    door = b.add_body("door", 1.0, [1e-2] * 3, position=[0.5, 0, 0])
    b.revolute("top", b.add_marker("dt", door, [-0.5, 0, 0.5]), b.add_marker("gt", b.ground, [0, 0, 0.5]))
    b.revolute("bottom", b.add_marker("db", door, [-0.5, 0, -0.5]), b.add_marker("gb", b.ground, [0, 0, -0.5]))
    model = b.build()
    with pytest.raises(rt.RedundancyError, match="redundant constraints"):
        model.assemble()
    assert len(model.assemble(redundancy="drop_dependent_rows")) == 1


def test_too_many_steps_is_an_integration_error():
    # A fixed step beyond the limit is refused before the run, naming the field;
    # an adaptive run stops once its steps project beyond it.
    with pytest.raises(rt.ParameterError, match="max_steps"):
        m.pendulum().forward_dynamics(1.0, 2, integrator=rt.rk4(1e-3), max_steps=10)
    with pytest.raises(rt.IntegrationError, match="max_steps"):
        m.pendulum().forward_dynamics(10.0, 2, integrator=rt.dormand_prince(rtol=1e-12), max_steps=20)


def test_expander_unknown_path_suggests_the_nearest():
    with pytest.raises(rt.ParameterError, match="did you mean `operation.speed_rpm`"):
        rt.expander.run(2000, set={"operation.sped_rpm": 1.0}, steps=8)


def test_expander_value_out_of_range():
    with pytest.raises(rt.ParameterError, match="geometry.rod_length_m"):
        rt.expander.run(2000, set={"geometry.rod_length_m": -1.0}, steps=8)


def test_model_file_text_errors_name_line_and_field():
    with pytest.raises(rt.ModelError, match="line 1"):
        rt.parse("name = ", "toml")
    with pytest.raises(rt.ModelError):
        rt.parse('{"name": "x", "bodies": [{"name": "a"}]}', "json")


WEIRD = [None, True, 0, -1, 2 ** 70, 1.5, float("nan"), float("inf"), -0.0, "", "x", "ground", b"bytes", [], [1],
         [1, 2, 3], [float("nan")] * 3, (1, 2, 3, 4), {}, {"a": 1}, object(), np.array([1.0, 2.0, 3.0]),
         np.float64(2.0), lambda: 0, 1j]


def test_random_arguments_raise_and_never_crash():
    rng = random.Random(20261225)
    expected = (TypeError, ValueError, KeyError, rt.RanotorError, OverflowError)
    calls = 0
    for _ in range(400):
        b = rt.ModelBuilder("fuzz")
        body = b.add_body("a", 1.0, [1, 1, 1])
        mk = b.add_marker("ma", body)
        mg = b.add_marker("mg", b.ground)
        targets = [
            (b.add_body, 3), (b.add_marker, 3), (b.revolute, 3), (b.gear, 6), (b.coupler, 2),
            (b.add_driver, 4), (b.spring_damper, 5), (b.constant_load, 3), (b.gravity, 1),
        ]
        f, n = rng.choice(targets)
        args = [rng.choice(WEIRD + [body, mk, mg]) for _ in range(n)]
        try:
            f(*args)
            b.build()
        except expected:
            pass
        calls += 1
    for _ in range(40):
        args = [rng.choice(WEIRD) for _ in range(3)]
        try:
            rt.expander.run(args[0], args[1], set={"operation.speed_rpm": 2000.0} if rng.random() < 0.5 else args[2],
                            steps=8, progress=False)
        except expected:
            pass
        try:
            rt.parse(rng.choice(["", "name='x'\n[[bodies]]\n", "{}", "[", "name = 1"]), rng.choice(["toml", "json", "x"]))
        except expected:
            pass
    assert calls == 400


def test_random_arguments_to_the_listed_times_and_studies_never_crash():
    rng = random.Random(20261226)
    expected = (TypeError, ValueError, KeyError, rt.RanotorError, OverflowError)
    model = m.slider_crank().outputs(body_poses=["slider"])
    paths = ["bodies.rod.mass", "gravity", "bodies", "", "a.b[3]", "markers.o.position[7]"]
    for _ in range(60):
        calls = [
            lambda: model.inverse_dynamics(times=rng.choice(WEIRD)),
            lambda: model.kinematics(rng.choice(WEIRD + [None]), rng.choice(WEIRD + [None]), times=rng.choice(WEIRD)),
            lambda: model.sensitivities([rng.choice(WEIRD + paths)], rng.choice(WEIRD)),
            lambda: model.sensitivities([("p", rng.choice(WEIRD), rng.choice(WEIRD))], [0.0, 0.01]),
            lambda: rt.expander.sensitivity(rng.choice(WEIRD), 45, steps=8, wrt=rng.choice(WEIRD + paths),
                                            progress=False),
            lambda: rt.expander.free(rng.choice(WEIRD), revolutions=rng.choice(WEIRD), progress=False),
            lambda: rt.expander.optimize(rng.choice(WEIRD + ["steam_work_j"]), rng.choice(WEIRD + [{"x": (0, 1)}]),
                                         steps=8, max_iterations=1, progress=False),
        ]
        try:
            rng.choice(calls)()
        except expected:
            pass


# One test per class, each raised by the library's error variant (the
# class is chosen from the variant, never from the message's words).

def test_text_that_is_not_a_model_file_is_exactly_a_model_error():
    with pytest.raises(rt.ModelError) as e:
        rt.parse("name = \"x\"\nbodies = 3\n", "toml")
    assert type(e.value) is rt.ModelError


def test_a_value_the_file_cannot_have_is_exactly_a_parameter_error():
    # The library's message begins "no ..." for a missing name and names a
    # value otherwise: both are the one variant, one class.
    for outputs in (dict(body_poses=["nobody"]), dict(driver_efforts=["no_such_driver"])):
        with pytest.raises(rt.ParameterError) as e:
            m.slider_crank().outputs(**outputs).inverse_dynamics(0.01, 2)
        assert type(e.value) is rt.ParameterError
        assert "no " in str(e.value)


def test_a_loop_that_cannot_close_is_exactly_an_assembly_error():
    b = rt.ModelBuilder("pinned-rod")
    rod = b.add_body("rod", 1.0, [1e-2] * 3, position=[0.5, 0, 0])
    # Both ends pinned to ground 3 m apart: a 1 m rod cannot reach.
    b.ball("a", b.add_marker("ra", rod, [-0.5, 0, 0]), b.add_marker("ga", b.ground, [0, 0, 0]))
    b.ball("b", b.add_marker("rb", rod, [0.5, 0, 0]), b.add_marker("gb", b.ground, [3.0, 0, 0]))
    with pytest.raises(rt.AssemblyError) as e:
        b.build().outputs(reactions=["a"]).assemble()
    assert type(e.value) is rt.AssemblyError


def test_dependent_equations_are_exactly_a_redundancy_error():
    b = rt.ModelBuilder("double-hinge")
    door = b.add_body("door", 1.0, [1e-2] * 3, position=[0.5, 0, 0])
    b.revolute("top", b.add_marker("dt", door, [-0.5, 0, 0.5]), b.add_marker("gt", b.ground, [0, 0, 0.5]))
    b.revolute("bottom", b.add_marker("db", door, [-0.5, 0, -0.5]), b.add_marker("gb", b.ground, [0, 0, -0.5]))
    with pytest.raises(rt.RedundancyError) as e:
        b.build().inverse_dynamics(times=[0.0, 0.1])
    assert type(e.value) is rt.RedundancyError


def test_a_step_limit_is_exactly_an_integration_error():
    with pytest.raises(rt.IntegrationError) as e:
        m.pendulum().forward_dynamics(10.0, 2, integrator=rt.dormand_prince(rtol=1e-12), max_steps=20)
    assert type(e.value) is rt.IntegrationError


def test_no_static_equilibrium_is_exactly_a_solver_error():
    # A block on a vertical prismatic joint under gravity, nothing holding it.
    b = rt.ModelBuilder("falling-block")
    b.gravity([0.0, -9.81, 0.0])
    block = b.add_body("block", 1.0, [1e-2] * 3)
    b.prismatic("guide", b.add_axis_marker("bm", block, [0, 0, 0], [0, 1, 0]),
                b.add_axis_marker("gm", b.ground, [0, 0, 0], [0, 1, 0]))
    with pytest.raises(rt.SolverError) as e:
        b.build().equilibrium()
    assert type(e.value) is rt.SolverError


def test_an_expander_parameter_out_of_range_is_exactly_a_parameter_error():
    # The expander's Param variant (its validation), naming the path and the limit.
    with pytest.raises(rt.ParameterError, match="geometry.rod_length_m` = 0.001: must be greater than") as e:
        rt.expander.run(2000, set={"geometry.rod_length_m": 1e-3}, steps=8, progress=False)
    assert type(e.value) is rt.ParameterError


def test_an_optimisation_that_is_not_well_posed_is_exactly_a_parameter_error():
    with pytest.raises(rt.ParameterError) as e:
        rt.expander.optimize("shaft_bearing_moment_peak_nm", {"bodies.counterweights[0].mass_kg": (0, 2)},
                             rpm=6000, no_steam=True, steps=8, progress=False)
    assert type(e.value) is rt.ParameterError
