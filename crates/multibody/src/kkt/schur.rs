//! The Schur complement strategy: eliminate the velocity coordinates with the
//! block-diagonal M^-1 and factorise S = G M^-1 G^T - D22 (m x m, symmetric
//! positive definite when G has full row rank) by sparse Cholesky, AMD order,
//! symbolic analysis once. D22 is the KKT's (2,2) diagonal (-1 on dropped rows).
//!
//! Dependent rows give a vanishing pivot; it is replaced by a huge one
//! (DELTA), which sets that multiplier to zero, and marks the row dependent.

use super::pattern::{csc_from_entries, KktPattern, INERTIA_LOWER};
use super::FactorError;
use crate::error::{MultibodyError, Result};
use crate::math::{Mat3, Vec3};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky,
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::SparseColMat;
use faer::{Conj, MatMut, Par, Side};

/// Pivots (rows scaled to a unit Schur diagonal) at most this are dependent.
const EPSILON: f64 = 1e-10;
/// The pivot a dependent row gets: its multiplier becomes ~0.
const DELTA: f64 = 1e8;

/// Sparse Cholesky of the Schur complement.
pub struct SchurSolver {
    s: SparseColMat<usize, f64>,
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    /// Per body, the rows touching it with their side: `body_rows[body_start[k]..body_start[k+1]]`.
    body_rows: Vec<(usize, usize)>,
    body_start: Vec<usize>,
    /// Per body, the S slots of its row pairs (a <= b in its row list), in order.
    pair_slots: Vec<usize>,
    pair_start: Vec<usize>,
    diag_slots: Vec<usize>,
    pivot_slot: Vec<usize>,
    inv_mass: Vec<f64>,
    inv_inertia: Vec<Mat3>,
    u: Vec<[f64; 6]>,
    x0: Vec<f64>,
    t: Vec<f64>,
    buffer: MemBuffer,
}

impl std::fmt::Debug for SchurSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "SchurSolver {{ nnz(S) = {}, nnz(L) = {} }}",
            self.s.val().len(),
            self.l_values.len()
        )
    }
}

impl SchurSolver {
    /// Builds the pattern of S and its symbolic factorisation.
    pub fn new(pattern: &KktPattern) -> Result<Self> {
        let (n, m) = (pattern.n, pattern.m);
        let nb = n / 6;
        let mut count = vec![0usize; nb + 1];
        for r in 0..m {
            for &(k, _) in pattern.row_bodies(r) {
                count[k as usize + 1] += 1;
            }
        }
        for k in 0..nb {
            count[k + 1] += count[k];
        }
        let body_start = count.clone();
        let mut fill = count;
        let mut body_rows = vec![(0, 0); body_start[nb]];
        for r in 0..m {
            for (side, &(k, _)) in pattern.row_bodies(r).iter().enumerate() {
                let k = k as usize;
                body_rows[fill[k]] = (r, side);
                fill[k] += 1;
            }
        }
        // Diagonal entries first, then every pair of rows sharing a body.
        let mut entries: Vec<(usize, usize)> = (0..m).map(|r| (r, r)).collect();
        let mut pair_start = vec![0];
        for k in 0..nb {
            let rows = &body_rows[body_start[k]..body_start[k + 1]];
            for a in 0..rows.len() {
                for b in a..rows.len() {
                    entries.push((rows[a].0.max(rows[b].0), rows[a].0.min(rows[b].0)));
                }
            }
            pair_start.push(entries.len() - m);
        }
        let (s, slots) = csc_from_entries(m, m, &entries);
        let diag_slots = slots[..m].to_vec();
        let pair_slots = slots[m..].to_vec();
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
            ..Default::default()
        };
        let symbolic =
            factorize_symbolic_cholesky(s.symbolic(), Side::Lower, SymmetricOrdering::Amd, params)
                .map_err(|e| {
                    MultibodyError::LinearSolver(format!("symbolic Cholesky of S: {e:?}"))
                })?;
        let col_ptr = match symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(sy) => sy.col_ptr().to_vec(),
            SymbolicCholeskyRaw::Supernodal(_) => {
                return Err(MultibodyError::LinearSolver(
                    "expected a simplicial factorisation".into(),
                ))
            }
        };
        let pivot_slot = match symbolic.perm() {
            Some(p) => {
                let (_, inv) = p.arrays();
                (0..m).map(|r| col_ptr[inv[r]]).collect()
            }
            None => (0..m).map(|r| col_ptr[r]).collect(),
        };
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let max_rows = (0..nb)
            .map(|k| body_start[k + 1] - body_start[k])
            .max()
            .unwrap_or(0);
        Ok(SchurSolver {
            l_values: vec![0.0; symbolic.len_val()],
            symbolic,
            s,
            body_rows,
            body_start,
            pair_slots,
            pair_start,
            diag_slots,
            pivot_slot,
            inv_mass: vec![0.0; nb],
            inv_inertia: vec![Mat3::zeros(); nb],
            u: vec![[0.0; 6]; max_rows],
            x0: vec![0.0; n],
            t: vec![0.0; m],
            buffer: MemBuffer::new(req),
        })
    }

    fn g(pattern: &KktPattern, r: usize, side: usize) -> [f64; 6] {
        let vals = &pattern.values;
        let s = pattern.row_slots(r);
        std::array::from_fn(|c| vals[s[6 * side + c] as usize])
    }

    fn apply_minv(&self, k: usize, v: &[f64; 6]) -> [f64; 6] {
        let w = self.inv_inertia[k] * Vec3::new(v[3], v[4], v[5]);
        let im = self.inv_mass[k];
        [im * v[0], im * v[1], im * v[2], w.x, w.y, w.z]
    }

    /// Assembles S from the KKT values and factorises it.
    pub fn factorize(&mut self, pattern: &KktPattern) -> std::result::Result<(), FactorError> {
        let vals = &pattern.values;
        let nb = self.inv_mass.len();
        for k in 0..nb {
            let s = &pattern.body_slots[k];
            self.inv_mass[k] = 1.0 / vals[s[0]];
            let mut j = Mat3::zeros();
            for (t, (r, c)) in INERTIA_LOWER.iter().enumerate() {
                j[(r - 3, c - 3)] = vals[s[3 + t]];
                j[(c - 3, r - 3)] = vals[s[3 + t]];
            }
            self.inv_inertia[k] = j.try_inverse().unwrap_or_else(Mat3::zeros);
        }
        let sv = self.s.val_mut();
        sv.fill(0.0);
        for k in 0..nb {
            let rows = &self.body_rows[self.body_start[k]..self.body_start[k + 1]];
            for (a, &(r, side)) in rows.iter().enumerate() {
                let g = Self::g(pattern, r, side);
                let w = self.inv_inertia[k] * Vec3::new(g[3], g[4], g[5]);
                let im = self.inv_mass[k];
                self.u[a] = [im * g[0], im * g[1], im * g[2], w.x, w.y, w.z];
            }
            let mut p = self.pair_start[k];
            for a in 0..rows.len() {
                for &(rb, side) in &rows[a..] {
                    let gb = Self::g(pattern, rb, side);
                    let ua = &self.u[a];
                    sv[self.pair_slots[p]] += (0..6).map(|c| ua[c] * gb[c]).sum::<f64>();
                    p += 1;
                }
            }
        }
        for r in 0..pattern.m {
            let slots = pattern.row_slots(r);
            sv[self.diag_slots[r]] -= vals[slots[slots.len() - 1] as usize];
        }
        let reg = LltRegularization {
            dynamic_regularization_delta: DELTA,
            dynamic_regularization_epsilon: EPSILON,
        };
        self.symbolic
            .factorize_numeric_llt(
                &mut self.l_values,
                self.s.as_ref(),
                Side::Lower,
                reg,
                Par::Seq,
                MemStack::new(&mut self.buffer),
                Default::default(),
            )
            .map_err(|e| match e {
                faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index } => {
                    FactorError {
                        unknown: self.symbolic.perm().map_or(Some(pattern.n + index), |p| {
                            p.arrays().0.get(index).map(|&r| pattern.n + r)
                        }),
                        problem: "a non-positive pivot in the Cholesky factorisation of G M^-1 G^T",
                    }
                }
            })?;
        Ok(())
    }

    /// Solves the KKT system in place: `rhs = [a; b]` becomes `[x; y]`.
    pub fn solve_in_place(&mut self, pattern: &KktPattern, rhs: &mut [f64]) {
        let (n, m) = (pattern.n, pattern.m);
        let nb = n / 6;
        for k in 0..nb {
            let a: [f64; 6] = std::array::from_fn(|c| rhs[6 * k + c]);
            let x = self.apply_minv(k, &a);
            self.x0[6 * k..6 * k + 6].copy_from_slice(&x);
        }
        for r in 0..m {
            let mut acc = -rhs[n + r];
            for (side, &(k, _)) in pattern.row_bodies(r).iter().enumerate() {
                let k = k as usize;
                let g = Self::g(pattern, r, side);
                acc += (0..6).map(|c| g[c] * self.x0[6 * k + c]).sum::<f64>();
            }
            self.t[r] = acc;
        }
        let llt = LltRef::new(&self.symbolic, &self.l_values);
        llt.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(&mut self.t, m, 1),
            Par::Seq,
            MemStack::new(&mut self.buffer),
        );
        // x = M^-1 (a - G^T y)
        for k in 0..nb {
            let mut f = [0.0; 6];
            for &(r, side) in &self.body_rows[self.body_start[k]..self.body_start[k + 1]] {
                let g = Self::g(pattern, r, side);
                for c in 0..6 {
                    f[c] += g[c] * self.t[r];
                }
            }
            let d = self.apply_minv(k, &f);
            for c in 0..6 {
                rhs[6 * k + c] = self.x0[6 * k + c] - d[c];
            }
        }
        rhs[n..n + m].copy_from_slice(&self.t);
    }

    /// Stored entries of the Cholesky factor of S.
    pub fn factor_nnz(&self) -> usize {
        self.l_values.len()
    }

    /// `true` when the pivot of an equation row was regularised (a dependent row).
    pub fn is_dependent(&self, pattern: &KktPattern, original_index: usize) -> bool {
        original_index >= pattern.n
            && self.l_values[self.pivot_slot[original_index - pattern.n]].powi(2) >= 0.1 * DELTA
    }
}
