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

pub mod dense_lu;
pub mod ldlt;
pub mod pattern;
pub mod schur;
pub mod sparse_lu;

pub use dense_lu::DenseLuSolver;
pub use ldlt::LdltSolver;
pub use pattern::KktPattern;
pub use schur::SchurSolver;
pub use sparse_lu::SparseLuSolver;

use crate::Result;

/// How the KKT system is factorised. The library's choice is
/// [`KktStrategy::SparseLdltBodyFirst`] for every model size: faer's LDL^T of
/// the KKT matrix itself, whose pivots are also the test for dependent
/// equations. In its body-first order the equation pivots are those of
/// `-G M^-1 G^T`, so it is as accurate as [`KktStrategy::SchurCholesky`],
/// which forms that matrix explicitly and factorises it by sparse Cholesky:
/// the Schur strategy takes 5-12 % less time per step on long chains and
/// about the same on the expander (see `docs/performance.md`); choose it with
/// [`crate::Workspace::with_strategy`]. The LU strategies are baselines.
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

/// The factorisation in use.
#[derive(Debug)]
pub enum KktSolver {
    /// Sparse LDL^T.
    Ldlt(LdltSolver),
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
            KktStrategy::SparseLdltBodyFirst => KktSolver::Ldlt(LdltSolver::new(pattern)?),
            KktStrategy::SchurCholesky => KktSolver::Schur(SchurSolver::new(pattern)?),
            KktStrategy::SparseLu => KktSolver::SparseLu(SparseLuSolver::new(pattern)?),
            KktStrategy::DenseLu => KktSolver::DenseLu(DenseLuSolver::new(pattern)),
        })
    }
    /// Numeric factorisation of the current values.
    pub fn factorize(&mut self, pattern: &KktPattern) -> Result<()> {
        match self {
            KktSolver::Ldlt(s) => s.factorize(pattern),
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
            KktSolver::Ldlt(s) => s.solve_in_place(rhs),
            KktSolver::Schur(s) => s.solve_in_place(pattern, rhs),
            KktSolver::SparseLu(s) => s.solve_in_place(rhs),
            KktSolver::DenseLu(s) => s.solve_in_place(rhs),
        }
    }
    /// Whether the pivot of an unknown marks a dependent equation (LDL^T and Schur only).
    pub fn is_dependent(&self, pattern: &KktPattern, original_index: usize) -> bool {
        match self {
            KktSolver::Ldlt(s) => s.is_dependent(original_index),
            KktSolver::Schur(s) => s.is_dependent(pattern, original_index),
            KktSolver::SparseLu(_) | KktSolver::DenseLu(_) => false,
        }
    }
    /// The pivot of an unknown (LDL^T only; NaN otherwise).
    pub fn pivot(&self, original_index: usize) -> f64 {
        match self {
            KktSolver::Ldlt(s) => s.pivot(original_index),
            _ => f64::NAN,
        }
    }
    /// Stored entries of the sparse factor (LDL^T and Schur only).
    pub fn factor_nnz(&self) -> Option<usize> {
        match self {
            KktSolver::Ldlt(s) => Some(s.factor_nnz()),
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
