//! Dense LU with partial pivoting of the full KKT matrix: the baseline the
//! sparse path is measured against. It allocates its dense matrix once, but
//! the faer high-level factorisation allocates per call, and it cannot tell
//! dependent equations (a singular K gives non-finite results).

use super::pattern::KktPattern;
use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::{Mat, MatMut};

/// Dense LU of K.
pub struct DenseLuSolver {
    dense: Mat<f64>,
    lu: Option<PartialPivLu<f64>>,
}

impl std::fmt::Debug for DenseLuSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "DenseLuSolver {{ dim = {} }}", self.dense.nrows())
    }
}

impl DenseLuSolver {
    /// Allocates the dense matrix.
    pub fn new(pattern: &KktPattern) -> Self {
        let d = pattern.n + pattern.m;
        DenseLuSolver {
            dense: Mat::zeros(d, d),
            lu: None,
        }
    }

    /// Copies the lower triangle into the full dense matrix and factorises it.
    pub fn factorize(&mut self, pattern: &KktPattern) {
        self.dense.fill(0.0);
        let s = pattern.lower.as_ref();
        for col in 0..s.ncols() {
            for idx in s.col_ptr()[col]..s.col_ptr()[col + 1] {
                let (row, v) = (s.row_idx()[idx], pattern.lower_value(idx));
                self.dense[(row, col)] = v;
                self.dense[(col, row)] = v;
            }
        }
        self.lu = Some(self.dense.partial_piv_lu());
    }

    /// Solves with the last factorisation.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        let n = rhs.len();
        if let Some(lu) = &self.lu {
            lu.solve_in_place(MatMut::from_column_major_slice_mut(rhs, n, 1));
        }
    }
}
