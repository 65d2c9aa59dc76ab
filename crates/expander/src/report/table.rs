//! The per-step CSV table: one row per step from phi = 0, a header of column
//! names each ending in its unit (`_deg`, `_s`, `_pa`, `_m`, `_mps`, `_mps2`,
//! `_n`, `_nm`, `_rad_s`, `_j`). Forces are in the ground frame N unless the
//! name says radial/tangential (the cylinder frame of the spec).

use crate::revolution::Revolution;
use crate::ExpanderError;

/// Column names and values of a revolution.
pub fn columns(rev: &Revolution) -> (Vec<String>, Vec<Vec<f64>>) {
    let n = rev.steps.first().map_or(0, |s| s.pressure_pa.len());
    let mut names: Vec<String> = vec!["phi_deg".into(), "time_s".into()];
    let per_piston = [
        ("p{}_pa", 0),
        ("piston{}_z_m", 1),
        ("piston{}_vz_mps", 2),
        ("piston{}_az_mps2", 3),
        ("piston{}_lateral_radial_n", 4),
        ("piston{}_lateral_tangential_n", 5),
    ];
    for (pattern, _) in per_piston {
        for k in 1..=n {
            names.push(pattern.replace("{}", &k.to_string()));
        }
    }
    names.extend(
        [
            "brake_torque_nm",
            "gear_tooth_force_n",
            "shaft_bearing_fx_n",
            "shaft_bearing_fy_n",
            "shaft_bearing_fz_n",
            "shaft_bearing_mx_nm",
            "shaft_bearing_my_nm",
            "shaft_bearing_mz_nm",
            "plate_bearing_fx_n",
            "plate_bearing_fy_n",
            "plate_bearing_fz_n",
            "plate_bearing_mx_nm",
            "plate_bearing_my_nm",
            "plate_bearing_mz_nm",
            "kinetic_energy_j",
        ]
        .map(String::from),
    );
    for j in &rev.joint_names {
        for c in ["x", "y", "z"] {
            names.push(format!("{j}_f{c}_n"));
        }
        for c in ["x", "y", "z"] {
            names.push(format!("{j}_t{c}_nm"));
        }
        for c in ["x", "y", "z"] {
            names.push(format!("{j}_slip_v{c}_mps"));
        }
        names.push(format!("{j}_slip_speed_mps"));
        for c in ["x", "y", "z"] {
            names.push(format!("{j}_rel_w{c}_rad_s"));
        }
    }
    let rows = rev
        .steps
        .iter()
        .map(|s| {
            let mut r = vec![s.phi_rad.to_degrees(), s.time_s];
            for v in [
                &s.pressure_pa,
                &s.piston_z_m,
                &s.piston_vz_mps,
                &s.piston_az_mps2,
                &s.lateral_radial_n,
                &s.lateral_tangential_n,
            ] {
                r.extend_from_slice(v);
            }
            r.push(s.brake_torque_nm);
            r.push(s.gear_tooth_force_n);
            for v in [
                s.shaft_bearing_force_n,
                s.shaft_bearing_moment_nm,
                s.plate_bearing_force_n,
                s.plate_bearing_moment_nm,
            ] {
                r.extend(v.iter());
            }
            r.push(s.kinetic_energy_j);
            for j in &s.joints {
                r.extend(j.force_on_i_n.iter());
                r.extend(j.torque_on_i_nm.iter());
                r.extend(j.slip_velocity_mps.iter());
                r.push(j.slip_velocity_mps.norm());
                r.extend(j.relative_angular_velocity_rad_s.iter());
            }
            r
        })
        .collect();
    (names, rows)
}

/// The CSV text of a revolution.
pub fn to_csv(rev: &Revolution) -> Result<Vec<u8>, ExpanderError> {
    let (names, rows) = columns(rev);
    let mut w = csv::Writer::from_writer(Vec::new());
    let out = |e: csv::Error| ExpanderError::Output(format!("CSV: {e}"));
    w.write_record(&names).map_err(out)?;
    for r in rows {
        w.write_record(r.iter().map(|v| format!("{v:.10e}")))
            .map_err(out)?;
    }
    w.into_inner()
        .map_err(|e| ExpanderError::Output(format!("CSV: {e}")))
}
