//! The paper's four checks (spec, last section) and the spec's closed forms,
//! on the solver's revolution results.

use expander::geometry::ExpanderGeometry;
use expander::steam::SteamModel;
use expander::{run_revolution, ExpanderParams, Revolution};
use std::f64::consts::TAU;

// The library's test helpers, shared by path rather than copied.
#[path = "../crates/multibody/tests/support/mod.rs"]
mod support;

fn case(rpm: f64, fill: Option<f64>, steps: usize) -> (ExpanderParams, Revolution) {
    let mut p = ExpanderParams::default();
    p.operation.speed_rpm = rpm;
    p.operation.filling_deg = fill;
    p.operation.steps_per_revolution = steps;
    let rev = run_revolution(&p, |_, _| {}).unwrap();
    (p, rev)
}

/// The step counts of the convergence study.
const STEPS: [usize; 4] = [90, 180, 360, 720];

/// Check 1: the brake's work balances the steam's, converging at first order;
/// pointwise T_zz = -sum p_i dV_i/dphi (the kinetic energy is constant).
#[test]
fn check1_work_balance_converges_first_order() {
    let mut errors = Vec::new();
    for steps in STEPS {
        let (p, rev) = case(2000.0, Some(45.0), steps);
        let steam = SteamModel::from_params(&p);
        let scale = rev
            .steps
            .iter()
            .map(|s| s.brake_torque_nm.abs())
            .fold(0.0, f64::max);
        for s in &rev.steps {
            let oracle = steam.gas_brake_torque_nm(s.phi_rad);
            // 1e-9 of the peak: both are exact, up to round-off of the KKT solve.
            assert!(
                (s.brake_torque_nm - oracle).abs() < 1e-9 * scale,
                "T_zz {} vs {oracle}",
                s.brake_torque_nm
            );
        }
        errors.push((rev.steam_work_j + rev.brake_work_j).abs());
        assert!(
            rev.steam_work_j > 0.0 && rev.brake_work_j < 0.0,
            "the brake absorbs the steam's work"
        );
    }
    // First order: the error times the step count stays of one size (its
    // constant depends on where the pressure jumps fall within a step, so it
    // wanders by up to 2x between grids) while the error itself falls.
    support::assert_first_order(&errors, &STEPS);
}

/// Check 2: without steam, at constant speed, T_zz is zero at every angle, and
/// the kinetic energy, the sum of piston heights and of piston velocities are constant.
#[test]
fn check2_no_steam_needs_no_brake_torque() {
    for rpm in [2000.0, 6000.0] {
        let (_, rev) = case(rpm, None, 360);
        // Scale: the torque one piston's inertial force alone would give.
        let m_piston = 0.408 + 0.465;
        let omega = rpm * TAU / 60.0;
        let scale = m_piston * 0.0585 * 20f64.to_radians().sin() * omega * omega * 0.0585;
        let ke0 = rev.steps[0].kinetic_energy_j;
        let z0: f64 = rev.steps[0].piston_z_m.iter().sum();
        for s in &rev.steps {
            assert!(
                s.brake_torque_nm.abs() < 1e-9 * scale,
                "T_zz = {} at {rpm} rpm",
                s.brake_torque_nm
            );
            assert!((s.kinetic_energy_j - ke0).abs() < 1e-10 * ke0);
            assert!((s.piston_z_m.iter().sum::<f64>() - z0).abs() < 1e-12);
            assert!(s.piston_vz_mps.iter().sum::<f64>().abs() < 1e-12 * omega);
        }
    }
}

/// Check 3: at rest without steam the shaft bearing carries the whole weight
/// and the other joints to ground carry no axial load.
#[test]
fn check3_at_rest_the_shaft_bearing_carries_the_weight() {
    let (p, rev) = case(0.0, None, 8);
    let weight = p.total_mass_kg() * p.operation.gravity_mps2;
    let names = &rev.joint_names;
    for s in &rev.steps {
        assert!(
            (s.shaft_bearing().force_on_i_w_n.z - weight).abs() < 1e-10 * weight,
            "{} vs {weight}",
            s.shaft_bearing().force_on_i_w_n.z
        );
        for (k, n) in names.iter().enumerate() {
            if n.ends_with("_cylinder") {
                assert!(
                    s.joints[k].force_on_i_w_n.z.abs() < 1e-10 * weight,
                    "{n} carries axial load"
                );
            }
        }
        assert!(s.gear_tooth_force_n.abs() < 1e-10 * weight);
    }
}

/// Check 4: the sum of external forces on the machine equals the total mass
/// times the centre-of-mass acceleration, zero for coinciding plate and shaft centres.
#[test]
fn check4_external_forces_balance() {
    for (rpm, fill) in [(6000.0, None), (2000.0, Some(90.0))] {
        let (p, rev) = case(rpm, fill, 120);
        let steam = SteamModel::from_params(&p);
        let g = ExpanderGeometry::from_params(&p);
        let names = &rev.joint_names;
        let gear = names.iter().position(|n| n == "gear").unwrap();
        let weight = p.total_mass_kg() * p.operation.gravity_mps2;
        for s in &rev.steps {
            let mut f = s.shaft_bearing().force_on_i_w_n + s.joints[gear].force_on_i_w_n;
            let mut scale = weight + s.shaft_bearing().force_on_i_w_n.norm();
            for (k, n) in names.iter().enumerate() {
                if n.ends_with("_cylinder") {
                    f += s.joints[k].force_on_i_w_n;
                }
            }
            for i in 0..g.piston_count {
                let gas = steam.gas_force_n(s.phi_rad, i);
                f.z -= gas;
                scale += gas.abs();
            }
            f.z -= weight;
            assert!(f.norm() < 1e-9 * scale, "net external force {f:?}");
        }
    }
}

/// The spec's closed forms: piston motion, eq. 7, the constant rod deflection.
#[test]
fn piston_motion_and_rod_deflection_closed_forms() {
    let (p, rev) = case(4000.0, None, 180);
    let g = ExpanderGeometry::from_params(&p);
    let omega = p.omega_rad_s();
    let (r, a) = (g.plate_radius_m, g.tilt_rad);
    let h = (g.rod_length_m.powi(2) - g.rod_offset_m().powi(2)).sqrt();
    for s in &rev.steps {
        let phi = s.phi_rad;
        assert!((s.piston_z_m[0] - (r * a.sin() * phi.cos() + h)).abs() < 1e-12);
        assert!((s.piston_vz_mps[0] - (-r * a.sin() * omega * phi.sin())).abs() < 1e-10);
        for i in 0..5 {
            let th = g.theta_rad(i);
            assert!((s.piston_z_m[i] - (r * a.sin() * (th - phi).sin() + h)).abs() < 1e-12);
        }
    }
    // Rod deflection from the solver's poses: asin(d / l) = 0.5054 deg.
    let ex = expander::build_expander(&p, expander::ShaftDrive::ConstantSpeed { omega }).unwrap();
    let mut state = multibody::State::initial(&ex.model);
    let mut ws = multibody::Workspace::new(&ex.model).unwrap();
    let opts = multibody::analysis::AssemblyOptions::default();
    multibody::analysis::assemble(&ex.model, &mut state, &mut ws, &opts).unwrap();
    // Steps k = 1 .. 39 of 1e-4 s from the assembled start.
    let continued = multibody::analysis::InverseOverTimeOptions {
        assembly: opts,
        start: multibody::analysis::Start::Step,
        ..Default::default()
    };
    let times = multibody::analysis::FnTimes {
        count: 39,
        time: |k| (k + 1) as f64 * 1e-4,
    };
    multibody::analysis::inverse_dynamics_over_time(
        &ex.model,
        &mut state,
        &mut ws,
        &continued,
        &times,
        |s| {
            for &rod in &ex.rods {
                let axis = s.state().rot_wb(rod)? * multibody::Vec3::z();
                let deflection = axis.z.acos().to_degrees();
                assert!(
                    (deflection - 0.5054).abs() < 5e-5,
                    "deflection {deflection}"
                );
            }
            Ok(())
        },
    )
    .unwrap();
}

/// Two loops of the lateral force per revolution without steam: the force
/// vector turns twice around its centre.
#[test]
fn lateral_force_traces_two_loops() {
    let (_, rev) = case(2000.0, None, 360);
    let pts: Vec<(f64, f64)> = rev
        .steps
        .iter()
        .map(|s| (s.lateral_radial_n[0], s.lateral_tangential_n[0]))
        .collect();
    let cx = pts.iter().map(|p| p.0).sum::<f64>() / pts.len() as f64;
    let cy = pts.iter().map(|p| p.1).sum::<f64>() / pts.len() as f64;
    let mut turn = 0.0;
    for k in 0..pts.len() {
        let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
        let t0 = (a.1 - cy).atan2(a.0 - cx);
        let t1 = (b.1 - cy).atan2(b.0 - cx);
        turn += multibody::math::wrap_angle(t1 - t0);
    }
    let loops = (turn / TAU).abs();
    assert!((loops - 2.0).abs() < 1e-6, "loops = {loops}");
}

/// Without steam the forces are a gravity part plus a part scaling with n^2.
#[test]
fn no_steam_forces_scale_with_speed_squared() {
    // F(n) = F_gravity + n^2 F_1: the at-rest sweep gives F_gravity.
    let (_, r0) = case(0.0, None, 72);
    let (_, r1) = case(2000.0, None, 72);
    let (_, r2) = case(6000.0, None, 72);
    for k in 0..72 {
        let (s0, s1, s2) = (&r0.steps[k], &r1.steps[k], &r2.steps[k]);
        for j in 0..s0.joints.len() {
            let d1 = s1.joints[j].force_on_i_w_n - s0.joints[j].force_on_i_w_n;
            let d2 = s2.joints[j].force_on_i_w_n - s0.joints[j].force_on_i_w_n;
            assert!(
                (d2 - 9.0 * d1).norm() < 1e-9 * (1.0 + d2.norm()),
                "joint {} step {k}: {d1:?} {d2:?}",
                r0.joint_names[j]
            );
        }
    }
}

/// Every piston has piston 1's force history shifted by 72 deg.
#[test]
fn pistons_share_one_history_shifted_by_72_deg() {
    for fill in [None, Some(45.0)] {
        let (_, rev) = case(2000.0, fill, 360);
        let scale = rev
            .steps
            .iter()
            .map(|s| {
                s.lateral_radial_n[0]
                    .abs()
                    .max(s.lateral_tangential_n[0].abs())
            })
            .fold(1.0, f64::max);
        for k in 0..360 {
            for i in 1..5 {
                let shifted = &rev.steps[(k + 360 - 72 * i) % 360];
                let s = &rev.steps[k];
                assert!((s.lateral_radial_n[i] - shifted.lateral_radial_n[0]).abs() < 1e-9 * scale);
                assert!(
                    (s.lateral_tangential_n[i] - shifted.lateral_tangential_n[0]).abs()
                        < 1e-9 * scale
                );
                assert_eq!(s.pressure_pa[i], shifted.pressure_pa[0]);
            }
        }
    }
}
