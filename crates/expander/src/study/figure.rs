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

    /// The signal as the vector it is the length of (`norm`), or as its
    /// one signed component: linear in the record's fields, so the same
    /// function of a record of derivatives gives the vector's derivative.
    /// What an optimiser linearises instead of the length, whose slope
    /// jumps where the vector passes through zero.
    pub fn components(&self, rec: &StepRecord) -> Components {
        let v3 = |v: Vec3| Components {
            v: [v.x, v.y, v.z],
            len: 3,
            norm: true,
        };
        match *self {
            Signal::JointForce(j) => v3(rec.joints[j].force_on_i_w_n),
            Signal::JointMoment(j) => v3(rec.joints[j].torque_on_i_w_nm),
            Signal::LateralForce(i) => Components {
                v: [rec.lateral_radial_n[i], rec.lateral_tangential_n[i], 0.0],
                len: 2,
                norm: true,
            },
            Signal::GearToothForce => Components {
                v: [rec.gear_tooth_force_n, 0.0, 0.0],
                len: 1,
                norm: true,
            },
            Signal::BrakeTorque => Components {
                v: [rec.brake_torque_nm, 0.0, 0.0],
                len: 1,
                norm: false,
            },
        }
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

/// A signal's vector at one step ([`Signal::components`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Components {
    /// The components; those from `len` on are 0.
    pub v: [f64; 3],
    /// How many components the vector has (1 to 3).
    pub len: usize,
    /// The signal is the vector's length (else its first component, signed).
    pub norm: bool,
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
