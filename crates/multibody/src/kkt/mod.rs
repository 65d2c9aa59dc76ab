//! The one linear system of every analysis:
//!
//! ```text
//! [ M  G^T ] [ x ]   [ a ]
//! [ G  0   ] [ y ] = [ b ]
//! ```
//!
//! with equation rows scaled so that each row's G M^-1 G^T diagonal is 1
//! (well-defined pivot thresholds, whatever the units). `pattern` is built once
//! per model, the factorisation's symbolic part once, and each step refills
//! values and refactorises numerically without allocating.

pub(crate) mod dense_lu;
pub(crate) mod iteration;
pub(crate) mod ldlt;
pub(crate) mod pattern;
pub(crate) mod refine;
pub(crate) mod schur;
pub(crate) mod sparse_lu;
pub(crate) mod system;

pub(crate) use dense_lu::DenseLuSolver;
pub(crate) use ldlt::LdltSolver;
pub(crate) use pattern::KktPattern;
pub(crate) use schur::SchurSolver;
pub(crate) use sparse_lu::SparseLuSolver;

use crate::error::Result;

/// A failed numeric factorisation: which unknown (original index: body
/// coordinates, then equations) and what happened. The analyses name the
/// unknown with `Model::unknown_name`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct FactorError {
    /// The unknown whose pivot failed, when known.
    pub unknown: Option<usize>,
    /// What happened.
    pub problem: &'static str,
}

/// How the KKT system is factorised. The library's choice is
/// [`KktStrategy::SparseLdltBodyFirst`] for every model size: faer's LDL^T of
/// the KKT matrix itself, whose pivots are also the test for dependent
/// equations. In its body-first order the equation pivots are those of
/// `-G M^-1 G^T`, so it is as accurate as [`KktStrategy::SchurCholesky`],
/// which forms that matrix explicitly and factorises it by sparse Cholesky:
/// the Schur strategy takes 5-12 % less time per step on long chains and
/// about the same on the expander (see `docs/performance.md`), but forms a
/// dense block for the equations of a hub body; choose it with
/// `Workspace::with_strategy`. The LU strategies are baselines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum KktStrategy {
    /// Sparse LDL^T of the full KKT matrix in body-first order (default).
    #[default]
    SparseLdltBodyFirst,
    /// Schur complement G M^-1 G^T with sparse Cholesky (AMD order).
    SchurCholesky,
    /// Sparse LU with partial pivoting of K (cannot detect dependent equations).
    SparseLu,
    /// Dense LU with partial pivoting (baseline; cannot detect dependent equations).
    DenseLu,
}

/// The smallest magnitude an early equation's pivot (one joining a hub,
/// eliminated before the hub) may have before the factorisation falls back
/// to the plain body-first order. Rows are scaled to a unit Schur diagonal,
/// so a pivot this small means the mechanism with the hub held still is
/// nearly singular at this configuration; below it the early elimination
/// could lose more than four digits.
pub(crate) const EARLY_PIVOT_MIN: f64 = 1e-4;

/// The LDL^T strategy: the hub-aware order, and the plain body-first order
/// built when an early pivot is too small, or another pivot eliminated
/// before a hub was regularised (then used from there on).
#[derive(Debug)]
pub(crate) struct LdltOrders {
    fast: LdltSolver,
    plain: Option<Box<LdltSolver>>,
    use_plain: bool,
    /// Original indices of the early equations (empty without hubs).
    early: Vec<usize>,
    /// Original indices of the other equations eliminated before the last
    /// hub. With the hubs held still, their pivots can vanish where the
    /// plain order's do not (a body pinned to a hub by an early ball joint
    /// at its centre of mass and to the ground by another); a regularised
    /// one sends the factorisation to the plain order too.
    held: Vec<usize>,
}

impl LdltOrders {
    fn new(pattern: &KktPattern) -> Result<Self> {
        let early: Vec<usize> = (0..pattern.m)
            .filter(|&r| pattern.early[r])
            .map(|r| pattern.n + r)
            .collect();
        let mut position = vec![0; pattern.forward.len()];
        for (p, &old) in pattern.forward.iter().enumerate() {
            position[old] = p;
        }
        // The hub of an early equation is its body eliminated last.
        let last_hub = early
            .iter()
            .filter_map(|&u| {
                pattern
                    .row_bodies(u - pattern.n)
                    .iter()
                    .map(|&(k, _)| position[6 * k as usize])
                    .max()
            })
            .max()
            .unwrap_or(0);
        let held = (0..pattern.m)
            .filter(|&r| !pattern.early[r] && position[pattern.n + r] < last_hub)
            .map(|r| pattern.n + r)
            .collect();
        Ok(LdltOrders {
            fast: LdltSolver::new(pattern, &pattern.forward)?,
            plain: None,
            use_plain: false,
            early,
            held,
        })
    }

    fn active(&self) -> &LdltSolver {
        match (&self.plain, self.use_plain) {
            (Some(p), true) => p,
            _ => &self.fast,
        }
    }

    fn factorize(
        &mut self,
        pattern: &KktPattern,
        regularize: bool,
    ) -> std::result::Result<(), FactorError> {
        if !self.use_plain {
            self.fast.factorize(pattern, regularize)?;
            let safe = self
                .early
                .iter()
                .all(|&u| self.fast.pivot(u).abs() >= EARLY_PIVOT_MIN)
                && !self.held.iter().any(|&u| self.fast.is_dependent(u));
            if safe {
                return Ok(());
            }
            // Rare: allocates the plain order's symbolic factorisation once.
            if self.plain.is_none() {
                let plain = LdltSolver::new(pattern, &pattern.plain).map_err(|_| FactorError {
                    unknown: None,
                    problem: "the symbolic analysis of the plain body-first order failed",
                })?;
                self.plain = Some(Box::new(plain));
            }
            self.use_plain = true;
        }
        match &mut self.plain {
            Some(p) => p.factorize(pattern, regularize),
            None => unreachable!("the plain order exists once in use"),
        }
    }

    /// Whether the plain order is in use (an early pivot was too small).
    pub fn uses_plain_order(&self) -> bool {
        self.use_plain
    }
}

/// The factorisation in use.
#[derive(Debug)]
pub(crate) enum KktSolver {
    /// Sparse LDL^T.
    Ldlt(LdltOrders),
    /// Schur complement with sparse Cholesky.
    Schur(SchurSolver),
    /// Sparse LU.
    SparseLu(SparseLuSolver),
    /// Dense LU.
    DenseLu(DenseLuSolver),
}

impl KktSolver {
    /// Symbolic set-up for a strategy.
    pub fn new(pattern: &KktPattern, strategy: KktStrategy) -> Result<Self> {
        Ok(match strategy {
            KktStrategy::SparseLdltBodyFirst => KktSolver::Ldlt(LdltOrders::new(pattern)?),
            KktStrategy::SchurCholesky => KktSolver::Schur(SchurSolver::new(pattern)?),
            KktStrategy::SparseLu => KktSolver::SparseLu(SparseLuSolver::new(pattern)?),
            KktStrategy::DenseLu => KktSolver::DenseLu(DenseLuSolver::new(pattern)),
        })
    }
    /// For LDL^T, the slot of each value of the pattern in the upper
    /// triangle the default order factorises, which from now on takes the
    /// values in that layout as they are (the caller moves them there with
    /// [`KktPattern::relayout`]); `None` for the other strategies, which
    /// read the pattern's layout.
    pub fn adopt_upper_layout(&mut self) -> Option<Vec<u32>> {
        match self {
            KktSolver::Ldlt(s) => Some(s.fast.adopt_upper_layout()),
            _ => None,
        }
    }
    /// Numeric factorisation of the current values; `regularize` replaces
    /// vanishing pivots (dependent rows) where the strategy can.
    pub fn factorize(
        &mut self,
        pattern: &KktPattern,
        regularize: bool,
    ) -> std::result::Result<(), FactorError> {
        match self {
            KktSolver::Ldlt(s) => s.factorize(pattern, regularize),
            KktSolver::Schur(s) => s.factorize(pattern),
            KktSolver::SparseLu(s) => s.factorize(pattern),
            KktSolver::DenseLu(s) => {
                s.factorize(pattern);
                Ok(())
            }
        }
    }
    /// Solves in place with the last factorisation.
    pub fn solve_in_place(&mut self, pattern: &KktPattern, rhs: &mut [f64]) {
        match self {
            KktSolver::Ldlt(s) => {
                if s.use_plain {
                    if let Some(p) = &mut s.plain {
                        return p.solve_in_place(rhs);
                    }
                }
                s.fast.solve_in_place(rhs)
            }
            KktSolver::Schur(s) => s.solve_in_place(pattern, rhs),
            KktSolver::SparseLu(s) => s.solve_in_place(rhs),
            KktSolver::DenseLu(s) => s.solve_in_place(rhs),
        }
    }
    /// Solves for the first `W` of the right-hand sides stored interleaved
    /// with stride `S` in `rhs` (`rhs[i * S + c]`: unknown `i` of column
    /// `c`), in one pass over the factor for LDL^T; the other strategies
    /// solve column by column through `column` (scratch of the system's
    /// dimension).
    ///
    /// # Panics
    /// If `W > S`, `rhs` does not hold `S` values per unknown, or `column`
    /// is shorter than the system.
    pub fn solve_interleaved<const S: usize, const W: usize>(
        &mut self,
        pattern: &KktPattern,
        rhs: &mut [f64],
        column: &mut [f64],
    ) {
        if let KktSolver::Ldlt(s) = self {
            if s.use_plain {
                if let Some(p) = &mut s.plain {
                    return p.solve_interleaved::<S, W>(rhs);
                }
            }
            return s.fast.solve_interleaved::<S, W>(rhs);
        }
        let n = pattern.n + pattern.m;
        const { assert!(W <= S, "solve_interleaved: W columns of a stride S < W") };
        assert!(
            rhs.len() == n * S && column.len() >= n,
            "solve_interleaved: S values per unknown and a column of the system's size"
        );
        for c in 0..W {
            for (i, x) in column[..n].iter_mut().enumerate() {
                *x = rhs[i * S + c];
            }
            self.solve_in_place(pattern, &mut column[..n]);
            for (i, x) in column[..n].iter().enumerate() {
                rhs[i * S + c] = *x;
            }
        }
    }
    /// Whether the pivot of an unknown marks a dependent equation (LDL^T and Schur only).
    pub fn is_dependent(&self, pattern: &KktPattern, original_index: usize) -> bool {
        match self {
            KktSolver::Ldlt(s) => s.active().is_dependent(original_index),
            KktSolver::Schur(s) => s.is_dependent(pattern, original_index),
            KktSolver::SparseLu(_) | KktSolver::DenseLu(_) => false,
        }
    }
    /// In one pass over the active equations: whether any pivot was
    /// regularised (a dependent row, or one made so by its masses), and the
    /// smallest pivot magnitude (LDL^T only; infinite for the others).
    pub fn row_pivot_summary(&self, pattern: &KktPattern, active: &[bool]) -> (bool, f64) {
        match self {
            KktSolver::Ldlt(s) => s.active().row_pivot_summary(pattern.n, active),
            KktSolver::Schur(s) => (
                (0..pattern.m).any(|r| active[r] && s.is_dependent(pattern, pattern.n + r)),
                f64::INFINITY,
            ),
            KktSolver::SparseLu(_) | KktSolver::DenseLu(_) => (false, f64::INFINITY),
        }
    }
    /// Whether the strategy can tell dependent rows (LDL^T and Schur).
    pub fn detects_dependency(&self) -> bool {
        matches!(self, KktSolver::Ldlt(_) | KktSolver::Schur(_))
    }
    /// The pivot of an unknown (LDL^T only; NaN otherwise).
    pub fn pivot(&self, original_index: usize) -> f64 {
        match self {
            KktSolver::Ldlt(s) => s.active().pivot(original_index),
            _ => f64::NAN,
        }
    }
    /// Stored entries of the sparse factor (LDL^T and Schur only).
    pub fn factor_nnz(&self) -> Option<usize> {
        match self {
            KktSolver::Ldlt(s) => Some(s.active().factor_nnz()),
            KktSolver::Schur(s) => Some(s.factor_nnz()),
            KktSolver::SparseLu(_) | KktSolver::DenseLu(_) => None,
        }
    }
    /// The strategy of this solver.
    pub fn strategy(&self) -> KktStrategy {
        match self {
            KktSolver::Ldlt(_) => KktStrategy::SparseLdltBodyFirst,
            KktSolver::Schur(_) => KktStrategy::SchurCholesky,
            KktSolver::SparseLu(_) => KktStrategy::SparseLu,
            KktSolver::DenseLu(_) => KktStrategy::DenseLu,
        }
    }
}
