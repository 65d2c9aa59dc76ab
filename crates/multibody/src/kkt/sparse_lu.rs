//! Sparse LU with partial pivoting of the full (both triangles) KKT matrix,
//! COLAMD column order, symbolic analysis once. A measured alternative: it
//! cannot tell dependent equations (a singular K gives non-finite results).

use super::pattern::{csc_from_entries, KktPattern};
use super::FactorError;
use crate::error::{MultibodyError, Result};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuRef, NumericLu, SymbolicLu};
use faer::sparse::SparseColMat;
use faer::{Conj, MatMut, Par};

/// Sparse LU of K.
pub struct SparseLuSolver {
    full: SparseColMat<usize, f64>,
    /// For each lower-triangle slot, its one or two slots in `full`.
    map: Vec<(usize, usize)>,
    symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    buffer: MemBuffer,
}

impl std::fmt::Debug for SparseLuSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "SparseLuSolver {{ nnz(K) = {} }}", self.full.val().len())
    }
}

impl SparseLuSolver {
    /// Builds the full pattern and the symbolic analysis.
    pub fn new(pattern: &KktPattern) -> Result<Self> {
        let d = pattern.n + pattern.m;
        let ls = pattern.lower.as_ref();
        // Each lower entry, then its mirror (the diagonal mirrors onto itself).
        let mut entries = Vec::with_capacity(2 * pattern.nnz());
        for col in 0..d {
            for idx in ls.col_ptr()[col]..ls.col_ptr()[col + 1] {
                let row = ls.row_idx()[idx];
                entries.push((row, col));
                entries.push((col, row));
            }
        }
        let (full, slots) = csc_from_entries(d, d, &entries);
        let map = slots.chunks(2).map(|p| (p[0], p[1])).collect();
        let symbolic = factorize_symbolic_lu(full.symbolic(), Default::default())
            .map_err(|e| MultibodyError::LinearSolver(format!("symbolic LU: {e:?}")))?;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        Ok(SparseLuSolver {
            full,
            map,
            symbolic,
            numeric: NumericLu::new(),
            buffer: MemBuffer::new(req),
        })
    }

    /// Copies the values into the full matrix and factorises it.
    pub fn factorize(&mut self, pattern: &KktPattern) -> std::result::Result<(), FactorError> {
        let fv = self.full.val_mut();
        for (l, &(a, b)) in self.map.iter().enumerate() {
            fv[a] = pattern.lower_value(l);
            fv[b] = pattern.lower_value(l);
        }
        self.symbolic
            .factorize_numeric_lu(
                &mut self.numeric,
                self.full.as_ref(),
                Par::Seq,
                MemStack::new(&mut self.buffer),
                Default::default(),
            )
            .map_err(|_| FactorError {
                unknown: None,
                problem: "a singular matrix in the sparse LU factorisation",
            })?;
        Ok(())
    }

    /// Solves with the last factorisation.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        let n = rhs.len();
        let lu = LuRef::new_unchecked(&self.symbolic, &self.numeric);
        lu.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            MemStack::new(&mut self.buffer),
        );
    }
}
