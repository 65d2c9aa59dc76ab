//! `expander export`: the model file of a case, for `mbs`.

use std::process::Command;

/// The file holds the 12 bodies, 18 joints of the spec, the brake driver,
/// one steam force per piston tabulated at the step angles, and one
/// analysis of `steps` rows; without steam it has no forces; with friction
/// its joints carry friction tables.
#[test]
fn export_writes_the_model_file_of_a_case() {
    let dir = std::env::temp_dir().join(format!("expander-export-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("expander.toml");
    let status = Command::new(env!("CARGO_BIN_EXE_expander"))
        .args([
            "export", "--rpm", "3000", "--fill", "30", "--steps", "72", "--out",
        ])
        .arg(&path)
        .status()
        .unwrap();
    assert!(status.success());
    let file = mbs::read(&path).unwrap();
    assert_eq!(file.bodies.len(), 12);
    assert_eq!(file.joints.len(), 18);
    assert_eq!(file.drivers.len(), 1);
    assert_eq!(file.forces.len(), 5);
    match &file.forces[0] {
        mbs::schema::ForceSpec::CoordinateTable { table, joint, .. } => {
            assert_eq!(joint, "shaft_bearing");
            assert_eq!(table.x.len(), 73);
            assert!(table.periodic);
        }
        other => panic!("{other:?}"),
    }
    let status = Command::new(env!("CARGO_BIN_EXE_expander"))
        .args(["export", "--rpm", "3000", "--no-steam", "--out"])
        .arg(dir.join("dry.json"))
        .status()
        .unwrap();
    assert!(status.success());
    let dry = mbs::read(&dir.join("dry.json")).unwrap();
    assert!(dry.forces.is_empty());
    let status = Command::new(env!("CARGO_BIN_EXE_expander"))
        .args(["export", "--rpm", "0", "--out"])
        .arg(dir.join("zero.toml"))
        .output()
        .unwrap();
    assert!(!status.status.success());
    assert!(String::from_utf8_lossy(&status.stderr).contains("needs a positive shaft speed"));
    // Friction goes into the joints' friction tables: a sleeve on the
    // plate bearing; ball friction adds the rods' spin locks.
    std::fs::write(
        dir.join("friction.toml"),
        "[tribology.plate_bearing]\nfriction_coefficient = 0.05\n[tribology.rod_plate_ball]\nfriction_coefficient = 0.1\n",
    )
    .unwrap();
    let status = Command::new(env!("CARGO_BIN_EXE_expander"))
        .args(["export", "--rpm", "3000", "--no-steam", "--params"])
        .arg(dir.join("friction.toml"))
        .arg("--out")
        .arg(dir.join("friction_model.toml"))
        .status()
        .unwrap();
    assert!(status.success());
    let file = mbs::read(&dir.join("friction_model.toml")).unwrap();
    assert_eq!(file.joints.len(), 18 + 5, "the joints and the spin locks");
    let with: Vec<(&str, mbs::schema::ContactSpec)> = file
        .joints
        .iter()
        .filter_map(|j| Some((j.name(), j.friction()?.contact?)))
        .collect();
    assert_eq!(with.len(), 6);
    assert_eq!(with[0], ("plate_bearing", mbs::schema::ContactSpec::Sleeve));
    assert!(with[1..].iter().all(
        |(name, c)| name.ends_with("_plate_ball") && *c == mbs::schema::ContactSpec::LoadedBall
    ));
    assert_eq!(file.outputs.friction.len(), 6);
}
