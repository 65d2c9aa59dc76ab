//! Sparse LDL^T of the full KKT matrix in body-first order, with sign-aware
//! dynamic regularisation as a safety net (it fires only on dependent rows).
//! Symbolic analysis once; each step a numeric factorisation into a
//! preallocated value array, with scratch memory allocated once.

use super::pattern::{csc_from_entries, KktPattern};
use super::FactorError;
use crate::error::{MultibodyError, Result};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholesky, SymbolicCholeskyRaw,
    SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMat, SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Par, Side};

/// Equation pivots of magnitude at most this (rows are scaled to unit Schur
/// diagonal) are treated as dependent and replaced by `-DELTA`.
pub const EPSILON: f64 = 1e-10;
/// The value a dependent pivot is replaced with.
pub const DELTA: f64 = 1e-8;

/// The symbolic and numeric parts of the LDL^T factorisation.
///
/// faer's simplicial kernel works on the upper triangle in the elimination
/// order. The values are either given in that layout already (the KKT
/// system's, laid out so by [`LdltSolver::adopt_upper_layout`]: nothing is
/// copied), or gathered into a copy of that matrix once per factorisation
/// (the plain order's fallback, the implicit integrator's matrix), instead
/// of having faer permute and transpose the matrix on every call.
pub struct LdltSolver {
    symbolic: SymbolicCholesky<u32>,
    /// The structure of the upper triangle in the elimination order.
    upper: SymbolicSparseColMat<u32>,
    /// For each value as the caller stores them, its slot in `upper`;
    /// empty when the caller stores them in `upper`'s own order.
    gather: Vec<u32>,
    /// The values gathered into `upper`'s order (unused without `gather`).
    upper_values: Vec<f64>,
    l_values: Vec<f64>,
    signs: Vec<i8>,
    /// Whether a pivot of the wrong sign (a negative body pivot, a positive
    /// equation pivot) is regularised too, as for the KKT matrix of the
    /// masses, which is quasi-definite; matrices with an indefinite (1,1)
    /// block only regularise vanishing pivots.
    sign_aware: bool,
    /// For each original index, where its pivot D sits in `l_values`.
    pivot_slot: Vec<usize>,
    forward: Vec<usize>,
    permuted: Vec<f64>,
    buffer: MemBuffer,
    /// Scratch of the interleaved solves.
    permuted_many: Vec<f64>,
    /// L by rows (below the diagonal), for the forward pass of the
    /// interleaved solves: `row_ptr` into `row_cols`, and each entry's slot
    /// in `l_values`; `row_values` is gathered after a factorisation, when
    /// `row_values_current` is false.
    row_ptr: Vec<u32>,
    row_cols: Vec<u32>,
    row_slots: Vec<u32>,
    row_values: Vec<f64>,
    row_values_current: bool,
}

impl std::fmt::Debug for LdltSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "LdltSolver {{ nnz(L) = {} }}", self.l_values.len())
    }
}

impl LdltSolver {
    /// Symbolic analysis of the pattern in the elimination order `forward`
    /// (`forward[new] = old`; body coordinates before the equations that
    /// need them).
    pub fn new(pattern: &KktPattern, forward: &[usize]) -> Result<Self> {
        Self::from_lower(
            pattern.lower.as_ref(),
            Some(&pattern.lower_slot),
            pattern.n,
            forward,
            true,
        )
    }

    /// Symbolic analysis of any symmetric matrix of lower triangle `lower`,
    /// whose first `n` unknowns are body coordinates and the others
    /// equations, in the elimination order `forward`. The values are stored
    /// in the order of `lower`'s entries, or with `storage`, the
    /// `idx`-th entry's at `storage[idx]`. With `sign_aware`, pivots of the
    /// wrong sign for a quasi-definite matrix are regularised like
    /// vanishing ones.
    pub fn from_lower(
        lower: SymbolicSparseColMatRef<'_, usize>,
        storage: Option<&[u32]>,
        n: usize,
        forward: &[usize],
        sign_aware: bool,
    ) -> Result<Self> {
        let dim = lower.ncols();
        let mut inverse = vec![0; dim];
        for (new, &old) in forward.iter().enumerate() {
            inverse[old] = new;
        }
        let inv = &inverse;
        // Each stored entry (row, col) of the lower triangle goes, renumbered
        // body-first, to the upper triangle of the permuted matrix.
        let ls = lower;
        let nnz = ls.row_idx().len();
        let mut entries = Vec::with_capacity(nnz);
        for col in 0..dim {
            for idx in ls.col_ptr()[col]..ls.col_ptr()[col + 1] {
                let (a, b) = (inv[ls.row_idx()[idx]], inv[col]);
                entries.push((a.min(b), a.max(b)));
            }
        }
        let (upper, slot_of_entry) = csc_from_entries(dim, dim, &entries);
        let upper = narrow_indices(upper)?;
        // Fits: the upper triangle has as many entries as the pattern.
        let mut gather = vec![0u32; nnz];
        for (idx, &slot) in slot_of_entry.iter().enumerate() {
            gather[storage.map_or(idx, |s| s[idx] as usize)] = slot as u32;
        }
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
            ..Default::default()
        };
        let symbolic = factorize_symbolic_cholesky(
            upper.as_ref(),
            Side::Upper,
            SymmetricOrdering::Identity,
            params,
        )
        .map_err(|e| {
            MultibodyError::LinearSolver(format!("symbolic LDL^T analysis failed: {e:?}"))
        })?;
        let SymbolicCholeskyRaw::Simplicial(simplicial) = symbolic.raw() else {
            return Err(MultibodyError::LinearSolver(
                "expected a simplicial factorisation".into(),
            ));
        };
        let col_ptr: Vec<usize> = simplicial.col_ptr().iter().map(|&p| p as usize).collect();
        let pivot_slot: Vec<usize> = (0..dim).map(|old| col_ptr[inv[old]]).collect();
        let (row_ptr, row_cols, row_slots) =
            rows_of_factor(simplicial.col_ptr(), simplicial.row_idx());
        // Only the equations' pivots are regularised (sign -1). A body
        // coordinate's pivot is its mass or inertia plus positive updates,
        // in kg or kg m^2: an absolute threshold would replace the inertia
        // of a small body (a 2 mg, 1 mm link has 5e-14 kg m^2) by DELTA,
        // so its sign is 0 (never regularised).
        let signs = forward
            .iter()
            .map(|&old| if old < n { 0 } else { -1 })
            .collect();
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_ldlt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        Ok(LdltSolver {
            l_values: vec![0.0; symbolic.len_val()],
            symbolic,
            upper,
            gather,
            upper_values: vec![0.0; nnz],
            signs,
            sign_aware,
            pivot_slot,
            forward: forward.to_vec(),
            permuted: vec![0.0; dim],
            buffer: MemBuffer::new(req),
            permuted_many: Vec::new(),
            row_values: vec![0.0; row_slots.len()],
            row_ptr,
            row_cols,
            row_slots,
            row_values_current: false,
        })
    }

    /// For each value in the caller's storage order, its slot in the upper
    /// triangle this solver factorises; from now on the values are taken in
    /// that order as they are (the caller moves them there, as
    /// [`KktPattern::relayout`] does), and nothing is gathered.
    pub fn adopt_upper_layout(&mut self) -> Vec<u32> {
        self.upper_values = Vec::new();
        std::mem::take(&mut self.gather)
    }

    /// Numeric factorisation of the current values of the pattern. With
    /// `regularize`, equation pivots of magnitude at most [`EPSILON`] (or
    /// positive) are replaced by `-DELTA`: dependent rows get a multiplier
    /// of zero. Body pivots (masses and inertias) are never changed.
    pub fn factorize(
        &mut self,
        pattern: &KktPattern,
        regularize: bool,
    ) -> std::result::Result<(), FactorError> {
        self.factorize_values(&pattern.values, regularize)
    }

    /// Numeric factorisation of the matrix values `values` (in the storage
    /// order given to [`LdltSolver::from_lower`], or this solver's own after
    /// [`LdltSolver::adopt_upper_layout`]).
    pub fn factorize_values(
        &mut self,
        values: &[f64],
        regularize: bool,
    ) -> std::result::Result<(), FactorError> {
        self.row_values_current = false;
        let upper = if self.gather.is_empty() {
            SparseColMatRef::new(self.upper.as_ref(), values)
        } else {
            for (value, &slot) in values.iter().zip(&self.gather) {
                self.upper_values[slot as usize] = *value;
            }
            SparseColMatRef::new(self.upper.as_ref(), &self.upper_values)
        };
        let reg = LdltRegularization {
            dynamic_regularization_signs: self.sign_aware.then_some(&self.signs[..]),
            dynamic_regularization_delta: DELTA,
            dynamic_regularization_epsilon: if regularize { EPSILON } else { 0.0 },
        };
        self.symbolic
            .factorize_numeric_ldlt(
                &mut self.l_values,
                upper,
                Side::Upper,
                reg,
                Par::Seq,
                MemStack::new(&mut self.buffer),
                Default::default(),
            )
            .map(|_| ())
            .map_err(|e| describe(&self.forward, e))
    }

    /// Solves K x = rhs in place with the last factorisation.
    ///
    /// The two triangular passes of faer's simplicial solve, over the
    /// factor's own slices: the same operations in the same order (the
    /// forward pass by columns, the backward pass summing each column from
    /// its last entry, D^-1 applied as a multiplication by its reciprocal),
    /// so the same numbers, without faer's generic index checks (half the
    /// instructions of a step's solves).
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        let n = self.forward.len();
        assert_eq!(rhs.len(), n, "solve_in_place: one value per unknown");
        let x = &mut self.permuted[..n];
        for (xi, &old) in x.iter_mut().zip(&self.forward) {
            *xi = rhs[old];
        }
        let (col_ptr, row_idx) = match self.symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => (s.col_ptr(), s.row_idx()),
            SymbolicCholeskyRaw::Supernodal(_) => {
                unreachable!("the symbolic analysis is forced simplicial")
            }
        };
        let l = &self.l_values;
        // L y = b, column by column (the unit diagonal first in each column).
        for j in 0..n {
            let (start, end) = (col_ptr[j] as usize + 1, col_ptr[j + 1] as usize);
            let xj = x[j];
            for (&i, &lij) in row_idx[start..end].iter().zip(&l[start..end]) {
                x[i as usize] -= lij * xj;
            }
        }
        // D^-1 then L^T: x_j = y_j / d_j - sum_i l_ij x_i, the sum from the
        // column's last entry.
        for j in (0..n).rev() {
            let (start, end) = (col_ptr[j] as usize, col_ptr[j + 1] as usize);
            let mut acc = 0.0;
            for (&i, &lij) in row_idx[start + 1..end].iter().zip(&l[start + 1..end]).rev() {
                acc += lij * x[i as usize];
            }
            x[j] = x[j] * l[start].recip() - acc;
        }
        for (&xi, &old) in x.iter().zip(&self.forward) {
            rhs[old] = xi;
        }
    }

    /// The same solve through faer's own simplicial solve, which
    /// [`LdltSolver::solve_in_place`] must match to the last bit.
    #[cfg(test)]
    fn solve_in_place_faer(&mut self, rhs: &mut [f64]) {
        use faer::sparse::linalg::cholesky::LdltRef;
        use faer::{Conj, MatMut};
        let n = rhs.len();
        for (new, &old) in self.forward.iter().enumerate() {
            self.permuted[new] = rhs[old];
        }
        let ldlt = LdltRef::new(&self.symbolic, &self.l_values);
        ldlt.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(&mut self.permuted, n, 1),
            Par::Seq,
            MemStack::new(&mut self.buffer),
        );
        for (new, &old) in self.forward.iter().enumerate() {
            rhs[old] = self.permuted[new];
        }
    }

    /// Solves K X = B in place for the right-hand sides stored interleaved
    /// with stride `S`: `rhs[i * S + c]` is unknown `i` of column `c`; the
    /// first `W <= S` columns are solved, the others left as they are. One
    /// pass over the factor serves every column (each entry of L is read
    /// once and applied to `W` values that sit side by side), which is
    /// several times cheaper than `W` separate solves. The scratch is
    /// allocated when `W` exceeds every earlier call's only.
    ///
    /// # Panics
    /// If `W > S` or `rhs` does not hold `S` values per unknown.
    pub fn solve_interleaved<const S: usize, const W: usize>(&mut self, rhs: &mut [f64]) {
        const { assert!(W <= S, "solve_interleaved: W columns of a stride S < W") };
        let n = self.forward.len();
        assert_eq!(rhs.len(), n * S, "solve_interleaved: S values per unknown");
        if self.permuted_many.len() < n * W {
            self.permuted_many = vec![0.0; n * W];
        }
        let (col_ptr, row_idx) = match self.symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(s) => (s.col_ptr(), s.row_idx()),
            SymbolicCholeskyRaw::Supernodal(_) => {
                unreachable!("the symbolic analysis is forced simplicial")
            }
        };
        let (x, _) = self.permuted_many[..n * W].as_chunks_mut::<W>();
        let (b, _) = rhs.as_chunks_mut::<S>();
        for (new, &old) in self.forward.iter().enumerate() {
            x[new].copy_from_slice(&b[old][..W]);
        }
        if !self.row_values_current {
            for (v, &slot) in self.row_values.iter_mut().zip(&self.row_slots) {
                *v = self.l_values[slot as usize];
            }
            self.row_values_current = true;
        }
        // L y = b, row by row: each unknown is finished in registers, and
        // only read (not written) where it is used.
        for i in 0..n {
            let (start, end) = (self.row_ptr[i] as usize, self.row_ptr[i + 1] as usize);
            let mut acc = x[i];
            for (&j, &lij) in self.row_cols[start..end]
                .iter()
                .zip(&self.row_values[start..end])
            {
                let xj = x[j as usize];
                for c in 0..W {
                    acc[c] -= lij * xj[c];
                }
            }
            x[i] = acc;
        }
        let l = &self.l_values;
        // Each column of L holds its pivot D first, then the entries below
        // the (unit) diagonal.
        // L^T x = D^-1 y, the division by D folded into the backward pass.
        for j in (0..n).rev() {
            let (start, end) = (col_ptr[j] as usize, col_ptr[j + 1] as usize);
            let d_inv = l[start].recip();
            let mut acc = x[j].map(|v| v * d_inv);
            for (&i, &lij) in row_idx[start + 1..end].iter().zip(&l[start + 1..end]) {
                let xi = x[i as usize];
                for c in 0..W {
                    acc[c] -= lij * xi[c];
                }
            }
            x[j] = acc;
        }
        for (new, &old) in self.forward.iter().enumerate() {
            b[old][..W].copy_from_slice(&x[new]);
        }
    }

    /// Stored entries of the factor L (with D on its diagonal).
    pub fn factor_nnz(&self) -> usize {
        self.l_values.len()
    }

    /// The pivot D of an unknown (original index) in the last factorisation.
    pub fn pivot(&self, original_index: usize) -> f64 {
        self.l_values[self.pivot_slot[original_index]]
    }

    /// Over the equations `n..` marked active: whether any pivot was
    /// regularised, and the smallest pivot magnitude.
    pub fn row_pivot_summary(&self, n: usize, active: &[bool]) -> (bool, f64) {
        let mut smallest = f64::INFINITY;
        for (slot, &on) in self.pivot_slot[n..].iter().zip(active) {
            if on {
                smallest = smallest.min(self.l_values[*slot].abs());
            }
        }
        (smallest <= 2.0 * DELTA, smallest)
    }

    /// `true` when the pivot of an equation row was regularised (a dependent row).
    pub fn is_dependent(&self, original_index: usize) -> bool {
        self.pivot(original_index).abs() <= 2.0 * DELTA
    }
}

/// The strictly lower entries of a simplicial factor (columns `col_ptr`,
/// `row_idx`, the pivot first in each column) listed by rows: row pointers,
/// column indices, and each entry's slot in the factor's values.
fn rows_of_factor(col_ptr: &[u32], row_idx: &[u32]) -> (Vec<u32>, Vec<u32>, Vec<u32>) {
    let n = col_ptr.len() - 1;
    let mut count = vec![0u32; n + 1];
    for j in 0..n {
        for &i in &row_idx[col_ptr[j] as usize + 1..col_ptr[j + 1] as usize] {
            count[i as usize + 1] += 1;
        }
    }
    for i in 0..n {
        count[i + 1] += count[i];
    }
    let row_ptr = count.clone();
    let total = row_ptr[n] as usize;
    let (mut cols, mut slots) = (vec![0u32; total], vec![0u32; total]);
    let mut next = count;
    for j in 0..n {
        let below = col_ptr[j] as usize + 1..col_ptr[j + 1] as usize;
        for (p, &i) in below.clone().zip(&row_idx[below]) {
            let at = next[i as usize] as usize;
            cols[at] = j as u32;
            slots[at] = p as u32;
            next[i as usize] += 1;
        }
    }
    (row_ptr, cols, slots)
}

/// A faer error, with the permuted index of a failed pivot turned into the
/// original unknown (named by the caller through `Model::unknown_name`).
fn describe(forward: &[usize], e: faer::linalg::cholesky::ldlt::factor::LdltError) -> FactorError {
    match e {
        faer::linalg::cholesky::ldlt::factor::LdltError::ZeroPivot { index } => FactorError {
            unknown: forward.get(index).copied(),
            problem: "a zero pivot in the LDL^T factorisation",
        },
    }
}

/// The structure with 32-bit indices: a quarter less memory traffic in the
/// factorisation and the solves, which are bound by it on large models.
fn narrow_indices(m: SparseColMat<usize, f64>) -> Result<SymbolicSparseColMat<u32>> {
    let too_large = || {
        MultibodyError::LinearSolver(format!(
            "the KKT matrix ({} unknowns, {} entries) exceeds 32-bit indices",
            m.ncols(),
            m.val().len()
        ))
    };
    let s = m.symbolic();
    let narrow = |v: &[usize]| -> Result<Vec<u32>> {
        v.iter()
            .map(|&x| u32::try_from(x).map_err(|_| too_large()))
            .collect()
    };
    let col_ptr = narrow(s.col_ptr())?;
    let row_idx = narrow(s.row_idx())?;
    Ok(SymbolicSparseColMat::new_checked(
        m.nrows(),
        m.ncols(),
        col_ptr,
        None,
        row_idx,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::Triplet;

    /// A quasi-definite KKT matrix `[M G^T; G 0]` (5 unknowns with masses,
    /// 3 equations) factorised in an order that mixes bodies and equations,
    /// so that L has fill.
    fn factored_example() -> (SparseColMat<usize, f64>, LdltSolver) {
        let (n, m) = (5, 3);
        let masses = [2.0, 1.5, 3.0, 0.7, 1.1];
        let g = [
            [1.0, -0.5, 0.0, 0.3, 0.0],
            [0.0, 0.8, 1.2, 0.0, -0.4],
            [0.6, 0.0, 0.0, -1.0, 0.9],
        ];
        let mut entries = Vec::new();
        for (k, &mass) in masses.iter().enumerate() {
            entries.push(Triplet::new(k, k, mass));
        }
        for (r, row) in g.iter().enumerate() {
            for (c, &v) in row.iter().enumerate() {
                if v != 0.0 {
                    entries.push(Triplet::new(n + r, c, v));
                }
            }
        }
        let dim = n + m;
        let lower = SparseColMat::<usize, f64>::try_new_from_triplets(dim, dim, &entries).unwrap();
        // An elimination order that mixes bodies and equations: fill-in.
        let forward = [4, 0, 2, 1, 3, 5, 6, 7];
        let mut solver = LdltSolver::from_lower(lower.symbolic(), None, n, &forward, true).unwrap();
        solver.factorize_values(lower.val(), true).unwrap();
        (lower, solver)
    }

    /// Values moved into the upper triangle's own layout
    /// ([`LdltSolver::adopt_upper_layout`]) factorise to the same factor, bit
    /// for bit, as the same values gathered from the lower triangle's order;
    /// a wrong slot would move or swap entries of K.
    #[test]
    fn values_in_the_upper_layout_factorise_as_gathered_ones() {
        let (lower, gathered) = factored_example();
        let forward = gathered.forward.clone();
        let mut direct = LdltSolver::from_lower(lower.symbolic(), None, 5, &forward, true).unwrap();
        let layout = direct.adopt_upper_layout();
        let mut moved = vec![f64::NAN; lower.val().len()];
        for (v, &slot) in lower.val().iter().zip(&layout) {
            moved[slot as usize] = *v;
        }
        direct.factorize_values(&moved, true).unwrap();
        assert_eq!(direct.l_values.len(), gathered.l_values.len());
        for (a, b) in direct.l_values.iter().zip(&gathered.l_values) {
            assert_eq!(a.to_bits(), b.to_bits(), "{a} against {b}");
        }
    }

    /// The solve over the factor's slices gives faer's simplicial solve's
    /// numbers to the last bit (the step's results must not move).
    #[test]
    fn solve_matches_faer_bit_for_bit() {
        let (lower, mut solver) = factored_example();
        let dim = lower.ncols();
        for seed in 0..20u64 {
            let rhs: Vec<f64> = (0..dim as u64)
                .map(|k| ((k * 7919 + seed * 104_729) % 1013) as f64 / 97.0 - 5.0)
                .collect();
            let (mut ours, mut theirs) = (rhs.clone(), rhs);
            solver.solve_in_place(&mut ours);
            solver.solve_in_place_faer(&mut theirs);
            for (a, b) in ours.iter().zip(&theirs) {
                assert_eq!(a.to_bits(), b.to_bits(), "{a} against {b}");
            }
        }
    }

    /// A quasi-definite KKT matrix `[M G^T; G 0]` (5 unknowns with masses,
    /// 3 equations) with fill in L, solved for 4 interleaved right-hand
    /// sides (and for the first 4 of 6 stored side by side), against the
    /// one-column solve of each: the passes must give the same solution to
    /// rounding.
    #[test]
    fn interleaved_solve_matches_column_solves() {
        let (lower, mut solver) = factored_example();
        let dim = lower.ncols();
        const W: usize = 4;
        let rhs: Vec<f64> = (0..dim * W).map(|k| ((k * 37 % 11) as f64) - 5.0).collect();
        let mut interleaved = rhs.clone();
        solver.solve_interleaved::<W, W>(&mut interleaved);
        // A stride wider than the columns solved leaves the others as they are.
        const S: usize = 6;
        let strided: Vec<f64> = (0..dim * S).map(|k| ((k * 53 % 13) as f64) - 6.0).collect();
        let mut partial = strided.clone();
        solver.solve_interleaved::<S, W>(&mut partial);
        for i in 0..dim {
            assert_eq!(
                partial[i * S + W..(i + 1) * S],
                strided[i * S + W..(i + 1) * S]
            );
        }
        for c in 0..W {
            let mut column: Vec<f64> = (0..dim).map(|i| rhs[i * W + c]).collect();
            let mut from_strided: Vec<f64> = (0..dim).map(|i| strided[i * S + c]).collect();
            solver.solve_in_place(&mut from_strided);
            solver.solve_in_place(&mut column);
            let scale = column.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for (i, v) in column.iter().enumerate() {
                let got = interleaved[i * W + c];
                assert!(
                    (got - v).abs() <= 1e-14 * scale,
                    "unknown {i}, column {c}: {got} against {v}"
                );
                let (got, v) = (partial[i * S + c], from_strided[i]);
                assert!(
                    (got - v).abs() <= 1e-14 * v.abs().max(scale),
                    "stride {S}, unknown {i}, column {c}: {got} against {v}"
                );
            }
        }
    }
}
