//! The per-step CSV table: one row per step from phi = 0, a header of unique
//! column names each ending in its unit (`_deg`, `_s`, `_pa`, `_m`, `_mps`,
//! `_mps2`, `_n`, `_nm`, `_rad_s`, `_j`). Forces are in the ground frame N
//! unless the name says radial/tangential (the cylinder frame of the spec).
//!
//! Each column's name and value come from one entry of [`columns`], so the
//! two cannot drift apart. Rows are written as they are computed.

use crate::error::{num, ExpanderError};
use crate::revolution::StepRecord;
use std::io::Write;
use std::path::PathBuf;

/// Where a column's value is in a [`StepRecord`].
#[derive(Debug, Clone, Copy)]
enum Value {
    PhiDeg,
    Time,
    Pressure(usize),
    PistonZ(usize),
    PistonVz(usize),
    PistonAz(usize),
    Radial(usize),
    Tangential(usize),
    Brake,
    Gear,
    Kinetic,
    Force(usize, usize),
    Torque(usize, usize),
    Slip(usize, usize),
    SlipSpeed(usize),
    RelW(usize, usize),
}

/// One CSV column: its name and where its value is.
#[derive(Debug, Clone)]
pub struct Column {
    /// The header name, ending in the unit.
    pub name: String,
    value: Value,
}

impl Column {
    /// The column's value in a record.
    pub fn value(&self, s: &StepRecord) -> f64 {
        match self.value {
            Value::PhiDeg => s.phi_rad.to_degrees(),
            Value::Time => s.time_s,
            Value::Pressure(i) => s.pressure_pa[i],
            Value::PistonZ(i) => s.piston_z_m[i],
            Value::PistonVz(i) => s.piston_vz_mps[i],
            Value::PistonAz(i) => s.piston_az_mps2[i],
            Value::Radial(i) => s.lateral_radial_n[i],
            Value::Tangential(i) => s.lateral_tangential_n[i],
            Value::Brake => s.brake_torque_nm,
            Value::Gear => s.gear_tooth_force_n,
            Value::Kinetic => s.kinetic_energy_j,
            Value::Force(j, c) => s.joints[j].force_on_i_n[c],
            Value::Torque(j, c) => s.joints[j].torque_on_i_nm[c],
            Value::Slip(j, c) => s.joints[j].slip_velocity_mps[c],
            Value::SlipSpeed(j) => s.joints[j].slip_velocity_mps.norm(),
            Value::RelW(j, c) => s.joints[j].relative_angular_velocity_rad_s[c],
        }
    }
}

/// The columns of a revolution of `pistons` pistons whose joints are
/// `joint_names` (model order). The bearing loads are the joint columns of
/// `shaft_bearing` and `plate_bearing`.
pub fn columns(pistons: usize, joint_names: &[String]) -> Vec<Column> {
    let col = |name: String, value| Column { name, value };
    let mut out = vec![
        col("phi_deg".into(), Value::PhiDeg),
        col("time_s".into(), Value::Time),
    ];
    type PerPiston = fn(usize) -> Value;
    let per_piston: [(&str, PerPiston); 6] = [
        ("p{}_pa", Value::Pressure),
        ("piston{}_z_m", Value::PistonZ),
        ("piston{}_vz_mps", Value::PistonVz),
        ("piston{}_az_mps2", Value::PistonAz),
        ("piston{}_lateral_radial_n", Value::Radial),
        ("piston{}_lateral_tangential_n", Value::Tangential),
    ];
    for (pattern, value) in per_piston {
        for i in 0..pistons {
            out.push(col(pattern.replace("{}", &(i + 1).to_string()), value(i)));
        }
    }
    out.push(col("brake_torque_nm".into(), Value::Brake));
    out.push(col("gear_tooth_force_n".into(), Value::Gear));
    out.push(col("kinetic_energy_j".into(), Value::Kinetic));
    for (j, name) in joint_names.iter().enumerate() {
        for (c, x) in ["x", "y", "z"].iter().enumerate() {
            out.push(col(format!("{name}_f{x}_n"), Value::Force(j, c)));
        }
        for (c, x) in ["x", "y", "z"].iter().enumerate() {
            out.push(col(format!("{name}_t{x}_nm"), Value::Torque(j, c)));
        }
        for (c, x) in ["x", "y", "z"].iter().enumerate() {
            out.push(col(format!("{name}_slip_v{x}_mps"), Value::Slip(j, c)));
        }
        out.push(col(format!("{name}_slip_speed_mps"), Value::SlipSpeed(j)));
        for (c, x) in ["x", "y", "z"].iter().enumerate() {
            out.push(col(format!("{name}_rel_w{x}_rad_s"), Value::RelW(j, c)));
        }
    }
    out
}

/// A CSV file written row by row: names once, then one line of `%.10e`
/// values per row. Refuses non-finite values (naming the column and the row).
pub struct CsvWriter<W: Write> {
    out: W,
    path: PathBuf,
    names: Vec<String>,
    line: String,
}

impl<W: Write> CsvWriter<W> {
    /// Writes the header line; `path` names the file in errors.
    pub fn new(mut out: W, path: PathBuf, names: Vec<String>) -> Result<Self, ExpanderError> {
        writeln!(out, "{}", names.join(",")).map_err(|e| ExpanderError::io(&path, e))?;
        Ok(CsvWriter {
            out,
            path,
            names,
            line: String::new(),
        })
    }

    /// Writes one row (as many values as names); `row` is the row's label in errors.
    pub fn row(
        &mut self,
        values: impl IntoIterator<Item = f64>,
        row: impl Fn() -> String,
    ) -> Result<(), ExpanderError> {
        use std::fmt::Write as _;
        self.line.clear();
        for (k, v) in values.into_iter().enumerate() {
            if !v.is_finite() {
                return Err(ExpanderError::Output(format!(
                    "{}: non-finite value {} in column `{}` at {}",
                    self.path.display(),
                    num(v),
                    self.names[k],
                    row()
                )));
            }
            let sep = if k == 0 { "" } else { "," };
            let _ = write!(self.line, "{sep}{v:.10e}");
        }
        self.line.push('\n');
        self.out
            .write_all(self.line.as_bytes())
            .map_err(|e| ExpanderError::io(&self.path, e))
    }

    /// The underlying writer, flushed.
    pub fn finish(mut self) -> Result<W, ExpanderError> {
        self.out
            .flush()
            .map_err(|e| ExpanderError::io(&self.path, e))?;
        Ok(self.out)
    }
}

/// Writes a revolution's records as CSV rows.
pub struct RevolutionTable<W: Write> {
    columns: Vec<Column>,
    csv: CsvWriter<W>,
}

impl<W: Write> RevolutionTable<W> {
    /// The header of `columns(pistons, joint_names)`.
    pub fn new(
        out: W,
        path: PathBuf,
        pistons: usize,
        joint_names: &[String],
    ) -> Result<Self, ExpanderError> {
        let columns = columns(pistons, joint_names);
        let names = columns.iter().map(|c| c.name.clone()).collect();
        Ok(RevolutionTable {
            csv: CsvWriter::new(out, path, names)?,
            columns,
        })
    }

    /// One row.
    pub fn write(&mut self, s: &StepRecord) -> Result<(), ExpanderError> {
        let cols = &self.columns;
        self.csv.row(cols.iter().map(|c| c.value(s)), || {
            format!("phi = {} deg", num(s.phi_rad.to_degrees()))
        })
    }

    /// The underlying writer, flushed.
    pub fn finish(self) -> Result<W, ExpanderError> {
        self.csv.finish()
    }
}
