//! Implicit forward dynamics: the generalized-alpha method (Chung and
//! Hulbert 1993, in the form of Arnold and Bruls 2007) on the index-3
//! equations of motion, on the Lie group of body poses (Bruls and Cardona
//! 2010), with Newton iterations on the position increments and the
//! multipliers (see `docs/dynamics.md` for the choice).
//!
//! A step from t_n to t_n+1 = t_n + h solves, for the accelerations nu'
//! (true, world linear and body angular), the pseudo-accelerations a and
//! the multipliers lambda at t_n+1,
//!
//! ```text
//! M nu' - Q(q, nu, t) + G(q)^T lambda = 0,   Phi(q, t) = 0,
//! (1 - alpha_m) a_n+1 + alpha_m a_n = (1 - alpha_f) nu'_n+1 + alpha_f nu'_n,
//! d = h nu_n + h^2 ((1/2 - beta) a_n + beta a_n+1),
//! x_n+1 = x_n + d_lin,   R_n+1 = R_n exp(d_ang),
//! nu_n+1 = nu_n + h ((1 - gamma) a_n + gamma a_n+1).
//! ```
//!
//! The unknowns of the iterations are the increments `dq` of `d` (body by
//! body, world displacement and body rotation vector) and scaled
//! multipliers: a change `dq` changes `a` by `dq / (beta h^2)`, the
//! velocities by `gamma / (beta h) dq` and the accelerations by
//! `beta' dq`, `beta' = (1 - alpha_m) / ((1 - alpha_f) beta h^2)`. Dividing
//! the equations of motion by `beta'` and taking `lambda / beta'` as the
//! unknown (the scaling of Bottasso, Bauchau and Cardona) gives the
//! iteration matrix `[M + c_v C + c_q K, G^T; G, 0]` with
//! `c_q = 1 / beta'` and `c_v = gamma / (beta h beta')`, which tends to the
//! KKT matrix of the masses as h -> 0 instead of growing like h^-4; its
//! rows are scaled as that matrix's ([`crate::kkt`]).
//!
//! `a_n` approximates the acceleration at `t_n + (alpha_m - alpha_f) h`.
//! The start takes the consistent accelerations (an O(h) error in `a_0`,
//! which costs positions and velocities O(h^3) and O(h^2) over the run,
//! the method's own order, and the iterate's multipliers a transient that
//! the outputs do not see: they are solved at each output state; a start
//! extrapolated to `t_0 + (alpha_m - alpha_f) h` would be exact to O(h^2)
//! but excites stiff modes the step does not resolve). When the step
//! changes from `h` to `h'`, `a_n` moves by `(alpha_m - alpha_f)(h' - h)`
//! times its rate over the last step, so that the method stays second
//! order across step changes and exact for constant accelerations (free
//! fall).

use super::assemble::{assemble, worst_equations, AssemblyOptions};
use super::budget::StepBudget;
use super::dynamics::{
    ensure_factorized, generalized_forces, inverse_dynamics_factorized,
    project_velocities_factorized,
};
use super::evaluate::{commit_memory, evaluate_rows, max_residual, write_scaled_rows, RowInputs};
use super::forward::{
    at_output, check_output_times, check_step, consistent_start, energies, hermite, hermite_body,
    integration_error, powers, step_toward_output, Energies, ErrorControl, ErrorScales,
    ForwardOptions, ForwardReport, Integrator, NewtonMethod, OutputTimes,
};
use super::solution::Solution;
use super::tangent::Tangents;
use crate::error::{Analysis, MultibodyError, Result};
use crate::kkt::iteration::{IterationPattern, IterationSolver};
use crate::math::{exp_rotation, skew, Rot, Vec3};
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

/// The coefficients of generalized-alpha for a spectral radius at infinity
/// (Chung and Hulbert's optimal choice: second order, the high-frequency
/// damping set by the radius, the least low-frequency damping for it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlphaCoefficients {
    /// Weight of the old pseudo-acceleration.
    pub alpha_m: f64,
    /// Weight of the old acceleration.
    pub alpha_f: f64,
    /// Newmark's beta.
    pub beta: f64,
    /// Newmark's gamma.
    pub gamma: f64,
}

impl AlphaCoefficients {
    /// The coefficients for the spectral radius `rho` (in [0, 1]).
    pub fn new(rho: f64) -> Self {
        let alpha_m = (2.0 * rho - 1.0) / (rho + 1.0);
        let alpha_f = rho / (rho + 1.0);
        let gamma = 0.5 + alpha_f - alpha_m;
        AlphaCoefficients {
            alpha_m,
            alpha_f,
            beta: 0.25 * (gamma + 0.5) * (gamma + 0.5),
            gamma,
        }
    }

    /// The pseudo-acceleration `a_n` approximates the acceleration at
    /// `t_n + shift h`.
    pub fn shift(&self) -> f64 {
        self.alpha_m - self.alpha_f
    }

    /// The local position error of a step is this times
    /// `h^2 (a_n+1 - a_n)` to leading order: with `a_n = x''(t_n + shift h)`,
    /// the update `h^2 ((1/2 - beta) a_n + beta a_n+1)` differs from the
    /// Taylor term `h^2 x''/2 + h^3 x'''/6` by `h^3 x''' (beta + shift/2 - 1/6)`,
    /// and `shift = 1/2 - gamma`.
    pub fn error_coefficient(&self) -> f64 {
        self.beta - 0.5 * self.gamma + 1.0 / 12.0
    }
}

/// A linear and an angular 3-vector of one body (world linear, body angular).
type Twist = [Vec3; 2];

/// Why a step attempt did not converge (the step is then shortened):
/// plain data, so that a retried step allocates nothing; described only
/// when the integration fails.
#[derive(Debug, Clone, Copy)]
enum NotConverged {
    /// The constraint residuals at an iterate were not finite.
    NonFiniteResidual { iteration: usize },
    /// A correction was not finite.
    NonFiniteCorrection { iteration: usize },
    /// The corrections grew with a fresh matrix at every iteration.
    Growing { iteration: usize, rate: f64 },
    /// No convergence within the iterations allowed.
    Exhausted { last: f64 },
    /// The iteration matrix could not be factorised.
    Singular(crate::kkt::FactorError),
    /// The joint friction could not be evaluated at an iterate.
    Friction { iteration: usize },
}

impl NotConverged {
    fn describe(&self, model: &Model) -> String {
        match *self {
            NotConverged::NonFiniteResidual { iteration } => {
                format!("non-finite constraint residuals at Newton iteration {iteration}")
            }
            NotConverged::NonFiniteCorrection { iteration } => {
                format!("a non-finite Newton correction at iteration {iteration}")
            }
            NotConverged::Growing { iteration, rate } => format!(
                "the Newton corrections grow (iteration {iteration}, by {rate:.2} per iteration)"
            ),
            NotConverged::Exhausted { last } => format!(
                "the Newton iterations did not converge in {MAX_ITERATIONS} iterations (last correction {last:.3e} of its tolerance)"
            ),
            NotConverged::Friction { iteration } => {
                format!("the joint friction could not be evaluated at Newton iteration {iteration}")
            }
            NotConverged::Singular(e) => format!(
                "the iteration matrix could not be factorised ({} at {})",
                e.problem,
                e.unknown
                    .map_or_else(|| "an unknown".to_string(), |u| model.unknown_name(u))
            ),
        }
    }
}

/// Tolerances of the iterations: the length [m] and angle [rad] of a
/// converged correction (the round-off floor of the coordinates: see
/// [`newton_tolerances`]), the largest correction [m, rad] accepted where
/// the corrections no longer contract (round-off of the linear solve),
/// and the largest constraint residual in units of its tolerance (raised
/// to the round-off floor of far-out mechanisms).
#[derive(Debug, Clone, Copy)]
struct Convergence {
    length: f64,
    angle: f64,
    stalled_length: f64,
    stalled_angle: f64,
    residual: f64,
}

/// Where the corrections stop contracting below their stalled bound, the
/// iterate is at the round-off of the linear solve: the bound is this
/// fraction of the step's local position error (or the projection's
/// tolerance, whichever is larger).
const STALLED_FRACTION: f64 = 1e-2;

/// The most iterations of one step attempt.
const MAX_ITERATIONS: usize = 12;
/// The most iterations with one factorisation before it is renewed
/// (modified Newton), and the contraction rate beyond which it is.
const ITERATIONS_PER_MATRIX: usize = 6;
const SLOW_RATE: f64 = 0.5;
/// A factorisation serves steps within this ratio of the one it was made for.
const STEP_RATIO_KEPT: f64 = 1.2;

/// The implicit integrator's state and buffers, allocated once per run.
struct GeneralizedAlpha {
    c: AlphaCoefficients,
    newton: NewtonMethod,
    /// At the start of the step: time, poses, velocities, accelerations,
    /// the pseudo-acceleration as the last step made it (for its step
    /// `h0`) and its rate over that step, and the multipliers.
    t0: f64,
    x0: Vec<Vec3>,
    rot0: Vec<Rot>,
    nu0: Vec<Twist>,
    acc0: Vec<Twist>,
    a0: Vec<Twist>,
    a_rate: Vec<Twist>,
    h0: f64,
    lambda0: Vec<f64>,
    /// Whether the first step has been tried (`h0` is its step).
    started: bool,
    /// The start of the last accepted step (poses, velocities,
    /// accelerations, constraint memory), for the outputs within it.
    prev_x: Vec<Vec3>,
    prev_rot: Vec<Rot>,
    prev_nu: Vec<Twist>,
    prev_acc: Vec<Twist>,
    prev_memory: Vec<f64>,
    /// The iterate: poses, velocities and accelerations in `work`, the
    /// step's increment `d` (displacement, rotation vector), the
    /// pseudo-accelerations at both ends, and the multipliers.
    work: State,
    d: Vec<Twist>,
    a_start: Vec<Twist>,
    a1: Vec<Twist>,
    nu1: Vec<Twist>,
    acc1: Vec<Twist>,
    lambda: Vec<f64>,
    residual: Vec<f64>,
    forces: Vec<f64>,
    rhs: Vec<f64>,
    row_scale: Vec<f64>,
    pattern: IterationPattern,
    /// The iteration matrix's lower-triangle values.
    values: Vec<f64>,
    solver: IterationSolver,
    tangents: Tangents,
    /// The step the current factorisation was made for, and the count of
    /// re-decisions of the dropped rows then (a factorisation belongs to
    /// its active rows).
    factored_step: Option<f64>,
    factored_redecisions: usize,
    iterations: usize,
    factorizations: usize,
    solves: usize,
}

impl GeneralizedAlpha {
    fn new(
        model: &Model,
        state: &State,
        ws: &Workspace,
        rho: f64,
        newton: NewtonMethod,
    ) -> Result<Self> {
        let nb = model.bodies().len();
        let m = model.equation_count();
        let (mut tangents, pairs) = Tangents::probe(model, state);
        let pattern = IterationPattern::new(model, &pairs)?;
        let solver = IterationSolver::new(&pattern)?;
        tangents.bind(&pattern);
        let twist = |a: &[Vec3], b: &[Vec3]| -> Vec<Twist> {
            a.iter().zip(b).map(|(x, y)| [*x, *y]).collect()
        };
        let zero = vec![[Vec3::zeros(); 2]; nb];
        Ok(GeneralizedAlpha {
            c: AlphaCoefficients::new(rho),
            newton,
            t0: state.time,
            x0: state.position_w.clone(),
            rot0: state.rot_wb.clone(),
            nu0: twist(&state.velocity_w, &state.angular_velocity_b),
            acc0: twist(&state.acceleration_w, &state.angular_acceleration_b),
            a0: twist(&state.acceleration_w, &state.angular_acceleration_b),
            a_rate: zero.clone(),
            h0: 0.0,
            lambda0: ws.rows.lambda().to_vec(),
            started: false,
            prev_x: state.position_w.clone(),
            prev_rot: state.rot_wb.clone(),
            prev_nu: zero.clone(),
            prev_acc: zero.clone(),
            prev_memory: state.memory.clone(),
            work: state.clone(),
            d: zero.clone(),
            a_start: zero.clone(),
            a1: zero.clone(),
            nu1: zero.clone(),
            acc1: zero,
            lambda: vec![0.0; m],
            residual: vec![0.0; 6 * nb],
            forces: vec![0.0; 6 * nb],
            rhs: vec![0.0; 6 * nb + m],
            row_scale: vec![0.0; m],
            values: vec![0.0; pattern.nnz()],
            pattern,
            solver,
            tangents,
            factored_step: None,
            factored_redecisions: 0,
            iterations: 0,
            factorizations: 0,
            solves: 0,
        })
    }

    /// Loads the predictor of a step `h` to `t1`: accelerations held, the
    /// pseudo-accelerations from the recurrence, increments and velocities
    /// from them, the multipliers of the last step.
    fn predict(&mut self, h: f64, t1: f64) {
        let c = self.c;
        let moved = c.shift() * (h - self.h0);
        for k in 0..self.x0.len() {
            for i in 0..2 {
                let a_n = self.a0[k][i] + moved * self.a_rate[k][i];
                let acc = self.acc0[k][i];
                let a1 = (acc - c.alpha_m * a_n) / (1.0 - c.alpha_m);
                self.a_start[k][i] = a_n;
                self.a1[k][i] = a1;
                self.acc1[k][i] = acc;
                self.d[k][i] = h * self.nu0[k][i] + h * h * ((0.5 - c.beta) * a_n + c.beta * a1);
                self.nu1[k][i] = self.nu0[k][i] + h * ((1.0 - c.gamma) * a_n + c.gamma * a1);
            }
        }
        self.lambda.copy_from_slice(&self.lambda0);
        self.work.time = t1;
        self.load();
    }

    /// Writes the iterate into the work state.
    fn load(&mut self) {
        let w = &mut self.work;
        for k in 0..self.x0.len() {
            w.position_w[k] = self.x0[k] + self.d[k][0];
            w.rot_wb[k] = self.rot0[k] * exp_rotation(&self.d[k][1]);
            w.velocity_w[k] = self.nu1[k][0];
            w.angular_velocity_b[k] = self.nu1[k][1];
            w.acceleration_w[k] = self.acc1[k][0];
            w.angular_acceleration_b[k] = self.acc1[k][1];
        }
    }

    /// The residual of the equations of motion at the evaluated iterate
    /// (`ws` holds its rows): `M nu' - Q + G^T lambda`, 6 per body. Joint
    /// friction is part of Q, from the iterate's velocities and reactions
    /// (its multipliers); the iteration matrix leaves it out, so that with
    /// friction the iterations converge linearly, at a rate that grows
    /// with the friction's slope below its transition speed.
    fn equations_of_motion(&mut self, model: &Model, ws: &mut Workspace) -> Result<()> {
        generalized_forces(model, &self.work, ws.rows.kin(), &mut self.forces);
        self.add_friction(model, ws)?;
        for (k, b) in model.bodies().iter().enumerate() {
            let (a, al) = (self.acc1[k][0], self.acc1[k][1]);
            let h = b.inertia_b * al;
            let r = &mut self.residual[6 * k..6 * k + 6];
            let q = &self.forces[6 * k..6 * k + 6];
            for i in 0..3 {
                r[i] = b.mass * a[i] - q[i];
                r[3 + i] = h[i] - q[3 + i];
            }
        }
        for block in model.constraint_blocks() {
            let nb = block.bodies.len();
            for r in block.first_row..block.first_row + block.rows {
                let l = self.lambda[r];
                if l == 0.0 || !ws.rows.row_active()[r] {
                    continue;
                }
                let base = block.jac_offset + (r - block.first_row) * nb;
                for &(k, local) in self.pattern.row_bodies(r) {
                    let (k, jac) = (k as usize, &ws.rows.jac()[base + local as usize]);
                    let ang_b = ws.rows.kin()[k].rot_wb.tr_mul(&jac.ang_w);
                    for i in 0..3 {
                        self.residual[6 * k + i] += l * jac.lin_w[i];
                        self.residual[6 * k + 3 + i] += l * ang_b[i];
                    }
                }
            }
        }
        Ok(())
    }

    /// Adds the joint friction at the evaluated iterate (its velocities and
    /// multipliers; `ws` holds its rows) to `self.forces`, and leaves its
    /// state in `ws.friction.states()` (for the dissipated power).
    fn add_friction(&mut self, model: &Model, ws: &mut Workspace) -> Result<()> {
        if model.frictions().is_empty() {
            return Ok(());
        }
        ws.rows.lambda_mut().copy_from_slice(&self.lambda);
        super::friction::friction_forces(model, &self.work, ws, &mut self.forces)
    }

    /// Forms and factorises the iteration matrix at the evaluated iterate
    /// for the coefficients `c_q` (stiffness) and `c_v` (damping).
    fn factorize(
        &mut self,
        model: &Model,
        ws: &Workspace,
        c_q: f64,
        c_v: f64,
    ) -> std::result::Result<(), NotConverged> {
        self.factorizations += 1;
        let pattern = &self.pattern;
        let vals = &mut self.values;
        vals.fill(0.0);
        for (k, b) in model.bodies().iter().enumerate() {
            let slots = &pattern.body_blocks[k];
            // The gyroscopic damping d(w x J w)/dw = [w]x J - [J w]x, symmetric part.
            let w = self.work.angular_velocity_b[k];
            let gyro = skew(&w) * b.inertia_b - skew(&(b.inertia_b * w));
            let gyro_sym = 0.5 * (gyro + gyro.transpose());
            for i in 0..3 {
                vals[slots[7 * i] as usize] += b.mass;
                for j in 0..=i {
                    vals[slots[6 * (3 + i) + 3 + j] as usize] +=
                        b.inertia_b[(i, j)] + c_v * gyro_sym[(i, j)];
                }
            }
        }
        self.tangents
            .add_to(model, &self.work, &self.lambda, c_q, c_v, pattern, vals);
        let rows = RowInputs {
            kin: ws.rows.kin(),
            jac: ws.rows.jac(),
            inv_inertia: ws.rows.inv_inertia(),
            active: ws.rows.row_active(),
        };
        let layout = |r| (pattern.row_slots(r), pattern.row_bodies(r));
        let row_scale = &mut self.row_scale;
        write_scaled_rows::<true, true>(model, rows, layout, vals, |r, scale| {
            row_scale[r] = scale.unwrap_or(0.0);
        });
        self.solver
            .factorize(&self.values)
            .map_err(NotConverged::Singular)
    }

    /// Newton iterations of one step `h` to `t1` from the predictor. On
    /// success the iterate has converged and `ws` holds its rows.
    fn solve_step(
        &mut self,
        model: &Model,
        ws: &mut Workspace,
        h: f64,
        t1: f64,
        tol: &Convergence,
    ) -> std::result::Result<(), NotConverged> {
        let c = self.c;
        self.predict(h, t1);
        // A row dropped since the last step keeps no multiplier: its stale
        // one would still enter the geometric stiffness.
        for (l, &on) in self.lambda.iter_mut().zip(ws.rows.row_active()) {
            if !on {
                *l = 0.0;
            }
        }
        let beta_prime = (1.0 - c.alpha_m) / ((1.0 - c.alpha_f) * c.beta * h * h);
        let gamma_prime = c.gamma / (c.beta * h);
        let (c_q, c_v) = (1.0 / beta_prime, gamma_prime / beta_prime);
        let n = 6 * self.x0.len();
        if self.newton == NewtonMethod::Modified {
            if let Some(h_f) = self.factored_step {
                if !(h / h_f <= STEP_RATIO_KEPT && h_f / h <= STEP_RATIO_KEPT)
                    || ws.kkt.stats().redecisions != self.factored_redecisions
                {
                    self.factored_step = None;
                }
            }
        }
        let mut last_norm: Option<f64> = None;
        // The error left after the last correction, in units of the tolerance:
        // the correction times theta / (1 - theta) for a contraction rate
        // theta measured on the last two (Hairer and Wanner's stopping rule),
        // the correction itself until a rate is known.
        let mut left = f64::INFINITY;
        let mut with_this_matrix = 0;
        let mut stalled = false;
        for iteration in 0..=MAX_ITERATIONS {
            evaluate_rows(model, &self.work, ws);
            let (res, _) = max_residual(ws);
            if !res.is_finite() {
                return Err(NotConverged::NonFiniteResidual { iteration });
            }
            if (left <= 1.0 || stalled) && res <= tol.residual {
                return Ok(());
            }
            if iteration == MAX_ITERATIONS {
                break;
            }
            if self.equations_of_motion(model, ws).is_err() {
                return Err(NotConverged::Friction { iteration });
            }
            let refresh = match self.newton {
                NewtonMethod::Full => true,
                NewtonMethod::Modified => {
                    self.factored_step.is_none() || with_this_matrix >= ITERATIONS_PER_MATRIX
                }
            };
            if refresh {
                self.factorize(model, ws, c_q, c_v)?;
                self.factored_redecisions = ws.kkt.stats().redecisions;
                self.factored_step = Some(h);
                with_this_matrix = 0;
            }
            with_this_matrix += 1;
            for i in 0..n {
                self.rhs[i] = -self.residual[i] * c_q;
            }
            for r in 0..ws.rows.phi().len() {
                self.rhs[n + r] = -self.row_scale[r] * ws.rows.phi()[r];
            }
            self.solver.solve_in_place(&mut self.rhs);
            self.solves += 1;
            self.iterations += 1;
            let mut norm: f64 = 0.0;
            let mut stalled_norm: f64 = 0.0;
            for k in 0..self.x0.len() {
                let dx = Vec3::new(self.rhs[6 * k], self.rhs[6 * k + 1], self.rhs[6 * k + 2]);
                let dth = Vec3::new(
                    self.rhs[6 * k + 3],
                    self.rhs[6 * k + 4],
                    self.rhs[6 * k + 5],
                );
                norm = norm.max(dx.amax() / tol.length).max(dth.amax() / tol.angle);
                stalled_norm = stalled_norm
                    .max(dx.amax() / tol.stalled_length)
                    .max(dth.amax() / tol.stalled_angle);
                for (i, dq) in [dx, dth].into_iter().enumerate() {
                    self.d[k][i] += dq;
                    self.a1[k][i] += dq / (c.beta * h * h);
                    self.nu1[k][i] += gamma_prime * dq;
                    self.acc1[k][i] += beta_prime * dq;
                }
            }
            for r in 0..ws.rows.phi().len() {
                self.lambda[r] += beta_prime * self.row_scale[r] * self.rhs[n + r];
            }
            if !norm.is_finite() {
                return Err(NotConverged::NonFiniteCorrection {
                    iteration: iteration + 1,
                });
            }
            self.load();
            left = norm;
            if let Some(prev) = last_norm {
                let rate = norm / prev;
                if rate < 1.0 {
                    left = norm.min(norm * rate / (1.0 - rate));
                }
                // No contraction with a matrix formed at this iterate (or the
                // last): the corrections are the linear solve's round-off.
                if rate > SLOW_RATE && with_this_matrix <= 2 && stalled_norm <= 1.0 {
                    stalled = true;
                }
                if rate > SLOW_RATE && norm > 1.0 {
                    match self.newton {
                        // Diverging with the exact (symmetrised) matrix: shorten the step.
                        NewtonMethod::Full if rate > 1.0 && iteration >= 2 => {
                            return Err(NotConverged::Growing {
                                iteration: iteration + 1,
                                rate,
                            });
                        }
                        NewtonMethod::Full => {}
                        // A stale matrix: renew it at the next iteration.
                        NewtonMethod::Modified => with_this_matrix = ITERATIONS_PER_MATRIX,
                    }
                }
            }
            last_norm = Some(norm);
        }
        Err(NotConverged::Exhausted {
            last: last_norm.unwrap_or(f64::NAN),
        })
    }

    /// The error norm of the converged step (see [`ErrorControl`]): the
    /// local position error `h^2 c_e (a_n+1 - a_n)` less its part across
    /// the constraints. The positions meet the constraints at every step,
    /// so they make no error across them; there the pseudo-accelerations
    /// only carry the index-3 method's transient of velocities and
    /// multipliers (damped by the spectral radius per step, alternating in
    /// sign), which a step change starts anew and which would otherwise
    /// make the estimate jump from step to step. The part is removed by one
    /// solve with the last factorisation: `[H, G^T; G, 0] [z; y] = [0; -G e]`
    /// and `e + z` (so that `G (e + z) = 0`); `ws` holds the rows of the
    /// converged iterate.
    fn error_norm(&mut self, model: &Model, ws: &Workspace, h: f64, scales: &ErrorScales) -> f64 {
        let coef = h * h * self.c.error_coefficient();
        let n = 6 * self.x0.len();
        for k in 0..self.x0.len() {
            for i in 0..2 {
                let e = coef * (self.a1[k][i] - self.a_start[k][i]);
                self.residual[6 * k + 3 * i..6 * k + 3 * i + 3].copy_from_slice(e.as_slice());
            }
        }
        self.rhs[..n].fill(0.0);
        for block in model.constraint_blocks() {
            let nb = block.bodies.len();
            for r in block.first_row..block.first_row + block.rows {
                let mut across = 0.0;
                if ws.rows.row_active()[r] {
                    let base = block.jac_offset + (r - block.first_row) * nb;
                    for &(k, local) in self.pattern.row_bodies(r) {
                        let (k, jac) = (k as usize, &ws.rows.jac()[base + local as usize]);
                        let ang_b = ws.rows.kin()[k].rot_wb.tr_mul(&jac.ang_w);
                        let e = &self.residual[6 * k..6 * k + 6];
                        across += jac.lin_w.dot(&Vec3::new(e[0], e[1], e[2]))
                            + ang_b.dot(&Vec3::new(e[3], e[4], e[5]));
                    }
                }
                self.rhs[n + r] = -self.row_scale[r] * across;
            }
        }
        if self.pattern.m > 0 {
            self.solver.solve_in_place(&mut self.rhs);
            self.solves += 1;
        }
        let mut worst: f64 = 0.0;
        for k in 0..self.x0.len() {
            let mut sum = 0.0;
            for i in 0..2 {
                for j in 0..3 {
                    let at = 6 * k + 3 * i + j;
                    let e = self.residual[at]
                        + if self.pattern.m > 0 {
                            self.rhs[at]
                        } else {
                            0.0
                        };
                    let (atol, size) = if i == 0 {
                        let x1 = self.x0[k][j] + self.d[k][0][j];
                        (scales.length, self.x0[k][j].abs().max(x1.abs()))
                    } else {
                        (scales.angle, self.d[k][1][j].abs())
                    };
                    sum += (e / (atol + scales.rtol * size)).powi(2);
                }
            }
            worst = worst.max((sum / 6.0).sqrt());
        }
        worst
    }

    /// Keeps the start of the step being accepted, for the outputs within it.
    fn keep_start(&mut self) {
        self.prev_x.copy_from_slice(&self.x0);
        self.prev_rot.copy_from_slice(&self.rot0);
        self.prev_nu.copy_from_slice(&self.nu0);
        self.prev_acc.copy_from_slice(&self.acc0);
        self.prev_memory.copy_from_slice(&self.work.memory);
    }

    /// Writes into `out` the state at `t0 + s h` in the step of length `h`
    /// just accepted (from [`Self::keep_start`] to the present start):
    /// cubic Hermite interpolation of positions with their velocities and
    /// of velocities with their accelerations (rotations as the rotation
    /// vector of the step's increment), which is exact to O(h^4) locally,
    /// beyond the method's second order; projected by the caller.
    fn interpolate(&self, s: f64, h: f64, out: &mut State) {
        for k in 0..self.x0.len() {
            let start = [
                self.prev_x[k],
                Vec3::zeros(),
                self.prev_nu[k][0],
                self.prev_nu[k][1],
                self.prev_acc[k][0],
                self.prev_acc[k][1],
            ];
            let stop = [
                self.x0[k],
                self.d[k][1],
                self.nu0[k][0],
                self.nu0[k][1],
                self.acc0[k][0],
                self.acc0[k][1],
            ];
            let [x, theta, v, w] = hermite_body(s, h, &start, &stop);
            out.position_w[k] = x;
            out.rot_wb[k] = self.prev_rot[k] * exp_rotation(&theta);
            out.velocity_w[k] = v;
            out.angular_velocity_b[k] = w;
        }
        out.memory.copy_from_slice(&self.prev_memory);
    }

    /// Makes the converged iterate the start of the next step.
    fn accept(&mut self, model: &Model, ws: &Workspace, h: f64) {
        commit_memory(model, &mut self.work, ws);
        for k in 0..self.x0.len() {
            for i in 0..2 {
                self.a_rate[k][i] = (self.a1[k][i] - self.a_start[k][i]) / h;
            }
            self.x0[k] = self.work.position_w[k];
            self.rot0[k] = self.work.rot_wb[k];
        }
        self.a0.copy_from_slice(&self.a1);
        self.nu0.copy_from_slice(&self.nu1);
        self.acc0.copy_from_slice(&self.acc1);
        self.lambda0.copy_from_slice(&self.lambda);
        self.h0 = h;
        self.t0 = self.work.time;
    }

    /// Puts the work state back to the start of the step (after a failed attempt).
    fn restore(&mut self) {
        self.work.time = self.t0;
        for k in 0..self.x0.len() {
            self.work.position_w[k] = self.x0[k];
            self.work.rot_wb[k] = self.rot0[k];
            self.work.velocity_w[k] = self.nu0[k][0];
            self.work.angular_velocity_b[k] = self.nu0[k][1];
            self.work.acceleration_w[k] = self.acc0[k][0];
            self.work.angular_acceleration_b[k] = self.acc0[k][1];
        }
    }
}

/// Copies the integrator's state into `state` and solves there what an
/// output reports: the velocities projected onto the velocity constraints
/// (the index-3 iterate satisfies them only to O(h^2)), the accelerations
/// and multipliers of that state. The integration itself goes on from its
/// own variables.
fn output_state(model: &Model, state: &mut State, ws: &mut Workspace, work: &State) -> Result<()> {
    state.time = work.time;
    state.position_w.copy_from_slice(&work.position_w);
    state.rot_wb.copy_from_slice(&work.rot_wb);
    state.velocity_w.copy_from_slice(&work.velocity_w);
    state
        .angular_velocity_b
        .copy_from_slice(&work.angular_velocity_b);
    state.memory.copy_from_slice(&work.memory);
    let policy = ws.redundancy();
    ensure_factorized(model, state, ws, policy, Analysis::ForwardDynamics)?;
    project_velocities_factorized(model, state, ws)?;
    inverse_dynamics_factorized(model, state, ws)
}

/// `simulate` with [`Integrator::GeneralizedAlpha`]. The output
/// callback is taken by reference, so that the integrator is compiled once
/// rather than once for every caller's closure.
pub(crate) fn simulate_implicit(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &ForwardOptions,
    output_times: &dyn OutputTimes,
    on_output: &mut dyn FnMut(&Solution, &Energies) -> Result<()>,
    on_step: &mut dyn FnMut(f64),
) -> Result<ForwardReport> {
    let Integrator::GeneralizedAlpha {
        spectral_radius,
        step,
        error_control,
        newton,
    } = options.integrator
    else {
        unreachable!("called for the implicit method only")
    };
    check_step(step)?;
    if !(0.0..=1.0).contains(&spectral_radius) {
        return Err(MultibodyError::InvalidParameter {
            element: "integrator",
            name: "generalized-alpha".into(),
            parameter: "spectral radius",
            problem: format!("must be in [0, 1], got {spectral_radius}"),
        });
    }
    if let Some(ec) = &error_control {
        check_error_control(ec)?;
    }
    let stats0 = ws.kkt.stats();
    let mut report = ForwardReport::starting();
    consistent_start(model, state, ws, options)?;
    let mut ga = GeneralizedAlpha::new(model, state, ws, spectral_radius, newton)?;
    let scales = error_control.map(|ec| ErrorScales {
        rtol: ec.rtol,
        length: ec.atol_length.in_model_units(model),
        angle: ec.atol_angle,
    });
    let min_step = error_control.map_or(step / 1024.0, |ec| ec.min_step);
    let mut works = [0.0; 3];
    let mut power0 = powers(model, &ga.work, ws, &ga.lambda0);
    let mut guard = BlowUpGuard::new(&energies(model, &ga.work, works));
    check_output_times(output_times, ga.t0)?;
    let t_end = output_times.last_time().unwrap_or(ga.t0);
    let (t_start, mut fixed_steps) = (ga.t0, 0usize);
    // The start of the step whose failure last re-decided the dropped rows.
    let mut redecided_at: Option<f64> = None;
    // Interpolated outputs are solved in their own workspace.
    let mut out_state = state.clone();
    let mut out_ws: Option<Workspace> = None;
    let mut h = step;
    let mut budget = StepBudget::new(options.max_steps, options.fixed_step(), ga.t0, t_end)?;
    let mut out_iter = (0..output_times.count())
        .map(|k| output_times.time(k))
        .peekable();
    while let Some(&t_out) = out_iter.peek() {
        if at_output(t_out, ga.t0) {
            output_state(model, state, ws, &ga.work)?;
            super::rank::prepare_report(model, ws);
            on_output(
                &Solution::new(model, state, ws, None),
                &energies(model, state, works),
            )?;
            out_iter.next();
            continue;
        }
        // Steps do not land on the output times (those are interpolated),
        // only on the end; fixed steps on the grid `t_start + k step`.
        let left = t_end - ga.t0;
        let h_try = if scales.is_some() {
            step_toward_output(h.min(options.max_step), left, true)
        } else {
            let next = t_start + (fixed_steps + 1) as f64 * h;
            step_toward_output(next - ga.t0, left, false)
        };
        budget.charge(ga.t0, h_try)?;
        on_step(ga.t0);
        let t1 = if h_try == left { t_end } else { ga.t0 + h_try };
        if !ga.started {
            // The start's pseudo-accelerations are its accelerations, for the first step.
            ga.started = true;
            ga.h0 = h_try;
        }
        let tol = newton_tolerances(&ga, options, model, ws.rows.residual_weights(), h_try);
        let outcome = ga.solve_step(model, ws, h_try, t1, &tol);
        let err = match (&outcome, &scales) {
            (Ok(()), Some(sc)) => ga.error_norm(model, ws, h_try, sc),
            _ => 0.0,
        };
        if let Err(why) = &outcome {
            if matches!(newton, NewtonMethod::Modified) && ga.factored_step.is_some() {
                // A failure with a matrix of another step: retry once with a fresh one.
                if ga.factored_step != Some(h_try) {
                    ga.factored_step = None;
                    ga.restore();
                    report.rejected += 1;
                    continue;
                }
            }
            if redecided_at != Some(ga.t0) && !ws.rows.dependent().is_empty() {
                // The dropped rows chosen earlier may leave the others nearly
                // dependent over this step (the dependency moving to other
                // rows): choose them again for conditioning, once per step.
                redecided_at = Some(ga.t0);
                ga.restore();
                let redecided = super::rank::redecide_for_conditioning(model, &ga.work, ws)
                    .map_err(|e| {
                        integration_error(
                            &ga.work,
                            h_try,
                            format!("re-deciding the dropped rows: {e}"),
                        )
                    })?;
                if redecided {
                    ga.factored_step = None;
                    report.rejected += 1;
                    continue;
                }
            }
            ga.restore();
            report.rejected += 1;
            h = h_try * 0.25;
            // A fixed-step run keeps its step: a step that does not converge
            // is an error, not a silent change of the step.
            if scales.is_none() || h < min_step {
                let worst = worst_equations(model, ws, 5);
                let listed = if worst.is_empty() {
                    String::new()
                } else {
                    format!(
                        "; largest residuals: {}",
                        worst
                            .iter()
                            .map(|e| e.to_string())
                            .collect::<Vec<_>>()
                            .join("; ")
                    )
                };
                let at = if scales.is_none() {
                    " at the fixed step (a fixed-step run does not shorten its steps: take a shorter step or error control)"
                } else {
                    " down to the smallest step"
                };
                return Err(integration_error(
                    &ga.work,
                    h_try,
                    format!("{}{at}{listed}", why.describe(model)),
                ));
            }
            // The shorter step starts with a fresh matrix.
            ga.factored_step = None;
            continue;
        }
        if err > 1.0 {
            ga.restore();
            report.rejected += 1;
            h = h_try * (0.9 * err.powf(-1.0 / 3.0)).clamp(0.1, 0.9);
            if h < min_step {
                return Err(integration_error(
                    &ga.work,
                    h,
                    format!("error estimate {err:.3e} still above tolerance at the minimum step"),
                ));
            }
            continue;
        }
        ga.keep_start();
        ga.accept(model, ws, h_try);
        // The friction's state at the accepted iterate, for its power.
        ga.add_friction(model, ws)
            .map_err(|e| integration_error(&ga.work, h_try, format!("joint friction: {e}")))?;
        let power1 = powers(model, &ga.work, ws, &ga.lambda0);
        let works0 = works;
        for (w, (p0, p1)) in works.iter_mut().zip(power0.into_iter().zip(power1)) {
            *w += 0.5 * h_try * (p0 + p1);
        }
        guard.check(&energies(model, &ga.work, works), &ga.work, h_try)?;
        report.steps += 1;
        fixed_steps += 1;
        report.min_step = report.min_step.min(h_try);
        report.max_step = report.max_step.max(h_try);
        // Outputs within the step: interpolated, projected, solved.
        while let Some(&t_out) = out_iter.peek() {
            if t_out >= ga.t0 || at_output(t_out, ga.t0) {
                break;
            }
            let s = (t_out - (ga.t0 - h_try)) / h_try;
            ga.interpolate(s, h_try, &mut out_state);
            out_state.time = t_out;
            if out_ws.is_none() {
                out_ws = Some(ws.sibling(model)?);
            }
            let ows = out_ws.as_mut().expect("created above");
            interpolated_output(model, &mut out_state, ows, options, h_try)?;
            let mut w = works0;
            for (i, w) in w.iter_mut().enumerate() {
                *w += hermite(s, h_try, 0.0, power0[i], works[i] - works0[i], power1[i]);
            }
            super::rank::prepare_report(model, ows);
            on_output(
                &Solution::new(model, &out_state, ows, None),
                &energies(model, &out_state, w),
            )?;
            out_iter.next();
        }
        power0 = power1;
        if scales.is_some() {
            let factor = if err > 0.0 {
                (0.9 * err.powf(-1.0 / 3.0)).clamp(0.2, 2.0)
            } else {
                2.0
            };
            // Do not let a step shortened to reach the end set the next one.
            h = (h_try * factor).max(if h_try < h { h } else { 0.0 });
        }
        if options.record_internal_steps && out_iter.peek().is_some_and(|&t| !at_output(t, ga.t0)) {
            output_state(model, state, ws, &ga.work)?;
            super::rank::prepare_report(model, ws);
            on_output(
                &Solution::new(model, state, ws, None),
                &energies(model, state, works),
            )?;
        }
    }
    report.finish(model, state, ws, stats0, works);
    report.factorizations += ga.factorizations;
    report.solves += ga.solves;
    report.newton_iterations = ga.iterations;
    Ok(report)
}

/// The tolerances of the Newton iterations of a step `h`. A Newton error
/// `e` in the increment `d` moves the velocities by `gamma / (beta h) e`,
/// which persists: over a run of `T / h` steps a tolerance `tol` on the
/// corrections costs the positions up to `T^2 tol / h^2`, which outgrows
/// the method's own `O(h^2)` error as the step shrinks (a pendulum at
/// 1e-10 m: 1.7e-4 m after 10 s at 1 ms, 2.6e-4 m at 0.5 ms). The
/// iterations therefore go to the round-off floor of the coordinates (16
/// machine epsilons of the largest, and of a radian), where the step's
/// solution is that of the method; where the corrections stop contracting
/// above that floor (the round-off of the linear solve of a long chain
/// grows with its length), a correction within the larger of the
/// projection's tolerance and 1 % of the step's local position error
/// (`h^3 |c_e a'|`, from the rate of the pseudo-accelerations over the
/// last step) is accepted.
fn newton_tolerances(
    ga: &GeneralizedAlpha,
    options: &ForwardOptions,
    model: &Model,
    residual_weights: (f64, f64),
    h: f64,
) -> Convergence {
    let length_scale = model.length_scale();
    let extent = ga.x0.iter().map(|p| p.amax()).fold(length_scale, f64::max);
    let floor = 16.0 * f64::EPSILON * extent;
    let (mut rate_lin, mut rate_ang): (f64, f64) = (0.0, 0.0);
    for r in &ga.a_rate {
        rate_lin = rate_lin.max(r[0].amax());
        rate_ang = rate_ang.max(r[1].amax());
    }
    let local = h * h * h * ga.c.error_coefficient().abs() * STALLED_FRACTION;
    let length = options
        .projection
        .length_tolerance
        .in_model_units(model)
        .max(floor);
    let angle = options.projection.angle_tolerance.max(16.0 * f64::EPSILON);
    Convergence {
        length: floor,
        angle: 16.0 * f64::EPSILON,
        stalled_length: length.max(local * rate_lin),
        stalled_angle: angle.max(local * rate_ang),
        residual: 1.0_f64
            .max(floor * residual_weights.0)
            .max(16.0 * f64::EPSILON * residual_weights.1),
    }
}

/// An energy balance grown by more than this many times the run's
/// energy scale is a blow-up. The scale is the largest of the start's
/// kinetic energy, the change of potential energy and the works (not the
/// kinetic energy reached, which a blow-up inflates with the growth).
/// Generalized-alpha with `rho < 1` only loses energy, up to its O(h^2)
/// error; the works of stiff force laws are integrated by the trapezoidal
/// rule, of the order of their energy even at steps far beyond their
/// period, so a growth of ten times the scale is an instability, not an
/// inaccuracy.
pub const BLOW_UP_FACTOR: f64 = 10.0;

/// Watches the energy balance of the accepted steps for a blow-up.
struct BlowUpGuard {
    balance0: f64,
    potential0: f64,
    scale: f64,
}

impl BlowUpGuard {
    fn new(e: &Energies) -> Self {
        BlowUpGuard {
            balance0: e.balance(),
            potential0: e.potential,
            scale: e.kinetic,
        }
    }

    /// An error if the balance has grown by more than [`BLOW_UP_FACTOR`]
    /// times the energy scale so far (or is not finite).
    fn check(&mut self, e: &Energies, state: &State, h: f64) -> Result<()> {
        let sizes = [
            (e.potential - self.potential0).abs(),
            e.applied_work.abs(),
            e.driver_work.abs(),
            e.dissipated.abs(),
        ];
        self.scale = sizes.into_iter().fold(self.scale, f64::max);
        let growth = e.balance() - self.balance0;
        let round_off = 1e3 * f64::EPSILON * (self.balance0.abs() + e.kinetic);
        if !growth.is_finite() || (growth > BLOW_UP_FACTOR * self.scale && growth > round_off) {
            return Err(integration_error(
                state,
                h,
                format!(
                    "the integration blew up: the energy balance grew by {growth:.3e} J, more than {BLOW_UP_FACTOR} times the run's energy scale {:.3e} J",
                    self.scale
                ),
            ));
        }
        Ok(())
    }
}

/// Solves what an output reports at an interpolated state: positions
/// projected onto the constraints, velocities onto the velocity
/// constraints, accelerations and multipliers there.
fn interpolated_output(
    model: &Model,
    out: &mut State,
    ws: &mut Workspace,
    options: &ForwardOptions,
    h: f64,
) -> Result<()> {
    let proj = AssemblyOptions {
        // A fresh factorization at each output: a chord from another
        // output's would leave a projection that depends on the grid.
        reuse_factorization: false,
        ..options.projection
    };
    assemble(model, out, ws, &proj)
        .and_then(|_| project_velocities_factorized(model, out, ws))
        .and_then(|_| inverse_dynamics_factorized(model, out, ws))
        .map_err(|cause| {
            integration_error(
                out,
                h,
                format!("projection of an interpolated output failed: {cause}"),
            )
        })
}

/// An error unless the tolerances of `ec` are usable.
fn check_error_control(ec: &ErrorControl) -> Result<()> {
    for (name, v) in [
        ("relative tolerance", ec.rtol),
        ("length tolerance", ec.atol_length.value()),
        ("angle tolerance", ec.atol_angle),
        ("minimum step", ec.min_step),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(MultibodyError::InvalidParameter {
                element: "integrator",
                name: "generalized-alpha".into(),
                parameter: name,
                problem: format!("must be finite and non-negative, got {v}"),
            });
        }
    }
    if ec.rtol == 0.0 && (ec.atol_length.value() == 0.0 || ec.atol_angle == 0.0) {
        return Err(MultibodyError::InvalidParameter {
            element: "integrator",
            name: "generalized-alpha".into(),
            parameter: "tolerances",
            problem: "a zero relative tolerance needs positive absolute tolerances".into(),
        });
    }
    Ok(())
}
