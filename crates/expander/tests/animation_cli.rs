//! `expander run --animate`: the `.glb` read back with the `gltf` crate
//! loops over the revolution, puts piston 1 where the table puts it at
//! every step, draws the bearings' forces as arrows, and its shapes follow
//! the geometry parameters. The files stay in the build's temporary folder
//! (`animation/`), where the browser check validates them.

mod support;

use expander::animate::{ForceArrows, Recording};
use expander::revolution::run_revolution_observed;
use expander::ExpanderParams;
use std::path::{Path, PathBuf};
use support::{expander, read_csv, stderr, temp_dir};

/// A store in memory for a recording's samples.
fn memory() -> Box<dyn animation::Store> {
    Box::new(std::io::Cursor::new(Vec::new()))
}

fn kept_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("animation")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.parent().unwrap()).unwrap();
    d
}

/// At 2000 rpm, 72 steps: the animation's times are the table's and one
/// more at the revolution's period (the loop), whose pose is the first;
/// piston 1's node is at the table's piston height at every step, to 1e-6
/// of the mechanism's size (0.3 m); the bearings' arrows are there.
#[test]
fn the_revolution_loops_with_piston_one_where_the_table_puts_it() {
    let out = kept_dir("expander");
    let o = expander(
        &[
            "run",
            "--rpm",
            "2000",
            "--fill",
            "45",
            "--steps",
            "72",
            "--animate",
        ],
        &out,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let (header, rows) = read_csv(&out.join("n2000_fill45.csv"));
    let col = |n: &str| header.iter().position(|c| c == n).unwrap();
    let g = gltf::Gltf::from_slice(&std::fs::read(out.join("animation.glb")).unwrap()).unwrap();
    let blob = g.blob.as_deref().unwrap();
    let names: Vec<&str> = g.nodes().filter_map(|n| n.name()).collect();
    for n in [
        "shaft",
        "plate",
        "rod1",
        "piston5",
        "ground",
        "force: shaft_bearing",
        "force: plate_bearing",
    ] {
        assert!(names.contains(&n), "{n} in {names:?}");
    }
    let animation = g.animations().next().unwrap();
    let period = 60.0 / 2000.0;
    for c in animation.channels() {
        let node = c.target().node().name().unwrap().to_string();
        let r = c.reader(|_| Some(blob));
        let times: Vec<f32> = r.read_inputs().unwrap().collect();
        assert_eq!(times.len(), rows.len() + 1);
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(times[k], row[col("time_s")] as f32);
        }
        assert!((times[rows.len()] as f64 - period).abs() < 1e-7 * period);
        if let gltf::animation::util::ReadOutputs::Translations(t) = r.read_outputs().unwrap() {
            let t: Vec<[f32; 3]> = t.collect();
            assert_eq!(t[0], t[rows.len()], "{node}: the loop closes");
            if node == "piston1" {
                for (k, row) in rows.iter().enumerate() {
                    let z = row[col("piston1.position_world_z_m")];
                    assert!((t[k][2] as f64 - z).abs() < 1e-6 * 0.3, "row {k}");
                }
            }
        }
    }
    assert!(out.join("animation.html").exists());
}

/// Without --animate the files are those of every run before animations.
#[test]
fn without_animate_no_animation_is_written() {
    let out = temp_dir("no-animation");
    let o = expander(
        &["run", "--rpm", "2000", "--fill", "45", "--steps", "12"],
        &out,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!out.join("animation.glb").exists());
}

/// A joint the expander does not have is refused by name; no file written.
#[test]
fn an_unknown_force_joint_is_refused() {
    let out = temp_dir("bad-force");
    let o = expander(
        &[
            "run",
            "--rpm",
            "2000",
            "--steps",
            "12",
            "--animate-forces",
            "crank",
        ],
        &out,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("\"crank\""), "{}", stderr(&o));
    assert!(!out.exists() || support::files_in(&out).is_empty());
}

/// The shapes of one step of a revolution at `params`: each body's shapes.
fn shapes(params: &ExpanderParams) -> Vec<(String, Vec<animation::Visual>)> {
    let mut scene = None;
    let mut p = params.clone();
    p.operation.steps_per_revolution = 4;
    run_revolution_observed(
        &p,
        |_, rec, model, state| {
            let r =
                scene.get_or_insert(Recording::new(&p, model, &ForceArrows::All, "x", memory())?);
            r.add(model, state, rec, rec.time_s)
        },
        |_, _| {},
    )
    .unwrap();
    let r = scene.unwrap();
    r.scene()
        .bodies
        .iter()
        .map(|b| (b.name.clone(), b.visuals.clone()))
        .collect()
}

fn cylinder(visual: &animation::Visual) -> (f64, f64) {
    match visual.shape {
        animation::Shape::Cylinder { radius, length } => (radius, length),
        ref s => panic!("{s:?}"),
    }
}

/// A longer rod draws a longer rod (to the piston's ball: l - 0.22 bore),
/// a wider bore wider pistons (radius bore / 2).
#[test]
fn a_change_of_geometry_changes_the_picture() {
    for (rod, bore) in [(0.2, 0.04), (0.26, 0.05)] {
        let mut p = ExpanderParams::default();
        p.geometry.rod_length_m = rod;
        p.steam.bore_m = bore;
        let s = shapes(&p);
        let rod1 = &s.iter().find(|(n, _)| n == "rod1").unwrap().1;
        let (_, length) = cylinder(&rod1[0]);
        assert!((length - (rod - 0.22 * bore)).abs() < 1e-12, "{length}");
        let piston = &s.iter().find(|(n, _)| n == "piston3").unwrap().1;
        let (radius, _) = cylinder(&piston[0]);
        assert!((radius - bore / 2.0).abs() < 1e-15);
    }
}

/// `expander free --animate`, one revolution: the animation's times are the
/// table's rows (no loop: a free run does not repeat), piston 1's node is
/// where the closed-form kinematics put it at the table's shaft angle, and
/// the shaft's node is turned by that angle about z, to 1e-6 of the
/// mechanism's size (0.3 m) at every row (the run's positions are on the
/// constraints to the projection's tolerance, far below that); the
/// bearings' arrows are there and the page's first signal is the speed.
#[test]
fn the_free_run_is_animated_at_its_rows() {
    let out = kept_dir("expander-free");
    let o = expander(
        &["free", "--fill", "15", "--revolutions", "1", "--animate"],
        &out,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let (header, rows) = read_csv(&out.join("free_fill15.csv"));
    assert_eq!(rows.len(), 360, "one row per degree");
    let col = |n: &str| header.iter().position(|c| c == n).unwrap();
    let g = gltf::Gltf::from_slice(&std::fs::read(out.join("animation.glb")).unwrap()).unwrap();
    let blob = g.blob.as_deref().unwrap();
    let names: Vec<&str> = g.nodes().filter_map(|n| n.name()).collect();
    for n in ["force: shaft_bearing", "force: plate_bearing", "piston1"] {
        assert!(names.contains(&n), "{n} in {names:?}");
    }
    let animation = g.animations().next().unwrap();
    assert_eq!(animation.name(), Some("free_fill15"));
    let geometry = expander::geometry::ExpanderGeometry::from_params(&ExpanderParams::default());
    let size = 0.3;
    let mut checked = 0;
    for c in animation.channels() {
        let node = c.target().node().name().unwrap().to_string();
        let r = c.reader(|_| Some(blob));
        let times: Vec<f32> = r.read_inputs().unwrap().collect();
        assert_eq!(times.len(), rows.len(), "{node}: one sample per row");
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(times[k], row[col("time_s")] as f32, "{node}: row {k}");
        }
        let phi = |k: usize| rows[k][col("phi_deg")].to_radians();
        match (node.as_str(), r.read_outputs().unwrap()) {
            ("piston1", gltf::animation::util::ReadOutputs::Translations(t)) => {
                for (k, t) in t.enumerate() {
                    let p = geometry.piston_ball(phi(k), 0);
                    let d = (0..3)
                        .map(|i| t[i] as f64 - p[i])
                        .map(|x| x * x)
                        .sum::<f64>();
                    assert!(d.sqrt() < 1e-6 * size, "row {k}: {t:?} against {p:?}");
                    checked += 1;
                }
            }
            ("shaft", gltf::animation::util::ReadOutputs::Rotations(q)) => {
                for (k, q) in q.into_f32().enumerate() {
                    // About z only, by the shaft angle.
                    assert!(q[0].abs() < 1e-6 && q[1].abs() < 1e-6, "row {k}: {q:?}");
                    let angle = 2.0 * (q[2] as f64).atan2(q[3] as f64);
                    let off = (angle - phi(k)).rem_euclid(std::f64::consts::TAU);
                    let off = off.min(std::f64::consts::TAU - off);
                    // A point at the mechanism's size from the axis moves by
                    // off * size.
                    assert!(off < 1e-6, "row {k}: {angle} against {}", phi(k));
                    checked += 1;
                }
            }
            _ => {}
        }
    }
    assert_eq!(checked, 2 * rows.len());
    let page = std::fs::read_to_string(out.join("animation.html")).unwrap();
    assert!(
        page.contains(r#""signals":[{"name":"speed_rpm""#),
        "the speed is plotted first"
    );
    assert!(
        page.contains(r#""period":null"#),
        "a free run does not loop"
    );
}

/// The animation does not change the free run: its table, summary and
/// figure are those of the run without it, byte for byte.
#[test]
fn animating_the_free_run_leaves_its_files_unchanged() {
    let plain = temp_dir("free-plain");
    let animated = temp_dir("free-animated");
    let args = ["free", "--fill", "45", "--revolutions", "2"];
    let o = expander(&args, &plain);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = expander(
        &[&args[..], &["--animate-forces", "all"]].concat(),
        &animated,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let files = support::files_in(&plain);
    assert_eq!(files.len(), 3, "{files:?}");
    for f in &files {
        assert_eq!(
            std::fs::read(plain.join(f)).unwrap(),
            std::fs::read(animated.join(f)).unwrap(),
            "{f}"
        );
    }
    let mut with = support::files_in(&animated);
    with.retain(|f| !files.contains(f));
    assert_eq!(with, ["animation.glb", "animation.html"]);
    let _ = std::fs::remove_dir_all(&plain);
    let _ = std::fs::remove_dir_all(&animated);
}

/// Every body's node in the free run's `.glb` is at the pose of the state
/// the run handed out at that row (to 1e-6 of the mechanism's size, the
/// rotation as the displacement of a point at that distance), and those
/// states are the rows': the same times and shaft angles, one per row, in
/// order.
#[test]
fn the_free_runs_nodes_are_its_states_poses() {
    use expander::free_running::{run_free_observed, SpeedSample};
    use multibody::{Model, State};
    let mut p = ExpanderParams::default();
    p.free_running.revolutions = 1;
    let mut rows = Vec::new();
    let mut states: Vec<(SpeedSample, State)> = Vec::new();
    let mut ids = Vec::new();
    let mut recording = None;
    let mut observe = |s: &SpeedSample, m: &Model, state: &State, rec: &expander::StepRecord| {
        let r = match recording.as_mut() {
            Some(r) => r,
            None => recording.insert(Recording::free_run(
                &p,
                m,
                &ForceArrows::Bearings,
                "free",
                memory(),
            )?),
        };
        r.add(m, state, rec, s.time_s)?;
        ids = m.body_ids().collect();
        states.push((*s, state.clone()));
        Ok(())
    };
    run_free_observed(
        &p,
        |s| {
            rows.push(*s);
            Ok(())
        },
        Some(&mut observe),
        |_, _| {},
    )
    .unwrap();
    let mut r = recording.unwrap();
    assert_eq!(states.len(), rows.len());
    for (k, ((s, st), row)) in states.iter().zip(&rows).enumerate() {
        assert_eq!(s.time_s, row.time_s, "row {k}");
        assert_eq!(s.phi_rad, row.phi_rad, "row {k}");
        assert_eq!(st.time, row.time_s, "row {k}: the state's time");
    }
    let size = r.size();
    let (glb, _) = r.files().unwrap();
    let scene = r.scene();
    let g = gltf::Gltf::from_slice(&glb).unwrap();
    let blob = g.blob.as_deref().unwrap();
    let animation = g.animations().next().unwrap();
    let mut bodies = 0;
    // The scene's bodies: the ground, then the model's in its order.
    assert_eq!(scene.bodies.len(), ids.len() + 1);
    for (b, &model_body) in scene.bodies[1..].iter().zip(&ids) {
        let mut seen = 0;
        for c in animation
            .channels()
            .filter(|c| c.target().node().name() == Some(&b.name))
        {
            let reader = c.reader(|_| Some(blob));
            match reader.read_outputs().unwrap() {
                gltf::animation::util::ReadOutputs::Translations(t) => {
                    for (k, t) in t.enumerate() {
                        let want = states[k].1.position_w(model_body).unwrap();
                        let d = (0..3).map(|i| (t[i] as f64 - want[i]).powi(2)).sum::<f64>();
                        assert!(d.sqrt() < 1e-6 * size, "{}: row {k}", b.name);
                    }
                    seen += 1;
                }
                gltf::animation::util::ReadOutputs::Rotations(q) => {
                    for (k, q) in q.into_f32().enumerate() {
                        let want = states[k].1.rot_wb(model_body).unwrap();
                        let got =
                            nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
                                q[3] as f64,
                                q[0] as f64,
                                q[1] as f64,
                                q[2] as f64,
                            ));
                        assert!(
                            got.angle_to(&want) * size < 1e-6 * size,
                            "{}: row {k}",
                            b.name
                        );
                    }
                    seen += 1;
                }
                _ => {}
            }
        }
        assert_eq!(seen, 2, "{}: a translation and a rotation channel", b.name);
        bodies += 1;
    }
    assert!(bodies >= 12, "{bodies} bodies");
}

/// `--animate` with `--inputs` is refused before anything is written.
#[test]
fn a_free_run_with_inputs_is_not_animated() {
    let out = temp_dir("free-inputs-animate");
    let table = temp_dir("free-inputs-table.csv");
    std::fs::write(&table, "time_s,load_torque_nm\n0,1\n").unwrap();
    let o = expander(
        &[
            "free",
            "--inputs",
            table.to_str().unwrap(),
            "--until",
            "0.01",
            "--animate",
        ],
        &out,
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--animate"), "{}", stderr(&o));
    assert!(!out.exists());
    let _ = std::fs::remove_file(&table);
}
