//! The 12-body mechanism of the spec as one model-file description (the
//! schema of the `mbs` crate): the `model` module builds the model from it
//! with the code `mbs` uses, and `expander export` writes it.
//!
//! Bodies: shaft Z (with its counterweights, if any: `crate::balancing`),
//! wobble plate W, N piston rods, N pistons. Joints:
//! `shaft_bearing` (revolute shaft-ground at O about world z, with the `brake`
//! driver), `plate_bearing` (revolute plate-shaft at O about T z), `gear`
//! (1:1 nutating bevel pair plate / crank case, carrier = shaft, tooth force at
//! the pitch point C), `rod{k}_plate_ball`, `rod{k}_piston_ball` and
//! `piston{k}_cylinder` (prismatic along world z), k = 1..N, and with ball
//! friction the rods' spin locks `rod{k}_spin_lock` (`crate::interface::friction`).
//! Gravity along -z. Numbers are the model's own doubles (orientations as
//! exact quaternions), so that the model built from the description is the
//! one built element by element.
//!
//! Joint bodies are ordered so that every reaction is reported as the spec asks:
//! ON the shaft BY the ground, ON the plate BY the shaft, ON the plate BY the
//! crank-case gear, ON rod k BY the plate, ON rod k BY piston k, ON piston k
//! BY its cylinder.
//!
//! Forces and motions that the schema cannot hold have a file form here,
//! which the `model` module replaces by name with the law itself
//! ([`mbs::build::Laws`]): the steam force `steam{k}` on each piston at its
//! ball centre is a force along ground -z tabulated against the shaft
//! bearing's angle at the step angles of the run (`steps_per_revolution`
//! points and the closing one, periodic, linear), so that at every step of
//! a revolution the table gives the gas force of
//! [`crate::steam::SteamModel::gas_force_n`] exactly (the file that
//! `export` writes; the model the expander builds for itself, whose laws
//! replace the tables, holds a one-point stand-in instead, so that its
//! memory does not grow with the step count); the quasi-static
//! sweep's brake motion (phi = t at rest) is phi = t; a free run's brake
//! torque is a zero torque on the shaft. Friction: each interface with a
//! coefficient puts its law on its joint as a friction table, which is the
//! law itself. At a constant speed the description also holds its analysis
//! (inverse dynamics at the step angles) and outputs (every joint's reaction
//! in world, the brake torque and the friction of the joints with friction).

use crate::balancing::MassProperties;
use crate::error::ExpanderError;
use crate::geometry::ExpanderGeometry;
use crate::interface::friction::{holds_rod_spin, with_friction, SpinLock};
use crate::params::{BrakeLaw, ExpanderParams};
use crate::steam::SteamModel;
use mbs::schema::*;
use multibody::math::{frame_from_z_axis, Mat3};
use multibody::{Rot, Vec3};
use nalgebra::UnitQuaternion;
use std::f64::consts::TAU;

/// How the shaft is held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShaftDrive {
    /// The ideal engine brake: the shaft angle is prescribed, phi = omega t.
    ConstantSpeed {
        /// Shaft speed [rad/s].
        omega: f64,
    },
    /// A quasi-static sweep at zero speed: the shaft angle equals the time
    /// variable (phi = t rad) with zero velocity and acceleration, so each step
    /// is a configuration at rest.
    QuasiStatic,
    /// No driver: the shaft turns freely, loaded by a brake law, with a flywheel.
    Free {
        /// A thin disc's inertia about the shaft axis [kg m^2] (half of it is
        /// added about the transverse axes).
        flywheel_inertia_kgm2: f64,
        /// The brake torque law.
        brake: BrakeLaw,
    },
}

/// The name of the brake: the shaft bearing's driver, or a free run's torque.
pub const BRAKE: &str = "brake";

/// The name of the steam force on piston k (1-based).
pub fn steam_force_name(k: usize) -> String {
    format!("steam{k}")
}

fn a3(v: &Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn quaternion(r: &Rot) -> Option<Orientation> {
    let q = r.quaternion();
    if *r == Rot::identity() {
        None
    } else {
        Some(Orientation::Quaternion([q.w, q.i, q.j, q.k]))
    }
}

fn rot(m: nalgebra::Rotation3<f64>) -> Rot {
    UnitQuaternion::from_rotation_matrix(&m)
}

/// A marker of `body` at `at` (body frame, from the centre of mass), aligned with the body.
fn point(name: &str, body: &str, at: Vec3) -> MarkerSpec {
    marker(name, body, at, None)
}

fn marker(name: &str, body: &str, at: Vec3, orientation: Option<Orientation>) -> MarkerSpec {
    MarkerSpec {
        name: name.into(),
        body: body.into(),
        position: a3(&at),
        orientation,
    }
}

/// A body of principal moments `inertia` about its own axes.
fn body(name: &str, mass: f64, inertia: [f64; 3], position: Vec3, orientation: Rot) -> BodySpec {
    BodySpec {
        name: name.into(),
        mass,
        inertia: Some(inertia),
        inertia_axes: None,
        inertia_tensor: None,
        position: a3(&position),
        orientation: quaternion(&orientation),
        velocity: [0.0; 3],
        angular_velocity: [0.0; 3],
        visual: Vec::new(),
    }
}

/// A body of inertia tensor `inertia` (its principal moments when the
/// tensor is diagonal, as written for a shaft without counterweights).
fn body_with_tensor(name: &str, mass: f64, inertia: &Mat3, position: Vec3) -> BodySpec {
    let diagonal = (0..3).all(|r| (0..3).all(|c| r == c || inertia[(r, c)] == 0.0));
    let mut spec = body(
        name,
        mass,
        [inertia[(0, 0)], inertia[(1, 1)], inertia[(2, 2)]],
        position,
        Rot::identity(),
    );
    if !diagonal {
        spec.inertia = None;
        spec.inertia_tensor = Some([0, 1, 2].map(|r| [0, 1, 2].map(|c| inertia[(r, c)])));
    }
    spec
}

fn pair(name: &str, marker_i: &str, marker_j: &str) -> PairJoint {
    PairJoint {
        name: name.into(),
        marker_i: marker_i.into(),
        marker_j: marker_j.into(),
        friction: None,
    }
}

/// The description of the mechanism of `params` held by `drive`, at
/// phi = 0 (piston 1 at top dead centre), for parameters already validated.
pub fn description(params: &ExpanderParams, drive: ShaftDrive) -> Result<ModelFile, ExpanderError> {
    description_with(params, drive, SteamTables::AtEveryStep)
}

/// How the description writes the steam forces' file form.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SteamTables {
    /// The gas force at every step angle: the file form `export` writes.
    AtEveryStep,
    /// The gas force at phi = 0 only (a constant periodic table): for a
    /// model whose steam laws are attached by name and replace the table,
    /// so that a run's memory does not grow with its step count.
    StandIn,
}

/// [`description`] with the steam forces' file form chosen.
pub(crate) fn description_with(
    params: &ExpanderParams,
    drive: ShaftDrive,
    tables: SteamTables,
) -> Result<ModelFile, ExpanderError> {
    let g = ExpanderGeometry::from_params(params);
    let steam = SteamModel::from_params(params);
    let bp = &params.bodies;
    let n = g.piston_count;
    let steps = params.operation.steps_per_revolution;
    let mut bodies = Vec::new();
    let mut markers = Vec::new();
    let mut joints = Vec::new();
    let mut forces = Vec::new();

    // Shaft: frame Rz(phi), centre of mass on the axis unless counterweights move it.
    let mut shaft_inertia = bp.shaft.inertia_kgm2;
    if let ShaftDrive::Free {
        flywheel_inertia_kgm2,
        ..
    } = drive
    {
        // A thin disc on the axis: J about the axis, J / 2 about a diameter.
        shaft_inertia[0] += 0.5 * flywheel_inertia_kgm2;
        shaft_inertia[1] += 0.5 * flywheel_inertia_kgm2;
        shaft_inertia[2] += flywheel_inertia_kgm2;
    }
    let shaft = MassProperties {
        mass_kg: bp.shaft.mass_kg,
        com_b: Vec3::new(0.0, 0.0, g.shaft_com_z_m),
        inertia_b: Mat3::from_diagonal(&Vec3::from(shaft_inertia)),
    }
    .with_counterweights(&bp.counterweights);
    let shaft_com = shaft.com_b;
    bodies.push(body_with_tensor(
        "shaft",
        shaft.mass_kg,
        &shaft.inertia_b,
        shaft_com,
    ));
    markers.push(point("shaft_at_o", "shaft", -shaft_com));
    markers.push(point("ground_at_o", "ground", Vec3::zeros()));
    joints.push(JointSpec::Revolute(pair(
        "shaft_bearing",
        "shaft_at_o",
        "ground_at_o",
    )));

    // Plate: W = Rz(phi) Rx(alpha) Rz(-phi), Rx(alpha) at phi = 0.
    let w0 = rot(g.plate_rotation(0.0));
    let plate_com = w0 * Vec3::new(0.0, 0.0, g.plate_com_z_m);
    bodies.push(body(
        "plate",
        bp.plate.mass_kg,
        bp.plate.inertia_kgm2,
        plate_com,
        w0,
    ));
    markers.push(point(
        "plate_at_o",
        "plate",
        Vec3::new(0.0, 0.0, -g.plate_com_z_m),
    ));
    let tilt = rot(nalgebra::Rotation3::from_axis_angle(
        &Vec3::x_axis(),
        g.tilt_rad,
    ));
    markers.push(marker(
        "shaft_tilted_at_o",
        "shaft",
        -shaft_com,
        quaternion(&tilt),
    ));
    joints.push(JointSpec::Revolute(pair(
        "plate_bearing",
        "plate_at_o",
        "shaft_tilted_at_o",
    )));

    // Gear: plate (gear 1) on T z, crank case (gear 2) on world z, carrier = shaft.
    joints.push(JointSpec::Gear(GearJoint {
        name: "gear".into(),
        carrier_axis_1: "shaft_tilted_at_o".into(),
        gear_1: "plate_at_o".into(),
        carrier_axis_2: "shaft_at_o".into(),
        gear_2: "ground_at_o".into(),
        pitch_point: a3(&(g.pitch_point(0.0) - shaft_com)),
        friction: None,
    }));

    // A free run's brake law has no file form: its stand-in is no torque.
    if let ShaftDrive::Free { .. } = drive {
        forces.push(ForceSpec::Constant {
            name: BRAKE.into(),
            marker: "shaft_at_o".into(),
            frame: LoadFrameSpec::World,
            force: [0.0; 3],
            torque: [0.0; 3],
        });
    }

    let table_steps = match tables {
        SteamTables::AtEveryStep => steps,
        SteamTables::StandIn => 1,
    };
    let angles: Vec<f64> = (0..=table_steps)
        .map(|j| TAU * j as f64 / table_steps as f64)
        .collect();
    for i in 0..n {
        let k = i + 1;
        let piston_ball = g.piston_ball(0.0, i);
        let (axis, rod_com) = g.rod_axis_and_com(0.0, i);
        let rod_rot = frame_from_z_axis(&axis);
        let (rod, piston) = (format!("rod{k}"), format!("piston{k}"));
        bodies.push(body(
            &rod,
            bp.rod.mass_kg,
            bp.rod.inertia_kgm2,
            rod_com,
            rod_rot,
        ));
        bodies.push(body(
            &piston,
            bp.piston.mass_kg,
            bp.piston.inertia_kgm2,
            piston_ball,
            Rot::identity(),
        ));
        let (f, l) = (g.rod_com_fraction, g.rod_length_m);
        let on_axis = |z: f64| Vec3::new(0.0, 0.0, z);
        let names = [
            format!("rod{k}_plate_end"),
            format!("rod{k}_piston_end"),
            format!("plate_socket{k}"),
            format!("piston{k}_wrist"),
            format!("cylinder{k}_axis"),
        ];
        markers.push(point(&names[0], &rod, on_axis(-f * l)));
        markers.push(point(&names[1], &rod, on_axis((1.0 - f) * l)));
        markers.push(point(
            &names[2],
            "plate",
            g.plate_ball_local(i) - on_axis(g.plate_com_z_m),
        ));
        markers.push(point(&names[3], &piston, Vec3::zeros()));
        markers.push(point(&names[4], "ground", g.cylinder_axis_point(i)));
        joints.push(JointSpec::Ball(pair(
            &format!("rod{k}_plate_ball"),
            &names[0],
            &names[2],
        )));
        joints.push(JointSpec::Ball(pair(
            &format!("rod{k}_piston_ball"),
            &names[1],
            &names[3],
        )));
        joints.push(JointSpec::Prismatic(pair(
            &format!("piston{k}_cylinder"),
            &names[3],
            &names[4],
        )));
        if holds_rod_spin(params) {
            let lock = SpinLock::of_rod(k, &rod_rot);
            // Axis markers, as the builder's: the z axis normalised, then its frame.
            let z_axis = |v: &Vec3| Some(Orientation::ZAxis(a3(v)));
            markers.push(marker(
                &lock.across,
                &rod,
                Vec3::zeros(),
                z_axis(&lock.across_b),
            ));
            markers.push(marker(
                &lock.guide,
                &piston,
                Vec3::zeros(),
                z_axis(&lock.guide_b),
            ));
            joints.push(JointSpec::Perpendicular(pair(
                &lock.joint,
                &lock.across,
                &lock.guide,
            )));
        }
        if steam.has_steam() {
            let mut y: Vec<f64> = angles
                .iter()
                .map(|&phi| steam.gas_force_n(phi, i))
                .collect();
            y[table_steps] = y[0];
            forces.push(ForceSpec::CoordinateTable {
                name: steam_force_name(k),
                joint: "shaft_bearing".into(),
                coordinate: Some("rotation".into()),
                marker: Some(names[3].clone()),
                frame: LoadFrameSpec::World,
                force: Some([0.0, 0.0, -1.0]),
                torque: None,
                table: TableSpec {
                    x: angles.clone(),
                    y,
                    interpolation: InterpolationSpec::Linear,
                    periodic: true,
                },
            });
        }
    }

    // Each interface with friction: the table of its law on its joint.
    let mut friction = Vec::new();
    for i in with_friction(params) {
        let slot = joints
            .iter_mut()
            .find(|j| j.name() == i.joint)
            .and_then(|j| j.friction_mut())
            .ok_or_else(|| {
                ExpanderError::Output(format!(
                    "interface '{}': the model has no joint '{}' to carry its friction",
                    i.name, i.joint
                ))
            })?;
        *slot = Some(mbs::build::friction_table(&i.law));
        friction.push(i.joint);
    }

    let shaft_coordinate = Some("rotation".to_string());
    let drivers = match drive {
        ShaftDrive::ConstantSpeed { omega } => vec![MotionSpec::ConstantSpeed {
            initial: 0.0,
            rate: omega,
        }],
        // phi = t: the model gives it zero velocity and acceleration.
        ShaftDrive::QuasiStatic => vec![MotionSpec::Polynomial {
            coefficients: vec![0.0, 1.0],
        }],
        ShaftDrive::Free { .. } => Vec::new(),
    }
    .into_iter()
    .map(|motion| DriverSpec {
        name: BRAKE.into(),
        joint: "shaft_bearing".into(),
        coordinate: shaft_coordinate.clone(),
        motion,
    })
    .collect();
    let mut file = ModelFile {
        name: format!("expander {}", params.case_name()),
        units: Units::Si,
        gravity: [0.0, 0.0, -params.operation.gravity_mps2],
        bodies,
        markers,
        joints,
        drivers,
        forces,
        analyses: Vec::new(),
        outputs: Outputs::default(),
        initial_conditions: Default::default(),
        plots: Vec::new(),
        fmu: None,
    };
    if let ShaftDrive::ConstantSpeed { omega } = drive {
        if omega.is_finite() && omega > 0.0 {
            with_revolution(&mut file, params, omega, friction);
        }
    }
    Ok(file)
}

/// Adds to `file` the revolution at `omega`: inverse dynamics at the step
/// angles, every joint's reaction, the brake torque, the friction of the
/// joints `friction`, and a plot of the brake torque.
fn with_revolution(
    file: &mut ModelFile,
    params: &ExpanderParams,
    omega: f64,
    friction: Vec<String>,
) {
    let steps = params.operation.steps_per_revolution;
    let period = TAU / omega;
    file.analyses = vec![AnalysisSpec::InverseDynamics {
        name: params.case_name(),
        time: TimeGrid {
            start: 0.0,
            end: period * (steps - 1) as f64 / steps as f64,
            steps: steps - 1,
        },
        redundancy: RedundancySpec::Error,
    }];
    file.outputs = Outputs {
        reactions: file
            .joints
            .iter()
            .map(|j| ReactionOutput {
                joint: j.name().to_string(),
                frame: ReactionFrameSpec::World,
            })
            .collect(),
        driver_efforts: vec![BRAKE.into()],
        friction,
        ..Outputs::default()
    };
    file.plots = vec![PlotSpec {
        file: "brake_torque.svg".into(),
        analysis: params.case_name(),
        title: Some("Brake torque on the shaft".into()),
        x: "time_s".into(),
        y: vec!["brake.effort_nm".into()],
    }];
}
