//! Applied force elements against closed forms, and a singular configuration
//! reported as an error.

mod support;
use support::{slider_crank, solved_start};

use multibody::analysis::{
    applied_power, assemble, inverse_dynamics_over_time, sensitivity_step, AssemblyOptions,
    FnTimes, InverseOverTimeOptions, Parameter, Seed, Sensitivity, Start,
};
use multibody::force::{ForceAt, ForceInput, ForceLaw, SpringDamper};
use multibody::{
    Body, DrivenCoordinate, ForceElement, ModelBuilder, MotionProfile, MultibodyError, Real, Rot,
    State, Vec3, Workspace,
};
use std::sync::Arc;

#[test]
fn spring_damper_on_a_slider() {
    let (m, k, c, l0) = (2.0, 300.0, 4.0, 0.25);
    let (x, v) = (0.4, -1.5);
    let mut b = ModelBuilder::new();
    let body = b
        .add_body(
            Body::new("mass", m, [0.01, 0.01, 0.01])
                .at(Vec3::new(0.0, 0.0, x), Rot::identity())
                .moving(Vec3::new(0.0, 0.0, v), Vec3::zeros()),
        )
        .unwrap();
    let on_body = b
        .add_marker("on_mass", body, Vec3::zeros(), Rot::identity())
        .unwrap();
    let anchor = b
        .add_marker("anchor", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    b.prismatic("slide", on_body, anchor).unwrap();
    b.add_force(
        "spring",
        ForceElement::SpringDamper {
            marker_i: on_body,
            marker_j: anchor,
            stiffness: k,
            damping: c,
            free_length: l0,
        },
    )
    .unwrap();
    let model = b.build().unwrap();
    let (state, mut ws) = solved_start(&model);
    let tension = k * (x - l0) + c * v;
    let a = -tension / m;
    assert!(
        (state.acceleration_w[0].z - a).abs() < 1e-10 * a.abs(),
        "{} vs {a}",
        state.acceleration_w[0].z
    );
    let p = applied_power(&model, &state, &mut ws).unwrap();
    assert!((p - (-tension * v)).abs() < 1e-10 * (tension * v).abs());
}

/// The mass on a slider of [`spring_damper_on_a_slider`], at height `x`
/// with velocity `v`, its spring-damper (k, c, L0), and a
/// point force of 5 N along z at the mass if `push`; the spring as a
/// [`SpringDamper`] law if `as_law`, else as a force element.
fn sprung_slider(
    (m, k, c, l0): (f64, f64, f64, f64),
    (x, v): (f64, f64),
    as_law: bool,
    push: bool,
) -> (multibody::Model, multibody::ForceId) {
    let mut b = ModelBuilder::new();
    let body = b
        .add_body(
            Body::new("mass", m, [0.01, 0.01, 0.01])
                .at(Vec3::new(0.0, 0.0, x), Rot::identity())
                .moving(Vec3::new(0.0, 0.0, v), Vec3::zeros()),
        )
        .unwrap();
    let on_body = b
        .add_marker("on_mass", body, Vec3::zeros(), Rot::identity())
        .unwrap();
    let anchor = b
        .add_marker("anchor", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    b.prismatic("slide", on_body, anchor).unwrap();
    let spring = if as_law {
        b.add_force_law("spring", SpringDamper::new(on_body, anchor, k, c, l0))
    } else {
        b.add_force(
            "spring",
            ForceElement::SpringDamper {
                marker_i: on_body,
                marker_j: anchor,
                stiffness: k,
                damping: c,
                free_length: l0,
            },
        )
    }
    .unwrap();
    if push {
        b.add_force(
            "push",
            ForceElement::PointForce {
                marker: on_body,
                force_w: Arc::new(|_, _| Vec3::new(0.0, 0.0, 5.0)),
            },
        )
        .unwrap();
    }
    (b.build().unwrap(), spring)
}

/// A spring-damper added as a force element or as a law is the same law
/// with the same three parameters (stiffness, damping, free length), whose
/// sensitivities follow the closed form of the slider's acceleration
/// `a = -(k (x - L0) + c v) / m`: da/dk = -(x - L0)/m, da/dc = -v/m,
/// da/dL0 = k/m (to 1e-12 of their size: the sensitivities are exact).
#[test]
fn a_spring_damper_added_either_way_has_its_parameters_and_their_sensitivities() {
    let (m, k, c, l0) = (2.0, 300.0, 4.0, 0.25);
    let (x, v) = (0.4, -1.5);
    let want = [-(x - l0) / m, -v / m, k / m];
    for as_law in [false, true] {
        let (model, spring) = sprung_slider((m, k, c, l0), (x, v), as_law, false);
        let f = model.force(spring).unwrap();
        assert_eq!(f.law.kind(), "spring-damper");
        let names: Vec<&str> = f.law.parameters().iter().map(|(n, _)| *n).collect();
        assert_eq!(names, ["stiffness", "damping", "free length"]);
        assert_eq!(model.force_parameter_values()[f.params.clone()], [k, c, l0]);
        let params: Vec<Parameter> = (0..3)
            .map(|index| Parameter {
                name: names[index].into(),
                seeds: vec![Seed::ForceParameter {
                    force: spring,
                    index,
                    d: 1.0,
                }],
            })
            .collect();
        let mut sens = Sensitivity::new(&model, &params).unwrap();
        let (state, mut ws) = solved_start(&model);
        sensitivity_step(&model, &state, &mut ws, &mut sens).unwrap();
        for (p, want) in want.iter().enumerate() {
            let got = sens.acceleration_w(p, 0);
            assert!(
                (got.z - want).abs() <= 1e-12 * want.abs() && got.x == 0.0 && got.y == 0.0,
                "as law {as_law}, d a / d {}: {got:?} vs {want}",
                names[p]
            );
        }
    }
}

/// A force given by a closure has no derivatives: sensitivities of a model
/// with one are refused by an error naming it, and sensitivities made for
/// another model are refused too rather than reaching the closure.
#[test]
fn sensitivities_refuse_a_closure_force_by_name() {
    let spring = (2.0, 300.0, 4.0, 0.25);
    let (model, _) = sprung_slider(spring, (0.4, -1.5), false, true);
    let mass = |m: &multibody::Model| {
        vec![Parameter {
            name: "m".into(),
            seeds: vec![Seed::BodyMass {
                body: m.body_by_name("mass").unwrap(),
                d: 1.0,
            }],
        }]
    };
    let params = mass(&model);
    let err = Sensitivity::new(&model, &params).unwrap_err();
    let text = err.to_string();
    assert!(
        matches!(&err, MultibodyError::InvalidParameter { element: "force", name, .. } if name == "push"),
        "{err:?}"
    );
    assert!(
        text.contains("'push'") && text.contains("closure"),
        "{text}"
    );
    // The same mechanism without the closure: its sensitivities are not
    // those of the model with it.
    let (plain, _) = sprung_slider(spring, (0.4, -1.5), false, false);
    let mut sens = Sensitivity::new(&plain, &mass(&plain)).unwrap();
    let (state, mut ws) = solved_start(&model);
    let err = sensitivity_step(&model, &state, &mut ws, &mut sens).unwrap_err();
    assert!(
        matches!(
            err,
            MultibodyError::ForeignObject {
                kind: "sensitivities",
                ..
            }
        ),
        "{err:?}"
    );
}

/// A law on two markers that writes a force at the second only (the
/// ground's, so that it moves nothing) and leaves the first unwritten.
#[derive(Debug)]
struct SecondOnly([multibody::MarkerId; 2]);

impl ForceLaw for SecondOnly {
    fn kind(&self) -> &'static str {
        "second marker only"
    }
    fn markers(&self) -> &[multibody::MarkerId] {
        &self.0
    }
    fn evaluate<S: Real>(&self, _input: &ForceInput<S>, out: &mut [ForceAt<S>]) {
        out[1].force_w = multibody::math::V3::new(S::zero(), S::zero(), S::cst(7.0));
    }
}

/// Every law starts from zero wrenches at its sites, in the sensitivities
/// as in the dynamics: a law after the spring-damper that leaves its
/// first site unwritten adds nothing there, and the derivative of the
/// slider's acceleration with respect to the anchor's height is the closed
/// form's k/m (it was doubled by the spring's wrench left over).
#[test]
fn a_law_that_leaves_a_site_unwritten_adds_nothing_there() {
    let (m, k, c, l0) = (2.0, 300.0, 4.0, 0.25);
    let (x, v) = (0.4, -1.5);
    let mut b = ModelBuilder::new();
    let body = b
        .add_body(
            Body::new("mass", m, [0.01, 0.01, 0.01])
                .at(Vec3::new(0.0, 0.0, x), Rot::identity())
                .moving(Vec3::new(0.0, 0.0, v), Vec3::zeros()),
        )
        .unwrap();
    let on_body = b
        .add_marker("on_mass", body, Vec3::zeros(), Rot::identity())
        .unwrap();
    let anchor = b
        .add_marker("anchor", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let rail = b
        .add_marker("rail", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    b.prismatic("slide", on_body, rail).unwrap();
    b.add_force_law("spring", SpringDamper::new(on_body, anchor, k, c, l0))
        .unwrap();
    b.add_force_law("second only", SecondOnly([on_body, anchor]))
        .unwrap();
    let model = b.build().unwrap();
    let params = vec![Parameter {
        name: "anchor height".into(),
        seeds: vec![Seed::MarkerPosition {
            marker: anchor,
            d_b: Vec3::z(),
        }],
    }];
    let mut sens = Sensitivity::new(&model, &params).unwrap();
    let (state, mut ws) = solved_start(&model);
    let a = -(k * (x - l0) + c * v) / m;
    assert!((state.acceleration_w[0].z - a).abs() <= 1e-12 * a.abs());
    sensitivity_step(&model, &state, &mut ws, &mut sens).unwrap();
    let got = sens.acceleration_w(0, 0).z;
    assert!((got - k / m).abs() <= 1e-12 * k / m, "{got} vs {}", k / m);
}

#[test]
fn torque_between_two_coaxial_wheels() {
    let (j1, j2, t) = (0.02, 0.05, 3.0);
    let mut b = ModelBuilder::new();
    let w1 = b
        .add_body(Body::new("wheel1", 1.0, [0.01, 0.01, j1]))
        .unwrap();
    let w2 = b
        .add_body(
            Body::new("wheel2", 1.0, [0.03, 0.03, j2])
                .at(Vec3::new(0.0, 0.0, 0.1), Rot::identity()),
        )
        .unwrap();
    let g1 = b
        .add_marker("g1", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let g2 = b
        .add_marker("g2", b.ground(), Vec3::new(0.0, 0.0, 0.1), Rot::identity())
        .unwrap();
    let m1 = b
        .add_marker("m1", w1, Vec3::zeros(), Rot::identity())
        .unwrap();
    let m2 = b
        .add_marker("m2", w2, Vec3::zeros(), Rot::identity())
        .unwrap();
    b.revolute("axle1", m1, g1).unwrap();
    b.revolute("axle2", m2, g2).unwrap();
    b.add_force(
        "motor",
        ForceElement::TorqueBetween {
            body_i: w1,
            body_j: w2,
            torque_w: Arc::new(move |_, _| Vec3::new(0.0, 0.0, t)),
        },
    )
    .unwrap();
    let model = b.build().unwrap();
    let (state, _) = support::solved_start(&model);
    assert!((state.angular_acceleration_b[0].z - t / j1).abs() < 1e-10 * t / j1);
    assert!((state.angular_acceleration_b[1].z + t / j2).abs() < 1e-10 * t / j2);
}

/// A slider-crank driven at the slider, pushed to full extension (x = r + l):
/// there the crank's rotation is undetermined and the Jacobian loses rank.
#[test]
fn full_extension_is_a_singular_configuration() {
    let (r, l) = (0.1, 0.3);
    let th: f64 = 0.5;
    let crank_rot = Rot::from_scaled_axis(Vec3::new(0.0, 0.0, th));
    let sc = slider_crank::slider_crank(r, l, th, Vec3::zeros(), crank_rot.inverse());
    let (mut b, slide, x0) = (sc.builder, sc.slide, sc.x0);
    // x(t) = x0 + (r + l - x0) t: full extension at t = 1.
    let reach = r + l;
    b.add_driver(
        "push",
        slide,
        DrivenCoordinate::Translation,
        MotionProfile::Function(Arc::new(move |t| [x0 + (reach - x0) * t, reach - x0, 0.0])),
    )
    .unwrap();
    let model = b.build().unwrap();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let opts = AssemblyOptions::default();
    assemble(&model, &mut state, &mut ws, &opts).unwrap();
    // Steps k = 1 ..= 10 of 0.1 s; the run stops at the first that fails.
    let continued = InverseOverTimeOptions {
        assembly: opts,
        start: Start::Step,
        ..Default::default()
    };
    let times = FnTimes {
        count: 10,
        time: |k| (k + 1) as f64 * 0.1,
    };
    let mut solved = 0;
    let e = inverse_dynamics_over_time(&model, &mut state, &mut ws, &continued, &times, |s| {
        solved = s.index() + 1;
        Ok(())
    })
    .expect_err("the step onto full extension must fail");
    let k = solved + 1;
    assert_eq!(k, 10, "only the singular step fails: {e}");
    let text = e.to_string();
    match e {
        MultibodyError::SingularConfiguration { .. } | MultibodyError::AssemblyFailed { .. } => {}
        other => panic!("unexpected error {other}"),
    }
    assert!(
        text.contains("slide") || text.contains("crank") || text.contains("rod"),
        "{text}"
    );
    println!("{text}");
}
