//! A singular position told from redundant equations. Equations found
//! dependent at one configuration are tested again at a nearby one: the
//! poses moved by a small pseudo-random step (1 % of the length scale and
//! 0.01 rad) and assembled back onto the joints' equations with the drivers
//! left out, so that the mechanism moves along its free motion away from a
//! change point or a dead centre. Equations dependent there too are
//! redundant (dependent everywhere); the others lost their rank only at
//! this configuration, which no policy on redundant rows can fix: dropping
//! them would leave the mechanism unconstrained once it moves on.

use crate::error::Result;
use crate::math::{exp_rotation, Vec3};
use crate::model::Model;
use crate::state::State;
use crate::workspace::{RedundancyPolicy, Workspace};

/// The assembly of the nearby configuration, given by the caller (the
/// assembly, which itself factorises through the rank test that calls this
/// one), so that this test sits below both: the assembly with default
/// options of `state` in `ws`.
pub(crate) type ProbeAssembly = fn(&Model, &mut State, &mut Workspace) -> Result<()>;

/// Size of the step to the nearby configuration, relative to the length
/// scale (and in radians): large enough that a pivot which vanishes at a
/// singular position (as the square of the distance from it) is well
/// above the dependency threshold of 1e-10 there, small enough that the
/// assembly converges from it.
const STEP: f64 = 1e-2;

/// Of the equations `found` dependent at `state` (rows evaluated there),
/// those that are independent at a nearby configuration; empty when all
/// are dependent there too, or when no nearby configuration could be
/// assembled (then they are taken as redundant, as without this test).
pub(crate) fn singular_rows(
    model: &Model,
    state: &State,
    found: &[usize],
    assemble: ProbeAssembly,
) -> Vec<usize> {
    let Some(nearby) = dependent_nearby(model, state, assemble) else {
        return Vec::new();
    };
    if nearby.len() >= found.len() {
        return Vec::new();
    }
    let lost: Vec<usize> = found
        .iter()
        .copied()
        .filter(|r| !nearby.contains(r))
        .collect();
    if lost.is_empty() {
        // Another row of the same dependency was eliminated last there.
        found[nearby.len()..].to_vec()
    } else {
        lost
    }
}

/// The equations dependent at a configuration near `state`, or `None` if
/// it cannot be assembled.
fn dependent_nearby(model: &Model, state: &State, assemble: ProbeAssembly) -> Option<Vec<usize>> {
    let mut probe = state.clone();
    // xorshift64 with a fixed seed: the same nearby configuration every run.
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut uniform = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut random3 = || Vec3::new(uniform(), uniform(), uniform());
    let l = model.length_scale();
    for k in 0..probe.position_w.len() {
        probe.position_w[k] += STEP * l * random3();
        probe.rot_wb[k] *= exp_rotation(&(STEP * random3()));
    }
    let mut ws = Workspace::new(model)
        .ok()?
        .with_redundancy(RedundancyPolicy::DropDependentRows);
    ws.kkt.set_probing();
    for block in &model.constraint_blocks()[model.joints().len()..] {
        for r in block.first_row..block.first_row + block.rows {
            ws.rows.set_active(r, false);
        }
    }
    assemble(model, &mut probe, &mut ws).ok()?;
    Some(ws.rows.dependent().to_vec())
}
