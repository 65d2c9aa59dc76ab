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

/// Every built-in kind is a file `type` of the name the library gives it,
/// and builds the library's joint, with its equation count.
#[test]
fn two_marker_kinds_build_the_library_joints() {
    for kind in JointKind::ALL {
        let name = kind.type_name();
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

/// The rows of the markdown table of `doc` whose header starts with
/// `header`: the cells of each row, trimmed.
fn doc_table(doc: &str, header: &str) -> Vec<Vec<String>> {
    let path = format!("{}/../../docs/{doc}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let start = text
        .find(header)
        .unwrap_or_else(|| panic!("{doc} has no table `{header}`"));
    text[start..]
        .lines()
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect()
}

/// The kinds named in backticks in a cell ("`revolute`, `cylindrical`").
fn named(cell: &str) -> Vec<&str> {
    cell.split('`').skip(1).step_by(2).collect()
}

/// The joint tables of docs/api.md and docs/model-files.md list every
/// built-in two-marker kind once, in the library's order, with its
/// equation count; the friction table gives each contact the kinds that
/// take it (in any order), and marks the kinds whose default it is.
#[test]
fn docs_list_every_joint_kind() {
    for (doc, header) in [
        ("api.md", "| shortcut | equations |"),
        ("model-files.md", "| `type` | equations |"),
    ] {
        let rows: Vec<(String, String)> = doc_table(doc, header)
            .into_iter()
            .map(|r| (named(&r[0]).join(","), r[1].clone()))
            .filter(|(n, _)| JointKind::ALL.iter().any(|k| k.type_name() == n))
            .collect();
        let kinds: Vec<(String, String)> = JointKind::ALL
            .iter()
            .map(|k| (k.type_name().to_string(), k.equation_count().to_string()))
            .collect();
        assert_eq!(rows, kinds, "{doc}: the table of joint kinds");
    }
    let contacts = doc_table("model-files.md", "| `contact` | joints |");
    assert_eq!(contacts.len(), multibody::FrictionContact::ALL.len());
    for row in contacts {
        let contact = named(&row[0])[0].replace('_', " ");
        let c = *multibody::FrictionContact::ALL
            .iter()
            .find(|c| c.name() == contact)
            .unwrap_or_else(|| panic!("model-files.md: no contact `{contact}`"));
        let lists = JointKind::ALL
            .iter()
            .map(|k| (k.type_name(), k.friction_contacts()))
            .chain([("gear", multibody::joint::gear::FRICTION_CONTACTS)]);
        let (mut takes, mut own) = (Vec::new(), Vec::new());
        for (kind, list) in lists {
            if list.contains(&c) {
                takes.push(kind);
            }
            if list.first() == Some(&c) {
                own.push(kind);
            }
        }
        let mut listed = named(&row[1]);
        listed.sort_unstable();
        takes.sort_unstable();
        assert_eq!(listed, takes, "model-files.md: the kinds of {contact}");
        let marked = row[1].contains("(its own)") || row[1].contains("(their own)");
        assert_eq!(
            marked,
            !own.is_empty(),
            "model-files.md: {contact}'s default"
        );
    }
}
