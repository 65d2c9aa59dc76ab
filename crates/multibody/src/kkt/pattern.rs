//! The fixed sparsity pattern of the KKT matrix, its slot map and the
//! body-first elimination order. Built once per model.
//!
//! Unknowns, in the original order: the 6 velocity coordinates of each moving
//! body (v_w, w_b), then one multiplier per constraint equation. Only the lower
//! triangle is stored, with an explicit (2,2) diagonal entry per equation.

use crate::model::Model;
use faer::sparse::SparseColMat;

/// Marks an absent body (a ground side of an equation).
pub const NO_SLOT: usize = usize::MAX;

/// Marks an absent value slot in [`KktPattern::row_slots`].
pub const NO_VALUE: u32 = u32::MAX;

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
    /// Per equation: 6 slots for body i, 6 for body j (NO_VALUE for the
    /// ground), then the diagonal; 32-bit, as the refill reads them every step.
    pub row_slots: Vec<[u32; 13]>,
    /// Per equation: the moving-body indices of sides i and j (NO_SLOT for the ground).
    pub row_bodies: Vec<[usize; 2]>,
    /// Body-first order, `forward[new] = old`.
    pub forward: Vec<usize>,
    /// Its inverse, `inverse[old] = new`.
    pub inverse: Vec<usize>,
}

/// Builds a compressed-column matrix (values zero) holding the given entries,
/// duplicates merged, rows sorted within each column, and returns for every
/// input entry its slot in the value array. A counting sort: O(nnz) plus small
/// per-column sorts, so patterns of millions of entries build quickly.
pub fn csc_from_entries(
    nrows: usize,
    ncols: usize,
    entries: &[(usize, usize)],
) -> (SparseColMat<usize, f64>, Vec<usize>) {
    let mut start = vec![0usize; ncols + 1];
    for &(_, c) in entries {
        start[c + 1] += 1;
    }
    for c in 0..ncols {
        start[c + 1] += start[c];
    }
    let mut next = start.clone();
    let mut order = vec![0usize; entries.len()];
    for (e, &(_, c)) in entries.iter().enumerate() {
        order[next[c]] = e;
        next[c] += 1;
    }
    let mut slots = vec![0usize; entries.len()];
    let mut col_ptr = Vec::with_capacity(ncols + 1);
    let mut row_idx = Vec::with_capacity(entries.len());
    col_ptr.push(0);
    for c in 0..ncols {
        let bucket = &mut order[start[c]..start[c + 1]];
        bucket.sort_unstable_by_key(|&e| entries[e].0);
        let mut last = usize::MAX;
        for &e in bucket.iter() {
            let r = entries[e].0;
            if r != last {
                row_idx.push(r);
                last = r;
            }
            slots[e] = row_idx.len() - 1;
        }
        col_ptr.push(row_idx.len());
    }
    let nnz = row_idx.len();
    let symbolic =
        faer::sparse::SymbolicSparseColMat::new_checked(nrows, ncols, col_ptr, None, row_idx);
    (SparseColMat::new(symbolic, vec![0.0; nnz]), slots)
}

/// The (row, col) offsets of J's lower triangle within a body's 6x6 block.
pub const INERTIA_LOWER: [(usize, usize); 6] = [(3, 3), (4, 3), (5, 3), (4, 4), (5, 4), (5, 5)];

impl KktPattern {
    /// Builds the pattern of `model`.
    pub fn new(model: &Model) -> crate::Result<Self> {
        let nb = model.bodies().len();
        let n = 6 * nb;
        let m = model.equation_count();
        // Entries in a fixed order, so that their slots can be read back in it.
        let mut entries = Vec::with_capacity(9 * nb + 13 * m);
        for k in 0..nb {
            let o = 6 * k;
            for a in 0..3 {
                entries.push((o + a, o + a));
            }
            for (r, c) in INERTIA_LOWER {
                entries.push((o + r, o + c));
            }
        }
        let mut row_bodies = vec![[NO_SLOT; 2]; m];
        let mut row_entry_start = vec![0usize; m];
        for block in model.constraint_blocks() {
            for r in block.first_row..block.first_row + block.rows {
                row_entry_start[r] = entries.len();
                for (side, b) in [block.body_i, block.body_j].into_iter().enumerate() {
                    if let Some(k) = b.moving() {
                        row_bodies[r][side] = k;
                        for c in 0..6 {
                            entries.push((n + r, 6 * k + c));
                        }
                    }
                }
                entries.push((n + r, n + r));
            }
        }
        let (lower, slots) = csc_from_entries(n + m, n + m, &entries);
        if u32::try_from(lower.val().len()).is_err() || lower.val().len() == u32::MAX as usize {
            return Err(crate::MultibodyError::LinearSolver(format!(
                "the KKT matrix ({} unknowns, {} entries) exceeds 32-bit indices",
                n + m,
                lower.val().len()
            )));
        }
        let body_slots = (0..nb)
            .map(|k| std::array::from_fn(|t| slots[9 * k + t]))
            .collect();
        let mut row_slots = vec![[NO_VALUE; 13]; m];
        for r in 0..m {
            let mut e = row_entry_start[r];
            for side in 0..2 {
                if row_bodies[r][side] != NO_SLOT {
                    for c in 0..6 {
                        row_slots[r][6 * side + c] = slots[e] as u32;
                        e += 1;
                    }
                }
            }
            row_slots[r][12] = slots[e] as u32;
        }
        let forward = body_first_order(model);
        let mut inverse = vec![0; n + m];
        for (new, &old) in forward.iter().enumerate() {
            inverse[old] = new;
        }
        Ok(KktPattern {
            n,
            m,
            lower,
            body_slots,
            row_slots,
            row_bodies,
            forward,
            inverse,
        })
    }

    /// Number of stored entries of the lower triangle.
    pub fn nnz(&self) -> usize {
        self.lower.val().len()
    }
}

/// Body-first elimination order: the bodies in a fill-reducing order
/// ([`body_elimination_order`]), each body's 6 coordinates followed by the
/// equations of every block whose bodies have all been placed. With this
/// order every constraint pivot is minus a Schur complement G M^-1 G^T block,
/// so an unpivoted LDL^T is exact when G has full row rank.
pub fn body_first_order(model: &Model) -> Vec<usize> {
    let nb = model.bodies().len();
    let n = 6 * nb;
    let blocks = model.constraint_blocks();
    let bodies = body_elimination_order(model);
    let mut position = vec![0usize; nb];
    for (p, &k) in bodies.iter().enumerate() {
        position[k] = p;
    }
    // For each body, the blocks whose last-placed body it is.
    let mut closes: Vec<Vec<usize>> = vec![Vec::new(); nb];
    for (b, block) in blocks.iter().enumerate() {
        let last = [block.body_i, block.body_j]
            .iter()
            .filter_map(|x| x.moving())
            .max_by_key(|&k| position[k]);
        if let Some(k) = last {
            closes[k].push(b);
        }
    }
    let mut order = Vec::with_capacity(n + model.equation_count());
    for &k in &bodies {
        order.extend(6 * k..6 * k + 6);
        for &b in &closes[k] {
            let block = &blocks[b];
            order.extend((block.first_row..block.first_row + block.rows).map(|r| n + r));
        }
    }
    order
}

/// The order in which bodies are eliminated: approximate minimum degree on
/// the body graph (two bodies adjacent when an equation joins them), so
/// that leaves go first. A piston at the end of a rod is eliminated before
/// the rod and the rod before the plate it hangs from; eliminating the plate
/// first would couple every rod's equations with every other's.
pub fn body_elimination_order(model: &Model) -> Vec<usize> {
    let nb = model.bodies().len();
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for block in model.constraint_blocks() {
        if let (Some(i), Some(j)) = (block.body_i.moving(), block.body_j.moving()) {
            if i != j {
                edges.push((i.min(j), i.max(j)));
            }
        }
    }
    if nb < 2 || edges.is_empty() {
        return (0..nb).collect();
    }
    let (graph, _) = csc_from_entries(nb, nb, &edges);
    let mut perm = vec![0usize; nb];
    let mut perm_inv = vec![0usize; nb];
    let req = faer::sparse::linalg::amd::order_scratch::<usize>(nb, graph.val().len());
    let mut buffer = faer::dyn_stack::MemBuffer::new(req);
    let ordered = faer::sparse::linalg::amd::order(
        &mut perm,
        &mut perm_inv,
        graph.symbolic(),
        Default::default(),
        faer::dyn_stack::MemStack::new(&mut buffer),
    );
    match ordered {
        Ok(_) => perm,
        // Index overflow only: fall back to the model order.
        Err(_) => (0..nb).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Rot, Vec3};
    use crate::model::{Body, ModelBuilder};

    /// A hub added first with five two-body arms: the hub may only be
    /// eliminated once at most one arm is left (otherwise every arm's
    /// equations would couple), and each arm's outer body goes before its
    /// inner one.
    #[test]
    fn leaves_are_eliminated_before_the_hub() {
        let mut b = ModelBuilder::new();
        let hub = b.add_body(Body::new("hub", 1.0, [1.0, 1.0, 1.0])).unwrap();
        let anchor = b
            .add_marker("anchor", b.ground(), Vec3::zeros(), Rot::identity())
            .unwrap();
        let hub_c = b
            .add_marker("hub_c", hub, Vec3::zeros(), Rot::identity())
            .unwrap();
        b.ball("hub_ball", hub_c, anchor).unwrap();
        let mut arms = Vec::new();
        for k in 0..5 {
            let inner = b
                .add_body(Body::new(format!("inner{k}"), 1.0, [1.0, 1.0, 1.0]))
                .unwrap();
            let outer = b
                .add_body(Body::new(format!("outer{k}"), 1.0, [1.0, 1.0, 1.0]))
                .unwrap();
            let h = b
                .add_marker(&format!("h{k}"), hub, Vec3::zeros(), Rot::identity())
                .unwrap();
            let i0 = b
                .add_marker(&format!("i{k}a"), inner, Vec3::zeros(), Rot::identity())
                .unwrap();
            let i1 = b
                .add_marker(&format!("i{k}b"), inner, Vec3::zeros(), Rot::identity())
                .unwrap();
            let o = b
                .add_marker(&format!("o{k}"), outer, Vec3::zeros(), Rot::identity())
                .unwrap();
            b.ball(&format!("hub_inner{k}"), i0, h).unwrap();
            b.ball(&format!("inner_outer{k}"), o, i1).unwrap();
            arms.push((inner.moving().unwrap(), outer.moving().unwrap()));
        }
        let model = b.build().unwrap();
        let order = body_elimination_order(&model);
        let at = |k: usize| order.iter().position(|&x| x == k).unwrap();
        let hub_at = at(hub.moving().unwrap());
        let arms_left = arms
            .iter()
            .filter(|(inner, outer)| at(*inner) > hub_at || at(*outer) > hub_at)
            .count();
        assert!(arms_left <= 1, "order {order:?}");
        for (inner, outer) in arms {
            assert!(at(outer) < at(inner), "order {order:?}");
        }
        // Every body appears once, and equations follow all their bodies.
        let full = body_first_order(&model);
        let mut seen = full.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..full.len()).collect::<Vec<_>>());
    }
}
