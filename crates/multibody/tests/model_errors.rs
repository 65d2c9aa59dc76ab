//! Every modelling mistake is an `Err` (never a panic), of the right variant,
//! whose message names the element at fault.

use multibody::analysis::{assemble, AssemblyOptions};
use multibody::math::Mat3;
use multibody::{
    Body, BodyId, DrivenCoordinate, ForceElement, GearPair, JointKind, MarkerId, ModelBuilder,
    MotionProfile, MultibodyError, Rot, State, Vec3, Workspace,
};
use std::sync::Arc;

/// The error of `r`, checking that its message names every string of `names`.
fn error_naming<T: std::fmt::Debug>(r: multibody::Result<T>, names: &[&str]) -> MultibodyError {
    let e = r.expect_err("expected an error");
    let text = e.to_string();
    for n in names {
        assert!(text.contains(n), "message {text:?} does not name {n:?}");
    }
    e
}

fn body(name: &str) -> Body {
    Body::new(name, 1.0, [0.1, 0.1, 0.1])
}

/// A marker named `name` at the origin of `body`'s frame, unturned.
fn marker(b: &mut ModelBuilder, name: &str, body: BodyId) -> MarkerId {
    b.add_marker(name, body, Vec3::zeros(), Rot::identity())
        .unwrap()
}

/// The error of `r`, naming every string of `names`: a duplicate name of
/// an element of `kind`.
fn duplicate<T: std::fmt::Debug>(r: multibody::Result<T>, names: &[&str], kind: &str) {
    let e = error_naming(r, names);
    assert!(
        matches!(e, MultibodyError::DuplicateName { kind: k, .. } if k == kind),
        "{e:?}"
    );
}

/// The error of `r`, naming `kind`: a handle of kind `kind` of another model.
fn foreign<T: std::fmt::Debug>(r: multibody::Result<T>, kind: &str) {
    let e = error_naming(r, &[kind]);
    assert!(
        matches!(e, MultibodyError::ForeignObject { kind: k, .. } if k == kind),
        "{e:?}"
    );
}

/// The assembly of the model `b` builds fails, naming as the worst
/// equations only joints of `joints`; returns the largest residual.
fn failed_assembly(b: ModelBuilder, joints: &[&str]) -> f64 {
    let model = b.build().unwrap();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let r = assemble(&model, &mut state, &mut ws, &AssemblyOptions::default());
    let e = error_naming(r, &[]);
    let text = e.to_string();
    match e {
        MultibodyError::AssemblyFailed {
            max_residual,
            worst,
            ..
        } => {
            assert!(!worst.is_empty(), "{text}");
            for eq in &worst {
                assert!(joints.contains(&eq.element.as_str()), "{text}");
                assert!(text.contains(&eq.element));
            }
            max_residual
        }
        other => panic!("expected AssemblyFailed, got {other:?}: {text}"),
    }
}

fn invalid(e: &MultibodyError, el: &str, nm: &str, par: &str) {
    match e {
        MultibodyError::InvalidParameter {
            element,
            name,
            parameter,
            ..
        } => {
            assert_eq!(*element, el, "{e}");
            assert_eq!(name, nm, "{e}");
            assert_eq!(*parameter, par, "{e}");
        }
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

#[test]
fn duplicate_names() {
    let mut b = ModelBuilder::new();
    let link = b.add_body(body("link")).unwrap();
    let e = error_naming(b.add_body(body("link")), &["link", "body"]);
    assert!(
        matches!(e, MultibodyError::DuplicateName { kind: "body", ref name } if name == "link")
    );
    // "ground" is taken by the ground.
    duplicate(b.add_body(body("ground")), &["ground"], "body");

    let m1 = marker(&mut b, "pin", link);
    duplicate(
        b.add_marker("pin", link, Vec3::x(), Rot::identity()),
        &["pin", "marker"],
        "marker",
    );
    duplicate(
        b.add_axis_marker("pin", b.ground(), Vec3::zeros(), Vec3::z()),
        &["pin"],
        "marker",
    );

    let g1 = marker(&mut b, "g1", BodyId::GROUND);
    let j = b.revolute("hinge", m1, g1).unwrap();
    duplicate(b.ball("hinge", m1, g1), &["hinge", "joint"], "joint");

    let profile = MotionProfile::ConstantVelocity {
        initial: 0.0,
        rate: 1.0,
    };
    b.add_driver("motor", j, DrivenCoordinate::Rotation, profile.clone())
        .unwrap();
    duplicate(
        b.add_driver("motor", j, DrivenCoordinate::Rotation, profile),
        &["motor", "driver"],
        "driver",
    );

    let torque = || ForceElement::BodyTorque {
        body: link,
        torque_w: Arc::new(|_, _| Vec3::zeros()),
    };
    b.add_force("brake", torque()).unwrap();
    duplicate(b.add_force("brake", torque()), &["brake", "force"], "force");

    // Names of different kinds do not clash.
    b.add_marker("link", link, Vec3::zeros(), Rot::identity())
        .unwrap();
    // Empty names are refused.
    let e = error_naming(b.add_body(body("  ")), &["name"]);
    invalid(&e, "body", "  ", "name");
    b.build().unwrap();
}

#[test]
fn unknown_names() {
    let mut b = ModelBuilder::new();
    let link = b.add_body(body("link")).unwrap();
    let m = marker(&mut b, "pin", link);
    let g = marker(&mut b, "pivot", BodyId::GROUND);
    let j = b.revolute("hinge", m, g).unwrap();
    let d = b
        .add_driver(
            "motor",
            j,
            DrivenCoordinate::Rotation,
            MotionProfile::ConstantVelocity {
                initial: 0.0,
                rate: 1.0,
            },
        )
        .unwrap();
    let model = b.build().unwrap();
    // Known names resolve.
    assert_eq!(model.body_by_name("link").unwrap(), link);
    assert_eq!(model.body_by_name("ground").unwrap(), BodyId::GROUND);
    assert_eq!(model.marker_by_name("pin").unwrap(), m);
    assert_eq!(model.joint_by_name("hinge").unwrap(), j);
    assert_eq!(model.driver_by_name("motor").unwrap(), d);
    // Unknown ones are errors naming what was looked for.
    for (kind, e) in [
        (
            "body",
            error_naming(model.body_by_name("lnk"), &["lnk", "body"]),
        ),
        (
            "marker",
            error_naming(model.marker_by_name("pn"), &["pn", "marker"]),
        ),
        (
            "joint",
            error_naming(model.joint_by_name("hnge"), &["hnge", "joint"]),
        ),
        (
            "driver",
            error_naming(model.driver_by_name("mtr"), &["mtr", "driver"]),
        ),
        // Lookups are by exact name, per kind.
        ("body", error_naming(model.body_by_name("pin"), &["pin"])),
    ] {
        assert!(
            matches!(e, MultibodyError::UnknownName { kind: k, .. } if k == kind),
            "{e:?}"
        );
    }
}

#[test]
fn foreign_handles() {
    let mut big = ModelBuilder::new();
    let mut last_body = BodyId::GROUND;
    let mut last_marker = None;
    for k in 0..3 {
        last_body = big.add_body(body(&format!("b{k}"))).unwrap();
        last_marker = Some(
            big.add_marker(&format!("m{k}"), last_body, Vec3::zeros(), Rot::identity())
                .unwrap(),
        );
    }
    let mut small = ModelBuilder::new();
    foreign(
        small.add_marker("m", last_body, Vec3::zeros(), Rot::identity()),
        "body",
    );
    let g = marker(&mut small, "g", BodyId::GROUND);
    foreign(small.ball("j", last_marker.unwrap(), g), "marker");
}

#[test]
fn self_joints() {
    let mut b = ModelBuilder::new();
    let link = b.add_body(body("link")).unwrap();
    let m1 = marker(&mut b, "a", link);
    let m2 = b.add_marker("b", link, Vec3::x(), Rot::identity()).unwrap();
    let e = error_naming(b.revolute("loop", m1, m2), &["loop", "link"]);
    assert!(
        matches!(e, MultibodyError::SelfJoint { ref joint, ref body } if joint == "loop" && body == "link")
    );
    // Ground to ground too.
    let g1 = marker(&mut b, "g1", BodyId::GROUND);
    let g2 = b
        .add_marker("g2", b.ground(), Vec3::x(), Rot::identity())
        .unwrap();
    let e = error_naming(b.ball("anchor", g1, g2), &["anchor", "ground"]);
    assert!(matches!(e, MultibodyError::SelfJoint { .. }));
    // A gear pair whose two gears are one body.
    let e = error_naming(
        b.gear(
            "mesh",
            GearPair {
                carrier_axis_1: g1,
                gear_1: m1,
                carrier_axis_2: g2,
                gear_2: m2,
                pitch_point_b: Vec3::new(0.5, 0.0, 0.0),
            },
        ),
        &["mesh", "link"],
    );
    assert!(matches!(e, MultibodyError::SelfJoint { .. }));
}

#[test]
fn bad_mass_and_inertia() {
    let mut b = ModelBuilder::new();
    for mass in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = error_naming(
            b.add_body(Body::new("heavy", mass, [0.1, 0.1, 0.1])),
            &["heavy", "mass"],
        );
        invalid(&e, "body", "heavy", "mass");
    }
    let mut j = Mat3::from_diagonal(&Vec3::new(0.1, 0.1, 0.1));
    j[(0, 1)] = 0.01; // j[(1, 0)] stays 0
    let e = error_naming(
        b.add_body(Body::with_inertia_tensor("skew", 1.0, j)),
        &["skew", "inertia", "symmetric"],
    );
    invalid(&e, "body", "skew", "inertia");
    // Symmetric, positive diagonal, but eigenvalues -0.1, 0.3, 0.1.
    let j = Mat3::new(0.1, 0.2, 0.0, 0.2, 0.1, 0.0, 0.0, 0.0, 0.1);
    let e = error_naming(
        b.add_body(Body::with_inertia_tensor("indefinite", 1.0, j)),
        &["indefinite", "positive definite"],
    );
    invalid(&e, "body", "indefinite", "inertia");
    let e = error_naming(
        b.add_body(Body::new("flat", 1.0, [0.0, 0.1, 0.1])),
        &["flat", "positive definite"],
    );
    invalid(&e, "body", "flat", "inertia");
    let e = error_naming(
        b.add_body(Body::new("impossible", 1.0, [0.1, 0.1, 0.3])),
        &["impossible", "triangle"],
    );
    invalid(&e, "body", "impossible", "inertia");
    let e = error_naming(
        b.add_body(Body::new("nan_inertia", 1.0, [0.1, f64::NAN, 0.1])),
        &["nan_inertia", "inertia"],
    );
    invalid(&e, "body", "nan_inertia", "inertia");
    let e = error_naming(
        b.add_body(body("lost").at(Vec3::new(f64::NAN, 0.0, 0.0), Rot::identity())),
        &["lost"],
    );
    invalid(&e, "body", "lost", "initial state");
    // The limit case of the triangle inequality, a flat plate (J3 = J1 + J2),
    // is accepted.
    b.add_body(Body::new("plate", 1.0, [0.1, 0.2, 0.3]))
        .unwrap();
    // Nothing was added by the failures.
    let model = b.build().unwrap();
    assert_eq!(model.bodies().len(), 1);
}

#[test]
fn bad_markers() {
    let mut b = ModelBuilder::new();
    let link = b.add_body(body("link")).unwrap();
    for axis in [
        Vec3::zeros(),
        Vec3::new(f64::NAN, 0.0, 1.0),
        Vec3::new(1e-15, 0.0, 0.0),
    ] {
        let e = error_naming(
            b.add_axis_marker("spindle", link, Vec3::zeros(), axis),
            &["spindle", "axis"],
        );
        invalid(&e, "marker", "spindle", "axis");
    }
    for p in [
        Vec3::new(0.0, f64::NAN, 0.0),
        Vec3::new(0.0, 0.0, f64::INFINITY),
    ] {
        let e = error_naming(
            b.add_marker("nowhere", link, p, Rot::identity()),
            &["nowhere"],
        );
        invalid(&e, "marker", "nowhere", "placement");
    }
    // A failed marker did not claim its name.
    b.add_axis_marker("spindle", link, Vec3::zeros(), Vec3::new(0.0, 2.0, 0.0))
        .unwrap();
    b.add_marker("nowhere", link, Vec3::zeros(), Rot::identity())
        .unwrap();
}

#[test]
fn bad_drivers() {
    let mut b = ModelBuilder::new();
    let link = b.add_body(body("link")).unwrap();
    let (m1, m2, m3, m4) = (
        marker(&mut b, "m1", link),
        marker(&mut b, "m2", link),
        marker(&mut b, "m3", link),
        marker(&mut b, "m4", link),
    );
    let g = marker(&mut b, "g", BodyId::GROUND);
    let ball = b.ball("socket", m1, g).unwrap();
    let rev = b.revolute("hinge", m2, g).unwrap();
    let pri = b.prismatic("slide", m3, g).unwrap();
    let uni = b.add_joint("cardan", JointKind::Universal, m4, g).unwrap();
    let cv = || MotionProfile::ConstantVelocity {
        initial: 0.0,
        rate: 1.0,
    };
    for (joint, name, kind, coord) in [
        (ball, "socket", "ball", DrivenCoordinate::Rotation),
        (ball, "socket", "ball", DrivenCoordinate::Translation),
        (rev, "hinge", "revolute", DrivenCoordinate::Translation),
        (pri, "slide", "prismatic", DrivenCoordinate::Rotation),
        (uni, "cardan", "universal", DrivenCoordinate::Rotation),
    ] {
        let e = error_naming(
            b.add_driver("motor", joint, coord, cv()),
            &["motor", name, kind],
        );
        assert!(
            matches!(e, MultibodyError::InvalidCoordinate { element: "driver", name: ref driver, ref joint, kind: k, .. }
                if driver == "motor" && joint == name && k == kind),
            "{e:?}"
        );
    }
    let e = error_naming(
        b.add_driver(
            "runaway",
            rev,
            DrivenCoordinate::Rotation,
            MotionProfile::ConstantVelocity {
                initial: 0.0,
                rate: f64::NAN,
            },
        ),
        &["runaway"],
    );
    invalid(&e, "driver", "runaway", "motion");
    // The failures did not claim the name.
    b.add_driver("motor", rev, DrivenCoordinate::Rotation, cv())
        .unwrap();
}

#[test]
fn bad_forces_and_gravity() {
    let mut b = ModelBuilder::new();
    let link = b.add_body(body("link")).unwrap();
    let m = marker(&mut b, "m", link);
    let g = marker(&mut b, "g", BodyId::GROUND);
    for (k, c, l0, par) in [
        (-1.0, 0.0, 0.1, "stiffness"),
        (1.0, f64::NAN, 0.1, "damping"),
        (1.0, 0.0, -0.1, "free length"),
    ] {
        let e = error_naming(
            b.add_force(
                "spring",
                ForceElement::SpringDamper {
                    marker_i: m,
                    marker_j: g,
                    stiffness: k,
                    damping: c,
                    free_length: l0,
                },
            ),
            &["spring", par],
        );
        invalid(&e, "force", "spring", par);
    }
    b.gravity(Vec3::new(0.0, 0.0, f64::NAN));
    let e = error_naming(b.build(), &["gravity"]);
    invalid(&e, "model", "model", "gravity");
}

#[test]
fn inconsistent_gears() {
    let mut b = ModelBuilder::new();
    let g1 = b.add_body(body("gear_1")).unwrap();
    let g2 = b
        .add_body(body("gear_2").at(Vec3::new(0.1, 0.0, 0.0), Rot::identity()))
        .unwrap();
    let carrier = b.add_body(body("carrier")).unwrap();
    let id = Rot::identity();
    let a1 = b.add_marker("a1", b.ground(), Vec3::zeros(), id).unwrap();
    let a2 = b
        .add_marker("a2", b.ground(), Vec3::new(0.1, 0.0, 0.0), id)
        .unwrap();
    let c2 = b.add_marker("c2", carrier, Vec3::zeros(), id).unwrap();
    let h1 = b.add_marker("h1", g1, Vec3::zeros(), id).unwrap();
    let h2 = b.add_marker("h2", g2, Vec3::zeros(), id).unwrap();
    let pair = |c: Vec3| GearPair {
        carrier_axis_1: a1,
        gear_1: h1,
        carrier_axis_2: a2,
        gear_2: h2,
        pitch_point_b: c,
    };
    // Off the plane of the two axes: the tangents are not parallel.
    let e = error_naming(
        b.gear("mesh", pair(Vec3::new(0.04, 0.02, 0.0))),
        &["mesh", "gear geometry", "not parallel"],
    );
    invalid(&e, "joint", "mesh", "gear geometry");
    // On a gear axis: zero pitch radius.
    let e = error_naming(
        b.gear("mesh", pair(Vec3::new(0.0, 0.0, 0.05))),
        &["mesh", "axis"],
    );
    invalid(&e, "joint", "mesh", "gear geometry");
    let e = error_naming(
        b.gear("mesh", pair(Vec3::new(f64::NAN, 0.0, 0.0))),
        &["mesh"],
    );
    invalid(&e, "joint", "mesh", "gear geometry");
    // The two axis markers must be on one carrier.
    let mut p = pair(Vec3::new(0.04, 0.0, 0.0));
    p.carrier_axis_2 = c2;
    let e = error_naming(b.gear("mesh", p), &["mesh", "carrier", "ground"]);
    invalid(&e, "joint", "mesh", "gear geometry");
    // A gear cannot be its own carrier.
    let mut p = pair(Vec3::new(0.04, 0.0, 0.0));
    p.gear_1 = h1;
    p.gear_2 = b.add_marker("c2b", carrier, Vec3::zeros(), id).unwrap();
    p.carrier_axis_1 = c2;
    p.carrier_axis_2 = b
        .add_marker("c2c", carrier, Vec3::new(0.1, 0.0, 0.0), id)
        .unwrap();
    let e = error_naming(b.gear("mesh", p), &["mesh"]);
    invalid(&e, "joint", "mesh", "gear geometry");
    // The consistent pair is accepted under the name the failures did not take.
    b.gear("mesh", pair(Vec3::new(0.04, 0.0, 0.0))).unwrap();
}

#[test]
fn infeasible_assembly_names_the_joints() {
    // A rod of length 0.5 between two ground points 1.0 apart, ball-jointed at
    // both ends: no configuration closes. Newton must give up with
    // AssemblyFailed naming the joints whose residuals remain.
    let mut b = ModelBuilder::new();
    let rod = b
        .add_body(Body::new("rod", 1.0, [0.02, 0.02, 0.001]).at(
            Vec3::new(0.5, 0.1, 0.0),
            Rot::from_axis_angle(&Vec3::y_axis(), 1.5),
        ))
        .unwrap();
    let id = Rot::identity();
    let ra = b
        .add_marker("rod_a", rod, Vec3::new(0.0, 0.0, -0.25), id)
        .unwrap();
    let rb = b
        .add_marker("rod_b", rod, Vec3::new(0.0, 0.0, 0.25), id)
        .unwrap();
    let ga = b
        .add_marker("ground_a", b.ground(), Vec3::zeros(), id)
        .unwrap();
    let gb = b
        .add_marker("ground_b", b.ground(), Vec3::new(1.0, 0.0, 0.0), id)
        .unwrap();
    b.ball("left_ball", ra, ga).unwrap();
    b.ball("right_ball", rb, gb).unwrap();
    let max_residual = failed_assembly(b, &["left_ball", "right_ball"]);
    // The gap is 0.5 m; the residual cannot be below a quarter of it
    // along the line (split between the two balls at best).
    assert!(max_residual >= 0.2, "{max_residual}");
}

#[test]
fn infeasible_crank_assembly_names_the_joints() {
    // Non-redundant variant: a crank of radius 0.1 about z at the origin, and a
    // rod of length 0.3 ball-jointed to the crank pin and to a ground point 1.0
    // away: the pin can come no closer than 0.9, the rod reaches 0.3.
    let mut b = ModelBuilder::new();
    let crank = b
        .add_body(
            Body::new("crank", 1.0, [0.01, 0.01, 0.015])
                .at(Vec3::new(0.05, 0.0, 0.0), Rot::identity()),
        )
        .unwrap();
    let rod = b
        .add_body(Body::new("rod", 1.0, [0.02, 0.02, 0.001]).at(
            Vec3::new(0.4, 0.05, 0.0),
            Rot::from_axis_angle(&Vec3::y_axis(), 1.5),
        ))
        .unwrap();
    let id = Rot::identity();
    let c_o = b
        .add_marker("crank_o", crank, Vec3::new(-0.05, 0.0, 0.0), id)
        .unwrap();
    let c_a = b
        .add_marker("crank_a", crank, Vec3::new(0.05, 0.0, 0.0), id)
        .unwrap();
    let r_a = b
        .add_marker("rod_a", rod, Vec3::new(0.0, 0.0, -0.15), id)
        .unwrap();
    let r_b = b
        .add_marker("rod_b", rod, Vec3::new(0.0, 0.0, 0.15), id)
        .unwrap();
    let g_o = b.add_marker("g_o", b.ground(), Vec3::zeros(), id).unwrap();
    let g_b = b
        .add_marker("g_b", b.ground(), Vec3::new(1.0, 0.0, 0.0), id)
        .unwrap();
    b.revolute("crank_pivot", c_o, g_o).unwrap();
    b.ball("big_end", r_a, c_a).unwrap();
    b.ball("anchor", r_b, g_b).unwrap();
    failed_assembly(b, &["crank_pivot", "big_end", "anchor"]);
}
