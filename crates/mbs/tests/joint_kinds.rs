//! Every joint kind of the schema builds the library's joint, with its
//! equations and coordinates; screws and differentials keep their relations.

use mbs::{parse, Format};
use multibody::JointKind;

/// A body on the ground through one joint of `kind` (markers at the
/// body's centre and the world origin, z axes crossing where the joint
/// needs them so).
fn one_joint(kind: &str) -> String {
    let turn = if kind == "universal" || kind == "perpendicular" {
        "orientation = { z_axis = [1.0, 0.0, 0.0] }"
    } else {
        ""
    };
    format!(
        r#"name = "{kind}"
[[bodies]]
name = "b"
mass = 1.0
inertia = [1.0, 1.0, 1.0]
[[markers]]
name = "on_b"
body = "b"
{turn}
[[markers]]
name = "origin"
body = "ground"
[[joints]]
type = "{kind}"
name = "j"
marker_i = "on_b"
marker_j = "origin"
"#
    )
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
    let screw = r#"name = "screw"
[[bodies]]
name = "nut"
mass = 1.0
inertia = [1.0, 1.0, 1.0]
[[markers]]
name = "on_nut"
body = "nut"
[[markers]]
name = "axis"
body = "ground"
[[joints]]
type = "cylindrical"
name = "thread"
marker_i = "on_nut"
marker_j = "axis"
[[joints]]
type = "screw"
name = "lead"
joint = "thread"
lead = 0.01
[[drivers]]
name = "turn"
joint = "thread"
coordinate = "rotation"
motion = { type = "constant_speed", rate = 3.0 }
[[analyses]]
type = "kinematics"
name = "k"
time = { end = 2.0, steps = 4 }
[outputs]
coordinates = ["thread"]
"#;
    let file = parse(screw, Format::Toml).unwrap();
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
        diff += &format!(
            "[[bodies]]\nname = \"{b}\"\nmass = 1.0\ninertia = [1.0, 1.0, 1.0]\n[[markers]]\nname = \"on_{b}\"\nbody = \"{b}\"\n[[markers]]\nname = \"axis_{b}\"\nbody = \"ground\"\n[[joints]]\ntype = \"revolute\"\nname = \"bearing_{b}\"\nmarker_i = \"on_{b}\"\nmarker_j = \"axis_{b}\"\n"
        );
    }
    diff += r#"[[joints]]
type = "differential"
name = "mean"
output_a = "bearing_a"
output_b = "bearing_b"
carrier = "bearing_c"
[[drivers]]
name = "drive_a"
joint = "bearing_a"
motion = { type = "constant_speed", rate = 1.0 }
[[drivers]]
name = "drive_b"
joint = "bearing_b"
motion = { type = "constant_speed", rate = 2.0 }
[[analyses]]
type = "kinematics"
name = "k"
time = { end = 1.0, steps = 2 }
[outputs]
coordinates = ["bearing_c"]
"#;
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
