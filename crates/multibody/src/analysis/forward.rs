//! Forward dynamics: explicit Runge-Kutta integration of the index-1 equations
//! (accelerations from the KKT system at every stage) on the Lie group of body
//! poses, with projection of positions and velocities back onto the
//! constraints after every step; or, for stiff mechanisms, the implicit
//! generalized-alpha method of the `implicit` module, which shares this
//! module's options, step control and dense output.
//!
//! Each body's rotation within a step is a body-frame rotation vector theta,
//! q = q0 exp(theta), with theta' = J_r(theta)^-1 w (Runge-Kutta-Munthe-Kaas),
//! so the scheme keeps its order on the group. After a step the positions are
//! moved onto Phi = 0 by Newton (mass-weighted least-norm corrections) and the
//! velocities projected (kinetic-energy norm), which removes the drift of the
//! index-1 formulation without changing the order.

use super::assemble::{assemble, AssemblyOptions, LengthTolerance, RedundancyPolicy};
use super::budget::StepBudget;
use super::crossing::{Crossing, DP_NODES, RK4_NODES};
use super::dynamics::{
    ensure_factorized, inverse_dynamics_factorized, project_velocities_factorized, redecide_ahead,
};
use super::energy::applied_power_unchecked;
use super::solution::Solution;
use crate::error::{Analysis, MultibodyError, Result};
use crate::math::{exp_rotation, Vec3};
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator {
    /// Classical 4th-order Runge-Kutta with a fixed step [s].
    Rk4 {
        /// Step [s].
        step: f64,
    },
    /// Dormand-Prince 5(4) with error control: a step is accepted when the
    /// error norm is at most 1. The norm is the largest, over the bodies, of
    /// the root mean square of a body's 12 scaled error components, so that
    /// a tolerance means the same error whatever the number of bodies:
    /// positions over `atol_length + rtol |x|` (`atol_length` in the model's
    /// unit of length, by default relative to its length scale), rotation vectors over `atol_angle + rtol |theta|`, and
    /// velocities (linear and angular) times the step over the same scales
    /// (`|v| h` for `|x|`), so that neither the unit of length nor that of
    /// time changes the steps taken.
    DormandPrince {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance of positions (a fraction of the length scale,
        /// or a length).
        atol_length: LengthTolerance,
        /// Absolute tolerance of rotations [rad].
        atol_angle: f64,
        /// First step tried [s].
        initial_step: f64,
        /// Smallest step before giving up [s].
        min_step: f64,
    },
    /// Generalized-alpha (Chung and Hulbert, in the form of Arnold and
    /// Bruls) on the index-3 equations, on the Lie group of body poses,
    /// with Newton iterations on the position increments and the
    /// multipliers: second order, for stiff mechanisms (stiff springs and
    /// bushings, long chains in tension), whose fastest modes it damps
    /// instead of resolving. See `docs/dynamics.md`.
    GeneralizedAlpha {
        /// Spectral radius at an infinite step, in [0, 1]: the factor by
        /// which a mode far beyond the step's resolution shrinks per step.
        /// 1 keeps every amplitude (no numerical damping), 0 removes such
        /// modes in one step; 0.8 is a common choice.
        spectral_radius: f64,
        /// The step [s], or with error control the first step tried.
        step: f64,
        /// Error control with step adaptation, or `None` for fixed steps.
        error_control: Option<ErrorControl>,
        /// When the iteration matrix is formed and factorised.
        newton: NewtonMethod,
    },
}

impl Integrator {
    /// Generalized-alpha at the fixed step `step` [s], spectral radius 0.8,
    /// modified Newton.
    pub fn generalized_alpha(step: f64) -> Self {
        Integrator::GeneralizedAlpha {
            spectral_radius: 0.8,
            step,
            error_control: None,
            newton: NewtonMethod::Modified,
        }
    }

    /// Generalized-alpha with error control at relative tolerance `rtol`
    /// (absolute tolerances `1e-3 rtol`, first step `initial_step` [s]),
    /// spectral radius 0.8, modified Newton.
    pub fn generalized_alpha_adaptive(rtol: f64, initial_step: f64) -> Self {
        Integrator::GeneralizedAlpha {
            spectral_radius: 0.8,
            step: initial_step,
            error_control: Some(ErrorControl {
                rtol,
                atol_length: LengthTolerance::Relative(1e-3 * rtol),
                atol_angle: 1e-3 * rtol,
                min_step: 1e-12,
            }),
            newton: NewtonMethod::Modified,
        }
    }
}

/// Error control of the implicit method: a step is accepted when the error
/// norm is at most 1, with the norm of [`Integrator::DormandPrince`] (the
/// largest over the bodies of a body's root mean square scaled error)
/// over the estimated position and rotation errors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorControl {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance of positions (a fraction of the length scale, or a
    /// length).
    pub atol_length: LengthTolerance,
    /// Absolute tolerance of rotations [rad].
    pub atol_angle: f64,
    /// Smallest step before giving up [s].
    pub min_step: f64,
}

/// When the implicit method forms and factorises its iteration matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NewtonMethod {
    /// At every iteration (quadratic convergence, one factorisation each).
    Full,
    /// Only when the iterations converge slowly or the step has changed by
    /// more than a fifth: the factorisation serves many iterations and steps.
    Modified,
}

/// Options of a simulation.
#[derive(Debug, Clone, Copy)]
pub struct ForwardOptions {
    /// The method.
    pub integrator: Integrator,
    /// Largest step [s] (adaptive method).
    pub max_step: f64,
    /// Projection after every step (tolerances relative to the mechanism's
    /// size, iterations). Dependent equations follow the workspace's policy
    /// ([`Workspace::set_redundancy`]).
    pub projection: AssemblyOptions,
    /// Call the output callback after every internal step too.
    pub record_internal_steps: bool,
    /// The most steps (accepted and rejected) one simulation may take:
    /// beyond it, or once the steps so far project beyond it at their mean
    /// length, the run stops with [`MultibodyError::StepLimit`]; a fixed
    /// step that cannot reach the end within it is refused up front.
    pub max_steps: usize,
}

/// The default of [`ForwardOptions::max_steps`]: about five minutes of a
/// small mechanism's steps.
pub const DEFAULT_MAX_STEPS: usize = 10_000_000;

impl ForwardOptions {
    /// The step of a fixed-step integrator, at most `max_step`; `None` for
    /// one that controls its error.
    pub(crate) fn fixed_step(&self) -> Option<f64> {
        let fixed = match self.integrator {
            Integrator::Rk4 { step } => Some(step),
            Integrator::GeneralizedAlpha {
                step,
                error_control: None,
                ..
            } => Some(step),
            _ => None,
        };
        fixed.map(|h| h.min(self.max_step))
    }
}

impl Default for ForwardOptions {
    fn default() -> Self {
        ForwardOptions {
            integrator: Integrator::DormandPrince {
                rtol: 1e-8,
                atol_length: LengthTolerance::Relative(1e-10),
                atol_angle: 1e-10,
                initial_step: 1e-4,
                min_step: 1e-12,
            },
            max_step: f64::INFINITY,
            projection: AssemblyOptions {
                length_tolerance: LengthTolerance::Relative(1e-10),
                angle_tolerance: 1e-11,
                max_iterations: 20,
                ..Default::default()
            },
            record_internal_steps: false,
            max_steps: DEFAULT_MAX_STEPS,
        }
    }
}

/// Energies and works since the start of the simulation [J].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Energies {
    /// Kinetic energy.
    pub kinetic: f64,
    /// Potential energy of gravity (zero at the world origin).
    pub potential: f64,
    /// Work done by applied forces other than gravity since the start.
    pub applied_work: f64,
    /// Work done by the drivers since the start.
    pub driver_work: f64,
    /// Energy dissipated by joint friction since the start (never negative).
    pub dissipated: f64,
}

impl Energies {
    /// Kinetic + potential - applied work - driver work + dissipated energy:
    /// constant for an exact solution.
    pub fn balance(&self) -> f64 {
        self.kinetic + self.potential - self.applied_work - self.driver_work + self.dissipated
    }
}

/// Statistics of a simulation.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ForwardReport {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Constraint evaluations.
    pub evaluations: usize,
    /// Numeric factorisations.
    pub factorizations: usize,
    /// Linear solves.
    pub solves: usize,
    /// Newton iterations (implicit method).
    pub newton_iterations: usize,
    /// Smallest accepted step [s].
    pub min_step: f64,
    /// Largest accepted step [s].
    pub max_step: f64,
    /// Steps of an explicit method whose length was chosen to pass a
    /// singular position instead of the method's own (a fixed-step run's
    /// grid moves by them; `analysis/crossing.rs`).
    pub placed_steps: usize,
    /// Final energies.
    pub energies: Energies,
}

/// One body's Runge-Kutta variables: position, rotation vector, velocities.
type BodyVars = [Vec3; 4];

/// Inverse of the right Jacobian of SO(3) applied to `w`: theta' for body rate w.
fn dexp_inv(theta: &Vec3, w: &Vec3) -> Vec3 {
    let a = theta.norm();
    let tw = theta.cross(w);
    let ttw = theta.cross(&tw);
    let c = if a < 1e-4 {
        1.0 / 12.0 + a * a / 720.0
    } else {
        1.0 / (a * a) - (1.0 + a.cos()) / (2.0 * a * a.sin())
    };
    w + 0.5 * tw + c * ttw
}

/// Power of non-gravity applied forces and of drivers at the current state,
/// the drivers' multipliers in `lambda`.
pub(crate) fn powers(model: &Model, state: &State, ws: &mut Workspace, lambda: &[f64]) -> [f64; 3] {
    let g = model.gravity_w();
    let gravity_power: f64 = model
        .bodies()
        .iter()
        .enumerate()
        .map(|(k, b)| b.mass * g.dot(&state.velocity_w[k]))
        .sum();
    let mut driver = 0.0;
    for (d, drv) in model.drivers().iter().enumerate() {
        let rate = drv.profile.eval(state.time)[1];
        let row = model.constraint_blocks()[model.joints().len() + d].first_row;
        driver += -lambda[row] * rate;
    }
    let applied = applied_power_unchecked(model, state, ws) - gravity_power;
    let dissipated = ws.friction.states().iter().map(|f| f.power).sum();
    [applied, driver, dissipated]
}

/// [`powers`] with the multipliers of the workspace's last solve.
fn stage_powers(model: &Model, state: &State, ws: &mut Workspace) -> [f64; 3] {
    let lambda = ws.rows.take_lambda();
    let p = powers(model, state, ws, &lambda);
    ws.rows.put_lambda(lambda);
    p
}

struct Stepper {
    base_pos: Vec<Vec3>,
    base_rot: Vec<crate::math::Rot>,
    y0: Vec<BodyVars>,
    stages: Vec<Vec<BodyVars>>,
    stage_power: Vec<[f64; 3]>,
    y_new: Vec<BodyVars>,
    err: Vec<BodyVars>,
}

// Dormand-Prince 5(4) tableau.
const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    // The last stage is taken at the new solution (first same as last).
    stages_of(DP_B),
];
/// The coefficients of the six earlier stages in weights `b`.
const fn stages_of(b: [f64; 7]) -> [f64; 6] {
    [b[0], b[1], b[2], b[3], b[4], b[5]]
}
const DP_B: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];
const DP_E: [f64; 7] = [
    35.0 / 384.0 - 5179.0 / 57600.0,
    0.0,
    500.0 / 1113.0 - 7571.0 / 16695.0,
    125.0 / 192.0 - 393.0 / 640.0,
    -2187.0 / 6784.0 + 92097.0 / 339200.0,
    11.0 / 84.0 - 187.0 / 2100.0,
    -1.0 / 40.0,
];
/// Dormand-Prince's continuous extension of order 4 (Hairer, Norsett and
/// Wanner, Solving ODEs I, II.6; `dopri5`'s `contd5`): with
/// `y1 - y0 = D`, `B = h k1 - D`, `C = D - h k7 - B`, `E = h sum d_i k_i`,
/// `y(t0 + s h) = y0 + s (D + (1 - s) (B + s (C + (1 - s) E)))`.
const DP_DENSE: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];
const RK4_C: [f64; 4] = [0.0, 0.5, 0.5, 1.0];
const RK4_A: [[f64; 6]; 4] = [
    [0.0; 6],
    [0.5, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.5, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
];
const RK4_B: [f64; 4] = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];

impl Stepper {
    fn new(nb: usize) -> Self {
        Stepper {
            base_pos: vec![Vec3::zeros(); nb],
            base_rot: vec![crate::math::Rot::identity(); nb],
            y0: vec![[Vec3::zeros(); 4]; nb],
            stages: vec![vec![[Vec3::zeros(); 4]; nb]; 7],
            stage_power: vec![[0.0; 3]; 7],
            y_new: vec![[Vec3::zeros(); 4]; nb],
            err: vec![[Vec3::zeros(); 4]; nb],
        }
    }

    /// Writes the variables `y` into the state at time `t`.
    fn load(&self, y: &[BodyVars], t: f64, state: &mut State) {
        for (k, v) in y.iter().enumerate() {
            state.position_w[k] = v[0];
            state.rot_wb[k] = self.base_rot[k] * exp_rotation(&v[1]);
            state.velocity_w[k] = v[2];
            state.angular_velocity_b[k] = v[3];
        }
        state.time = t;
    }

    /// Derivative of the variables at the loaded state (accelerations solved).
    fn derivative(&self, y: &[BodyVars], state: &State, out: &mut [BodyVars]) {
        for (k, v) in y.iter().enumerate() {
            out[k] = [
                v[2],
                dexp_inv(&v[1], &v[3]),
                state.acceleration_w[k],
                state.angular_acceleration_b[k],
            ];
        }
    }

    /// One Runge-Kutta step of size h from the consistent `state` (accelerations
    /// solved). Returns the error norm (0 for RK4) and the works done.
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        model: &Model,
        state: &mut State,
        ws: &mut Workspace,
        h: f64,
        c: &[f64],
        a: &[[f64; 6]],
        b: &[f64],
        e: Option<(&[f64], ErrorScales)>,
    ) -> Result<(f64, [f64; 3])> {
        let t0 = state.time;
        let nb = state.position_w.len();
        for k in 0..nb {
            self.base_pos[k] = state.position_w[k];
            self.base_rot[k] = state.rot_wb[k];
            self.y0[k] = [
                state.position_w[k],
                Vec3::zeros(),
                state.velocity_w[k],
                state.angular_velocity_b[k],
            ];
        }
        let y0 = std::mem::take(&mut self.y0);
        let mut stages = std::mem::take(&mut self.stages);
        let mut y = std::mem::take(&mut self.y_new);
        self.derivative(&y0, state, &mut stages[0]);
        self.stage_power[0] = stage_powers(model, state, ws);
        let mut result = Ok(());
        for s in 1..c.len() {
            for k in 0..nb {
                for comp in 0..4 {
                    let mut acc = y0[k][comp];
                    for (j, aj) in a[s].iter().enumerate().take(s) {
                        if *aj != 0.0 {
                            acc += h * aj * stages[j][k][comp];
                        }
                    }
                    y[k][comp] = acc;
                }
            }
            self.load(&y, t0 + c[s] * h, state);
            if let Err(err) = stage_dynamics(model, state, ws) {
                result = Err(err);
                break;
            }
            self.derivative(&y, state, &mut stages[s]);
            self.stage_power[s] = stage_powers(model, state, ws);
        }
        let mut err_norm = 0.0;
        let mut works = [0.0; 3];
        if result.is_ok() {
            for k in 0..nb {
                for comp in 0..4 {
                    let mut acc = y0[k][comp];
                    for (j, bj) in b.iter().enumerate() {
                        acc += h * bj * stages[j][k][comp];
                    }
                    y[k][comp] = acc;
                }
            }
            for (j, bj) in b.iter().enumerate() {
                for (w, p) in works.iter_mut().zip(self.stage_power[j]) {
                    *w += h * bj * p;
                }
            }
            if let Some((ecoef, scales)) = e {
                for (k, body_err) in self.err.iter_mut().enumerate() {
                    for (comp, d) in body_err.iter_mut().enumerate() {
                        *d = Vec3::zeros();
                        for (j, ej) in ecoef.iter().enumerate() {
                            *d += h * ej * stages[j][k][comp];
                        }
                    }
                }
                err_norm = error_norm(&y0, &y, &self.err, h, scales);
            }
        }
        self.y0 = y0;
        self.stages = stages;
        self.y_new = y;
        result?;
        Ok((err_norm, works))
    }

    /// Writes into `out` the state at `t0 + s h` within the accepted step
    /// of length `h` (before projection onto the constraints), and returns
    /// the works done since the step's start. Dormand-Prince: its own
    /// continuous extension of order 4 over the stages. RK4: cubic Hermite
    /// interpolation between the step's ends (`end`, the projected new
    /// state with its accelerations; the step's works and the powers at
    /// its end),
    /// positions with their velocities and velocities with their
    /// accelerations (rotations as rotation vectors from the start's),
    /// local errors O(h^4) like the method's.
    fn dense(
        &self,
        s: f64,
        h: f64,
        dormand_prince: bool,
        end: &State,
        (step_works, end_power): ([f64; 3], [f64; 3]),
        out: &mut State,
    ) -> [f64; 3] {
        let t0 = end.time - h;
        let mut works = [0.0; 3];
        if dormand_prince {
            let k = &self.stages;
            let dense = |y0: Vec3, y1: Vec3, comp: usize, kb: usize| {
                let d = y1 - y0;
                let b = h * k[0][kb][comp] - d;
                let c = d - h * k[6][kb][comp] - b;
                let mut e = Vec3::zeros();
                for (j, dj) in DP_DENSE.iter().enumerate() {
                    if *dj != 0.0 {
                        e += h * dj * k[j][kb][comp];
                    }
                }
                y0 + s * (d + (1.0 - s) * (b + s * (c + (1.0 - s) * e)))
            };
            for kb in 0..self.y0.len() {
                let (y0, y1) = (&self.y0[kb], &self.y_new[kb]);
                out.position_w[kb] = dense(y0[0], y1[0], 0, kb);
                out.rot_wb[kb] = self.base_rot[kb] * exp_rotation(&dense(y0[1], y1[1], 1, kb));
                out.velocity_w[kb] = dense(y0[2], y1[2], 2, kb);
                out.angular_velocity_b[kb] = dense(y0[3], y1[3], 3, kb);
            }
            let p = &self.stage_power;
            for (i, w) in works.iter_mut().enumerate() {
                let d: f64 = (0..7).map(|j| h * DP_B[j] * p[j][i]).sum();
                let b = h * p[0][i] - d;
                let c = d - h * p[6][i] - b;
                let e: f64 = (0..7).map(|j| h * DP_DENSE[j] * p[j][i]).sum();
                *w = s * (d + (1.0 - s) * (b + s * (c + (1.0 - s) * e)));
            }
        } else {
            for kb in 0..self.y0.len() {
                let start = [
                    self.y0[kb][0],
                    Vec3::zeros(),
                    self.y0[kb][2],
                    self.y0[kb][3],
                    self.stages[0][kb][2],
                    self.stages[0][kb][3],
                ];
                let theta1 = (self.base_rot[kb].inverse() * end.rot_wb[kb]).scaled_axis();
                let stop = [
                    end.position_w[kb],
                    theta1,
                    end.velocity_w[kb],
                    end.angular_velocity_b[kb],
                    end.acceleration_w[kb],
                    end.angular_acceleration_b[kb],
                ];
                let [x, theta, v, w] = hermite_body(s, h, &start, &stop);
                out.position_w[kb] = x;
                out.rot_wb[kb] = self.base_rot[kb] * exp_rotation(&theta);
                out.velocity_w[kb] = v;
                out.angular_velocity_b[kb] = w;
            }
            for (i, w) in works.iter_mut().enumerate() {
                *w = hermite(
                    s,
                    h,
                    0.0,
                    self.stage_power[0][i],
                    step_works[i],
                    end_power[i],
                );
            }
        }
        out.time = t0 + s * h;
        works
    }

    /// The error norm of the last step with its position and velocity
    /// errors projected (in the mass metric) onto the motions the joints
    /// allow at the step's last stage, whose factorisation `ws` holds: the
    /// part across the joints is what the projection after the step
    /// removes. Used for steps placed over a singular position, where the
    /// error across the joints (along the motion the position would add,
    /// whose stiffness vanishes there) is large and projected away.
    fn tangent_error_norm(
        &mut self,
        model: &Model,
        ws: &mut Workspace,
        h: f64,
        scales: ErrorScales,
    ) -> f64 {
        let bodies = model.bodies();
        for (lin, ang) in [(0, 1), (2, 3)] {
            let (_, rhs) = ws.kkt.pattern_and_rhs_mut();
            rhs.fill(0.0);
            for (k, b) in bodies.iter().enumerate() {
                let (f, t) = (b.mass * self.err[k][lin], b.inertia_b * self.err[k][ang]);
                for a in 0..3 {
                    rhs[6 * k + a] = f[a];
                    rhs[6 * k + 3 + a] = t[a];
                }
            }
            ws.kkt.solve_rhs();
            let x = ws.kkt.rhs();
            for k in 0..bodies.len() {
                self.err[k][lin] = Vec3::new(x[6 * k], x[6 * k + 1], x[6 * k + 2]);
                self.err[k][ang] = Vec3::new(x[6 * k + 3], x[6 * k + 4], x[6 * k + 5]);
            }
        }
        error_norm(&self.y0, &self.y_new, &self.err, h, scales)
    }

    /// Restores the state at the start of the step (after a rejected step).
    fn restore(&self, state: &mut State, t0: f64) {
        for k in 0..state.position_w.len() {
            state.position_w[k] = self.base_pos[k];
            state.rot_wb[k] = self.base_rot[k];
            state.velocity_w[k] = self.y0[k][2];
            state.angular_velocity_b[k] = self.y0[k][3];
        }
        state.time = t0;
    }
}

/// The largest over the bodies of the root mean square of the errors `err`
/// of a step of `h` from `y0` to `y`, each relative to its tolerance.
fn error_norm(
    y0: &[BodyVars],
    y: &[BodyVars],
    err: &[BodyVars],
    h: f64,
    scales: ErrorScales,
) -> f64 {
    let mut err_norm = 0.0;
    for k in 0..err.len() {
        let mut sum = 0.0;
        for comp in 0..4 {
            let d = err[k][comp];
            // Rates count through the position error they make in one step.
            let (atol, weight) = match comp {
                0 => (scales.length, 1.0),
                1 => (scales.angle, 1.0),
                2 => (scales.length, h),
                _ => (scales.angle, h),
            };
            for i in 0..3 {
                let size = y0[k][comp][i].abs().max(y[k][comp][i].abs()) * weight;
                sum += (d[i] * weight / (atol + scales.rtol * size)).powi(2);
            }
        }
        err_norm = f64::max(err_norm, (sum / 12.0).sqrt());
    }
    err_norm
}

/// The cubic Hermite interpolant at `t0 + s h` of a quantity `y0` at
/// `t0` and `y1` at `t0 + h` with rates `m0` and `m1` there.
pub(crate) fn hermite<T>(s: f64, h: f64, y0: T, m0: T, y1: T, m1: T) -> T
where
    T: std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
{
    let s2 = s * s;
    let s3 = s2 * s;
    y0 * (2.0 * s3 - 3.0 * s2 + 1.0)
        + m0 * (h * (s3 - 2.0 * s2 + s))
        + y1 * (3.0 * s2 - 2.0 * s3)
        + m1 * (h * (s3 - s2))
}

/// One body's cubic Hermite interpolant within a step `h`, from its
/// `[position, rotation vector, velocity, body angular velocity,
/// acceleration, body angular acceleration]` at both ends (the rotation
/// vector from the start's rotation, zero at the start): positions with
/// the velocities as rates, the rotation vector with `J_r(theta)^-1 w`,
/// the velocities with the accelerations. Returns position, rotation
/// vector, velocity and angular velocity at `t0 + s h`.
pub(crate) fn hermite_body(s: f64, h: f64, p0: &[Vec3; 6], p1: &[Vec3; 6]) -> [Vec3; 4] {
    let theta_rate1 = dexp_inv(&p1[1], &p1[3]);
    [
        hermite(s, h, p0[0], p0[2], p1[0], p1[2]),
        hermite(s, h, p0[1], dexp_inv(&p0[1], &p0[3]), p1[1], theta_rate1),
        hermite(s, h, p0[2], p0[4], p1[2], p1[4]),
        hermite(s, h, p0[3], p0[5], p1[3], p1[5]),
    ]
}

pub(crate) fn energies(model: &Model, state: &State, works: [f64; 3]) -> Energies {
    Energies {
        kinetic: state.kinetic_energy(model),
        potential: state.gravity_potential_energy(model),
        applied_work: works[0],
        driver_work: works[1],
        dissipated: works[2],
    }
}

/// A Runge-Kutta tableau (nodes, stages, weights) and, for an embedded
/// pair, its error weights and the error scales.
type Tableau<'a> = (
    &'a [f64],
    &'a [[f64; 6]],
    &'a [f64],
    Option<(&'a [f64], ErrorScales)>,
);

/// The scales of the error norm (see [`Integrator::DormandPrince`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ErrorScales {
    pub(crate) rtol: f64,
    pub(crate) length: f64,
    pub(crate) angle: f64,
}

/// Accelerations at a stage's state (positions and velocities as the stage
/// made them): factorise there and solve.
fn stage_dynamics(model: &Model, state: &mut State, ws: &mut Workspace) -> Result<()> {
    ensure_factorized(
        model,
        state,
        ws,
        RedundancyPolicy::DropDependentRows,
        Analysis::ForwardDynamics,
    )?;
    inverse_dynamics_factorized(model, state, ws)
}

/// Accelerations at a consistent state, under the policy of the run.
pub(crate) fn solve_at(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    policy: RedundancyPolicy,
) -> Result<()> {
    ensure_factorized(model, state, ws, policy, Analysis::ForwardDynamics)?;
    inverse_dynamics_factorized(model, state, ws)
}

pub(crate) fn integration_error(state: &State, h: f64, reason: String) -> MultibodyError {
    MultibodyError::IntegrationFailed {
        time: state.time,
        step: h,
        reason,
    }
}

/// An error unless `h` is a usable step.
pub(crate) fn check_step(h: f64) -> Result<()> {
    if h > 0.0 && h.is_finite() {
        Ok(())
    } else {
        Err(MultibodyError::InvalidParameter {
            element: "integrator",
            name: "forward dynamics".into(),
            parameter: "step",
            problem: format!("must be positive and finite, got {h}"),
        })
    }
}

/// An error if the output time `t_out` lies before the time `t` reached.
pub(crate) fn check_output_time(t_out: f64, t: f64) -> Result<()> {
    if t_out < t - 1e-12 {
        return Err(MultibodyError::InvalidParameter {
            element: "integrator",
            name: "forward dynamics".into(),
            parameter: "output times",
            problem: format!(
                "must be ascending and not before the start (got {t_out} s at t = {t} s)"
            ),
        });
    }
    Ok(())
}

/// The output times of a run, ascending: a list (`&[f64]`, an array, a
/// `Vec`), or a rule that gives the `k`-th time, so that a run of a million
/// outputs need not hold a million times.
pub trait OutputTimes {
    /// How many times.
    fn count(&self) -> usize;
    /// The `k`-th time [s], `k < count()`.
    fn time(&self, k: usize) -> f64;
    /// The last time, if any.
    fn last_time(&self) -> Option<f64> {
        self.count().checked_sub(1).map(|k| self.time(k))
    }
}

impl OutputTimes for [f64] {
    fn count(&self) -> usize {
        self.len()
    }
    fn time(&self, k: usize) -> f64 {
        self[k]
    }
}

impl<const N: usize> OutputTimes for [f64; N] {
    fn count(&self) -> usize {
        N
    }
    fn time(&self, k: usize) -> f64 {
        self[k]
    }
}

impl OutputTimes for Vec<f64> {
    fn count(&self) -> usize {
        self.len()
    }
    fn time(&self, k: usize) -> f64 {
        self[k]
    }
}

/// Output times of any kind (a slice too) behind one `dyn` type, so that
/// the integrators are compiled once.
pub(crate) struct ByRef<'a, T: ?Sized>(pub(crate) &'a T);

impl<T: OutputTimes + ?Sized> OutputTimes for ByRef<'_, T> {
    fn count(&self) -> usize {
        self.0.count()
    }
    fn time(&self, k: usize) -> f64 {
        self.0.time(k)
    }
}

/// An error unless the output times are ascending and none lies before
/// the start `t0`.
pub(crate) fn check_output_times(times: &dyn OutputTimes, t0: f64) -> Result<()> {
    let mut last = t0;
    for t in (0..times.count()).map(|k| times.time(k)) {
        if !t.is_finite() {
            return Err(MultibodyError::InvalidParameter {
                element: "integrator",
                name: "forward dynamics".into(),
                parameter: "output times",
                problem: format!("must be finite (got {t} s)"),
            });
        }
        check_output_time(t, last)?;
        last = last.max(t);
    }
    Ok(())
}

/// Whether the time `t` reached is the output time `t_out`.
pub(crate) fn at_output(t_out: f64, t: f64) -> bool {
    (t_out - t).abs() <= 1e-12 * t_out.abs().max(1.0)
}

/// The next step toward the end, `left` ahead, for a step of at most
/// `h`: the rest when it is within `h` (or a millionth more); with error control, half the rest
/// when it is within two steps, so that no sliver of a step (whose ratio to
/// its neighbours upsets the error estimate and the implicit iteration
/// matrix) is left before the output.
pub(crate) fn step_toward_output(h: f64, left: f64, error_control: bool) -> f64 {
    if left <= h * (1.0 + 1e-6) {
        left
    } else if error_control && left < 2.0 * h {
        0.5 * left
    } else {
        h
    }
}

/// The explicit integrators' run ([`Integrator::Rk4`],
/// [`Integrator::DormandPrince`]) of `simulate_with_progress`, once the
/// objects are checked.
pub(crate) fn simulate_explicit(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &ForwardOptions,
    output_times: &dyn OutputTimes,
    mut on_output: impl FnMut(&Solution, &Energies) -> Result<()>,
    on_step: &mut dyn FnMut(f64),
) -> Result<ForwardReport> {
    let stats0 = ws.kkt.stats();
    let mut report = ForwardReport::starting();
    let start = consistent_start(model, state, ws, options)?;
    let proj = AssemblyOptions {
        reuse_factorization: true,
        ..start
    };
    let mut stepper = Stepper::new(state.position_w.len());
    let mut crossing = Crossing::default();
    let mut pivot0 = ws.kkt.row_pivot_summary(ws.rows.row_active()).1;
    let mut works = [0.0; 3];
    let mut h = match options.integrator {
        Integrator::Rk4 { step } => step,
        Integrator::DormandPrince { initial_step, .. } => initial_step,
        Integrator::GeneralizedAlpha { step, .. } => step,
    };
    check_step(h)?;
    check_output_times(output_times, state.time)?;
    let t_end = output_times.last_time().unwrap_or(state.time);
    // The outputs within a step are interpolated into their own state and
    // solved in their own workspace, so that the steps are the same
    // whatever the outputs asked for.
    let mut out_state = state.clone();
    let mut out_ws: Option<Workspace> = None;
    let mut memory0 = state.memory.clone();
    let mut budget = StepBudget::new(options.max_steps, options.fixed_step(), state.time, t_end)?;
    let mut out_iter = (0..output_times.count())
        .map(|k| output_times.time(k))
        .peekable();
    while let Some(&t_out) = out_iter.peek() {
        if at_output(t_out, state.time) {
            super::rank::prepare_report(model, ws);
            on_output(
                &Solution::new(model, state, ws, None),
                &energies(model, state, works),
            )?;
            out_iter.next();
            continue;
        }
        let t0 = state.time;
        memory0.copy_from_slice(&state.memory);
        let adaptive = matches!(options.integrator, Integrator::DormandPrince { .. });
        let nodes: &[f64] = if adaptive { &DP_NODES } else { &RK4_NODES };
        let h_try = step_toward_output(h.min(options.max_step), t_end - t0, adaptive);
        let h_placed = crossing.step(t0, h_try, nodes);
        report.placed_steps += usize::from(h_placed != h_try);
        let h_try = h_placed;
        budget.charge(t0, h_try)?;
        on_step(t0);
        let (c, a, b, e): Tableau = match options.integrator {
            Integrator::Rk4 { .. } | Integrator::GeneralizedAlpha { .. } => {
                (&RK4_C, &RK4_A, &RK4_B, None)
            }
            Integrator::DormandPrince {
                rtol,
                atol_length,
                atol_angle,
                ..
            } => (
                &DP_C,
                &DP_A,
                &DP_B,
                Some((
                    &DP_E[..],
                    ErrorScales {
                        rtol,
                        length: atol_length.in_model_units(model),
                        angle: atol_angle,
                    },
                )),
            ),
        };
        let outcome = stepper.step(model, state, ws, h_try, c, a, b, e);
        let min_step = match options.integrator {
            Integrator::Rk4 { .. } | Integrator::GeneralizedAlpha { .. } => h_try * 0.5,
            Integrator::DormandPrince { min_step, .. } => min_step,
        };
        let (err, step_works) = match outcome {
            Ok((err, works)) if err > 1.0 && crossing.at.is_some() => {
                let Some((_, scales)) = e else {
                    unreachable!("an error estimate without its scales")
                };
                (stepper.tangent_error_norm(model, ws, h_try, scales), works)
            }
            Ok(x) => x,
            Err(cause) => {
                stepper.restore(state, t0);
                let policy = ws.redundancy();
                solve_at(model, state, ws, policy)?; // the stages overwrote its accelerations
                if let MultibodyError::SingularConfiguration { time, .. } = cause {
                    if crossing.met(time) {
                        report.rejected += 1;
                        continue;
                    }
                }
                if matches!(options.integrator, Integrator::Rk4 { .. }) || h_try * 0.25 < min_step {
                    return Err(integration_error(
                        state,
                        h_try,
                        format!("a stage failed: {cause}"),
                    ));
                }
                h = h_try * 0.25;
                report.rejected += 1;
                continue;
            }
        };
        if err > 1.0 {
            stepper.restore(state, t0);
            let policy = ws.redundancy();
            solve_at(model, state, ws, policy)?; // the stages overwrote its accelerations
            crossing.rejected();
            let factor = (0.9 * err.powf(-0.2)).clamp(0.1, 0.9);
            h = h_try * factor;
            report.rejected += 1;
            if h < min_step {
                return Err(integration_error(
                    state,
                    h,
                    format!("error estimate {err:.3e} still above tolerance at the minimum step"),
                ));
            }
            continue;
        }
        // Accept: load the new variables, project onto the constraints.
        let y = std::mem::take(&mut stepper.y_new);
        stepper.load(&y, t0 + h_try, state);
        stepper.y_new = y;
        if let Err(cause) = assemble(model, state, ws, &proj)
            .and_then(|_| project_velocities_factorized(model, state, ws))
            .and_then(|_| inverse_dynamics_factorized(model, state, ws))
        {
            if let MultibodyError::SingularConfiguration { time, .. } = cause {
                // The step ended at the position: place it again.
                if crossing.met(time) {
                    stepper.restore(state, t0);
                    let policy = ws.redundancy();
                    solve_at(model, state, ws, policy)?;
                    report.rejected += 1;
                    continue;
                }
            }
            return Err(integration_error(
                state,
                h_try,
                format!("projection onto the constraints failed: {cause}"),
            ));
        }
        let mut pivot = ws.kkt.row_pivot_summary(ws.rows.row_active()).1;
        if crossing.watch((t0, pivot0), (state.time, pivot), 3.0 * h_try, adaptive) {
            let policy = ws.redundancy();
            if redecide_ahead(model, state, ws, policy)? {
                // The dependency moves to another row, not a singular position.
                crossing.forget();
                inverse_dynamics_factorized(model, state, ws)?;
                pivot = ws.kkt.row_pivot_summary(ws.rows.row_active()).1;
            }
        }
        pivot0 = pivot;
        let works0 = works;
        for (w, d) in works.iter_mut().zip(step_works) {
            *w += d;
        }
        // Outputs within the step: the method's continuous extension, then
        // projected onto the constraints and solved there.
        while let Some(&t_out) = out_iter.peek() {
            if t_out >= state.time || at_output(t_out, state.time) {
                break;
            }
            let end_power = if adaptive {
                [0.0; 3]
            } else {
                stage_powers(model, state, ws)
            };
            let s = (t_out - t0) / h_try;
            out_state.memory.copy_from_slice(&memory0);
            let dw = stepper.dense(
                s,
                h_try,
                adaptive,
                state,
                (step_works, end_power),
                &mut out_state,
            );
            out_state.time = t_out;
            if out_ws.is_none() {
                out_ws = Some(ws.sibling(model)?);
            }
            let ows = out_ws.as_mut().expect("created above");
            // A fresh factorization at each output: a chord from another
            // output's would leave a projection that depends on the grid.
            if let Err(cause) = assemble(model, &mut out_state, ows, &start)
                .and_then(|_| project_velocities_factorized(model, &mut out_state, ows))
                .and_then(|_| inverse_dynamics_factorized(model, &mut out_state, ows))
            {
                return Err(integration_error(
                    &out_state,
                    h_try,
                    format!("projection of an interpolated output failed: {cause}"),
                ));
            }
            let mut w = works0;
            for (w, d) in w.iter_mut().zip(dw) {
                *w += d;
            }
            super::rank::prepare_report(model, ows);
            on_output(
                &Solution::new(model, &out_state, ows, None),
                &energies(model, &out_state, w),
            )?;
            out_iter.next();
        }
        report.steps += 1;
        report.min_step = report.min_step.min(h_try);
        report.max_step = report.max_step.max(h_try);
        if let Integrator::DormandPrince { .. } = options.integrator {
            let factor = if err > 0.0 {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            } else {
                5.0
            };
            // Do not let a step shortened to hit an output time set the next one.
            h = (h_try * factor).max(if h_try < h { h } else { 0.0 });
        }
        if options.record_internal_steps
            && out_iter.peek().is_some_and(|&t| !at_output(t, state.time))
        {
            super::rank::prepare_report(model, ws);
            on_output(
                &Solution::new(model, state, ws, None),
                &energies(model, state, works),
            )?;
        }
    }
    report.finish(model, state, ws, stats0, works);
    Ok(report)
}

/// The start of every integration: `state` assembled at its time with the
/// run's projection options (under the workspace's redundancy policy), its
/// velocities projected and its accelerations solved. Returns those options.
pub(crate) fn consistent_start(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &ForwardOptions,
) -> Result<AssemblyOptions> {
    let start = options.projection;
    assemble(model, state, ws, &start)?;
    project_velocities_factorized(model, state, ws)?;
    let policy = ws.redundancy();
    solve_at(model, state, ws, policy)?;
    Ok(start)
}

impl ForwardReport {
    /// An empty report, its smallest step to be lowered.
    pub(crate) fn starting() -> Self {
        ForwardReport {
            min_step: f64::INFINITY,
            ..Default::default()
        }
    }

    /// Fills in the final energies (with the works done) and the workspace's
    /// counts since `stats0`.
    pub(crate) fn finish(
        &mut self,
        model: &Model,
        state: &State,
        ws: &Workspace,
        stats0: crate::workspace::SolverStats,
        works: [f64; 3],
    ) {
        self.energies = energies(model, state, works);
        self.evaluations = ws.kkt.stats().evaluations - stats0.evaluations;
        self.factorizations = ws.kkt.stats().factorizations - stats0.factorizations;
        self.solves = ws.kkt.stats().solves - stats0.solves;
        if self.min_step == f64::INFINITY {
            self.min_step = 0.0;
        }
    }
}
