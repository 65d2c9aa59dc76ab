//! The 12-body mechanism of the spec as a [`multibody::Model`]: built from
//! its description ([`crate::description`]) by the code `mbs` uses
//! ([`mbs::build::build_with`]), with the laws the description holds only
//! in file form attached by name: the steam force on each piston (a force
//! law of the shaft angle, so that sensitivities differentiate it), the
//! quasi-static brake motion and a free run's brake torque (a law of the
//! shaft's speed, [`crate::brake`]).

use crate::brake::BrakeTorque;
use crate::description::{description_with, steam_force_name, SteamTables, BRAKE};
use crate::error::ExpanderError;
use crate::geometry::ExpanderGeometry;
use crate::params::ExpanderParams;
use crate::steam::{SteamForce, SteamModel};
use mbs::build::{build_with, Built, Laws};
use multibody::math::twist_angle;
use multibody::{BodyId, DriverId, ForceElement, JointId, Model, MotionProfile, State, Vec3};
use std::sync::Arc;

pub use crate::description::ShaftDrive;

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
    let file = description_with(params, drive, SteamTables::StandIn)?;
    let steam = Arc::new(SteamModel::from_params(params));
    let mut laws = Laws::new();
    laws.own_scales();
    if steam.has_steam() {
        for i in 0..params.geometry.piston_count {
            let (k, steam) = (i + 1, Arc::clone(&steam));
            laws.force(steam_force_name(k), move |at: &mbs::build::Elements| {
                let shaft_o = at.marker("shaft_at_o")?;
                let wrist = at.marker(&format!("piston{k}_wrist"))?;
                let law = SteamForce::new(shaft_o, wrist, i, Arc::clone(&steam));
                Ok(ForceElement::Law(Arc::new(law)))
            });
        }
    }
    match drive {
        ShaftDrive::ConstantSpeed { .. } => {}
        ShaftDrive::QuasiStatic => {
            laws.motion(BRAKE, MotionProfile::Function(Arc::new(|t| [t, 0.0, 0.0])));
        }
        ShaftDrive::Free { brake, .. } => {
            laws.force(BRAKE, move |at: &mbs::build::Elements| {
                let shaft = at.body("shaft")?;
                Ok(ForceElement::Law(Arc::new(BrakeTorque::new(shaft, brake))))
            });
        }
    }
    let built = build_with(&file, true, &laws)?;
    let n = params.geometry.piston_count;
    let body = |name: &str| handle(&built, &built.bodies, name, "body");
    let joint = |name: &str| handle(&built, &built.joints, name, "joint");
    let shaft = body("shaft")?;
    let rods = (1..=n)
        .map(|k| body(&format!("rod{k}")))
        .collect::<Result<_, _>>()?;
    let pistons = (1..=n)
        .map(|k| body(&format!("piston{k}")))
        .collect::<Result<_, _>>()?;
    let cylinders = (1..=n)
        .map(|k| joint(&format!("piston{k}_cylinder")))
        .collect::<Result<_, _>>()?;
    let gear = joint("gear")?;
    // The records name the bearings by position (`StepRecord::shaft_bearing`).
    debug_assert!(joint("shaft_bearing")?.index() == 0 && joint("plate_bearing")?.index() == 1);
    let brake = built.drivers.get(BRAKE).copied();
    Ok(Expander {
        model: built.model,
        geometry: ExpanderGeometry::from_params(params),
        steam,
        shaft,
        rods,
        pistons,
        gear,
        cylinders,
        brake,
    })
}

/// The handle of the element `name` of `kind` in a built description.
fn handle<T: Copy>(
    built: &Built,
    handles: &std::collections::HashMap<String, T>,
    name: &str,
    kind: &str,
) -> Result<T, ExpanderError> {
    handles.get(name).copied().ok_or_else(|| {
        ExpanderError::Output(format!(
            "the model '{}' has no {kind} '{name}'",
            built.model.name()
        ))
    })
}
