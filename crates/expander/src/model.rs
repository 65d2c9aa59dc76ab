//! The 12-body mechanism of the spec, built on the generic joint-graph API.
//!
//! Bodies: shaft Z (with its counterweights, if any: `crate::balancing`),
//! wobble plate W, N piston rods, N pistons. Joints:
//! `shaft_bearing` (revolute shaft-ground at O about N z, with the `brake`
//! driver), `plate_bearing` (revolute plate-shaft at O about T z), `gear`
//! (1:1 nutating bevel pair plate / crank case, carrier = shaft, tooth force at
//! the pitch point C), `rod{k}_plate_ball`, `rod{k}_piston_ball` and
//! `piston{k}_cylinder` (prismatic along N z), k = 1..N. Gravity along -z, and
//! the steam force on each piston at its ball centre (a force law of the
//! shaft angle, so that sensitivities differentiate it).
//!
//! Joint bodies are ordered so that every reaction is reported as the spec asks:
//! ON the shaft BY the ground, ON the plate BY the shaft, ON the plate BY the
//! crank-case gear, ON rod k BY the plate, ON rod k BY piston k, ON piston k
//! BY its cylinder.

use crate::balancing::MassProperties;
use crate::error::ExpanderError;
use crate::geometry::ExpanderGeometry;
use crate::params::{BrakeLaw, ExpanderParams};
use crate::steam::{SteamForce, SteamModel};
use multibody::math::{frame_from_z_axis, twist_angle, Mat3};
use multibody::{
    Body, BodyId, DrivenCoordinate, DriverId, ForceElement, GearPair, JointId, MarkerId, Model,
    ModelBuilder, MotionProfile, MultibodyError, Rot, State, Vec3,
};
use nalgebra::UnitQuaternion;
use std::sync::Arc;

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

/// The built mechanism and the handles of everything the outputs need.
#[derive(Debug, Clone)]
pub struct Expander {
    /// The generic model.
    pub model: Model,
    /// Resolved geometry.
    pub geometry: ExpanderGeometry,
    /// The steam model.
    pub steam: Arc<SteamModel>,
    /// Engine shaft.
    pub shaft: BodyId,
    /// Piston rods, piston order.
    pub rods: Vec<BodyId>,
    /// Pistons.
    pub pistons: Vec<BodyId>,
    /// Plate / crank-case gear.
    pub gear: JointId,
    /// Piston-cylinder prismatic joints.
    pub cylinders: Vec<JointId>,
    /// The brake driver (constant-speed runs only).
    pub brake: Option<DriverId>,
}

/// The shaft angle of a state [rad], in (-pi, pi].
pub fn shaft_angle(state: &State, shaft: BodyId) -> f64 {
    twist_angle(&state.rot_wb[shaft.index()], &Vec3::z())
}

/// A marker of `body` at `at` (body frame, from the centre of mass), aligned with the body.
fn point(
    b: &mut ModelBuilder,
    name: &str,
    body: BodyId,
    at: Vec3,
) -> Result<MarkerId, MultibodyError> {
    b.add_marker(name, body, at, Rot::identity())
}

fn rot(m: nalgebra::Rotation3<f64>) -> Rot {
    UnitQuaternion::from_rotation_matrix(&m)
}

/// Builds the mechanism at phi = 0 (piston 1 at top dead centre).
pub fn build_expander(
    params: &ExpanderParams,
    drive: ShaftDrive,
) -> Result<Expander, ExpanderError> {
    params.validate()?;
    build_validated(params, drive)
}

/// [`build_expander`] for parameters already validated (those made by
/// [`ExpanderParams::with`], for instance).
pub(crate) fn build_validated(
    params: &ExpanderParams,
    drive: ShaftDrive,
) -> Result<Expander, ExpanderError> {
    let g = ExpanderGeometry::from_params(params);
    let steam = Arc::new(SteamModel::from_params(params));
    let n = g.piston_count;
    let mut b = ModelBuilder::new();
    b.gravity(Vec3::new(0.0, 0.0, -params.operation.gravity_mps2));
    let ground = b.ground();
    let bp = &params.bodies;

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
    let shaft_props = MassProperties {
        mass_kg: bp.shaft.mass_kg,
        com_b: Vec3::new(0.0, 0.0, g.shaft_com_z_m),
        inertia_b: Mat3::from_diagonal(&Vec3::from(shaft_inertia)),
    }
    .with_counterweights(&bp.counterweights);
    let shaft_com = shaft_props.com_b;
    let shaft = b.add_body(
        Body::with_inertia_tensor("shaft", shaft_props.mass_kg, shaft_props.inertia_b)
            .at(shaft_com, Rot::identity()),
    )?;
    let shaft_o = point(&mut b, "shaft_at_o", shaft, -shaft_com)?;
    let ground_o = point(&mut b, "ground_at_o", ground, Vec3::zeros())?;
    let shaft_bearing = b.revolute("shaft_bearing", shaft_o, ground_o)?;
    // Every joint by name, for the friction elements of the contact interfaces.
    let mut joints = vec![("shaft_bearing".to_string(), shaft_bearing)];
    let brake = match drive {
        ShaftDrive::ConstantSpeed { omega } => Some(b.add_driver(
            "brake",
            shaft_bearing,
            DrivenCoordinate::Rotation,
            MotionProfile::ConstantVelocity {
                initial: 0.0,
                rate: omega,
            },
        )?),
        ShaftDrive::QuasiStatic => Some(b.add_driver(
            "brake",
            shaft_bearing,
            DrivenCoordinate::Rotation,
            MotionProfile::Function(Arc::new(|t| [t, 0.0, 0.0])),
        )?),
        ShaftDrive::Free { brake, .. } => {
            b.add_force(
                "brake",
                ForceElement::BodyTorque {
                    body: shaft,
                    torque_w: Arc::new(move |_t, state: &State| {
                        let k = shaft.index();
                        let w = (state.rot_wb[k] * state.angular_velocity_b[k]).z;
                        Vec3::new(0.0, 0.0, brake.torque_nm(w))
                    }),
                },
            )?;
            None
        }
    };

    // Plate: W = Rz(phi) Rx(alpha) Rz(-phi), Rx(alpha) at phi = 0.
    let w0 = rot(g.plate_rotation(0.0));
    let plate_com = w0 * Vec3::new(0.0, 0.0, g.plate_com_z_m);
    let plate =
        b.add_body(Body::new("plate", bp.plate.mass_kg, bp.plate.inertia_kgm2).at(plate_com, w0))?;
    let plate_o = point(
        &mut b,
        "plate_at_o",
        plate,
        Vec3::new(0.0, 0.0, -g.plate_com_z_m),
    )?;
    let shaft_tilted = b.add_marker(
        "shaft_tilted_at_o",
        shaft,
        -shaft_com,
        rot(nalgebra::Rotation3::from_axis_angle(
            &Vec3::x_axis(),
            g.tilt_rad,
        )),
    )?;
    let plate_bearing = b.revolute("plate_bearing", plate_o, shaft_tilted)?;
    joints.push(("plate_bearing".into(), plate_bearing));

    // Gear: plate (gear 1) on T z, crank case (gear 2) on N z, carrier = shaft.
    let gear = b.gear(
        "gear",
        GearPair {
            carrier_axis_1: shaft_tilted,
            gear_1: plate_o,
            carrier_axis_2: shaft_o,
            gear_2: ground_o,
            pitch_point_b: g.pitch_point(0.0) - shaft_com,
        },
    )?;
    joints.push(("gear".into(), gear));

    let mut rods = Vec::with_capacity(n);
    let mut pistons = Vec::with_capacity(n);
    let mut cylinders = Vec::with_capacity(n);
    for i in 0..n {
        let k = i + 1;
        let piston_ball = g.piston_ball(0.0, i);
        let (axis, rod_com) = g.rod_axis_and_com(0.0, i);
        let rod_rot = frame_from_z_axis(&axis);
        let rod = b.add_body(
            Body::new(format!("rod{k}"), bp.rod.mass_kg, bp.rod.inertia_kgm2).at(rod_com, rod_rot),
        )?;
        let piston = Body::new(
            format!("piston{k}"),
            bp.piston.mass_kg,
            bp.piston.inertia_kgm2,
        );
        let piston = b.add_body(piston.at(piston_ball, Rot::identity()))?;
        let (f, l) = (g.rod_com_fraction, g.rod_length_m);
        let on_axis = |z: f64| Vec3::new(0.0, 0.0, z);
        let rod_low = point(&mut b, &format!("rod{k}_plate_end"), rod, on_axis(-f * l))?;
        let rod_high = point(
            &mut b,
            &format!("rod{k}_piston_end"),
            rod,
            on_axis((1.0 - f) * l),
        )?;
        let socket_at = g.plate_ball_local(i) - on_axis(g.plate_com_z_m);
        let plate_socket = point(&mut b, &format!("plate_socket{k}"), plate, socket_at)?;
        let piston_wrist = point(&mut b, &format!("piston{k}_wrist"), piston, Vec3::zeros())?;
        let axis_at = g.cylinder_axis_point(i);
        let cylinder_axis = point(&mut b, &format!("cylinder{k}_axis"), ground, axis_at)?;
        for (name, marker_i, marker_j) in [
            (format!("rod{k}_plate_ball"), rod_low, plate_socket),
            (format!("rod{k}_piston_ball"), rod_high, piston_wrist),
        ] {
            let id = b.ball(&name, marker_i, marker_j)?;
            joints.push((name, id));
        }
        let name = format!("piston{k}_cylinder");
        let cylinder = b.prismatic(&name, piston_wrist, cylinder_axis)?;
        joints.push((name, cylinder));
        cylinders.push(cylinder);
        crate::tribology::friction::add_spin_lock(&mut b, params, k, rod, piston, &rod_rot)?;
        if steam.has_steam() {
            let law = SteamForce::new(shaft_o, piston_wrist, i, Arc::clone(&steam));
            b.add_force_law(&format!("steam{k}"), law)?;
        }
        rods.push(rod);
        pistons.push(piston);
    }
    // The records name the bearings by position (`StepRecord::shaft_bearing`).
    debug_assert!(shaft_bearing.index() == 0 && plate_bearing.index() == 1);
    crate::tribology::friction::add_friction(&mut b, params, &joints)?;
    Ok(Expander {
        model: b.build()?,
        geometry: g,
        steam,
        shaft,
        rods,
        pistons,
        gear,
        cylinders,
        brake,
    })
}
