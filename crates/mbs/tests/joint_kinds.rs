//! Every joint kind of the schema builds the library's joint, with its
//! equations and coordinates; screws and differentials keep their relations.

use mbs::{parse, Format};
use multibody::JointKind;

mod support;
use support::{body, constant_speed, joint, kinematics_of, marker};

/// A body on the ground through one joint of `kind` (markers at the
/// body's centre and the world origin, z axes crossing where the joint
/// needs them so).
fn one_joint(kind: &str) -> String {
    let turn = if kind == "universal" || kind == "perpendicular" {
        "orientation = { z_axis = [1.0, 0.0, 0.0] }\n"
    } else {
        ""
    };
    format!("name = \"{kind}\"\n")
        + &body("b", 1.0)
        + &marker("on_b", "b")
        + turn
        + &marker("origin", "ground")
        + &joint(kind, "j", "on_b", "origin")
}

/// The file's kind names are the library's kinds, with their equation
/// counts and coordinates.
#[test]
fn two_marker_kinds_build_the_library_joints() {
    let names = [
        ("ball", JointKind::Ball),
        ("revolute", JointKind::Revolute),
        ("prismatic", JointKind::Prismatic),
        ("universal", JointKind::Universal),
        ("cylindrical", JointKind::Cylindrical),
        ("fixed", JointKind::Fixed),
        ("planar", JointKind::Planar),
        ("in_line", JointKind::InLine),
        ("in_plane", JointKind::InPlane),
        ("orientation", JointKind::Orientation),
        ("parallel_axes", JointKind::ParallelAxes),
        ("perpendicular", JointKind::Perpendicular),
    ];
    assert_eq!(names.len(), JointKind::ALL.len());
    for (name, kind) in names {
        let file = parse(&one_joint(name), Format::Toml).unwrap();
        let built = mbs::build::build(&file, true).unwrap();
        let j = &built.model.joints()[0];
        assert_eq!(j.equations(), kind.equations(), "{name}");
        let report = mbs::check::check(&file).unwrap();
        assert_eq!(report.rank_dof, 6 - kind.equation_count() as i64, "{name}");
    }
}

/// A screw of lead 0.01 m on a cylindrical joint driven in rotation at
/// 3 rad/s advances x = lead theta / (2 pi); a differential of three
/// revolutes (outputs driven at 1 and 2 rad/s) turns its carrier at the
/// mean, 1.5 rad/s.
#[test]
fn screw_and_differential_relations_hold() {
    let screw = String::from("name = \"screw\"\n")
        + &body("nut", 1.0)
        + &marker("on_nut", "nut")
        + &marker("axis", "ground")
        + &joint("cylindrical", "thread", "on_nut", "axis")
        + "[[joints]]\ntype = \"screw\"\nname = \"lead\"\njoint = \"thread\"\nlead = 0.01\n"
        + &constant_speed("turn", "thread", Some("rotation"), 3.0)
        + &kinematics_of("thread", 2.0, 4);
    let file = parse(&screw, Format::Toml).unwrap();
    let r = &mbs::run::run_all(&file, &mut |_, _, _| {}).unwrap()[0];
    let (theta, x) = (
        r.column("thread.rotation_rad").unwrap(),
        r.column("thread.translation_m").unwrap(),
    );
    for k in 0..x.len() {
        assert!((x[k] - 0.01 * theta[k] / std::f64::consts::TAU).abs() < 1e-14);
    }
    assert!((theta[4] - 6.0).abs() < 1e-12);
    let mut diff = String::from("name = \"differential\"\n");
    for b in ["a", "b", "c"] {
        let (on, axis) = (format!("on_{b}"), format!("axis_{b}"));
        diff += &(body(b, 1.0)
            + &marker(&on, b)
            + &marker(&axis, "ground")
            + &joint("revolute", &format!("bearing_{b}"), &on, &axis));
    }
    diff += "[[joints]]\ntype = \"differential\"\nname = \"mean\"\n";
    diff += "output_a = \"bearing_a\"\noutput_b = \"bearing_b\"\ncarrier = \"bearing_c\"\n";
    diff += &constant_speed("drive_a", "bearing_a", None, 1.0);
    diff += &constant_speed("drive_b", "bearing_b", None, 2.0);
    diff += &kinematics_of("bearing_c", 1.0, 2);
    let file = parse(&diff, Format::Toml).unwrap();
    let r = &mbs::run::run_all(&file, &mut |_, _, _| {}).unwrap()[0];
    let (t, c) = (
        r.column("time_s").unwrap(),
        r.column("bearing_c.rotation_rad").unwrap(),
    );
    for k in 0..t.len() {
        assert!((c[k] - 1.5 * t[k]).abs() < 1e-12, "{} at {}", c[k], t[k]);
    }
}
