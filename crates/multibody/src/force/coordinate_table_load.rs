//! A load tabulated against a joint coordinate: a gas force against a crank
//! angle, a cam load against a cam angle, a spring characteristic against a
//! slider's travel.
//!
//! The law reads the frames of the joint's two markers and evaluates the
//! joint's coordinate from them (an angle in (-pi, pi]: the law keeps no
//! memory of turns, so a table against an angle should be periodic with
//! period 2 pi, or span (-pi, pi]). The value `f(q)` then either scales a
//! force and torque at a marker, or acts along the coordinate itself: a
//! torque about a revolute's axis or a force along a prismatic's, `+f` on
//! the joint's body i and the reaction on body j (its power is `f q'`).

use super::law::{ForceAt, ForceInput, ForceLaw};
use super::load_frame::LoadFrame;
use crate::error::{MultibodyError, Result};
use crate::ids::MarkerId;
use crate::joint::constraint::{ConstraintInput, DynConstraint, Need};
use crate::math::{mul3, Real, Table, Vec3};
use std::sync::Arc;

/// Where a coordinate-tabulated load acts.
#[derive(Debug, Clone, PartialEq)]
pub enum CoordinateLoadAction {
    /// Along the coordinate: a generalised force `f(q)` on it (torque [N m]
    /// for an angle, force [N] for a length), on body i of the joint, with
    /// the reaction on body j.
    AlongCoordinate,
    /// `f(q) force` [N] and `f(q) torque` [N m] at a marker's origin.
    AtMarker {
        /// The marker.
        marker: MarkerId,
        /// The frame of `force` and `torque`.
        frame: LoadFrame,
        /// The force per unit table value.
        force: Vec3,
        /// The torque per unit table value.
        torque: Vec3,
    },
}

/// A load tabulated against coordinate `coordinate` of a joint.
#[derive(Debug, Clone)]
pub struct CoordinateTableLoad {
    /// The joint's markers (i, j), then the marker acted at, if any.
    markers: Vec<MarkerId>,
    joint: Arc<dyn DynConstraint>,
    coordinate: usize,
    action: CoordinateLoadAction,
    table: Arc<Table>,
}

impl CoordinateTableLoad {
    /// The load `table(q)` on coordinate `coordinate` of `joint` (a
    /// two-marker joint on two bodies, as every built-in joint with
    /// coordinates is; `ModelBuilder::joint_constraint` gives it).
    pub fn new(
        joint: Arc<dyn DynConstraint>,
        coordinate: usize,
        action: CoordinateLoadAction,
        table: Arc<Table>,
    ) -> Result<Self> {
        let bad = |problem: String| MultibodyError::InvalidParameter {
            element: "force",
            name: "coordinate table load".into(),
            parameter: "joint",
            problem,
        };
        if joint.markers().len() != 2 || joint.bodies().len() != 2 {
            return Err(bad(format!(
                "must be a two-marker joint on two bodies, a {} joint reads {} markers",
                joint.kind(),
                joint.markers().len()
            )));
        }
        if coordinate >= joint.coordinates().len() {
            return Err(bad(format!(
                "a {} joint has {} coordinate(s), index {coordinate} was asked for",
                joint.kind(),
                joint.coordinates().len()
            )));
        }
        let mut markers = joint.markers().to_vec();
        if let CoordinateLoadAction::AtMarker { marker, .. } = &action {
            markers.push(*marker);
        }
        Ok(CoordinateTableLoad {
            markers,
            joint,
            coordinate,
            action,
            table,
        })
    }
}

impl ForceLaw for CoordinateTableLoad {
    fn kind(&self) -> &'static str {
        "coordinate table load"
    }
    fn markers(&self) -> &[MarkerId] {
        &self.markers
    }
    fn parameters(&self) -> Vec<(&'static str, f64)> {
        self.joint.parameters()
    }
    fn evaluate<S: Real>(&self, input: &ForceInput<S>, out: &mut [ForceAt<S>]) {
        let joint_input = ConstraintInput {
            markers: &input.markers[..2],
            time: input.time,
            params: input.params,
            memory: &[],
            need: Need::All,
        };
        let row =
            crate::joint::constraint::coordinate_dyn(&*self.joint, &joint_input, self.coordinate);
        let value = self.table.eval_real(row.value);
        match &self.action {
            CoordinateLoadAction::AlongCoordinate => {
                // The generalised force `value` on q acts on each body through
                // the coordinate's velocity row: force `value lin` at the centre
                // of mass and torque `value ang`; at the marker origin (arm a)
                // the torque is `value ang - a x (value lin)`.
                for (k, jac) in [row.i, row.j].iter().enumerate() {
                    let force_w = mul3(&jac.lin_w, value);
                    let torque_w = mul3(&jac.ang_w, value) - input.markers[k].arm_w.cross(&force_w);
                    out[k] = ForceAt { force_w, torque_w };
                }
            }
            CoordinateLoadAction::AtMarker {
                frame,
                force,
                torque,
                ..
            } => {
                let at = &input.markers[2];
                out[2] = ForceAt {
                    force_w: mul3(&frame.to_world(at, force), value),
                    torque_w: mul3(&frame.to_world(at, torque), value),
                };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::force::law::ForceLaw;
    use crate::ids::{BodyId, ModelTag};
    use crate::joint::revolute::Revolute;
    use crate::joint::MarkerPair;
    use crate::kinematics::{BodyKin, MarkerKin};
    use crate::math::{Dual, Interpolation, M3, V3};

    /// Marker i on a body turned by theta about z, marker j on the ground:
    /// the revolute's coordinate is theta, so the load at marker i is
    /// f(theta) (0, 0, 2) with f linear through (0, 1) and (1, 4): its
    /// value 1 + 3 theta and, in dual numbers along theta, its derivative
    /// 3 x 2 = 6; along the coordinate the torque on body i is f(theta)
    /// about z and on body j its opposite.
    #[test]
    fn value_and_derivative_along_the_coordinate() {
        let tag = ModelTag::fresh();
        let pair = MarkerPair {
            markers: [MarkerId::new(tag, 0), MarkerId::new(tag, 1)],
            bodies: [BodyId::new(tag, 0), BodyId::GROUND],
        };
        let table = Arc::new(
            Table::new(vec![0.0, 1.0], vec![1.0, 4.0], Interpolation::Linear, false).unwrap(),
        );
        let theta = 0.4;
        let t = Dual::variable(theta, 0);
        let (c, s) = (t.cos(), t.sin());
        let (z, o) = (Dual::cst(0.0), Dual::cst(1.0));
        let body = BodyKin {
            position_w: V3::new(z, z, z),
            rot_wb: M3::new(c, -s, z, s, c, z, z, z, o),
            velocity_w: V3::zeros(),
            omega_w: V3::zeros(),
        };
        let mi = MarkerKin::new(body, &V3::zeros(), &M3::identity());
        let mj = MarkerKin::new(BodyKin::ground(), &V3::zeros(), &M3::identity());
        let at_marker = CoordinateTableLoad::new(
            Arc::new(Revolute::new(pair)),
            0,
            CoordinateLoadAction::AtMarker {
                marker: pair.markers[0],
                frame: LoadFrame::World,
                force: Vec3::new(0.0, 0.0, 2.0),
                torque: Vec3::zeros(),
            },
            Arc::clone(&table),
        )
        .unwrap();
        let frames = [mi, mj, mi];
        let input = ForceInput {
            markers: &frames,
            time: Dual::cst(0.0),
            params: &[],
        };
        let mut out = [ForceAt::<Dual>::default(); 3];
        ForceLaw::evaluate(&at_marker, &input, &mut out);
        let fz = out[2].force_w.z;
        assert!((fz.re - 2.0 * (1.0 + 3.0 * theta)).abs() < 1e-14);
        assert!((fz.du[0] - 6.0).abs() < 1e-12, "{}", fz.du[0]);
        let along = CoordinateTableLoad::new(
            Arc::new(Revolute::new(pair)),
            0,
            CoordinateLoadAction::AlongCoordinate,
            table,
        )
        .unwrap();
        let mut out = [ForceAt::<Dual>::default(); 2];
        ForceLaw::evaluate(&along, &input, &mut out[..]);
        assert!((out[0].torque_w.z.re - (1.0 + 3.0 * theta)).abs() < 1e-14);
        assert!((out[1].torque_w.z.re + (1.0 + 3.0 * theta)).abs() < 1e-14);
        assert!(crate::math::re3(&out[0].force_w).norm() < 1e-14);
    }
}
