//! Everything an analysis needs besides the model and the state, allocated once
//! per model: the KKT pattern and factorisation, row buffers, right-hand sides.

use crate::analysis::evaluate::{write_body_blocks, Metric};
use crate::analysis::RedundancyPolicy;
use crate::error::{EquationRef, MultibodyError, Result};
use crate::joint::constraint::{Jac, Unit};
use crate::kinematics::BodyKin;
use crate::kkt::{KktPattern, KktSolver, KktStrategy};
use crate::math::{Mat3, Rot, Vec3};
use crate::model::handles::ModelTag;
use crate::model::Model;

/// Counters of the expensive operations, for tests and benchmarks.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SolverStats {
    /// Numeric factorisations.
    pub factorizations: usize,
    /// Triangular solves (refinement corrections included).
    pub solves: usize,
    /// Constraint evaluations.
    pub evaluations: usize,
    /// Mass-independent rank tests (each one factorisation more).
    pub rank_tests: usize,
}

/// Preallocated buffers and the factorisation of one model.
#[derive(Debug)]
pub struct Workspace {
    pub(crate) tag: ModelTag,
    pub(crate) pattern: KktPattern,
    pub(crate) solver: KktSolver,
    pub(crate) kin: Vec<BodyKin<f64>>,
    /// Residuals, velocity and acceleration right-hand sides, per equation.
    pub(crate) phi: Vec<f64>,
    pub(crate) vel_rhs: Vec<f64>,
    pub(crate) gamma: Vec<f64>,
    /// Jacobian blocks, block by block (`rows x bodies`, row-major).
    pub(crate) jac: Vec<Jac<f64>>,
    /// The constraints' memory at the last position-level evaluation.
    pub(crate) memory_next: Vec<f64>,
    /// Whether each equation's residual is a length (else an angle).
    pub(crate) is_length: Vec<bool>,
    /// The weights of length and angle residuals: one over their tolerances,
    /// so that a weighted residual at most 1 has converged.
    pub(crate) residual_weights: (f64, f64),
    pub(crate) row_scale: Vec<f64>,
    /// Velocity right-hand sides, scaled, at the factorised configuration.
    pub(crate) vel_rhs_scaled: Vec<f64>,
    /// Largest weighted residual of the last full evaluation, and its row.
    pub(crate) max_residual: (f64, usize),
    pub(crate) row_active: Vec<bool>,
    /// Equations found dependent by the last rank test (global rows).
    pub(crate) dependent: Vec<usize>,
    /// Per dependent equation, the multiplier direction that changes no
    /// generalised force (m values each), at the last solve.
    pub(crate) null_vectors: Vec<f64>,
    /// Whether the rank has been tested (mass-independent) for this workspace.
    pub(crate) rank_tested: bool,
    /// Whether this workspace tests the rank near another configuration
    /// (which then is not tested near it again).
    pub(crate) probing: bool,
    /// Whether solves with the current factorisation are refined.
    pub(crate) refine: bool,
    /// [`crate::kkt::refine::mass_spread`] of the model.
    pub(crate) mass_spread: f64,
    pub(crate) rhs: Vec<f64>,
    pub(crate) refine_b: Vec<f64>,
    pub(crate) refine_r: Vec<f64>,
    pub(crate) refine_lo: Vec<f64>,
    pub(crate) lambda: Vec<f64>,
    pub(crate) inv_inertia: Vec<Mat3>,
    pub(crate) backup_position: Vec<Vec3>,
    pub(crate) backup_rotation: Vec<Rot>,
    pub(crate) backup_velocity: Vec<[Vec3; 2]>,
    pub(crate) factored_for: Option<u64>,
    /// Incremented whenever rows, multipliers or the factorisation change,
    /// so that a solution read later can tell it is stale.
    pub(crate) generation: u64,
    /// The generation and motion fingerprint of the last inverse-dynamics
    /// solve.
    pub(crate) solved: Option<(u64, u64)>,
    pub(crate) stats: SolverStats,
    /// Applied forces without friction, and with it, for the friction fixed point.
    pub(crate) q_base: Vec<f64>,
    pub(crate) q_friction: Vec<f64>,
    /// Each friction element at the last solve.
    pub(crate) friction_state: Vec<crate::friction::FrictionState>,
    /// The friction fixed point's previous iterate: its image (the
    /// multipliers solved from it) and its residual (image - iterate).
    pub(crate) friction_image_prev: Vec<f64>,
    pub(crate) friction_residual_prev: Vec<f64>,
    /// What every analysis on this workspace does with dependent equations.
    pub(crate) redundancy: RedundancyPolicy,
}

impl Workspace {
    /// Pattern, ordering and symbolic factorisation of `model`, and all buffers,
    /// with the library's default factorisation.
    pub fn new(model: &Model) -> Result<Self> {
        Self::with_strategy(model, KktStrategy::default())
    }

    /// As [`Workspace::new`] with a chosen factorisation strategy.
    pub fn with_strategy(model: &Model, strategy: KktStrategy) -> Result<Self> {
        let pattern = KktPattern::new(model)?;
        let solver = KktSolver::new(&pattern, strategy)?;
        let nb = model.bodies().len();
        let m = model.equation_count();
        let dim = pattern.n + m;
        let mut is_length = vec![false; m];
        for block in model.constraint_blocks() {
            for (k, e) in block.constraint.equations().iter().enumerate() {
                is_length[block.first_row + k] = e.unit == Unit::Length;
            }
        }
        let mut ws = Workspace {
            tag: model.tag(),
            solver,
            kin: vec![BodyKin::GROUND; nb],
            phi: vec![0.0; m],
            vel_rhs: vec![0.0; m],
            gamma: vec![0.0; m],
            jac: vec![Jac::default(); model.jac_len],
            memory_next: vec![0.0; model.memory_len],
            is_length,
            residual_weights: (1.0 / model.length_scale(), 1.0),
            row_scale: vec![1.0; m],
            vel_rhs_scaled: vec![0.0; m],
            max_residual: (0.0, 0),
            row_active: vec![true; m],
            dependent: Vec::new(),
            null_vectors: Vec::new(),
            rank_tested: false,
            probing: false,
            refine: false,
            mass_spread: crate::kkt::refine::mass_spread(model),
            rhs: vec![0.0; dim],
            refine_b: vec![0.0; dim],
            refine_r: vec![0.0; dim],
            refine_lo: vec![0.0; dim],
            lambda: vec![0.0; m],
            inv_inertia: model
                .bodies()
                .iter()
                .map(|b| b.inertia_b.try_inverse().unwrap_or_else(Mat3::zeros))
                .collect(),
            backup_position: vec![Vec3::zeros(); nb],
            backup_rotation: vec![Rot::identity(); nb],
            backup_velocity: vec![[Vec3::zeros(); 2]; nb],
            factored_for: None,
            generation: 0,
            solved: None,
            stats: SolverStats::default(),
            q_base: vec![0.0; 6 * nb],
            q_friction: vec![0.0; 6 * nb],
            friction_state: vec![Default::default(); model.frictions().len()],
            friction_image_prev: vec![0.0; pattern.m],
            friction_residual_prev: vec![0.0; pattern.m],
            redundancy: RedundancyPolicy::Error,
            pattern,
        };
        write_body_blocks(model, &mut ws, Metric::Mass);
        Ok(ws)
    }

    /// Sets what every analysis on this workspace does with dependent
    /// equations (by default [`RedundancyPolicy::Error`]): one policy for the
    /// assembly, the velocity projection, inverse and forward dynamics, so
    /// that rows one analysis dropped are dropped for the next.
    pub fn set_redundancy(&mut self, policy: RedundancyPolicy) {
        self.redundancy = policy;
    }

    /// A new workspace for the same model with this one's KKT strategy and
    /// redundancy policy: for solves beside the run's own (the outputs
    /// between an integrator's steps).
    pub(crate) fn sibling(&self, model: &Model) -> Result<Workspace> {
        Ok(Workspace::with_strategy(model, self.strategy())?.with_redundancy(self.redundancy))
    }

    /// [`Workspace::set_redundancy`] in a chain: `Workspace::new(&m)?.with_redundancy(p)`.
    pub fn with_redundancy(mut self, policy: RedundancyPolicy) -> Self {
        self.redundancy = policy;
        self
    }

    /// What the analyses on this workspace do with dependent equations.
    pub fn redundancy(&self) -> RedundancyPolicy {
        self.redundancy
    }

    /// An error unless this workspace belongs to `model`.
    pub fn check(&self, model: &Model) -> Result<()> {
        if self.tag == model.tag() && self.lambda.len() == model.equation_count() {
            Ok(())
        } else {
            Err(MultibodyError::ForeignObject {
                kind: "workspace",
                what: String::new(),
                model: model.name().to_string(),
            })
        }
    }

    /// Equations found dependent on the others (empty for a mechanism
    /// without redundant constraints), named as the errors name them: the
    /// joint or element, the equation's row within it and its description
    /// (`value` is 0). An error if this workspace is not `model`'s. Not bare
    /// row numbers of the KKT system:
    ///
    /// ```compile_fail
    /// fn rows(ws: &multibody::Workspace) -> &[usize] {
    ///     ws.dependent_equations()
    /// }
    /// ```
    pub fn dependent_equations(&self, model: &Model) -> Result<Vec<EquationRef>> {
        self.check(model)?;
        Ok(self
            .dependent
            .iter()
            .map(|&r| model.equation_ref(r, 0.0))
            .collect())
    }

    /// Operation counters since creation.
    pub fn stats(&self) -> SolverStats {
        self.stats
    }

    /// The KKT matrix dimension and its stored lower-triangle entries.
    pub fn kkt_size(&self) -> (usize, usize) {
        (self.pattern.n + self.pattern.m, self.pattern.nnz())
    }

    /// Stored entries of the sparse factor (LDL^T and Schur strategies).
    pub fn factor_nnz(&self) -> Option<usize> {
        self.solver.factor_nnz()
    }

    /// The factorisation strategy in use.
    pub fn strategy(&self) -> KktStrategy {
        self.solver.strategy()
    }

    /// Whether the LDL^T strategy fell back to the plain body-first order
    /// (an equation joining a hub had a small pivot with the hub held still).
    pub fn uses_plain_order(&self) -> bool {
        matches!(&self.solver, KktSolver::Ldlt(s) if s.uses_plain_order())
    }

    /// The pivot of equation `row` in the last factorisation (LDL^T only; NaN otherwise).
    pub fn equation_pivot(&self, row: usize) -> f64 {
        self.solver.pivot(self.pattern.n + row)
    }

    /// Whether solves are refined in extended precision (the pivots of the
    /// current factorisation revealed ill-conditioning, as with bodies whose
    /// masses differ by many orders of magnitude).
    pub fn refines(&self) -> bool {
        self.refine
    }

    /// Solves `ws.rhs` in place with the current factorisation, refined in
    /// extended precision when [`Workspace::refines`].
    pub(crate) fn solve_rhs(&mut self) {
        self.stats.solves += 1;
        if !self.refine {
            self.solver.solve_in_place(&self.pattern, &mut self.rhs);
            return;
        }
        self.refine_b.copy_from_slice(&self.rhs);
        self.solver.solve_in_place(&self.pattern, &mut self.rhs);
        for _ in 0..crate::kkt::refine::MAX_STEPS {
            crate::kkt::refine::residual(
                &self.pattern.lower,
                &self.rhs,
                &self.refine_b,
                &mut self.refine_r,
                &mut self.refine_lo,
            );
            self.stats.solves += 1;
            self.solver
                .solve_in_place(&self.pattern, &mut self.refine_r);
            let mut change: f64 = 0.0;
            let mut size: f64 = 0.0;
            for (x, d) in self.rhs.iter_mut().zip(&self.refine_r) {
                *x += d;
                change = change.max(d.abs());
                size = size.max(x.abs());
            }
            if change <= 4.0 * f64::EPSILON * size || !change.is_finite() {
                break;
            }
        }
    }
}
