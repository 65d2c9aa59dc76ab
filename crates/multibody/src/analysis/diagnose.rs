//! Where a non-finite number came from: the first body, force element or
//! equation whose data are not finite, named (error paths only; allocates).

use super::applied::generalized_forces;
use crate::math::finite3;
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

/// A sentence naming the first non-finite input of the last solve: the
/// state of a body, an applied force, an equation's row or right-hand side;
/// or, if all inputs are finite, the overflow of the solve itself.
pub(crate) fn non_finite_cause(model: &Model, state: &State, ws: &Workspace) -> String {
    for (k, b) in model.bodies().iter().enumerate() {
        let q = state.rot_wb[k].coords;
        if !(finite3(&state.position_w[k]) && q.iter().all(|x| x.is_finite())) {
            return format!("the pose of body '{}' is not finite", b.name);
        }
        if !(finite3(&state.velocity_w[k]) && finite3(&state.angular_velocity_b[k])) {
            return format!("the velocity of body '{}' is not finite", b.name);
        }
    }
    let mut q = vec![0.0; 6 * model.bodies().len()];
    generalized_forces(model, state, ws.rows.kin(), &mut q);
    for (k, b) in model.bodies().iter().enumerate() {
        if q[6 * k..6 * k + 6].iter().any(|x| !x.is_finite()) {
            return format!(
                "the applied forces on body '{}' (gravity, force elements, gyroscopic term) are not finite",
                b.name
            );
        }
    }
    for block in model.constraint_blocks() {
        let nb = block.bodies.len();
        for r in block.first_row..block.first_row + block.rows {
            let base = block.jac_offset + (r - block.first_row) * nb;
            let row_ok = ws.rows.jac()[base..base + nb]
                .iter()
                .all(|j| finite3(&j.lin_w) && finite3(&j.ang_w));
            let e = model.equation_ref(r, ws.rows.phi()[r]);
            if !(ws.rows.phi()[r].is_finite() && row_ok) {
                return format!(
                    "equation {}[{}] ({}) has a non-finite residual or Jacobian row",
                    e.element, e.row, e.description
                );
            }
            if !(ws.rows.vel_rhs()[r].is_finite() && ws.rows.gamma()[r].is_finite()) {
                return format!(
                    "equation {}[{}] ({}) has a non-finite velocity or acceleration right-hand side",
                    e.element, e.row, e.description
                );
            }
        }
    }
    "every input is finite: the solve overflowed (forces, masses or speeds too large for double precision)".into()
}
