//! Linearisation of the equations of motion about an operating point, in
//! independent coordinates of the constraint manifold.
//!
//! About a state with multipliers `lambda` (from inverse dynamics there),
//! small motions `dq` of the body coordinates (world displacement, body
//! rotation vector: the KKT system's) obey
//!
//! ```text
//! M dnu' + C dnu + K dq + G^T dlambda = F u,      G dq = 0,
//! ```
//!
//! with `K = d(G^T lambda)/dq - dQ/dq` (the constraints' geometric
//! stiffness at fixed multipliers and the force laws' stiffness) and
//! `C = -dQ/dnu` (their damping and the gyroscopic term): the same exact
//! dual-number tangent the implicit integrator uses ([`super::tangent`]),
//! here unsymmetrised. Every admissible `dq` is `V z` for a basis `V` of
//! the null space of `G`; projecting with `V^T` removes the multipliers:
//!
//! ```text
//! M_r z'' + C_r z' + K_r z = V^T F u,    M_r = V^T M V, C_r = V^T C V, K_r = V^T K V,
//! ```
//!
//! a state-space model `x' = A x + B u`, `y = C x + D u` with `x = (z, z')`.
//! The basis is either orthonormal (an SVD of the Jacobian, angles counted
//! as arcs of the model's length scale L so that lengths and angles weigh
//! alike) or that of chosen coordinates (joint coordinates, body
//! displacements or rotations: `R V = I` for their rows `R`). A change of
//! basis `V -> V T` is a congruence of the three matrices, so eigenvalues
//! do not depend on the choice. Drivers are constraint rows, so they are
//! held. The model is exact about a state at rest; about a moving state it
//! is the linearisation with the coefficients frozen at that instant.

use super::assemble::check_objects;
use super::dynamics::{inverse_dynamics, InverseDynamicsOptions};
use super::measure::measure_row;
pub use super::measure::Measure;
use super::rates::{constraint_rates, measure_rates, RowRates};
use super::tangent::Tangents;
use crate::error::{MultibodyError, Result};
use crate::math::{skew, Vec3};
use crate::model::handles::{BodyId, DriverId, JointId, MarkerId};
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;
use faer::linalg::solvers::{DenseSolveCore, Solve};
use faer::{Mat, Side};

/// An input of the linear model.
#[derive(Debug, Clone, PartialEq)]
pub enum LinearInput {
    /// A force [N] at a marker's origin along a fixed world direction.
    Force {
        /// Where it acts.
        marker: MarkerId,
        /// Its direction (normalised here).
        direction_w: Vec3,
    },
    /// A torque [N m] on a body about a fixed world axis.
    Torque {
        /// The body.
        body: BodyId,
        /// The axis (normalised here).
        axis_w: Vec3,
    },
    /// An effort along a joint coordinate [N or N m]: the generalised force
    /// that does work `u dq` on the coordinate (an actuator between the
    /// joint's bodies, equal and opposite on them).
    Effort {
        /// The joint.
        joint: JointId,
        /// The coordinate's name.
        name: String,
    },
    /// A driver's effort [N or N m] (`-lambda`, the sign of
    /// [`super::Solution::driver_effort`]) about its value at the operating
    /// point, the driver released: its equation leaves the constraints of
    /// the linear model, which gains the driven coordinate as a degree of
    /// freedom, and its effort becomes an input.
    DriverEffort {
        /// The driver.
        driver: DriverId,
    },
}

/// Which time derivative of a displacement an output is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Derivative {
    /// The displacement [m or rad].
    #[default]
    Position,
    /// Its rate [m/s or rad/s].
    Velocity,
    /// Its second derivative [m/s^2 or rad/s^2]: depends on the inputs (D).
    Acceleration,
}

/// An output of the linear model: a row of C and D.
#[derive(Debug, Clone, PartialEq)]
pub enum LinearOutput {
    /// A displacement, or one of its derivatives.
    Motion {
        /// The displacement.
        measure: Measure,
        /// Which derivative.
        derivative: Derivative,
    },
    /// The component along a world direction of the force [N] that a joint
    /// puts ON its body i BY its body j (minus that on body j when body i is
    /// the ground).
    ReactionForce {
        /// The joint.
        joint: JointId,
        /// The direction (normalised here).
        direction_w: Vec3,
    },
    /// A driver's effort [N or N m] (the sign of
    /// [`super::Solution::driver_effort`]); the input itself for a released
    /// driver.
    DriverEffort {
        /// The driver.
        driver: DriverId,
    },
}

impl From<Measure> for LinearOutput {
    /// The displacement itself.
    fn from(measure: Measure) -> Self {
        LinearOutput::Motion {
            measure,
            derivative: Derivative::Position,
        }
    }
}

/// Which independent coordinates the linear model is written in.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum IndependentCoordinates {
    /// An orthonormal basis of the constraints' null space (angles as arcs
    /// of the length scale L): the coordinates have no physical meaning, the
    /// eigenvalues do.
    #[default]
    Orthonormal,
    /// These displacements, as many as the mechanism has degrees of
    /// freedom, which must fix its configuration to first order.
    Chosen(Vec<Measure>),
}

/// Options of [`linearize`].
#[derive(Debug, Clone, Default)]
pub struct LinearizeOptions {
    /// The coordinates of the model.
    pub coordinates: IndependentCoordinates,
    /// The columns of B.
    pub inputs: Vec<LinearInput>,
    /// The rows of C and D.
    pub outputs: Vec<LinearOutput>,
}

/// A linear model about an operating point (see the module docs). Row-major
/// meaning of every matrix is (row, column); `d` degrees of freedom.
#[derive(Debug, Clone)]
pub struct Linearization {
    /// The time of the operating point [s].
    pub time: f64,
    /// `V`: 6 rows per moving body (world displacement [m], body rotation
    /// vector [rad]) per unit of each independent coordinate (d columns).
    pub basis: Mat<f64>,
    /// `M_r` (d x d).
    pub mass: Mat<f64>,
    /// `K_r` (d x d).
    pub stiffness: Mat<f64>,
    /// `C_r` (d x d).
    pub damping: Mat<f64>,
    /// State matrix, state `(z, z')` (2d x 2d).
    pub a: Mat<f64>,
    /// Input matrix (2d x inputs).
    pub b: Mat<f64>,
    /// Output matrix (outputs x 2d).
    pub c: Mat<f64>,
    /// Feedthrough (outputs x inputs): non-zero for accelerations,
    /// reactions and efforts, which the inputs change at once.
    pub d: Mat<f64>,
}

impl Linearization {
    /// The number of degrees of freedom d.
    pub fn dof(&self) -> usize {
        self.basis.ncols()
    }
}

/// The dense body-coordinate matrices of the linearised equations at a
/// solved state.
#[derive(Clone)]
pub(crate) struct Tangent {
    /// 6n.
    pub n: usize,
    /// `M`, `K`, `C` (n x n).
    pub mass: Mat<f64>,
    pub stiffness: Mat<f64>,
    pub damping: Mat<f64>,
    /// The active constraint rows (m' x n).
    pub jacobian: Mat<f64>,
    /// The model's equation of each row of `jacobian`.
    pub rows: Vec<usize>,
    /// The applied generalised forces `Q` at the state (n).
    pub forces: Vec<f64>,
}

/// Refuses forces given by closures: they have no derivatives.
pub(crate) fn check_differentiable(model: &Model, analysis: &str) -> Result<()> {
    for f in model.forces() {
        if !f.law.differentiable() {
            return Err(MultibodyError::InvalidParameter {
                element: "force",
                name: f.name.clone(),
                parameter: "kind",
                problem: format!(
                    "is given by a closure, which has no derivatives; write it as a force::ForceLaw for {analysis}"
                ),
            });
        }
    }
    Ok(())
}

/// Inverse dynamics at `state` (for the multipliers), then `M`, `K`, `C`,
/// `G` and `Q` there. `state` keeps its poses and velocities.
pub(crate) fn tangent_at(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    tangents: &mut Tangents,
) -> Result<Tangent> {
    inverse_dynamics(model, state, ws, &InverseDynamicsOptions::default())?;
    let nb = model.bodies().len();
    let n = 6 * nb;
    let mut mass = Mat::<f64>::zeros(n, n);
    let mut k = vec![0.0; n * n];
    let mut c = vec![0.0; n * n];
    tangents.add_dense(model, state, ws.rows.lambda(), &mut k, &mut c);
    for (b, body) in model.bodies().iter().enumerate() {
        let w = state.angular_velocity_b[b];
        let gyro = skew(&w) * body.inertia_b - skew(&(body.inertia_b * w));
        for i in 0..3 {
            mass[(6 * b + i, 6 * b + i)] = body.mass;
            for j in 0..3 {
                mass[(6 * b + 3 + i, 6 * b + 3 + j)] = body.inertia_b[(i, j)];
                c[(6 * b + 3 + i) * n + 6 * b + 3 + j] += gyro[(i, j)];
            }
        }
    }
    let stiffness = Mat::from_fn(n, n, |i, j| k[i * n + j]);
    let damping = Mat::from_fn(n, n, |i, j| c[i * n + j]);
    let (jacobian, forces) = jacobian_and_loads(model, state, ws, false);
    let rows = (0..model.equation_count())
        .filter(|&r| ws.rows.row_active()[r])
        .collect();
    Ok(Tangent {
        n,
        mass,
        stiffness,
        damping,
        jacobian,
        rows,
        forces,
    })
}

/// The active constraint rows (dense, body coordinates) and the applied
/// generalised forces without the gyroscopic term, at `state`; the rows
/// are evaluated into `ws` if `evaluate`, else read from it (just solved
/// at `state`, so that its solution stays current).
pub(crate) fn jacobian_and_loads(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    evaluate: bool,
) -> (Mat<f64>, Vec<f64>) {
    if evaluate {
        super::evaluate::evaluate_rows(model, state, ws);
    }
    let nb = model.bodies().len();
    let n = 6 * nb;
    let active: Vec<usize> = (0..model.equation_count())
        .filter(|&r| ws.rows.row_active()[r])
        .collect();
    let mut jacobian = Mat::<f64>::zeros(active.len(), n);
    for (a, &r) in active.iter().enumerate() {
        let block = model.block_of_row(r);
        let nbb = block.bodies.len();
        for (local, body) in model.block_bodies(block).iter().enumerate() {
            let Some(b) = body.moving() else { continue };
            let jac = &ws.rows.jac()[block.jac_offset + (r - block.first_row) * nbb + local];
            let ang_b = ws.rows.kin()[b].rot_wb.tr_mul(&jac.ang_w);
            for i in 0..3 {
                jacobian[(a, 6 * b + i)] += jac.lin_w[i];
                jacobian[(a, 6 * b + 3 + i)] += ang_b[i];
            }
        }
    }
    let mut forces = vec![0.0; n];
    super::dynamics::generalized_forces(model, state, ws.rows.kin(), &mut forces);
    for b in 0..nb {
        // The gyroscopic term is in C, not a load.
        let w = state.angular_velocity_b[b];
        let gyro = w.cross(&(model.bodies()[b].inertia_b * w));
        for i in 0..3 {
            forces[6 * b + 3 + i] += gyro[i];
        }
    }
    (jacobian, forces)
}

/// An orthonormal basis of the null space of `jacobian`, in the scaled
/// coordinates `u` (angles times L), returned in body coordinates
/// (`V = S^-1 N_u`): rows of the Jacobian normalised, rank by singular
/// values above 1e-9 of the largest.
pub(crate) fn null_space(jacobian: &Mat<f64>, length: f64) -> Result<Mat<f64>> {
    let (m, n) = (jacobian.nrows(), jacobian.ncols());
    let unscale = |j: usize| if j % 6 < 3 { 1.0 } else { 1.0 / length };
    if m == 0 {
        return Ok(Mat::from_fn(
            n,
            n,
            |i, j| if i == j { unscale(i) } else { 0.0 },
        ));
    }
    let mut g = Mat::from_fn(m, n, |i, j| jacobian[(i, j)] * unscale(j));
    for i in 0..m {
        let norm = (0..n).map(|j| g[(i, j)].powi(2)).sum::<f64>().sqrt();
        if norm > 0.0 {
            for j in 0..n {
                g[(i, j)] /= norm;
            }
        }
    }
    let svd = g
        .svd()
        .map_err(|e| MultibodyError::LinearSolver(format!("SVD of the Jacobian: {e:?}")))?;
    let s = svd.S().column_vector();
    let largest = (0..s.nrows()).map(|i| s[i]).fold(0.0, f64::max);
    let rank = (0..s.nrows()).filter(|&i| s[i] > 1e-9 * largest).count();
    let v = svd.V();
    Ok(Mat::from_fn(n, n - rank, |i, j| {
        v[(i, rank + j)] * unscale(i)
    }))
}

/// The generalised force (body coordinates) of one unit of an input.
fn input_column(
    model: &Model,
    state: &State,
    t: &Tangent,
    input: &LinearInput,
) -> Result<Vec<f64>> {
    let n = 6 * model.bodies().len();
    let mut f = vec![0.0; n];
    let bad = |what: &'static str| MultibodyError::InvalidParameter {
        element: "input",
        name: format!("{input:?}"),
        parameter: what,
        problem: "must be a finite, non-zero vector".into(),
    };
    match input {
        LinearInput::Force {
            marker,
            direction_w,
        } => {
            let norm = direction_w.norm();
            if !(norm.is_finite() && norm > 0.0) {
                return Err(bad("direction_w"));
            }
            let e = direction_w / norm;
            let at = state.marker_kin(model, *marker)?;
            if let Some(k) = model.marker(*marker)?.body.moving() {
                let torque_b = state.kin(k).rot_wb.tr_mul(&at.arm_w.cross(&e));
                for i in 0..3 {
                    f[6 * k + i] = e[i];
                    f[6 * k + 3 + i] = torque_b[i];
                }
            }
        }
        LinearInput::Torque { body, axis_w } => {
            let norm = axis_w.norm();
            if !(norm.is_finite() && norm > 0.0) {
                return Err(bad("axis_w"));
            }
            if let Some(k) = model.body_index(*body)? {
                let torque_b = state.kin(k).rot_wb.tr_mul(&(axis_w / norm));
                f[6 * k + 3..6 * k + 6].copy_from_slice(torque_b.as_slice());
            }
        }
        LinearInput::Effort { joint, name } => {
            // Work u dq: the coordinate's row, transposed.
            f = measure_row(
                model,
                state,
                &Measure::Coordinate {
                    joint: *joint,
                    name: name.clone(),
                },
            )?;
        }
        LinearInput::DriverEffort { driver } => {
            // -G_d^T lambda with lambda = -u: the driver's row.
            let row = model.driver_block(*driver)?.first_row;
            let a = t.rows.iter().position(|&r| r == row).ok_or_else(|| {
                MultibodyError::InvalidParameter {
                    element: "driver",
                    name: model
                        .driver(*driver)
                        .map(|d| d.name.clone())
                        .unwrap_or_default(),
                    parameter: "equation",
                    problem:
                        "is dependent on the others here (dropped), so its effort is not an input"
                            .into(),
                }
            })?;
            for (i, x) in f.iter_mut().enumerate() {
                *x = t.jacobian[(a, i)];
            }
        }
    }
    Ok(f)
}

/// The rows `R` (one per measure, body coordinates) of `measures`.
fn measure_rows(model: &Model, state: &State, measures: &[Measure]) -> Result<Mat<f64>> {
    let n = 6 * model.bodies().len();
    let mut out = Mat::<f64>::zeros(measures.len(), n);
    for (i, m) in measures.iter().enumerate() {
        for (j, x) in measure_row(model, state, m)?.into_iter().enumerate() {
            out[(i, j)] = x;
        }
    }
    Ok(out)
}

/// The rates of coordinates `z = R dq` whose rows are fixed in body
/// coordinates (the orthonormal basis): a body's rotation vector turns with
/// it, `theta' = domega - omega x theta`, so with `W` the blocks
/// `[omega_b]x`, `z' = R dnu - R W dq` and
/// `z'' = R dnu' - R W dnu + R (W^2 - W') dq`.
fn body_fixed_rates(state: &State, rows: &Mat<f64>) -> RowRates {
    let n = rows.ncols();
    let mut w = Mat::<f64>::zeros(n, n);
    let mut w_rate = Mat::<f64>::zeros(n, n);
    for k in 0..n / 6 {
        let (o, a) = (
            skew(&state.angular_velocity_b[k]),
            skew(&state.angular_acceleration_b[k]),
        );
        for i in 0..3 {
            for j in 0..3 {
                w[(6 * k + 3 + i, 6 * k + 3 + j)] = o[(i, j)];
                w_rate[(6 * k + 3 + i, 6 * k + 3 + j)] = a[(i, j)];
            }
        }
    }
    let rw = rows * &w;
    let rw2 = &rw * &w;
    let rwd = rows * &w_rate;
    RowRates {
        velocity_q: negated(&rw),
        acceleration_q: &rw2 - &rwd,
        acceleration_nu: negated(&rw),
    }
}

fn negated(a: &Mat<f64>) -> Mat<f64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| -a[(i, j)])
}

/// `[a | b]`.
fn beside(a: &Mat<f64>, b: &Mat<f64>) -> Mat<f64> {
    let k = a.ncols();
    Mat::from_fn(a.nrows(), k + b.ncols(), |i, j| {
        if j < k {
            a[(i, j)]
        } else {
            b[(i, j - k)]
        }
    })
}

/// Columns `from..to` of `a`.
fn columns(a: &Mat<f64>, from: usize, to: usize) -> Mat<f64> {
    Mat::from_fn(a.nrows(), to - from, |i, j| a[(i, from + j)])
}

/// The linear model of the mechanism about `state` (positions on the
/// constraints, velocities consistent; an equilibrium from `equilibrium`
/// at rest, or any state of a motion). Inverse dynamics is solved at a copy
/// of `state` for the accelerations and multipliers; `ws` is left with that
/// solution. An error names a closure force (no derivatives), chosen
/// coordinates that are not as many as the degrees of freedom or do not
/// fix the configuration, or a mass matrix that is singular on the free
/// motions.
pub fn linearize(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    options: &LinearizeOptions,
) -> Result<Linearization> {
    check_objects(model, state, ws)?;
    check_differentiable(model, "a linearisation")?;
    let mut at = state.clone();
    let (mut tangents, _) = Tangents::probe(model, &at);
    let mut t = tangent_at(model, &mut at, ws, &mut tangents)?;
    let lambda = ws.rows.lambda().to_vec();
    // Released drivers: their rows leave the constraints of the model.
    let mut released = Vec::new();
    for input in &options.inputs {
        if let LinearInput::DriverEffort { driver } = input {
            let row = model.driver_block(*driver)?.first_row;
            if !released.contains(&row) {
                released.push(row);
            }
        }
    }
    let kept: Vec<usize> = (0..t.rows.len())
        .filter(|&a| !released.contains(&t.rows[a]))
        .collect();
    let held = Mat::from_fn(kept.len(), t.n, |a, j| t.jacobian[(kept[a], j)]);
    let mut basis = null_space(&held, model.length_scale())?;
    let dof = basis.ncols();
    let (rows, rates) = match &options.coordinates {
        IndependentCoordinates::Chosen(measures) => {
            if measures.len() != dof {
                return Err(MultibodyError::InvalidParameter {
                    element: "linearisation",
                    name: model.name().into(),
                    parameter: "coordinates",
                    problem: format!(
                        "lists {} coordinate(s) but the mechanism has {dof} degree(s) of freedom here",
                        measures.len()
                    ),
                });
            }
            let full = measure_rows(model, &at, measures)?;
            let r = &full * &basis;
            let lu = r.full_piv_lu();
            let sv = r
                .singular_values()
                .map_err(|e| MultibodyError::LinearSolver(format!("{e:?}")))?;
            let (hi, lo) = (
                sv.first().copied().unwrap_or(0.0),
                sv.last().copied().unwrap_or(0.0),
            );
            if dof > 0 && (lo.is_nan() || lo <= 1e-9 * hi) {
                return Err(MultibodyError::InvalidParameter {
                    element: "linearisation",
                    name: model.name().into(),
                    parameter: "coordinates",
                    problem: format!(
                        "{measures:?} do not fix the configuration to first order (smallest singular value {lo:.3e} of {hi:.3e}): choose coordinates that are independent here"
                    ),
                });
            }
            let inverse = lu.inverse();
            basis = &basis * &inverse;
            (full, measure_rates(model, &at, measures)?)
        }
        IndependentCoordinates::Orthonormal => {
            // z = N_u^T S dq for V = S^-1 N_u: rows V^T S^2.
            let l2 = model.length_scale().powi(2);
            let r = Mat::from_fn(dof, t.n, |i, j| {
                basis[(j, i)] * if j % 6 < 3 { 1.0 } else { l2 }
            });
            let rates = body_fixed_rates(&at, &r);
            (r, rates)
        }
    };
    let held_rows: Vec<usize> = kept.iter().map(|&a| t.rows[a]).collect();
    let constraint = constraint_rates(model, &at, &held_rows);
    let released_jacobian = std::mem::replace(&mut t.jacobian, held);
    let all_rows = std::mem::replace(&mut t.rows, held_rows);
    let full = Tangent {
        jacobian: released_jacobian,
        rows: all_rows,
        ..t.clone()
    };
    reduce(
        model,
        &at,
        &Reduction {
            t: &t,
            full: &full,
            lambda: &lambda,
            released: &released,
            rows: &rows,
            rates: &rates,
            constraint: &constraint,
        },
        &mut tangents,
        basis,
        options,
    )
}

/// What [`reduce`] reads besides the basis.
struct Reduction<'a> {
    /// The matrices with the held rows only.
    t: &'a Tangent,
    /// The same with every active row (released drivers too).
    full: &'a Tangent,
    /// The multipliers at the operating point (every equation).
    lambda: &'a [f64],
    /// The equations of released drivers.
    released: &'a [usize],
    /// The coordinates' rows `R` (`R V = I`).
    rows: &'a Mat<f64>,
    /// Their rates.
    rates: &'a RowRates,
    /// The rates of the held constraint rows.
    constraint: &'a RowRates,
}

/// The body-coordinate motion of a state `x = (z, z')` of the linear model
/// (see [`reduce`]).
struct Motion {
    /// `dnu = U z + V z'`: `U` (n x d).
    u: Mat<f64>,
    /// The particular part of `dnu'` that keeps the acceleration level:
    /// `G p = -(H_q dq + H_nu dnu)` (n x 2d).
    particular: Mat<f64>,
    /// `z'' - w`, with `dnu' = V w + p` (d x 2d).
    extra: Mat<f64>,
    /// `dnu' = V z'' + corr x` (n x 2d).
    corr: Mat<f64>,
}

/// `G^+ rhs`: the least-norm solution of `G x = rhs` (`G` of full row rank:
/// its active rows).
fn least_norm(g: &Mat<f64>, rhs: &Mat<f64>) -> Mat<f64> {
    if g.nrows() == 0 {
        return Mat::zeros(g.ncols(), rhs.ncols());
    }
    let normal = g * g.transpose();
    g.transpose() * normal.full_piv_lu().solve(rhs)
}

impl Motion {
    /// With `H_q`, `H_nu`, `E_q` the constraint rates and `P_q`, `S_q`,
    /// `S_nu` those of the coordinates:
    /// `dq = V z`; `dnu = U z + V z'` from `G dnu = -E_q dq` and
    /// `R dnu + P_q dq = z'`; `dnu' = V w + p` from the acceleration level;
    /// `z'' = R dnu' + S_q dq + S_nu dnu = w + extra x`.
    fn of(r: &Reduction, basis: &Mat<f64>) -> Motion {
        let g = &r.t.jacobian;
        let (c, m) = (r.constraint, r.rates);
        let d = basis.ncols();
        let p = negated(&least_norm(g, &(&c.velocity_q * basis)));
        let u = &p - basis * (&(&m.velocity_q * basis) + r.rows * &p);
        let dq_x = beside(basis, &Mat::zeros(basis.nrows(), d));
        let dnu_x = beside(&u, basis);
        let h = &c.acceleration_q * &dq_x + &c.acceleration_nu * &dnu_x;
        let particular = negated(&least_norm(g, &h));
        let extra = r.rows * &particular + &m.acceleration_q * &dq_x + &m.acceleration_nu * &dnu_x;
        let corr = &particular - basis * &extra;
        Motion {
            u,
            particular,
            extra,
            corr,
        }
    }
}

/// The reduced matrices and the state-space model for `basis`.
///
/// `M_r z'' + C_r z' + K_r z = V^T F u` with, from the projected equations
/// `V^T (M dnu' + C dnu + K dq) = V^T F u` and [`Motion`]:
/// `K_r = V^T (K V + C U + M p_z) - M_r extra_z`,
/// `C_r = V^T (C V + M p_z') - M_r extra_z'` (the motion terms vanish at
/// rest in an equilibrium). The multipliers follow from the unreduced
/// equations, `G^T dlambda = F u - K dq - C dnu - M dnu'` (a right-hand
/// side in the range of `G^T` by construction, solved by the normal
/// equations).
fn reduce(
    model: &Model,
    state: &State,
    r: &Reduction,
    tangents: &mut Tangents,
    basis: Mat<f64>,
    options: &LinearizeOptions,
) -> Result<Linearization> {
    let t = r.t;
    let n = t.n;
    let d = basis.ncols();
    let vt = basis.transpose();
    let mass = vt * &t.mass * &basis;
    let motion = Motion::of(r, &basis);
    let mp = vt * &t.mass * &motion.particular;
    let me = &mass * &motion.extra;
    let mut stiffness = vt * &t.stiffness * &basis;
    stiffness += vt * &t.damping * &motion.u;
    stiffness += columns(&mp, 0, d);
    stiffness -= columns(&me, 0, d);
    let mut damping = vt * &t.damping * &basis;
    damping += columns(&mp, d, 2 * d);
    damping -= columns(&me, d, 2 * d);
    let sym = Mat::from_fn(d, d, |i, j| 0.5 * (mass[(i, j)] + mass[(j, i)]));
    let llt = sym
        .llt(Side::Lower)
        .map_err(|_| MultibodyError::InvalidParameter {
            element: "linearisation",
            name: model.name().into(),
            parameter: "mass",
            problem: "the mass matrix is singular on the free motions (a massless free direction)"
                .into(),
        })?;
    let mk = llt.solve(&stiffness);
    let mc = llt.solve(&damping);
    let mut a = Mat::<f64>::zeros(2 * d, 2 * d);
    for i in 0..d {
        a[(i, d + i)] = 1.0;
        for j in 0..d {
            a[(d + i, j)] = -mk[(i, j)];
            a[(d + i, d + j)] = -mc[(i, j)];
        }
    }
    let p = options.inputs.len();
    let mut loads = Mat::<f64>::zeros(n, p);
    for (col, input) in options.inputs.iter().enumerate() {
        let f = input_column(model, state, r.full, input)?;
        for (i, x) in f.iter().enumerate() {
            loads[(i, col)] = *x;
        }
    }
    let forces = vt * &loads;
    let mf = llt.solve(&forces);
    let mut b = Mat::<f64>::zeros(2 * d, p);
    for i in 0..d {
        for j in 0..p {
            b[(d + i, j)] = mf[(i, j)];
        }
    }
    // The accelerations' rows: z'' = [A21 A22] x + B2 u.
    let acc_x = Mat::from_fn(d, 2 * d, |i, j| a[(d + i, j)]);
    let q = options.outputs.len();
    let mut c = Mat::<f64>::zeros(q, 2 * d);
    let mut dm = Mat::<f64>::zeros(q, p);
    let needs_multipliers = options
        .outputs
        .iter()
        .any(|o| !matches!(o, LinearOutput::Motion { .. }));
    let (lambda_x, lambda_u) = if needs_multipliers {
        multipliers(t, &basis, &motion, &acc_x, &mf, &loads)?
    } else {
        (Mat::zeros(0, 2 * d), Mat::zeros(0, p))
    };
    let measured: Vec<Measure> = options
        .outputs
        .iter()
        .filter_map(|o| match o {
            LinearOutput::Motion { measure, .. } => Some(measure.clone()),
            _ => None,
        })
        .collect();
    let output_rates = measure_rates(model, state, &measured)?;
    let mut motion_index = 0;
    for (i, output) in options.outputs.iter().enumerate() {
        match output {
            LinearOutput::Motion {
                measure,
                derivative,
            } => {
                let o = motion_index;
                motion_index += 1;
                let row = measure_row(model, state, measure)?;
                let along =
                    |m: &Mat<f64>, k: usize| -> f64 { (0..n).map(|l| row[l] * m[(l, k)]).sum() };
                let rate = |m: &Mat<f64>, v: &Mat<f64>, k: usize| -> f64 {
                    (0..n).map(|l| m[(o, l)] * v[(l, k)]).sum()
                };
                let rv: Vec<f64> = (0..d).map(|j| along(&basis, j)).collect();
                match derivative {
                    Derivative::Position => {
                        for j in 0..d {
                            c[(i, j)] = rv[j];
                        }
                    }
                    Derivative::Velocity => {
                        // R_o dnu + P_o dq.
                        for j in 0..d {
                            c[(i, d + j)] = rv[j];
                            c[(i, j)] =
                                along(&motion.u, j) + rate(&output_rates.velocity_q, &basis, j);
                        }
                    }
                    Derivative::Acceleration => {
                        // R_o dnu' + S_o dq + S_o,nu dnu.
                        for k in 0..d {
                            for j in 0..2 * d {
                                c[(i, j)] += rv[k] * acc_x[(k, j)];
                            }
                            for j in 0..p {
                                dm[(i, j)] += rv[k] * mf[(k, j)];
                            }
                        }
                        for j in 0..2 * d {
                            c[(i, j)] += along(&motion.corr, j);
                        }
                        for j in 0..d {
                            c[(i, j)] += rate(&output_rates.acceleration_q, &basis, j)
                                + rate(&output_rates.acceleration_nu, &motion.u, j);
                            c[(i, d + j)] += rate(&output_rates.acceleration_nu, &basis, j);
                        }
                    }
                }
            }
            LinearOutput::DriverEffort { driver } => {
                let row = model.driver_block(*driver)?.first_row;
                if r.released.contains(&row) {
                    // The input itself.
                    for (col, input) in options.inputs.iter().enumerate() {
                        if let LinearInput::DriverEffort { driver: o } = input {
                            if model.driver_block(*o)?.first_row == row {
                                dm[(i, col)] = 1.0;
                                break;
                            }
                        }
                    }
                } else if let Some(a) = t.rows.iter().position(|&x| x == row) {
                    for j in 0..2 * d {
                        c[(i, j)] = -lambda_x[(a, j)];
                    }
                    for j in 0..p {
                        dm[(i, j)] = -lambda_u[(a, j)];
                    }
                }
            }
            LinearOutput::ReactionForce { joint, direction_w } => {
                let norm = direction_w.norm();
                if !(norm.is_finite() && norm > 0.0) {
                    return Err(MultibodyError::InvalidParameter {
                        element: "output",
                        name: model.joint(*joint)?.name.clone(),
                        parameter: "direction_w",
                        problem: "must be a finite, non-zero vector".into(),
                    });
                }
                let e = direction_w / norm;
                let block = model.joint_block(*joint)?;
                let bodies = model.block_bodies(block);
                // Body i if it moves, else body j with the opposite sign.
                let (k, sign) = match (bodies[0].moving(), bodies.get(1).and_then(|b| b.moving())) {
                    (Some(k), _) => (k, 1.0),
                    (None, Some(k)) => (k, -1.0),
                    (None, None) => continue,
                };
                // At fixed multipliers: -e . (d(G_j^T lambda)/dq V)_k.
                let index = model
                    .constraint_blocks()
                    .iter()
                    .position(|b| b.first_row == block.first_row)
                    .expect("a joint's block is one of the model's");
                let mut kj = vec![0.0; n * n];
                tangents.add_block_dense(model, state, r.lambda, index, &mut kj);
                for j in 0..d {
                    let mut v = 0.0;
                    for (l, el) in e.iter().enumerate() {
                        let row = 6 * k + l;
                        v += el * (0..n).map(|m| kj[row * n + m] * basis[(m, j)]).sum::<f64>();
                    }
                    c[(i, j)] -= sign * v;
                }
                // The multipliers' change: -e . G_jk^T dlambda_j.
                for (a, &row) in t.rows.iter().enumerate() {
                    if row < block.first_row || row >= block.first_row + block.rows {
                        continue;
                    }
                    let w: f64 = (0..3).map(|l| e[l] * t.jacobian[(a, 6 * k + l)]).sum();
                    for j in 0..2 * d {
                        c[(i, j)] -= sign * w * lambda_x[(a, j)];
                    }
                    for j in 0..p {
                        dm[(i, j)] -= sign * w * lambda_u[(a, j)];
                    }
                }
            }
        }
    }
    Ok(Linearization {
        time: state.time,
        basis,
        mass,
        stiffness,
        damping,
        a,
        b,
        c,
        d: dm,
    })
}

/// The multipliers' change of the held rows, `dlambda = Lx x + Lu u`, from
/// `G^T dlambda = F u - K dq - C dnu - M dnu'`.
fn multipliers(
    t: &Tangent,
    basis: &Mat<f64>,
    motion: &Motion,
    acc_x: &Mat<f64>,
    acc_u: &Mat<f64>,
    loads: &Mat<f64>,
) -> Result<(Mat<f64>, Mat<f64>)> {
    let (n, d) = (t.n, basis.ncols());
    let kv = &t.stiffness * basis;
    let cv = &t.damping * basis;
    let cu = &t.damping * &motion.u;
    let mv = &t.mass * basis;
    let mut rhs_x = Mat::<f64>::zeros(n, 2 * d);
    for i in 0..n {
        for j in 0..d {
            rhs_x[(i, j)] = -kv[(i, j)];
            rhs_x[(i, d + j)] = -cv[(i, j)];
        }
    }
    rhs_x -= &mv * acc_x;
    for i in 0..n {
        for j in 0..d {
            rhs_x[(i, j)] -= cu[(i, j)];
        }
    }
    rhs_x -= &t.mass * &motion.corr;
    let rhs_u = loads - &mv * acc_u;
    let g = &t.jacobian;
    let normal = g * g.transpose();
    let lu = normal.full_piv_lu();
    Ok((lu.solve(g * &rhs_x), lu.solve(g * &rhs_u)))
}

/// Sets the velocities of `state` (positions on the constraints) to those
/// of a steady motion: the drivers' rates kept (the constraints' velocity
/// level), the chosen `coordinates` (as many as the degrees of freedom)
/// at rest. About a driver turning a body, this is the mechanism turning
/// with it, the operating point of a linearisation along that motion. An
/// error names coordinates that are not as many as the degrees of freedom
/// or do not fix the configuration.
pub fn hold_coordinates(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    coordinates: &[Measure],
) -> Result<()> {
    check_objects(model, state, ws)?;
    super::dynamics::project_velocities(model, state, ws, &InverseDynamicsOptions::default())?;
    let (g, _) = jacobian_and_loads(model, state, ws, true);
    let basis = null_space(&g, model.length_scale())?;
    let d = basis.ncols();
    if coordinates.len() != d {
        return Err(MultibodyError::InvalidParameter {
            element: "steady motion",
            name: model.name().into(),
            parameter: "coordinates",
            problem: format!(
                "lists {} coordinate(s) but the mechanism has {d} degree(s) of freedom here",
                coordinates.len()
            ),
        });
    }
    if d == 0 {
        return Ok(());
    }
    let rows = measure_rows(model, state, coordinates)?;
    let rn = &rows * &basis;
    let sv = rn
        .singular_values()
        .map_err(|e| MultibodyError::LinearSolver(format!("{e:?}")))?;
    let (hi, lo) = (sv[0], sv[sv.len() - 1]);
    if lo.is_nan() || lo <= 1e-9 * hi {
        return Err(MultibodyError::InvalidParameter {
            element: "steady motion",
            name: model.name().into(),
            parameter: "coordinates",
            problem: format!(
                "{coordinates:?} do not fix the configuration to first order (smallest singular value {lo:.3e} of {hi:.3e})"
            ),
        });
    }
    let n = rows.ncols();
    let nu = Mat::from_fn(n, 1, |i, _| {
        let k = i / 6;
        match i % 6 {
            c @ 0..=2 => state.velocity_w[k][c],
            c => state.angular_velocity_b[k][c - 3],
        }
    });
    let w = rn.full_piv_lu().solve(&rows * &nu);
    let held = &nu - &basis * &w;
    for k in 0..n / 6 {
        for c in 0..3 {
            state.velocity_w[k][c] = held[(6 * k + c, 0)];
            state.angular_velocity_b[k][c] = held[(6 * k + 3 + c, 0)];
        }
    }
    Ok(())
}
