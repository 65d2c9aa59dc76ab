//! A Campbell table's parts: the driver whose speed varies, the file at
//! each speed, the columns, and each speed's row from its modes.
//!
//! A row lists the mechanism's d modes (as many as its degrees of freedom)
//! in increasing frequency: an oscillating mode (a complex pair of
//! eigenvalues) by its damped frequency `|Im s| / 2 pi` and damping ratio;
//! two real eigenvalues, paired in increasing `|s|`, as one mode of
//! frequency 0 and damping ratio 1 (both decay), 0 (neutral: a free
//! coordinate) or -1 (one grows: a divergence, the instability of a slider
//! past its critical speed).

use crate::build::Built;
use crate::error::{invalid, Result};
use crate::schema::{ModelFile, MotionSpec};
use multibody::analysis::VibrationMode;
use multibody::Unit;
use std::f64::consts::TAU;

/// The index in the file of the driver `name` (analysis `path`) and the
/// unit of its coordinate; an error unless its motion is a constant speed.
pub fn driver_of(file: &ModelFile, built: &Built, path: &str, name: &str) -> Result<(usize, Unit)> {
    let at = format!("{path}.driver");
    let Some(index) = file.drivers.iter().position(|d| d.name == name) else {
        let names: Vec<&str> = file.drivers.iter().map(|d| d.name.as_str()).collect();
        return Err(invalid(
            at,
            format!(
                "no driver named \"{name}\"; drivers are: {}",
                names.join(", ")
            ),
        ));
    };
    if !matches!(file.drivers[index].motion, MotionSpec::ConstantSpeed { .. }) {
        return Err(invalid(
            at,
            format!(
                "driver \"{name}\" must have a constant_speed motion, whose rate the table varies"
            ),
        ));
    }
    let id = built
        .drivers
        .get(name)
        .copied()
        .ok_or_else(|| invalid(&at, format!("driver \"{name}\" is not in the model")))?;
    let d = built
        .model
        .driver(id)
        .map_err(|e| invalid(&at, e.to_string()))?;
    let j = built
        .model
        .joint(d.joint)
        .map_err(|e| invalid(&at, e.to_string()))?;
    Ok((index, j.coordinates()[d.coordinate].unit))
}

/// Checks the speeds and coordinates of analysis `path`.
pub fn check(path: &str, speeds: &[f64], coordinates: &[String]) -> Result<()> {
    if speeds.is_empty() {
        return Err(invalid(
            format!("{path}.speeds"),
            "must list at least one speed",
        ));
    }
    if let Some(k) = speeds.iter().position(|s| !s.is_finite()) {
        return Err(invalid(format!("{path}.speeds[{k}]"), "must be finite"));
    }
    if coordinates.is_empty() {
        return Err(invalid(
            format!("{path}.coordinates"),
            "must list the independent coordinates (\"JOINT.COORDINATE\", as many as the degrees of freedom): joint coordinates move with the mechanism",
        ));
    }
    Ok(())
}

/// `file` with driver `index` at `speed`.
pub fn at_speed(file: &ModelFile, index: usize, speed: f64) -> ModelFile {
    let mut f = file.clone();
    if let MotionSpec::ConstantSpeed { rate, .. } = &mut f.drivers[index].motion {
        *rate = speed;
    }
    f
}

/// The columns for `modes` modes, the speed in `unit`.
pub fn columns(unit: Unit, modes: usize) -> Vec<String> {
    let mut c = vec![match unit {
        Unit::Angle => "speed_rad_s".to_string(),
        Unit::Length => "speed_m_s".to_string(),
    }];
    if unit == Unit::Angle {
        c.push("running_frequency_hz".into());
    }
    c.push("stable".into());
    c.push("largest_real_part_per_s".into());
    for k in 1..=modes {
        c.push(format!("mode{k}_frequency_hz"));
        c.push(format!("mode{k}_damping_ratio"));
    }
    c
}

/// The d modes of `found` as (frequency [Hz], damping ratio), in
/// increasing frequency (see the module docs).
pub fn paired(found: &[VibrationMode]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = found
        .iter()
        .filter(|m| m.imaginary > 0.0)
        .map(|m| (m.damped_frequency_hz, m.damping_ratio))
        .collect();
    let mut reals: Vec<f64> = found
        .iter()
        .filter(|m| m.imaginary == 0.0)
        .map(|m| m.real)
        .collect();
    reals.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
    for pair in reals.chunks(2) {
        let hi = pair.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let zeta = if hi > 0.0 {
            -1.0
        } else if hi < 0.0 {
            1.0
        } else {
            0.0
        };
        out.push((0.0, zeta));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.total_cmp(&a.1)));
    out
}

/// The row of one speed: the speed, its running frequency (rotations), 1
/// if no mode grows, the largest real part of an eigenvalue, and the
/// paired modes (NaN where fewer than `modes`).
pub fn row(unit: Unit, speed: f64, found: &[VibrationMode], modes: usize, row: &mut Vec<f64>) {
    row.clear();
    row.push(speed);
    if unit == Unit::Angle {
        row.push(speed / TAU);
    }
    let largest = found
        .iter()
        .map(|m| m.real)
        .fold(f64::NEG_INFINITY, f64::max);
    let largest = if largest.is_finite() { largest } else { 0.0 };
    row.push(if largest > 0.0 { 0.0 } else { 1.0 });
    row.push(largest);
    let p = paired(found);
    for k in 0..modes {
        let (f, z) = p.get(k).copied().unwrap_or((f64::NAN, f64::NAN));
        row.push(f);
        // An undamped mode's ratio is -0 / |s|: written as 0.
        row.push(z + 0.0);
    }
}
