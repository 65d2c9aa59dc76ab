//! The free-running machine's mode about its operating speed: the
//! mechanism has one degree of freedom, the shaft angle phi, so its linear
//! model along the steady motion has two eigenvalues, zero (a shift of the
//! angle along the motion) and the speed mode.
//!
//! With `J(phi)` the inertia of the whole mechanism reduced to the shaft
//! (flywheel included) and `T(phi, omega)` the torques on it (steam and
//! brake), `J phi'' + J'(phi) omega^2 / 2 = T`, so a speed perturbation at
//! angle phi obeys `domega' = a(phi) domega` with
//! `a = (dT/domega - J'(phi) omega) / J(phi)`: the linear model's
//! `A[1][1]` at that angle. Over a revolution of the periodic motion the
//! product of the two Floquet multipliers is `exp(integral of a dt)`
//! (Liouville) and one is 1, so the speed mode's eigenvalue is the mean of
//! `a` over a revolution; the `J'/J` term integrates to `ln J` and drops
//! out, leaving
//!
//! ```text
//! lambda = mean over the revolution of (dT_brake/domega + dT_steam/domega) / J(phi)
//! ```
//!
//! The steam force here is a function of the shaft angle alone
//! (`dT_steam/domega = 0`), so `lambda = -c mean(1/J)` for a proportional
//! brake of coefficient c and 0 for a constant one: a speed disturbance
//! decays with the time constant `1/|lambda|`, whatever the operating
//! speed. The samples are the constant-speed motion at the operating speed
//! (uniform in angle and time) rebound to the free model.

use crate::brake::BrakeTorque;
use crate::error::ExpanderError;
use crate::interface::friction::holds_rod_spin;
use crate::model::{build_expander, ShaftDrive};
use crate::params::ExpanderParams;
use multibody::analysis::{
    inverse_dynamics_over_time, linearize, IndependentCoordinates, InverseOverTimeOptions,
    LinearizeOptions, Measure,
};
use multibody::{State, Vec3, Workspace};
use std::f64::consts::TAU;

/// The linear model at one shaft angle.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct SpeedModeSample {
    /// Shaft angle [deg].
    pub phi_deg: f64,
    /// `J(phi)`, the reduced inertia of the linear model [kg m^2].
    pub inertia_kgm2: f64,
    /// `2 E_kin / omega^2` of the state [kg m^2]: the same inertia from the
    /// bodies' velocities.
    pub kinetic_inertia_kgm2: f64,
    /// `A[1][1]` [1/s]: the speed perturbation's rate at this angle.
    pub rate_per_s: f64,
    /// `A[1][0]` [1/s^2]: the angle's (from the steam force's slope in phi
    /// and the inertia's change).
    pub angle_stiffness_per_s2: f64,
}

/// The speed mode about an operating speed.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SpeedMode {
    /// The operating speed [rad/s].
    pub operating_speed_rad_s: f64,
    /// The brake's slope dT/domega [N m s].
    pub brake_slope_nm_s: f64,
    /// The steam torque's slope dT/domega [N m s] (a function of the angle
    /// alone: 0).
    pub steam_slope_nm_s: f64,
    /// The eigenvalue: the mean of `A[1][1]` over the revolution [1/s].
    pub eigenvalue_per_s: f64,
    /// The closed form: the slopes times the mean of `1 / J` [1/s].
    pub closed_form_per_s: f64,
    /// The mean reduced inertia [kg m^2].
    pub mean_inertia_kgm2: f64,
    /// `-1 / eigenvalue` [s] (infinite for a constant brake).
    pub time_constant_s: f64,
    /// The factor a speed disturbance is multiplied by per revolution,
    /// `exp(eigenvalue 2 pi / omega)`.
    pub decay_per_revolution: f64,
    /// Per sampled angle.
    pub samples: Vec<SpeedModeSample>,
}

/// The kinetic energy of `state` [J].
fn kinetic_energy(model: &multibody::Model, state: &State) -> f64 {
    model
        .bodies()
        .iter()
        .enumerate()
        .map(|(k, b)| {
            let w = state.angular_velocity_b[k];
            0.5 * b.mass * state.velocity_w[k].norm_squared() + 0.5 * w.dot(&(b.inertia_b * w))
        })
        .sum()
}

/// The speed mode of the free-running machine of `params` (flywheel and
/// brake of `params.free_running`, filling of `params.operation`) about
/// `speed_rad_s`, from `samples` shaft angles over a revolution.
pub fn speed_mode(
    params: &ExpanderParams,
    speed_rad_s: f64,
    samples: usize,
    mut progress: impl FnMut(usize, usize),
) -> Result<SpeedMode, ExpanderError> {
    params.validate()?;
    if !(speed_rad_s.is_finite() && speed_rad_s > 0.0) {
        return Err(ExpanderError::Output(format!(
            "the operating speed must be positive, got {speed_rad_s} rad/s"
        )));
    }
    if samples < 4 {
        return Err(ExpanderError::Output(format!(
            "at least 4 angles per revolution are needed, got {samples}"
        )));
    }
    let fr = &params.free_running;
    let driven = build_expander(params, ShaftDrive::ConstantSpeed { omega: speed_rad_s })?;
    let free = build_expander(
        params,
        ShaftDrive::Free {
            flywheel_inertia_kgm2: fr.flywheel_inertia_kgm2,
            brake: fr.brake,
        },
    )?;
    let period = TAU / speed_rad_s;
    let times: Vec<f64> = (0..samples)
        .map(|k| period * k as f64 / samples as f64)
        .collect();
    let mut states = Vec::with_capacity(samples);
    let mut state = State::initial(&driven.model);
    let mut ws = Workspace::new(&driven.model)?;
    inverse_dynamics_over_time(
        &driven.model,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions::default(),
        &times,
        |sol| {
            states.push(sol.state().clone());
            Ok(())
        },
    )
    .map_err(crate::revolution::first_time_error)?;
    let m = &free.model;
    let bearing = m.joint_by_name("shaft_bearing")?;
    let mut ws = Workspace::new(m)?;
    let mut out = Vec::with_capacity(samples);
    for (k, s) in states.iter().enumerate() {
        let s = s.rebind(m)?;
        // The shaft angle, then each rod's spin about its own axis (body
        // z) where no friction holds it.
        let mut coordinates = vec![Measure::Coordinate {
            joint: bearing,
            name: "rotation".into(),
        }];
        if !holds_rod_spin(params) {
            for rod in &free.rods {
                let r = s.rot_wb[rod.index()];
                coordinates.push(Measure::Rotation {
                    body: *rod,
                    axis_w: r * Vec3::z(),
                });
            }
        }
        let options = LinearizeOptions {
            coordinates: IndependentCoordinates::Chosen(coordinates),
            ..Default::default()
        };
        let lin = linearize(m, &s, &mut ws, &options)?;
        let d = lin.dof();
        out.push(SpeedModeSample {
            phi_deg: 360.0 * k as f64 / samples as f64,
            inertia_kgm2: lin.mass[(0, 0)],
            kinetic_inertia_kgm2: 2.0 * kinetic_energy(m, &s) / (speed_rad_s * speed_rad_s),
            rate_per_s: lin.a[(d, d)],
            angle_stiffness_per_s2: lin.a[(d, 0)],
        });
        progress(k + 1, samples);
    }
    let n = out.len() as f64;
    let eigenvalue = out.iter().map(|s| s.rate_per_s).sum::<f64>() / n;
    let brake_slope = BrakeTorque::new(free.shaft, fr.brake).slope_nm_s();
    let steam_slope = 0.0;
    let mean_inverse = out.iter().map(|s| 1.0 / s.inertia_kgm2).sum::<f64>() / n;
    let mean_inertia = out.iter().map(|s| s.inertia_kgm2).sum::<f64>() / n;
    Ok(SpeedMode {
        operating_speed_rad_s: speed_rad_s,
        brake_slope_nm_s: brake_slope,
        steam_slope_nm_s: steam_slope,
        eigenvalue_per_s: eigenvalue,
        closed_form_per_s: (brake_slope + steam_slope) * mean_inverse,
        mean_inertia_kgm2: mean_inertia,
        time_constant_s: if eigenvalue < 0.0 {
            -1.0 / eigenvalue
        } else {
            f64::INFINITY
        },
        decay_per_revolution: (eigenvalue * period).exp(),
        samples: out,
    })
}
