//! One figure of merit and the signal of the step records it reduces:
//! what the revolution's figures (`merit`) and the tribology's
//! (`contact_merit`) are made of, below both.

use crate::revolution::{norm_and_rate, StepRecord};
use multibody::Vec3;

/// A scalar of one step record.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signal {
    /// |force ON the joint's first body BY its second| of joint `j` (model order) [N].
    JointForce(usize),
    /// |torque ON the joint's first body BY its second| of joint `j` [N m].
    JointMoment(usize),
    /// |lateral force ON piston `i` BY its cylinder| [N].
    LateralForce(usize),
    /// |tooth force ON the plate BY the crank-case gear| [N].
    GearToothForce,
    /// Torque ON the shaft BY the brake about +z [N m].
    BrakeTorque,
}

impl Signal {
    /// Value of the signal in `rec`.
    pub fn value(&self, rec: &StepRecord) -> f64 {
        self.value_and_rate(rec, None).0
    }

    /// Derivative of the signal, `rec` the record and `rate` the record of
    /// the derivatives of its fields (same layout, every field d/dp).
    pub fn derivative(&self, rec: &StepRecord, rate: &StepRecord) -> f64 {
        self.value_and_rate(rec, Some(rate)).1
    }

    fn value_and_rate(&self, rec: &StepRecord, rate: Option<&StepRecord>) -> (f64, f64) {
        let zero = Vec3::zeros();
        match *self {
            Signal::JointForce(j) => norm_and_rate(
                rec.joints[j].force_on_i_w_n,
                rate.map_or(zero, |r| r.joints[j].force_on_i_w_n),
            ),
            Signal::JointMoment(j) => norm_and_rate(
                rec.joints[j].torque_on_i_w_nm,
                rate.map_or(zero, |r| r.joints[j].torque_on_i_w_nm),
            ),
            Signal::LateralForce(i) => {
                let lateral = |r: &StepRecord| {
                    Vec3::new(r.lateral_radial_n[i], r.lateral_tangential_n[i], 0.0)
                };
                norm_and_rate(lateral(rec), rate.map_or(zero, lateral))
            }
            Signal::GearToothForce => {
                let f = rec.gear_tooth_force_n;
                let df = rate.map_or(0.0, |r| r.gear_tooth_force_n);
                (f.abs(), if f < 0.0 { -df } else { df })
            }
            Signal::BrakeTorque => (rec.brake_torque_nm, rate.map_or(0.0, |r| r.brake_torque_nm)),
        }
    }
}

/// One figure of merit as computed.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Unique name with its unit (`rod1_plate_ball_force_peak_n`).
    pub name: String,
    /// Value [unit of the name].
    pub value: f64,
    /// The signal and the step (index from phi = 0) of a peak; `None` for means
    /// and for figures that are not reductions of a signal.
    pub at: Option<(Signal, usize)>,
    /// Shaft angle of the peak [deg].
    pub at_phi_deg: Option<f64>,
}
