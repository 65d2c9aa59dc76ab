//! The KKT part of a workspace: the pattern and its values, the solver
//! (symbolic once, numeric per step), the right-hand side solved in place,
//! the refinement's scratch, and the stamps that tell whether the
//! factorisation and the last solution are still current. Only this part
//! factorises and solves, so that every factorisation counts and every
//! stamp moves in one place.

use super::pattern::INERTIA_LOWER;
use super::{FactorError, KktPattern, KktSolver, KktStrategy};
use crate::error::Result;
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
    /// Times the dependent equations were re-decided because the
    /// dependency moved to other rows along a motion.
    pub redecisions: usize,
}

/// Which inverse mass the body blocks and the scaled rows use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Metric {
    /// The bodies' masses and inertias (the dynamics).
    Mass,
    /// Unit mass and inertia `L^2` for every body, L the model's length
    /// scale: the rank test, which must not depend on the masses.
    Unit,
}

/// The KKT matrix of one model, its factorisation and its stamps.
#[derive(Debug)]
pub(crate) struct KktSystem {
    pattern: KktPattern,
    solver: KktSolver,
    /// The right-hand side, overwritten by the solution (body unknowns,
    /// then scaled multipliers).
    rhs: Vec<f64>,
    refine_b: Vec<f64>,
    refine_r: Vec<f64>,
    refine_lo: Vec<f64>,
    /// Whether solves with the current factorisation are refined.
    refine: bool,
    /// [`super::refine::mass_spread`] of the model.
    mass_spread: f64,
    stats: SolverStats,
    /// The configuration fingerprint the factorisation belongs to (none
    /// while it belongs to an intermediate one, as in a Newton iteration).
    factored_for: Option<u64>,
    /// Incremented whenever rows, multipliers or the factorisation change,
    /// so that a solution read later can tell it is stale.
    generation: u64,
    /// The generation and motion fingerprint of the last inverse-dynamics
    /// solve.
    solved: Option<(u64, u64)>,
    /// Whether the rank has been tested (mass-independent) for this workspace.
    rank_tested: bool,
    /// Whether this workspace tests the rank near another configuration
    /// (which then is not tested near it again).
    probing: bool,
}

impl KktSystem {
    /// Pattern, ordering and symbolic factorisation of `model`, with the
    /// body blocks of the masses written.
    pub(crate) fn new(model: &Model, strategy: KktStrategy) -> Result<Self> {
        let mut pattern = KktPattern::new(model)?;
        let mut solver = KktSolver::new(&pattern, strategy)?;
        // The refill then writes each value where the factorisation reads it.
        if let Some(layout) = solver.adopt_upper_layout() {
            pattern.relayout(&layout);
        }
        let dim = pattern.n + pattern.m;
        let mut kkt = KktSystem {
            pattern,
            solver,
            rhs: vec![0.0; dim],
            refine_b: vec![0.0; dim],
            refine_r: vec![0.0; dim],
            refine_lo: vec![0.0; dim],
            refine: false,
            mass_spread: super::refine::mass_spread(model),
            stats: SolverStats::default(),
            factored_for: None,
            generation: 0,
            solved: None,
            rank_tested: false,
            probing: false,
        };
        kkt.write_body_blocks(model, Metric::Mass);
        Ok(kkt)
    }

    /// Body unknowns (6 per moving body).
    #[inline]
    pub(crate) fn n(&self) -> usize {
        self.pattern.n
    }

    /// Equations.
    #[inline]
    pub(crate) fn m(&self) -> usize {
        self.pattern.m
    }

    /// The pattern's row layout and the matrix values, to refill the rows.
    #[inline]
    pub(crate) fn rows_and_values(&mut self) -> (&super::pattern::RowMap, &mut [f64]) {
        (&self.pattern.rows, &mut self.pattern.values)
    }

    /// The matrix values, in the pattern's storage order.
    #[cfg(feature = "bench-internals")]
    pub(crate) fn values(&self) -> &[f64] {
        &self.pattern.values
    }

    /// Overwrites the matrix values: the factorisation and any solution
    /// read later are stale.
    #[cfg(feature = "bench-internals")]
    pub(crate) fn set_values(&mut self, values: &[f64]) {
        self.generation += 1;
        self.factored_for = None;
        self.pattern.values.copy_from_slice(values);
    }

    /// Writes the body blocks of the metric into the matrix values.
    pub(crate) fn write_body_blocks(&mut self, model: &Model, metric: Metric) {
        let vals = &mut self.pattern.values;
        let l2 = model.length_scale * model.length_scale;
        for (k, b) in model.bodies().iter().enumerate() {
            let s = self.pattern.body_slots[k];
            for slot in s.iter().take(3) {
                vals[*slot] = match metric {
                    Metric::Mass => b.mass,
                    Metric::Unit => 1.0,
                };
            }
            for (t, (r, c)) in INERTIA_LOWER.iter().enumerate() {
                vals[s[3 + t]] = match metric {
                    Metric::Mass => b.inertia_b[(r - 3, c - 3)],
                    Metric::Unit => {
                        if r == c {
                            l2
                        } else {
                            0.0
                        }
                    }
                };
            }
        }
    }

    /// Numeric factorisation of the current values; `regularize` replaces
    /// vanishing pivots (dependent rows) where the strategy can. The only
    /// place a factorisation happens.
    pub(crate) fn factorize(&mut self, regularize: bool) -> std::result::Result<(), FactorError> {
        self.stats.factorizations += 1;
        self.generation += 1;
        self.solver.factorize(&self.pattern, regularize)
    }

    /// Records which configuration the factorisation belongs to (`None`:
    /// none that a later analysis may reuse).
    #[inline]
    pub(crate) fn set_factored_for(&mut self, fingerprint: Option<u64>) {
        self.factored_for = fingerprint;
    }

    /// The configuration fingerprint the factorisation belongs to.
    #[inline]
    pub(crate) fn factored_for(&self) -> Option<u64> {
        self.factored_for
    }

    /// Decides from the last factorisation's smallest row pivot whether the
    /// solves are refined (or always, for a wide spread of masses).
    pub(crate) fn choose_refinement(&mut self, smallest_pivot: f64) {
        self.refine = smallest_pivot < super::refine::REFINE_BELOW
            || self.mass_spread > super::refine::SPREAD_REFINE_ABOVE;
    }

    /// Whether solves are refined in extended precision.
    #[inline]
    pub(crate) fn refines(&self) -> bool {
        self.refine
    }

    /// The right-hand side / solution.
    #[inline]
    pub(crate) fn rhs(&self) -> &[f64] {
        &self.rhs
    }

    /// The right-hand side to fill before a solve.
    #[inline]
    pub(crate) fn rhs_mut(&mut self) -> &mut [f64] {
        &mut self.rhs
    }

    /// The pattern (to read the rows' layout) beside the right-hand side.
    #[inline]
    pub(crate) fn pattern_and_rhs_mut(&mut self) -> (&KktPattern, &mut [f64]) {
        (&self.pattern, &mut self.rhs)
    }

    /// Solves the right-hand side in place with the current factorisation,
    /// refined in extended precision when [`KktSystem::refines`].
    pub(crate) fn solve_rhs(&mut self) {
        self.stats.solves += 1;
        if !self.refine {
            self.solver.solve_in_place(&self.pattern, &mut self.rhs);
            return;
        }
        self.refine_b.copy_from_slice(&self.rhs);
        self.solver.solve_in_place(&self.pattern, &mut self.rhs);
        for _ in 0..super::refine::MAX_STEPS {
            super::refine::residual(
                &self.pattern,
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

    /// Solves the right-hand side in place, never refined (the chord
    /// iterations of the assembly, whose corrections need no accuracy).
    pub(crate) fn solve_rhs_unrefined(&mut self) {
        self.stats.solves += 1;
        self.solver.solve_in_place(&self.pattern, &mut self.rhs);
    }

    /// Solves `rhs` (of the system's dimension) in place, unrefined.
    #[cfg(feature = "bench-internals")]
    pub(crate) fn solve_other(&mut self, rhs: &mut [f64]) {
        self.stats.solves += 1;
        self.solver.solve_in_place(&self.pattern, rhs)
    }

    /// Solves `count` right-hand sides stored interleaved with stride `S`
    /// (see [`KktSolver::solve_interleaved`]): the lanes in use rounded up
    /// to an even width (the pairs the vector registers hold).
    pub(crate) fn solve_lanes<const S: usize>(
        &mut self,
        rhs: &mut [f64],
        column: &mut [f64],
        count: usize,
    ) {
        self.stats.solves += count;
        let (solver, pattern) = (&mut self.solver, &self.pattern);
        match count {
            0..=2 => solver.solve_interleaved::<S, 2>(pattern, rhs, column),
            3..=4 => solver.solve_interleaved::<S, 4>(pattern, rhs, column),
            5..=6 => solver.solve_interleaved::<S, 6>(pattern, rhs, column),
            _ => solver.solve_interleaved::<S, S>(pattern, rhs, column),
        }
    }

    /// Counts a constraint evaluation: rows changed, so solutions are stale.
    #[inline]
    pub(crate) fn count_evaluation(&mut self) {
        self.stats.evaluations += 1;
        self.generation += 1;
    }

    /// Counts a rank test.
    #[inline]
    pub(crate) fn count_rank_test(&mut self) {
        self.stats.rank_tests += 1;
    }

    /// Counts a re-decision of the dependent equations.
    #[inline]
    pub(crate) fn count_redecision(&mut self) {
        self.stats.redecisions += 1;
    }

    /// Marks the multipliers or the solution as changed (stale for a
    /// solution read before).
    #[inline]
    pub(crate) fn touch(&mut self) {
        self.generation += 1;
    }

    /// The generation of rows, multipliers and factorisation.
    #[inline]
    pub(crate) fn generation(&self) -> u64 {
        self.generation
    }

    /// Records an inverse-dynamics solve at the current generation for the
    /// motion `motion` (`None`: the last solve failed).
    #[inline]
    pub(crate) fn set_solved(&mut self, motion: Option<u64>) {
        self.solved = motion.map(|m| (self.generation, m));
    }

    /// The generation and motion fingerprint of the last solve.
    #[inline]
    pub(crate) fn solved(&self) -> Option<(u64, u64)> {
        self.solved
    }

    /// Operation counters since creation.
    #[inline]
    pub(crate) fn stats(&self) -> SolverStats {
        self.stats
    }

    /// Whether the rank has been tested without the masses.
    #[inline]
    pub(crate) fn rank_tested(&self) -> bool {
        self.rank_tested
    }

    /// Records that the rank has been tested.
    #[inline]
    pub(crate) fn set_rank_tested(&mut self) {
        self.rank_tested = true;
    }

    /// Whether this workspace probes the rank near another configuration.
    #[inline]
    pub(crate) fn probing(&self) -> bool {
        self.probing
    }

    /// Makes this workspace a probe near another configuration.
    #[inline]
    pub(crate) fn set_probing(&mut self) {
        self.probing = true;
    }

    /// Whether the pivot of equation `r` was regularised.
    pub(crate) fn is_dependent_row(&self, r: usize) -> bool {
        self.solver.is_dependent(&self.pattern, self.pattern.n + r)
    }

    /// Whether any active row's pivot was regularised, and the smallest pivot.
    pub(crate) fn row_pivot_summary(&self, active: &[bool]) -> (bool, f64) {
        self.solver.row_pivot_summary(&self.pattern, active)
    }

    /// Whether the strategy can tell dependent rows.
    pub(crate) fn detects_dependency(&self) -> bool {
        self.solver.detects_dependency()
    }

    /// The pivot of equation `r` (LDL^T only; NaN otherwise).
    pub(crate) fn row_pivot(&self, r: usize) -> f64 {
        self.solver.pivot(self.pattern.n + r)
    }

    /// The KKT matrix dimension and its stored lower-triangle entries.
    pub(crate) fn size(&self) -> (usize, usize) {
        (self.pattern.n + self.pattern.m, self.pattern.nnz())
    }

    /// Stored entries of the sparse factor.
    pub(crate) fn factor_nnz(&self) -> Option<usize> {
        self.solver.factor_nnz()
    }

    /// The factorisation strategy.
    pub(crate) fn strategy(&self) -> KktStrategy {
        self.solver.strategy()
    }

    /// Whether the LDL^T strategy fell back to the plain body-first order.
    pub(crate) fn uses_plain_order(&self) -> bool {
        matches!(&self.solver, KktSolver::Ldlt(s) if s.uses_plain_order())
    }
}
