//! The expander case the step benches, tests and examples run: the paper's
//! default speed, filling 45 deg, the shaft driven at constant speed, 360
//! steps per revolution, assembled at phi = 0.
#![allow(dead_code)]

use expander::{build_expander, Expander, ExpanderParams, ShaftDrive};
use multibody::analysis::{assemble, AssemblyOptions};
use multibody::kkt::KktStrategy;
use multibody::{State, Workspace};

/// The model and the time [s] of one step (1 degree of shaft rotation).
pub fn fill45() -> (Expander, f64) {
    let mut p = ExpanderParams::default();
    p.operation.filling_deg = Some(45.0);
    let omega = p.omega_rad_s();
    let ex = build_expander(&p, ShaftDrive::ConstantSpeed { omega })
        .expect("the paper's expander builds");
    (ex, std::f64::consts::TAU / omega / 360.0)
}

/// The case assembled at phi = 0, with a workspace of the given strategy.
pub fn assembled(strategy: KktStrategy) -> (Expander, State, Workspace, f64) {
    let (ex, dt) = fill45();
    let mut state = State::initial(&ex.model);
    let mut ws = Workspace::with_strategy(&ex.model, strategy).expect("workspace");
    assemble(&ex.model, &mut state, &mut ws, &AssemblyOptions::default())
        .expect("the expander assembles");
    (ex, state, ws, dt)
}

/// Twenty parameter paths over every part of the parameter file (the
/// sensitivity bench and profile).
pub const SENSITIVITY_PATHS: [&str; 20] = [
    "bodies.shaft.mass_kg",
    "bodies.plate.mass_kg",
    "bodies.piston.mass_kg",
    "bodies.rod.mass_kg",
    "bodies.shaft.inertia_kgm2[2]",
    "bodies.plate.inertia_kgm2[2]",
    "bodies.piston.inertia_kgm2[2]",
    "bodies.rod.inertia_kgm2[2]",
    "geometry.tilt_deg",
    "geometry.rod_length_m",
    "geometry.plate_radius_m",
    "geometry.cylinder_radius_m",
    "geometry.rod_com_fraction",
    "geometry.pitch_radius_factor",
    "operation.speed_rpm",
    "operation.filling_deg",
    "operation.gravity_mps2",
    "steam.admission_pressure_pa",
    "steam.kappa",
    "steam.bore_m",
];
