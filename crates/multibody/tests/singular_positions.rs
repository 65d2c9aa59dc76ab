//! A singular position told from redundant equations. Equations that are
//! dependent only at one configuration (a parallelogram four-bar with its
//! links in line, a slider-crank driven by its slider at dead centre) are
//! a singular position, named with the joints and drivers involved and the
//! time, under either redundancy policy; equations dependent everywhere (a
//! planar four-bar of four revolutes repeats three out-of-plane equations)
//! stay redundant. Each mechanism is also assembled away from its singular
//! position, where it is regular.
//!
//! The links lie in the world xy plane along their body x axes; each is
//! held in the plane by a planar joint and pinned by in-line joints along
//! world z (2 equations each), so that only the position decides the rank.

use multibody::analysis::{assemble, AssemblyOptions, RedundancyPolicy};
use multibody::{
    DrivenCoordinate, JointId, JointKind, MarkerId, Model, ModelBuilder, MotionProfile,
    MultibodyError, Rot, State, Vec3, Workspace,
};
use std::f64::consts::FRAC_PI_2;

/// The time of every assembly [s]: the drivers reach their singular value
/// there, not at t = 0, so that the error's time is the assembly's.
const T: f64 = 0.3;

struct Link {
    /// The markers at the link's two ends (body x = -half and +half).
    ends: [MarkerId; 2],
    /// Its planar joint, if any.
    in_plane: Option<JointId>,
}

/// A link of length `2 half` from `start` at `angle` to world x, its centre
/// of mass midway, with a planar joint to the ground's marker `plane` if
/// there is one.
fn link(
    b: &mut ModelBuilder,
    name: &str,
    start: Vec3,
    angle: f64,
    half: f64,
    plane: Option<MarkerId>,
) -> Link {
    let axis = Vec3::new(angle.cos(), angle.sin(), 0.0);
    let rot = Rot::from_axis_angle(&Vec3::z_axis(), angle);
    let body = b
        .add_body(multibody::Body::new(name, 0.5, [1e-4, 2e-3, 2e-3]).at(start + half * axis, rot))
        .unwrap();
    let id = Rot::identity();
    let ends = [
        b.add_marker(&format!("{name}_0"), body, Vec3::new(-half, 0.0, 0.0), id)
            .unwrap(),
        b.add_marker(&format!("{name}_1"), body, Vec3::new(half, 0.0, 0.0), id)
            .unwrap(),
    ];
    let in_plane = plane.map(|plane| {
        let m = b
            .add_marker(&format!("{name}_plane"), body, Vec3::zeros(), id)
            .unwrap();
        b.add_joint(&format!("{name}_in_plane"), JointKind::Planar, m, plane)
            .unwrap()
    });
    Link { ends, in_plane }
}

/// A parallelogram four-bar: ground pivots O = (0, 0) and D = (0.4, 0) m,
/// crank O-A and rocker D-B of 0.1 m, coupler A-B of 0.4 m, the crank at
/// `theta` [rad] at time T (driven at 1 rad/s). At theta = 0 every link
/// lies on the x axis: the change point, where the open and the crossed
/// branches meet and the joints' equations lose one rank. With
/// `revolutes`, the pins are revolutes and no planar joints are used
/// (three out-of-plane equations repeated everywhere).
fn parallelogram(theta: f64, revolutes: bool) -> Model {
    let mut b = ModelBuilder::new();
    let id = Rot::identity();
    let ground = b.ground();
    let plane = (!revolutes).then(|| b.add_marker("plane", ground, Vec3::zeros(), id).unwrap());
    let o = b.add_marker("o", ground, Vec3::zeros(), id).unwrap();
    let d = b
        .add_marker("d", ground, Vec3::new(0.4, 0.0, 0.0), id)
        .unwrap();
    let a = 0.1 * Vec3::new(theta.cos(), theta.sin(), 0.0);
    let crank = link(&mut b, "crank", Vec3::zeros(), theta, 0.05, plane);
    let coupler = link(&mut b, "coupler", a, 0.0, 0.2, plane);
    let rocker = link(
        &mut b,
        "rocker",
        Vec3::new(0.4, 0.0, 0.0),
        theta,
        0.05,
        plane,
    );
    let pin = if revolutes {
        JointKind::Revolute
    } else {
        JointKind::InLine
    };
    let pivot_o = b.add_joint("pivot_o", pin, crank.ends[0], o).unwrap();
    b.add_joint("pin_a", pin, coupler.ends[0], crank.ends[1])
        .unwrap();
    b.add_joint("pin_b", pin, coupler.ends[1], rocker.ends[1])
        .unwrap();
    b.add_joint("pivot_d", pin, rocker.ends[0], d).unwrap();
    // The crank's angle: its planar joint's rotation, or the pivot's.
    let driven = crank.in_plane.unwrap_or(pivot_o);
    let profile = MotionProfile::ConstantVelocity {
        initial: theta - T,
        rate: 1.0,
    };
    b.add_driver("motor", driven, DrivenCoordinate::Rotation, profile)
        .unwrap();
    b.build().unwrap()
}

/// A slider-crank: crank O-A of 0.05 m at `theta`, rod A-B of 0.2 m, the
/// slider at B on a prismatic joint along world x, driven at -0.1 m/s
/// through its position at time T. At theta = 0 the slider is at its outer
/// dead centre (0.25 m), where its position stands still as the crank
/// turns: the driver's equation depends on the joints' there only.
fn slider_crank(theta: f64) -> Model {
    let (r, l) = (0.05, 0.2);
    let mut b = ModelBuilder::new();
    let id = Rot::identity();
    let ground = b.ground();
    let plane = b.add_marker("plane", ground, Vec3::zeros(), id).unwrap();
    let o = b.add_marker("o", ground, Vec3::zeros(), id).unwrap();
    let a = r * Vec3::new(theta.cos(), theta.sin(), 0.0);
    let x = r * theta.cos() + (l * l - (r * theta.sin()).powi(2)).sqrt();
    let phi = (-a.y).atan2(x - a.x);
    let crank = link(&mut b, "crank", Vec3::zeros(), theta, r / 2.0, Some(plane));
    let rod = link(&mut b, "rod", a, phi, l / 2.0, Some(plane));
    let along_x = Rot::from_axis_angle(&Vec3::y_axis(), FRAC_PI_2);
    let slider = b
        .add_body(
            multibody::Body::new("slider", 0.3, [1e-4, 1e-4, 1e-4]).at(Vec3::new(x, 0.0, 0.0), id),
        )
        .unwrap();
    let guide = b
        .add_marker("guide", ground, Vec3::zeros(), along_x)
        .unwrap();
    let on_slider = b
        .add_marker("on_slider", slider, Vec3::zeros(), along_x)
        .unwrap();
    let wrist = b.add_marker("slider_b", slider, Vec3::zeros(), id).unwrap();
    b.add_joint("pivot", JointKind::InLine, crank.ends[0], o)
        .unwrap();
    b.add_joint("crank_pin", JointKind::InLine, rod.ends[0], crank.ends[1])
        .unwrap();
    b.add_joint("wrist_pin", JointKind::InLine, wrist, rod.ends[1])
        .unwrap();
    let slide = b
        .add_joint("slide", JointKind::Prismatic, on_slider, guide)
        .unwrap();
    let profile = MotionProfile::ConstantVelocity {
        initial: x + 0.1 * T,
        rate: -0.1,
    };
    b.add_driver("push", slide, DrivenCoordinate::Translation, profile)
        .unwrap();
    b.build().unwrap()
}

fn assemble_at_t(model: &Model, policy: RedundancyPolicy) -> multibody::Result<(State, Workspace)> {
    let mut state = State::initial(model);
    state.time = T;
    let mut state = state.rebind(model)?;
    let mut ws = Workspace::new(model)?.with_redundancy(policy);
    assemble(model, &mut state, &mut ws, &AssemblyOptions::default())?;
    Ok((state, ws))
}

const POLICIES: [RedundancyPolicy; 2] =
    [RedundancyPolicy::Error, RedundancyPolicy::DropDependentRows];

/// A singular position at T naming every element of `involved`, and the
/// message saying so (not "redundant", no rows to drop).
fn assert_singular(what: &str, result: multibody::Result<(State, Workspace)>, involved: &[&str]) {
    let e = match result {
        Ok(_) => panic!("{what}: assembled"),
        Err(e) => e,
    };
    let message = e.to_string();
    match &e {
        MultibodyError::SingularConfiguration {
            time,
            equations,
            elements,
        } => {
            assert_eq!(*time, T, "{what}: {message}");
            assert!(!equations.is_empty(), "{what}: {message}");
            for name in involved {
                assert!(
                    elements.iter().any(|e| e == name),
                    "{what}: {name} not in {elements:?}"
                );
                assert!(message.contains(&format!("'{name}'")), "{what}: {message}");
            }
        }
        other => panic!("{what}: not a singular position: {other}"),
    }
    assert!(
        message.starts_with(&format!("singular position at t = {T} s")),
        "{message}"
    );
    assert!(!message.contains("redundant constraints"), "{message}");
    assert!(!message.contains("DropDependentRows"), "{message}");
}

#[test]
fn a_four_bar_at_its_change_point_is_singular_not_redundant() {
    for policy in POLICIES {
        assert_singular(
            &format!("{policy:?}"),
            assemble_at_t(&parallelogram(0.0, false), policy),
            &["pivot_o", "pin_a", "pin_b", "pivot_d"],
        );
    }
    // Away from it the same linkage assembles with every equation independent.
    let model = parallelogram(0.6, false);
    let (_, ws) = assemble_at_t(&model, RedundancyPolicy::Error).unwrap();
    assert!(ws.dependent_equations(&model).unwrap().is_empty());
}

#[test]
fn a_slider_crank_driven_by_its_slider_at_dead_centre_is_singular() {
    for policy in POLICIES {
        assert_singular(
            &format!("{policy:?}"),
            assemble_at_t(&slider_crank(0.0), policy),
            &["push", "pivot", "crank_pin", "wrist_pin"],
        );
    }
    let model = slider_crank(0.6);
    let (_, ws) = assemble_at_t(&model, RedundancyPolicy::Error).unwrap();
    assert!(ws.dependent_equations(&model).unwrap().is_empty());
}

/// Four revolutes with parallel axes: 3 x 6 - 4 x 5 = -2 by the mobility
/// formula, 1 degree of freedom by rank, so 3 equations are dependent at
/// every position: still redundant constraints, and dropped on request.
#[test]
fn a_four_bar_of_revolutes_is_still_redundant() {
    let model = parallelogram(0.6, true);
    match assemble_at_t(&model, RedundancyPolicy::Error) {
        Err(MultibodyError::RedundantConstraints { equations, .. }) => {
            assert_eq!(equations.len(), 3, "{equations:?}")
        }
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("assembled under RedundancyPolicy::Error"),
    }
    let (_, ws) = assemble_at_t(&model, RedundancyPolicy::DropDependentRows).unwrap();
    assert_eq!(ws.dependent_equations(&model).unwrap().len(), 3);
    // At its change point it is both: one rank more is lost there only.
    assert_singular(
        "revolutes at the change point",
        assemble_at_t(
            &parallelogram(0.0, true),
            RedundancyPolicy::DropDependentRows,
        ),
        &["pivot_o", "pin_a", "pin_b", "pivot_d"],
    );
}
