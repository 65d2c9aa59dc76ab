//! Linearisation along a steady motion (a driver turning a body at constant
//! speed) in coordinates that move with the mechanism: the centrifugal
//! softening and the gyroscopic coupling against closed forms, the
//! geometric stiffness of a tensioned link against central differences of
//! the forward dynamics, and a forward run's measured frequency.

use multibody::analysis::{
    inverse_dynamics, linearize, modes, simulate, ForwardOptions, IndependentCoordinates,
    Integrator, InverseDynamicsOptions, LengthTolerance, LinearizeOptions, Measure,
};
use multibody::math::frame_from_z_axis;
use multibody::{
    Body, DrivenCoordinate, ForceElement, JointId, Model, ModelBuilder, MotionProfile, Rot, State,
    Vec3, Workspace,
};
use std::f64::consts::TAU;

/// Slider data: mass [kg], spring stiffness [N/m] (sqrt(k/m) = 10 rad/s),
/// free length [m], start radius [m].
const M: f64 = 1.0;
const K: f64 = 100.0;
const L0: f64 = 0.2;
const R0: f64 = 0.3;

/// A rigid arm turned about world z at `omega` [rad/s] by a driver, and a
/// slider on it along the arm (prismatic "slide", body x = arm x) held
/// towards the hub by a spring of free length `L0`: in the arm's frame
/// `m s'' = -k (s - L0) + m omega^2 s`.
fn rotating_slider(omega: f64) -> (Model, JointId) {
    let mut b = ModelBuilder::named("rotating slider");
    b.gravity(Vec3::zeros());
    let arm = b.add_body(Body::new("arm", 2.0, [0.1, 0.1, 0.2])).unwrap();
    let pin_g = b
        .add_marker("pin_ground", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let pin_a = b
        .add_marker("pin_arm", arm, Vec3::zeros(), Rot::identity())
        .unwrap();
    let spin = b.revolute("spin", pin_a, pin_g).unwrap();
    b.add_driver(
        "drive",
        spin,
        DrivenCoordinate::Rotation,
        MotionProfile::ConstantVelocity {
            initial: 0.0,
            rate: omega,
        },
    )
    .unwrap();
    let along = frame_from_z_axis(&Vec3::x());
    let slider = b
        .add_body(
            Body::new("slider", M, [1e-3, 1e-3, 1e-3]).at(Vec3::new(R0, 0.0, 0.0), Rot::identity()),
        )
        .unwrap();
    let rail = b.add_marker("rail", arm, Vec3::zeros(), along).unwrap();
    let on = b.add_marker("on", slider, Vec3::zeros(), along).unwrap();
    let slide = b.prismatic("slide", on, rail).unwrap();
    b.add_force(
        "spring",
        ForceElement::SpringDamper {
            marker_i: on,
            marker_j: rail,
            stiffness: K,
            damping: 0.0,
            free_length: L0,
        },
    )
    .unwrap();
    (b.build().unwrap(), slide)
}

/// Every body turning with the driver at `omega` about world z, at rest
/// relative to it (bodies on the z axis through the origin).
fn co_rotating(model: &Model, omega: f64) -> State {
    let mut st = State::initial(model);
    for k in 0..model.bodies().len() {
        let w = Vec3::new(0.0, 0.0, omega);
        st.velocity_w[k] = w.cross(&st.position_w[k]);
        st.angular_velocity_b[k] = st.rot_wb[k].inverse() * w;
    }
    st
}

fn translation(joint: JointId) -> Measure {
    Measure::Coordinate {
        joint,
        name: "translation".into(),
    }
}

fn rotation(joint: JointId) -> Measure {
    Measure::Coordinate {
        joint,
        name: "rotation".into(),
    }
}

/// The slider's frequency falls as sqrt(k/m - omega^2) with the speed (the
/// frozen linearisation would keep sqrt(k/m)); past sqrt(k/m) the slider
/// diverges: a real eigenvalue sqrt(omega^2 - k/m) > 0, reported as a
/// growing mode.
#[test]
fn a_slider_on_a_turning_arm_softens_and_diverges_past_the_critical_speed() {
    let w0 = (K / M).sqrt();
    for omega in [0.0, 2.0, 5.0, 8.0, 9.5, 10.5, 12.0] {
        let (model, slide) = rotating_slider(omega);
        let state = co_rotating(&model, omega);
        let mut ws = Workspace::new(&model).unwrap();
        let options = LinearizeOptions {
            coordinates: IndependentCoordinates::Chosen(vec![translation(slide)]),
            ..Default::default()
        };
        let lin = linearize(&model, &state, &mut ws, &options).unwrap();
        assert_eq!(lin.dof(), 1);
        let found = modes(&lin).unwrap();
        let net = w0 * w0 - omega * omega;
        if net > 0.0 {
            assert_eq!(found.len(), 1, "{found:?}");
            let want = net.sqrt();
            assert!(
                (found[0].imaginary - want).abs() < 1e-9 * w0 && found[0].real.abs() < 1e-9 * w0,
                "omega {omega}: {:?} vs {want} rad/s",
                found[0]
            );
        } else {
            let grows = found
                .iter()
                .find(|m| !m.decays() && m.real > 0.0)
                .unwrap_or_else(|| panic!("omega {omega}: no growing mode in {found:?}"));
            let want = (-net).sqrt();
            assert!(
                (grows.real - want).abs() < 1e-9 * w0 && grows.imaginary == 0.0,
                "omega {omega}: {grows:?} vs {want} 1/s"
            );
            assert!(grows.damping_ratio < 0.0);
        }
    }
}

/// A puck on a turntable turning at omega, held at the centre by two
/// springs along the table's x and y (k each, at their free lengths: no
/// transverse stiffness), free on a planar joint: in the table's frame
/// `r'' + 2 i omega r' + (k/m - omega^2) r = 0` for `r = x + i y`, whose
/// frequencies are sqrt(k/m) - omega and sqrt(k/m) + omega.
#[test]
fn a_puck_on_a_turntable_splits_into_forward_and_backward_whirl() {
    let (w0, omega, a) = ((K / M).sqrt(), 3.0, 0.25);
    let mut b = ModelBuilder::named("turntable");
    b.gravity(Vec3::zeros());
    let table = b
        .add_body(Body::new("table", 5.0, [0.2, 0.2, 0.4]))
        .unwrap();
    let pin_g = b
        .add_marker("pin_ground", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let pin_t = b
        .add_marker("pin_table", table, Vec3::zeros(), Rot::identity())
        .unwrap();
    let spin = b.revolute("spin", pin_t, pin_g).unwrap();
    b.add_driver(
        "drive",
        spin,
        DrivenCoordinate::Rotation,
        MotionProfile::ConstantVelocity {
            initial: 0.0,
            rate: omega,
        },
    )
    .unwrap();
    let puck = b
        .add_body(Body::new("puck", M, [1e-3, 1e-3, 2e-3]))
        .unwrap();
    let on = b
        .add_marker("on", puck, Vec3::zeros(), Rot::identity())
        .unwrap();
    let plane = b
        .add_marker("plane", table, Vec3::zeros(), Rot::identity())
        .unwrap();
    let slide = b.planar("slide", on, plane).unwrap();
    for (name, at) in [
        ("x", Vec3::new(-a, 0.0, 0.0)),
        ("y", Vec3::new(0.0, -a, 0.0)),
    ] {
        let anchor = b
            .add_marker(&format!("anchor_{name}"), table, at, Rot::identity())
            .unwrap();
        b.add_force(
            &format!("spring_{name}"),
            ForceElement::SpringDamper {
                marker_i: on,
                marker_j: anchor,
                stiffness: K,
                damping: 0.0,
                free_length: a,
            },
        )
        .unwrap();
    }
    let model = b.build().unwrap();
    let state = co_rotating(&model, omega);
    let mut ws = Workspace::new(&model).unwrap();
    let coordinate = |name: &str| Measure::Coordinate {
        joint: slide,
        name: name.into(),
    };
    let options = LinearizeOptions {
        coordinates: IndependentCoordinates::Chosen(vec![
            coordinate("x"),
            coordinate("y"),
            coordinate("rotation"),
        ]),
        ..Default::default()
    };
    let lin = linearize(&model, &state, &mut ws, &options).unwrap();
    let found = modes(&lin).unwrap();
    let mut whirl: Vec<f64> = found
        .iter()
        .filter(|m| m.imaginary > 0.0)
        .map(|m| {
            assert!(m.real.abs() < 1e-9 * w0, "{m:?}");
            m.imaginary
        })
        .collect();
    whirl.sort_by(f64::total_cmp);
    assert_eq!(whirl.len(), 2, "{found:?}");
    for (got, want) in whirl.iter().zip([w0 - omega, w0 + omega]) {
        assert!(
            (got - want).abs() < 1e-9 * w0,
            "{got} vs {want} rad/s ({found:?})"
        );
    }
    // The puck's own rotation on the table is free: zero eigenvalues.
    assert!(found
        .iter()
        .any(|m| m.real.abs() < 1e-9 * w0 && m.imaginary == 0.0));
}

/// A pendulum hinged at radius `ARM` on an arm turning at omega (a
/// centrifugal pendulum, no gravity): the hinge's tension, not a spring,
/// holds it radial, so its stiffness is the constraint's geometric
/// stiffness. In the hinge angle psi, `(m l^2 + J) psi'' = -m R l omega^2
/// sin psi`.
const ARM: f64 = 0.5;
const ROD: f64 = 0.1;
const BOB: f64 = 0.4;
const BOB_J: f64 = 2e-4;

fn centrifugal_pendulum(omega: f64) -> (Model, JointId) {
    let mut b = ModelBuilder::named("centrifugal pendulum");
    b.gravity(Vec3::zeros());
    let arm = b.add_body(Body::new("arm", 2.0, [0.1, 0.1, 0.2])).unwrap();
    let pin_g = b
        .add_marker("pin_ground", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let pin_a = b
        .add_marker("pin_arm", arm, Vec3::zeros(), Rot::identity())
        .unwrap();
    let spin = b.revolute("spin", pin_a, pin_g).unwrap();
    b.add_driver(
        "drive",
        spin,
        DrivenCoordinate::Rotation,
        MotionProfile::ConstantVelocity {
            initial: 0.0,
            rate: omega,
        },
    )
    .unwrap();
    let bob = b
        .add_body(
            Body::new("bob", BOB, [BOB_J, BOB_J, BOB_J])
                .at(Vec3::new(ARM + ROD, 0.0, 0.0), Rot::identity()),
        )
        .unwrap();
    let tip = b
        .add_marker("tip", arm, Vec3::new(ARM, 0.0, 0.0), Rot::identity())
        .unwrap();
    let root = b
        .add_marker("root", bob, Vec3::new(-ROD, 0.0, 0.0), Rot::identity())
        .unwrap();
    let hinge = b.revolute("hinge", root, tip).unwrap();
    (b.build().unwrap(), hinge)
}

/// The centrifugal pendulum at hinge angle `psi` and hinge rate `rate`
/// with the arm at angle 0 turning at `omega`, its accelerations solved.
fn pendulum_at(model: &Model, omega: f64, psi: f64, rate: f64) -> State {
    let mut st = State::initial(model);
    let z = Vec3::z();
    let e = Vec3::new(psi.cos(), psi.sin(), 0.0);
    let tip = Vec3::new(ARM, 0.0, 0.0);
    st.position_w[0] = Vec3::zeros();
    st.rot_wb[0] = Rot::identity();
    st.velocity_w[0] = Vec3::zeros();
    st.angular_velocity_b[0] = z * omega;
    st.position_w[1] = tip + e * ROD;
    st.rot_wb[1] = Rot::from_axis_angle(&Vec3::z_axis(), psi);
    st.velocity_w[1] = (z * omega).cross(&tip) + (z * (omega + rate)).cross(&(e * ROD));
    st.angular_velocity_b[1] = z * (omega + rate);
    let mut ws = Workspace::new(model).unwrap();
    inverse_dynamics(model, &mut st, &mut ws, &InverseDynamicsOptions::default()).unwrap();
    st
}

/// The centrifugal pendulum's linear model in the hinge angle and rate, at
/// the radial position and 0.3 rad off it: against the closed form
/// `A21 = -m R l omega^2 cos psi / (m l^2 + J)`, `A22 = 0`, and against
/// Richardson-extrapolated central differences of the forward dynamics'
/// hinge acceleration (error O(h^4) ~ 1e-13 for h = 1e-3). Its frequency
/// at the radial position is omega sqrt(m R l / (m l^2 + J)).
#[test]
fn the_hinge_tension_stiffens_a_centrifugal_pendulum() {
    let omega = 7.0;
    let (model, hinge) = centrifugal_pendulum(omega);
    let inertia = BOB * ROD * ROD + BOB_J;
    for psi in [0.0, 0.3] {
        let state = pendulum_at(&model, omega, psi, 0.0);
        let mut ws = Workspace::new(&model).unwrap();
        let options = LinearizeOptions {
            coordinates: IndependentCoordinates::Chosen(vec![rotation(hinge)]),
            ..Default::default()
        };
        let lin = linearize(&model, &state, &mut ws, &options).unwrap();
        let a21 = -BOB * ARM * ROD * omega * omega * psi.cos() / inertia;
        let scale = a21.abs();
        assert!(
            (lin.a[(1, 0)] - a21).abs() < 1e-9 * scale,
            "psi {psi}: A21 {} vs {a21}",
            lin.a[(1, 0)]
        );
        assert!(
            lin.a[(1, 1)].abs() < 1e-9 * scale.sqrt(),
            "A22 {}",
            lin.a[(1, 1)]
        );
        let acc = |p: f64, r: f64| {
            let st = pendulum_at(&model, omega, p, r);
            st.angular_acceleration_b[1].z - st.angular_acceleration_b[0].z
        };
        let diff = |f: &dyn Fn(f64) -> f64, h: f64| {
            let d = |h: f64| (f(h) - f(-h)) / (2.0 * h);
            (4.0 * d(h) - d(2.0 * h)) / 3.0
        };
        let by_angle = diff(&|h| acc(psi + h, 0.0), 1e-3);
        let by_rate = diff(&|h| acc(psi, h), 1e-3);
        assert!(
            (lin.a[(1, 0)] - by_angle).abs() < 1e-8 * scale,
            "psi {psi}: A21 {} vs differences {by_angle}",
            lin.a[(1, 0)]
        );
        assert!(
            (lin.a[(1, 1)] - by_rate).abs() < 1e-8 * scale.sqrt(),
            "psi {psi}: A22 {} vs differences {by_rate}",
            lin.a[(1, 1)]
        );
        if psi == 0.0 {
            let found = modes(&lin).unwrap();
            let want = omega * (BOB * ARM * ROD / inertia).sqrt();
            assert!(
                (found[0].imaginary - want).abs() < 1e-9 * want,
                "{found:?} vs {want}"
            );
        }
    }
}

/// A free run of the slider on the arm turning at 6 rad/s, started 1 cm off
/// its steady radius: its oscillation's period, from the upward zero
/// crossings of the radius about the steady one over ten periods, is the
/// linear model's 2 pi / sqrt(k/m - omega^2) to 1e-6.
#[test]
fn a_free_run_of_the_turning_slider_oscillates_at_the_linear_frequency() {
    let omega = 6.0;
    let (model, slide) = rotating_slider(omega);
    let state = co_rotating(&model, omega);
    let mut ws = Workspace::new(&model).unwrap();
    let options = LinearizeOptions {
        coordinates: IndependentCoordinates::Chosen(vec![translation(slide)]),
        ..Default::default()
    };
    let lin = linearize(&model, &state, &mut ws, &options).unwrap();
    let found = modes(&lin).unwrap();
    let period = TAU / found[0].imaginary;
    assert!((period - TAU / (K / M - omega * omega).sqrt()).abs() < 1e-9 * period);

    let steady = K * L0 / (K - M * omega * omega);
    let (start_model, _) = {
        // The same mechanism with the slider placed at steady + 0.01.
        let (m, s) = rotating_slider(omega);
        (m, s)
    };
    let mut st = State::initial(&start_model);
    st.position_w[1] = Vec3::new(steady + 0.01, 0.0, 0.0);
    let st = {
        let mut s = co_rotating(&start_model, omega);
        s.position_w[1] = st.position_w[1];
        s.velocity_w[1] = Vec3::new(0.0, 0.0, omega).cross(&s.position_w[1]);
        s
    };
    let mut st = st;
    let mut w = Workspace::new(&start_model).unwrap();
    let rows = 4000;
    let end = 10.5 * period;
    let times: Vec<f64> = (0..=rows).map(|i| end * i as f64 / rows as f64).collect();
    let mut samples = Vec::new();
    let fo = ForwardOptions {
        integrator: Integrator::DormandPrince {
            rtol: 1e-11,
            atol_length: LengthTolerance::Relative(1e-13),
            atol_angle: 1e-13,
            initial_step: 1e-4,
            min_step: 1e-12,
        },
        ..Default::default()
    };
    let radius = |s: &State| s.position_w[1].norm() - steady;
    simulate(&start_model, &mut st, &mut w, &fo, &times, |sol, _| {
        samples.push((sol.state().time, radius(sol.state())));
        Ok(())
    })
    .unwrap();
    let mut crossings = Vec::new();
    for pair in samples.windows(2) {
        let ((t0, a0), (t1, a1)) = (pair[0], pair[1]);
        if a0 < 0.0 && a1 >= 0.0 {
            crossings.push(t0 + (t1 - t0) * (-a0) / (a1 - a0));
        }
    }
    assert!(crossings.len() >= 9, "{} crossings", crossings.len());
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    assert!(
        (measured - period).abs() < 1e-6 * period,
        "measured period {measured} s vs {period} s"
    );
}
