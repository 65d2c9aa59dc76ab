//! How the velocity and acceleration levels of the constraints and of
//! measured displacements change with the state, for a linearisation along
//! a motion: exact, by evaluating them in dual numbers along every pose and
//! velocity coordinate of their bodies ([`super::derivatives`]).
//!
//! For a row with Jacobian `G(q)` (body coordinates: world displacement and
//! body rotation vector; velocities `v_w`, `omega_b`), velocity right-hand
//! side `b(q, t)` and acceleration right-hand side `gamma(q, nu, t)`
//! (`G nu' = gamma`), about a state with velocities `nu` and accelerations
//! `a`:
//!
//! * `velocity_q = d(G nu - b)/dq` at fixed `nu`: how a displacement
//!   changes the velocity level (a rotating Jacobian times the speed);
//! * `acceleration_q = d(G a - gamma)/dq`, `acceleration_nu =
//!   -d(gamma)/dnu`: how the acceleration level changes (the centripetal
//!   and Coriolis terms).
//!
//! At rest in an equilibrium (`nu = 0`, `a = 0`) all three vanish. A
//! measure (a joint coordinate `m(q)`, a body's position or rotation along
//! a world direction, a marker's position) has rate `R(q) nu` and second
//! derivative `R(q) nu' - g(q, nu)`: the same three matrices with `b = 0`
//! and `gamma = g`.

use super::derivatives::{
    dual_body, evaluate_own_block_dual, mul3v, BodySeed, DualDirections, DualRows,
};
use super::measure::Measure;
use crate::error::{MultibodyError, Result};
use crate::joint::constraint::{ConstraintInput, Jac, Need};
use crate::kinematics::{BodyKin, MarkerKin};
use crate::math::{Dual, Real, Vec3, LANES, M3, V3};
use crate::model::{ConstraintBlock, Model, MAX_CONSTRAINT_MARKERS};
use crate::state::State;
use faer::Mat;

/// The three derivative matrices of some rows (rows x 6n each).
#[derive(Debug, Clone)]
pub(crate) struct RowRates {
    /// `d(G nu - b)/dq`.
    pub velocity_q: Mat<f64>,
    /// `d(G a - gamma)/dq`.
    pub acceleration_q: Mat<f64>,
    /// `d(G a - gamma)/dnu`.
    pub acceleration_nu: Mat<f64>,
}

impl RowRates {
    fn zeros(rows: usize, n: usize) -> Self {
        RowRates {
            velocity_q: Mat::zeros(rows, n),
            acceleration_q: Mat::zeros(rows, n),
            acceleration_nu: Mat::zeros(rows, n),
        }
    }

    /// Stores the lanes of a row's velocity level `v` and acceleration
    /// level `acc` along `dirs` (moving body, coordinate 0..12).
    fn store(&mut self, row: usize, dirs: &[(usize, usize)], v: Dual, acc: Dual) {
        for (l, &(k, c)) in dirs.iter().enumerate() {
            if c < 6 {
                self.velocity_q[(row, 6 * k + c)] += v.du[l];
                self.acceleration_q[(row, 6 * k + c)] += acc.du[l];
            } else {
                self.acceleration_nu[(row, 6 * k + c - 6)] += acc.du[l];
            }
        }
    }
}

/// The seed of moving body `k` along `dirs` (lane l along `dirs[l]`).
fn seed(k: usize, dirs: &[(usize, usize)], rot_wb: &M3<f64>) -> BodySeed {
    let mut s = BodySeed::default();
    for (l, &(b, c)) in dirs.iter().enumerate() {
        if b != k {
            continue;
        }
        let mut e = Vec3::zeros();
        e[c % 3] = 1.0;
        match c / 3 {
            0 => s.dx_w[l] = e,
            1 => s.dtheta_w[l] = rot_wb * e,
            2 => s.dv_w[l] = e,
            _ => s.domega_b[l] = e,
        }
    }
    s
}

/// Every (moving body, coordinate) direction of `bodies`, in chunks of
/// [`LANES`].
fn directions(bodies: &[usize]) -> Vec<Vec<(usize, usize)>> {
    let all: Vec<(usize, usize)> = bodies
        .iter()
        .flat_map(|&k| (0..12).map(move |c| (k, c)))
        .collect();
    all.chunks(LANES).map(|c| c.to_vec()).collect()
}

fn dot(a: &V3<Dual>, b: &V3<Dual>) -> Dual {
    a.x * b.x + a.y * b.y + a.z * b.z
}

fn cross(a: &V3<Dual>, b: &V3<Dual>) -> V3<Dual> {
    V3::new(
        a.y * b.z - a.z * b.y,
        a.z * b.x - a.x * b.z,
        a.x * b.y - a.y * b.x,
    )
}

fn constant(v: &Vec3) -> V3<Dual> {
    V3::new(Dual::cst(v.x), Dual::cst(v.y), Dual::cst(v.z))
}

/// The dual kinematics of body `body` (moving index or the ground) along
/// `dirs`.
fn body_along(state: &State, body: Option<usize>, dirs: &[(usize, usize)]) -> BodyKin<Dual> {
    match body {
        None => BodyKin::<Dual>::ground(),
        Some(k) => {
            let kin = state.kin(k);
            dual_body(
                &kin,
                &state.angular_velocity_b[k],
                &seed(k, dirs, &kin.rot_wb),
            )
        }
    }
}

/// A Jacobian block against a body's velocities (`G nu`) and against its
/// accelerations held in body coordinates (`G a`: `omega'_w = R omega'_b`).
fn rate_and_acceleration(
    jac: &Jac<Dual>,
    body: &BodyKin<Dual>,
    state: &State,
    moving: Option<usize>,
) -> (Dual, Dual) {
    let Some(k) = moving else {
        return (Dual::cst(0.0), Dual::cst(0.0));
    };
    let rate = dot(&jac.lin_w, &body.velocity_w) + dot(&jac.ang_w, &body.omega_w);
    let alpha_w = mul3v(&body.rot_wb, &constant(&state.angular_acceleration_b[k]));
    let acc = dot(&jac.lin_w, &constant(&state.acceleration_w[k])) + dot(&jac.ang_w, &alpha_w);
    (rate, acc)
}

/// The moving bodies of `block`, each once.
fn block_moving(model: &Model, block: &ConstraintBlock) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::new();
    for b in model.block_bodies(block) {
        if let Some(k) = b.moving() {
            if !out.contains(&k) {
                out.push(k);
            }
        }
    }
    out
}

/// The rates of the model's equations `rows` (indices into the model's
/// equations) at `state`, whose accelerations are solved.
pub(crate) fn constraint_rates(model: &Model, state: &State, rows: &[usize]) -> RowRates {
    let n = 6 * model.bodies().len();
    let mut out = RowRates::zeros(rows.len(), n);
    let no_marker = |_: usize| None;
    let no_param = |_: usize| [0.0; LANES];
    for block in model.constraint_blocks() {
        let mine: Vec<(usize, usize)> = rows
            .iter()
            .enumerate()
            .filter(|(_, &r)| r >= block.first_row && r < block.first_row + block.rows)
            .map(|(a, &r)| (a, r - block.first_row))
            .collect();
        if mine.is_empty() {
            continue;
        }
        let bodies = model.block_bodies(block);
        let nbb = bodies.len();
        let mut dual = DualRows::for_block(block);
        for dirs in directions(&block_moving(model, block)) {
            let seeds = |k: usize| seed(k, &dirs, &state.kin(k).rot_wb);
            let along = DualDirections {
                bodies: &seeds,
                markers: &no_marker,
                time_du: [0.0; LANES],
                params_du: &no_param,
            };
            evaluate_own_block_dual(model, state, block, &along, Need::All, &mut dual);
            let kins: Vec<BodyKin<Dual>> = bodies
                .iter()
                .map(|b| body_along(state, b.moving(), &dirs))
                .collect();
            for &(a, r) in &mine {
                let mut v = -dual.vel_rhs[r];
                let mut acc = -dual.gamma[r];
                for (local, b) in bodies.iter().enumerate() {
                    let (dv, da) = rate_and_acceleration(
                        &dual.jac[r * nbb + local],
                        &kins[local],
                        state,
                        b.moving(),
                    );
                    v += dv;
                    acc += da;
                }
                out.store(a, &dirs, v, acc);
            }
        }
    }
    out
}

/// The rates of `measures` at `state`, whose accelerations are solved.
pub(crate) fn measure_rates(
    model: &Model,
    state: &State,
    measures: &[Measure],
) -> Result<RowRates> {
    let n = 6 * model.bodies().len();
    let mut out = RowRates::zeros(measures.len(), n);
    for (a, measure) in measures.iter().enumerate() {
        match measure {
            Measure::Position { body, .. } => {
                // Rate e . v, second derivative e . v': constant rows.
                model.body_index(*body)?;
            }
            Measure::Rotation { body, axis_w } => {
                let Some(k) = model.body_index(*body)? else {
                    continue;
                };
                let e = constant(&unit(axis_w));
                for dirs in directions(&[k]) {
                    let kin = body_along(state, Some(k), &dirs);
                    let alpha_w = mul3v(&kin.rot_wb, &constant(&state.angular_acceleration_b[k]));
                    out.store(a, &dirs, dot(&e, &kin.omega_w), dot(&e, &alpha_w));
                }
            }
            Measure::Point {
                marker,
                direction_w,
            } => {
                let m = model.marker(*marker)?;
                let Some(k) = m.body.moving() else { continue };
                let e = constant(&unit(direction_w));
                for dirs in directions(&[k]) {
                    let kin = body_along(state, Some(k), &dirs);
                    let arm = mul3v(&kin.rot_wb, &constant(&m.position_b));
                    let alpha_w = mul3v(&kin.rot_wb, &constant(&state.angular_acceleration_b[k]));
                    let rate = kin.velocity_w + cross(&kin.omega_w, &arm);
                    let acc = constant(&state.acceleration_w[k])
                        + cross(&alpha_w, &arm)
                        + cross(&kin.omega_w, &cross(&kin.omega_w, &arm));
                    out.store(a, &dirs, dot(&e, &rate), dot(&e, &acc));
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
                            problem: format!("it has no coordinate '{name}'"),
                        })?;
                let block = model.joint_block(*joint)?;
                let bodies = model.block_bodies(block);
                let params: Vec<Dual> = model.parameter_values()[block.params.clone()]
                    .iter()
                    .map(|&p| Dual::cst(p))
                    .collect();
                for dirs in directions(&block_moving(model, block)) {
                    let frames = block_frames(model, state, block, &dirs);
                    let input = ConstraintInput {
                        markers: &frames[..model.block_markers(block).len()],
                        time: Dual::cst(state.time),
                        params: &params,
                        memory: &state.memory[block.memory.clone()],
                        need: Need::All,
                    };
                    let c = block.constraint.coordinate_dual(&input, index);
                    let mut v = Dual::cst(0.0);
                    let mut acc = -c.gamma;
                    for (jac, b) in [c.i, c.j].iter().zip(bodies) {
                        let kin = body_along(state, b.moving(), &dirs);
                        let (dv, da) = rate_and_acceleration(jac, &kin, state, b.moving());
                        v += dv;
                        acc += da;
                    }
                    out.store(a, &dirs, v, acc);
                }
            }
        }
    }
    Ok(out)
}

/// A direction normalised (measures are checked for non-zero directions
/// where their rows are built).
fn unit(v: &Vec3) -> Vec3 {
    let norm = v.norm();
    if norm > 0.0 {
        v / norm
    } else {
        *v
    }
}

/// The dual frames of `block`'s markers along `dirs`.
fn block_frames(
    model: &Model,
    state: &State,
    block: &ConstraintBlock,
    dirs: &[(usize, usize)],
) -> [MarkerKin<Dual>; MAX_CONSTRAINT_MARKERS] {
    let ground = BodyKin::<Dual>::ground();
    let mut frames = [MarkerKin {
        body: ground,
        arm_w: V3::zeros(),
        point_w: V3::zeros(),
        rot_wm: M3::identity(),
    }; MAX_CONSTRAINT_MARKERS];
    for (slot, id) in frames.iter_mut().zip(model.block_markers(block)) {
        let m = &model.markers()[id.index()];
        let body = body_along(state, m.body.moving(), dirs);
        *slot = super::derivatives::dual_marker(
            &body,
            &m.position_b,
            &m.rot_bm_matrix,
            None,
            block.axes,
        );
    }
    frames
}
