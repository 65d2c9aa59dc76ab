//! Everything an analysis needs besides the model and the state, allocated once
//! per model: the KKT pattern and factorisation, row buffers, right-hand sides.

use crate::error::EquationRef;
use crate::joint::primitives::{BodyKin, RowEval};
use crate::kkt::{KktPattern, KktSolver, KktStrategy};
use crate::math::{Mat3, Rot, Vec3};
use crate::model::Model;
use crate::Result;

/// Counters of the expensive operations, for tests and benchmarks.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SolverStats {
    /// Numeric factorisations.
    pub factorizations: usize,
    /// Triangular solves.
    pub solves: usize,
    /// Constraint evaluations.
    pub evaluations: usize,
}

/// Preallocated buffers and the factorisation of one model.
#[derive(Debug)]
pub struct Workspace {
    pub(crate) pattern: KktPattern,
    pub(crate) solver: KktSolver,
    pub(crate) kin: Vec<BodyKin>,
    pub(crate) rows: Vec<RowEval>,
    pub(crate) row_scale: Vec<f64>,
    /// Velocity right-hand sides, scaled, at the factorised configuration.
    pub(crate) vel_rhs_scaled: Vec<f64>,
    /// Acceleration right-hand sides gamma of the last evaluation (compact copy).
    pub(crate) gamma: Vec<f64>,
    /// Unwrapped gear angles of the last full evaluation, per joint.
    pub(crate) gear_theta: Vec<(f64, f64)>,
    /// The indices of the gear joints.
    pub(crate) gear_joints: Vec<usize>,
    /// Largest active residual of the last full evaluation, and its row.
    pub(crate) max_residual: (f64, usize),
    pub(crate) row_active: Vec<bool>,
    pub(crate) dropped: Vec<EquationRef>,
    pub(crate) rhs: Vec<f64>,
    pub(crate) lambda: Vec<f64>,
    pub(crate) inv_inertia: Vec<Mat3>,
    pub(crate) backup_position: Vec<Vec3>,
    pub(crate) backup_orientation: Vec<Rot>,
    pub(crate) factored_for: Option<u64>,
    pub(crate) redundancy_checked: bool,
    pub(crate) stats: SolverStats,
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
        let mut ws = Workspace {
            solver,
            kin: vec![BodyKin::GROUND; nb],
            rows: vec![RowEval::default(); m],
            row_scale: vec![1.0; m],
            vel_rhs_scaled: vec![0.0; m],
            gamma: vec![0.0; m],
            gear_theta: vec![(0.0, 0.0); model.joints().len()],
            gear_joints: (0..model.joints().len())
                .filter(|&k| matches!(model.joints()[k].kind, crate::joint::JointKind::Gear(_)))
                .collect(),
            max_residual: (0.0, 0),
            row_active: vec![true; m],
            dropped: Vec::new(),
            rhs: vec![0.0; pattern.n + m],
            lambda: vec![0.0; m],
            inv_inertia: model
                .bodies()
                .iter()
                .map(|b| b.inertia_b.try_inverse().unwrap_or_else(Mat3::zeros))
                .collect(),
            backup_position: vec![Vec3::zeros(); nb],
            backup_orientation: vec![Rot::identity(); nb],
            factored_for: None,
            redundancy_checked: false,
            stats: SolverStats::default(),
            pattern,
        };
        ws.write_mass_blocks(model);
        Ok(ws)
    }

    fn write_mass_blocks(&mut self, model: &Model) {
        let vals = self.pattern.lower.val_mut();
        for (k, b) in model.bodies().iter().enumerate() {
            let s = self.pattern.body_slots[k];
            for slot in s.iter().take(3) {
                vals[*slot] = b.mass;
            }
            for (t, (r, c)) in crate::kkt::pattern::INERTIA_LOWER.iter().enumerate() {
                vals[s[3 + t]] = b.inertia_b[(r - 3, c - 3)];
            }
        }
    }

    /// The constraint multipliers of the last acceleration solve (unscaled, one per equation).
    pub fn multipliers(&self) -> &[f64] {
        &self.lambda
    }

    /// Equations dropped as dependent (empty unless opted in).
    pub fn dropped_equations(&self) -> &[EquationRef] {
        &self.dropped
    }

    /// `true` when reactions are unique (no dependent equation was dropped).
    pub fn reactions_unique(&self) -> bool {
        self.dropped.is_empty()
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

    /// The KKT pattern (for benchmarks and alternative solvers).
    pub fn pattern(&self) -> &KktPattern {
        &self.pattern
    }

    /// The factorisation strategy in use.
    pub fn strategy(&self) -> KktStrategy {
        self.solver.strategy()
    }

    /// The current KKT lower-triangle values (pattern order).
    pub fn kkt_values(&self) -> &[f64] {
        self.pattern.lower.val()
    }

    /// Overwrites the KKT values (for benchmarks of the bare linear algebra).
    pub fn set_kkt_values(&mut self, values: &[f64]) {
        self.pattern.lower.val_mut().copy_from_slice(values);
    }

    /// Refactorises the current matrix values (for benchmarks of the bare linear algebra).
    pub fn factorize_current(&mut self) -> Result<()> {
        self.stats.factorizations += 1;
        self.solver.factorize(&self.pattern)
    }

    /// Solves with the last factorisation (for benchmarks of the bare linear algebra).
    pub fn solve_current(&mut self, rhs: &mut [f64]) {
        self.stats.solves += 1;
        self.solver.solve_in_place(&self.pattern, rhs)
    }
}
