//! A scalar displacement of the mechanism (a joint coordinate, a body's
//! position or rotation along a world direction, a marker's position): the
//! outputs of a linear model and the independent coordinates it may be
//! written in, and its row in body coordinates.

use crate::error::{MultibodyError, Result};
use crate::joint::constraint::Need;
use crate::math::Vec3;
use crate::model::frames::{block_input, frame_buffer, frames_at};
use crate::model::handles::{BodyId, JointId, MarkerId};
use crate::model::Model;
use crate::state::State;

/// A scalar displacement of the mechanism: an output, or one of the chosen
/// independent coordinates.
#[derive(Debug, Clone, PartialEq)]
pub enum Measure {
    /// A joint coordinate (by its name, e.g. "rotation") [m or rad].
    Coordinate {
        /// The joint.
        joint: JointId,
        /// The coordinate's name.
        name: String,
    },
    /// A body's centre-of-mass displacement along a world direction [m].
    Position {
        /// The body.
        body: BodyId,
        /// The direction (normalised here).
        direction_w: Vec3,
    },
    /// A body's rotation about a world axis [rad].
    Rotation {
        /// The body.
        body: BodyId,
        /// The axis (normalised here).
        axis_w: Vec3,
    },
    /// A marker origin's displacement along a world direction [m]: a
    /// sensor's position (its velocity and acceleration as outputs).
    Point {
        /// The marker.
        marker: MarkerId,
        /// The direction (normalised here).
        direction_w: Vec3,
    },
}

/// The row of a measure in body coordinates at `state`.
pub(crate) fn measure_row(model: &Model, state: &State, measure: &Measure) -> Result<Vec<f64>> {
    let n = 6 * model.bodies().len();
    let mut row = vec![0.0; n];
    let unit = |v: &Vec3, what: &'static str| -> Result<Vec3> {
        let norm = v.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(MultibodyError::InvalidParameter {
                element: "measure",
                name: format!("{measure:?}"),
                parameter: what,
                problem: "must be a finite, non-zero vector".into(),
            });
        }
        Ok(v / norm)
    };
    match measure {
        Measure::Position { body, direction_w } => {
            let e = unit(direction_w, "direction_w")?;
            if let Some(k) = model.body_index(*body)? {
                row[6 * k..6 * k + 3].copy_from_slice(e.as_slice());
            }
        }
        Measure::Rotation { body, axis_w } => {
            let e = unit(axis_w, "axis_w")?;
            if let Some(k) = model.body_index(*body)? {
                let e_b = state.kin(k).rot_wb.tr_mul(&e);
                row[6 * k + 3..6 * k + 6].copy_from_slice(e_b.as_slice());
            }
        }
        Measure::Point {
            marker,
            direction_w,
        } => {
            let e = unit(direction_w, "direction_w")?;
            let at = state.marker_kin(model, *marker)?;
            if let Some(k) = model.marker(*marker)?.body.moving() {
                // d(x + R a) = dx + R (dtheta x a_b) = dx - arm_w x R dtheta.
                let ang_b = state.kin(k).rot_wb.tr_mul(&at.arm_w.cross(&e));
                row[6 * k..6 * k + 3].copy_from_slice(e.as_slice());
                row[6 * k + 3..6 * k + 6].copy_from_slice(ang_b.as_slice());
            }
        }
        Measure::Coordinate { joint, name } => {
            let j = model.joint(*joint)?;
            let index =
                j.coordinate_index(name)
                    .ok_or_else(|| MultibodyError::InvalidCoordinate {
                        element: "measure",
                        name: name.clone(),
                        joint: j.name.clone(),
                        kind: j.kind(),
                        problem: format!(
                            "it has no coordinate '{name}' (it has: {})",
                            j.coordinates()
                                .iter()
                                .map(|c| c.name)
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    })?;
            let block = model.joint_block(*joint)?;
            let mut frames = frame_buffer();
            let count = frames_at(model, state, block, &mut frames);
            let input = block_input(
                model,
                block,
                &frames[..count],
                state.time,
                &state.memory,
                Need::All,
            );
            let r = block.constraint.coordinate_f64(&input, index);
            for (jac, body) in [r.i, r.j].iter().zip(model.block_bodies(block)) {
                let Some(k) = body.moving() else { continue };
                let ang_b = state.kin(k).rot_wb.tr_mul(&jac.ang_w);
                for i in 0..3 {
                    row[6 * k + i] += jac.lin_w[i];
                    row[6 * k + 3 + i] += ang_b[i];
                }
            }
        }
    }
    Ok(row)
}
