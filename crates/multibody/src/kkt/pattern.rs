//! The fixed sparsity pattern of the KKT matrix, its slot map and the
//! body-first elimination order. Built once per model.
//!
//! Unknowns, in the original order: the 6 velocity coordinates of each moving
//! body (v_w, w_b), then one multiplier per constraint equation. Only the lower
//! triangle is stored, with an explicit (2,2) diagonal entry per equation.

use crate::model::Model;
use faer::sparse::{SparseColMat, Triplet};

/// Marks an absent slot (a ground side of an equation).
pub const NO_SLOT: usize = usize::MAX;

/// Where each contribution lands in the value array of the lower-triangle matrix.
#[derive(Debug, Clone)]
pub struct KktPattern {
    /// Number of velocity coordinates.
    pub n: usize,
    /// Number of equations.
    pub m: usize,
    /// The lower triangle, values refilled each step.
    pub lower: SparseColMat<usize, f64>,
    /// Per body: slots of m (x3), then J's lower triangle (00, 10, 20, 11, 21, 22).
    pub body_slots: Vec<[usize; 9]>,
    /// Per equation: 6 slots for body i, 6 for body j (NO_SLOT for the ground), then the diagonal.
    pub row_slots: Vec<[usize; 13]>,
    /// Per equation: the moving-body indices of sides i and j (NO_SLOT for the ground).
    pub row_bodies: Vec<[usize; 2]>,
    /// Body-first order, `forward[new] = old`.
    pub forward: Vec<usize>,
    /// Its inverse, `inverse[old] = new`.
    pub inverse: Vec<usize>,
}

/// Position of entry (row, col) in the value array of a sparse matrix whose
/// pattern holds it (row indices sorted within each column).
pub fn value_slot(matrix: &SparseColMat<usize, f64>, row: usize, col: usize) -> usize {
    let s = matrix.symbolic();
    let start = s.col_ptr()[col];
    start
        + s.row_idx()[start..s.col_ptr()[col + 1]]
            .binary_search(&row)
            .expect("entry is in the pattern")
}

/// The (row, col) offsets of J's lower triangle within a body's 6x6 block.
pub const INERTIA_LOWER: [(usize, usize); 6] = [(3, 3), (4, 3), (5, 3), (4, 4), (5, 4), (5, 5)];

impl KktPattern {
    /// Builds the pattern of `model`.
    pub fn new(model: &Model) -> Self {
        let nb = model.bodies().len();
        let n = 6 * nb;
        let m = model.equation_count();
        let mut triplets = Vec::with_capacity(9 * nb + 13 * m);
        for k in 0..nb {
            let o = 6 * k;
            for a in 0..3 {
                triplets.push(Triplet::new(o + a, o + a, 0.0));
            }
            for (r, c) in INERTIA_LOWER {
                triplets.push(Triplet::new(o + r, o + c, 0.0));
            }
        }
        for block in model.constraint_blocks() {
            for r in block.first_row..block.first_row + block.rows {
                for b in [block.body_i, block.body_j] {
                    if let Some(k) = b.moving() {
                        for c in 0..6 {
                            triplets.push(Triplet::new(n + r, 6 * k + c, 0.0));
                        }
                    }
                }
                triplets.push(Triplet::new(n + r, n + r, 0.0));
            }
        }
        let lower = SparseColMat::<usize, f64>::try_new_from_triplets(n + m, n + m, &triplets)
            .expect("the KKT pattern has valid indices by construction");
        let slot = |row: usize, col: usize| value_slot(&lower, row, col);
        let body_slots = (0..nb)
            .map(|k| {
                let o = 6 * k;
                let mut s = [0; 9];
                for a in 0..3 {
                    s[a] = slot(o + a, o + a);
                }
                for (t, (r, c)) in INERTIA_LOWER.iter().enumerate() {
                    s[3 + t] = slot(o + r, o + c);
                }
                s
            })
            .collect();
        let mut row_slots = vec![[NO_SLOT; 13]; m];
        let mut row_bodies = vec![[NO_SLOT; 2]; m];
        for block in model.constraint_blocks() {
            for r in block.first_row..block.first_row + block.rows {
                for (side, b) in [block.body_i, block.body_j].into_iter().enumerate() {
                    if let Some(k) = b.moving() {
                        row_bodies[r][side] = k;
                        for c in 0..6 {
                            row_slots[r][6 * side + c] = slot(n + r, 6 * k + c);
                        }
                    }
                }
                row_slots[r][12] = slot(n + r, n + r);
            }
        }
        let forward = body_first_order(model);
        let mut inverse = vec![0; n + m];
        for (new, &old) in forward.iter().enumerate() {
            inverse[old] = new;
        }
        KktPattern {
            n,
            m,
            lower,
            body_slots,
            row_slots,
            row_bodies,
            forward,
            inverse,
        }
    }

    /// Number of stored entries of the lower triangle.
    pub fn nnz(&self) -> usize {
        self.lower.val().len()
    }
}

/// Body-first elimination order: each body's 6 coordinates, then the equations
/// of every block whose bodies have all been placed. With this order every
/// constraint pivot is minus a Schur complement G M^-1 G^T block, so an
/// unpivoted LDL^T is exact when G has full row rank.
pub fn body_first_order(model: &Model) -> Vec<usize> {
    let nb = model.bodies().len();
    let n = 6 * nb;
    let blocks = model.constraint_blocks();
    // For each body, the blocks whose last-placed body it is.
    let mut closes: Vec<Vec<usize>> = vec![Vec::new(); nb];
    for (b, block) in blocks.iter().enumerate() {
        let last = [block.body_i, block.body_j]
            .iter()
            .filter_map(|x| x.moving())
            .max();
        if let Some(k) = last {
            closes[k].push(b);
        }
    }
    let mut order = Vec::with_capacity(n + model.equation_count());
    for (k, closing) in closes.iter().enumerate() {
        order.extend(6 * k..6 * k + 6);
        for &b in closing {
            let block = &blocks[b];
            order.extend((block.first_row..block.first_row + block.rows).map(|r| n + r));
        }
    }
    order
}
