//! A free run's brake as a force law of the shaft's speed, so that the
//! linearisation of the free-running machine differentiates it (its slope
//! `dT/domega` damps the speed mode of the free machine).
//!
//! The torque is [`BrakeLaw::torque_nm`] about world z on the shaft, at
//! the shaft's centre of mass. In `f64` the speed is read from the state as
//! the closure it replaces read it (the quaternion turning the body-frame
//! angular velocity), so that free runs are unchanged to the last bit; in
//! dual numbers from the shaft's frame, whose lanes carry the derivatives.

use crate::params::BrakeLaw;
use multibody::force::{DynForceLaw, ForceAt, ForceInput};
use multibody::math::{Dual, Real, V3};
use multibody::{BodyId, MarkerId, State};

/// The brake torque on the shaft.
#[derive(Debug, Clone)]
pub struct BrakeTorque {
    shaft: [BodyId; 1],
    law: BrakeLaw,
}

impl BrakeTorque {
    /// The brake `law` on body `shaft` (its axis world z).
    pub fn new(shaft: BodyId, law: BrakeLaw) -> Self {
        BrakeTorque {
            shaft: [shaft],
            law,
        }
    }

    /// The torque ON the shaft about +z [N m] at speed `omega` [rad/s], in
    /// any scalar: [`BrakeLaw::torque_nm`].
    pub fn torque<S: Real>(&self, omega: S) -> S {
        match self.law {
            BrakeLaw::Constant { torque_nm } => S::cst(-torque_nm),
            BrakeLaw::Proportional { coefficient_nm_s } => omega.scale(-coefficient_nm_s),
        }
    }

    /// `dT/domega` [N m s]: the brake's slope (minus the damping it adds).
    pub fn slope_nm_s(&self) -> f64 {
        match self.law {
            BrakeLaw::Constant { .. } => 0.0,
            BrakeLaw::Proportional { coefficient_nm_s } => -coefficient_nm_s,
        }
    }

    fn wrench<S: Real>(torque: S) -> ForceAt<S> {
        ForceAt {
            force_w: V3::zeros(),
            torque_w: V3::new(S::zero(), S::zero(), torque),
        }
    }
}

impl DynForceLaw for BrakeTorque {
    fn kind(&self) -> &'static str {
        "brake torque"
    }
    fn markers(&self) -> &[MarkerId] {
        &[]
    }
    fn bodies(&self) -> &[BodyId] {
        &self.shaft
    }
    fn parameters(&self) -> Vec<(&'static str, f64)> {
        Vec::new()
    }
    fn evaluate_f64(&self, _input: &ForceInput<f64>, state: &State, out: &mut [ForceAt<f64>]) {
        let k = self.shaft[0].index();
        let w = (state.rot_wb[k] * state.angular_velocity_b[k]).z;
        out[0] = Self::wrench(self.torque(w));
    }
    fn evaluate_dual(&self, input: &ForceInput<Dual>, _state: &State, out: &mut [ForceAt<Dual>]) {
        let w = input.markers[0].body.omega_w.z;
        out[0] = Self::wrench(self.torque(w));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The generic torque is the law's in `f64`, and its dual derivative is
    /// the slope.
    #[test]
    fn torque_and_slope_are_the_laws() {
        for law in [
            BrakeLaw::Constant { torque_nm: 12.5 },
            BrakeLaw::Proportional {
                coefficient_nm_s: 0.3,
            },
        ] {
            let b = BrakeTorque::new(BodyId::GROUND, law);
            for w in [0.0, 150.0, 209.4] {
                assert_eq!(b.torque(w).to_bits(), law.torque_nm(w).to_bits());
                let d = b.torque(Dual::variable(w, 0));
                assert_eq!(d.re, law.torque_nm(w));
                assert_eq!(d.du[0], b.slope_nm_s());
            }
        }
    }
}
