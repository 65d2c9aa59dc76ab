//! The fixed sparsity pattern of the KKT matrix, its slot map and the
//! elimination orders. Built once per model.
//!
//! Unknowns, in the original order: the 6 velocity coordinates of each moving
//! body (v_w, w_b), then one multiplier per constraint equation. Only the lower
//! triangle is stored, with an explicit (2,2) diagonal entry per equation.
//! An equation may involve any number of bodies (a coupler of three joints).

use crate::model::Model;
use faer::sparse::{SparseColMat, SymbolicSparseColMat};

/// A body with at least this many neighbours in the body graph is a hub:
/// the equations joining it to a neighbour are eliminated with that
/// neighbour, before the hub, so that a hub with N arms costs O(N) and not
/// O(N^3) (see [`body_first_order`]).
pub const HUB_DEGREE: usize = 6;

/// Where each contribution lands in the value array of the KKT matrix.
///
/// The values are kept apart from the structure of the lower triangle, in
/// the order of the matrix the factorisation reads (for LDL^T, faer's upper
/// triangle in the elimination order, see [`KktPattern::relayout`]), so that
/// the refill writes each value where it is factorised and no copy is made
/// per factorisation.
#[derive(Debug, Clone)]
pub struct KktPattern {
    /// Number of velocity coordinates.
    pub n: usize,
    /// Number of equations.
    pub m: usize,
    /// The structure of the lower triangle (rows sorted in each column).
    pub lower: SymbolicSparseColMat<usize>,
    /// The matrix values, refilled each step, in the storage order.
    pub values: Vec<f64>,
    /// For each stored entry of `lower` (in its column order), its slot in
    /// `values`.
    pub lower_slot: Vec<u32>,
    /// Per body: slots of m (x3), then J's lower triangle (00, 10, 20, 11, 21, 22).
    pub body_slots: Vec<[usize; 9]>,
    /// Each equation's moving bodies and value slots.
    pub rows: RowMap,
    /// The default elimination order (hubs last), `forward[new] = old`.
    pub forward: Vec<usize>,
    /// The equations that this order eliminates before one of their bodies
    /// (those joining a hub to a neighbour).
    pub early: Vec<bool>,
    /// The plain body-first order (every equation after all its bodies),
    /// the fallback when an early pivot is small; empty when there are no
    /// early equations.
    pub plain: Vec<usize>,
}

/// Per equation: its moving bodies and where its values go.
#[derive(Debug, Clone)]
pub struct RowMap {
    /// Per equation, where its moving bodies are in `bodies` (m + 1 entries).
    body_start: Vec<u32>,
    /// The moving bodies of each equation, and their positions among the
    /// block's bodies (where the Jacobian blocks are).
    bodies: Vec<(u32, u32)>,
    /// Per equation, where its value slots are in `slots` (m + 1 entries).
    slot_start: Vec<u32>,
    /// 6 slots per moving body of the equation, then the diagonal; 32-bit,
    /// as the refill reads them every step.
    slots: Vec<u32>,
}

impl RowMap {
    /// The moving bodies of equation `r` and their positions among its block's bodies.
    #[inline(always)]
    pub fn bodies(&self, r: usize) -> &[(u32, u32)] {
        &self.bodies[self.body_start[r] as usize..self.body_start[r + 1] as usize]
    }

    /// The value slots of equation `r`: 6 per moving body, then the diagonal.
    #[inline(always)]
    pub fn slots(&self, r: usize) -> &[u32] {
        &self.slots[self.slot_start[r] as usize..self.slot_start[r + 1] as usize]
    }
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

fn too_large(what: &str, n: usize) -> crate::error::MultibodyError {
    crate::error::MultibodyError::LinearSolver(format!(
        "the KKT matrix's {what} ({n}) exceeds 32-bit indices"
    ))
}

impl KktPattern {
    /// Builds the pattern of `model`.
    pub fn new(model: &Model) -> crate::error::Result<Self> {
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
        let mut row_body_start = Vec::with_capacity(m + 1);
        let mut row_bodies = Vec::new();
        let mut row_entry_start = Vec::with_capacity(m);
        for block in model.constraint_blocks() {
            let bodies = model.block_bodies(block);
            for r in block.first_row..block.first_row + block.rows {
                row_body_start.push(row_bodies.len() as u32);
                row_entry_start.push(entries.len());
                for (local, b) in bodies.iter().enumerate() {
                    if let Some(k) = b.moving() {
                        row_bodies.push((k as u32, local as u32));
                        for c in 0..6 {
                            entries.push((n + r, 6 * k + c));
                        }
                    }
                }
                entries.push((n + r, n + r));
            }
        }
        row_body_start.push(row_bodies.len() as u32);
        let (lower, slots) = csc_from_entries(n + m, n + m, &entries);
        let (lower, values) = lower.into_parts();
        if u32::try_from(values.len()).is_err() || values.len() == u32::MAX as usize {
            return Err(too_large("entries", values.len()));
        }
        if u32::try_from(n + m).is_err() {
            return Err(too_large("unknowns", n + m));
        }
        let body_slots = (0..nb)
            .map(|k| std::array::from_fn(|t| slots[9 * k + t]))
            .collect();
        let mut row_slot_start = Vec::with_capacity(m + 1);
        let mut row_slots = Vec::with_capacity(entries.len() - 9 * nb);
        for r in 0..m {
            row_slot_start.push(row_slots.len() as u32);
            let count = 6 * (row_body_start[r + 1] - row_body_start[r]) as usize + 1;
            let e = row_entry_start[r];
            row_slots.extend((e..e + count).map(|x| slots[x] as u32));
        }
        row_slot_start.push(row_slots.len() as u32);
        let (forward, early) = body_first_order(model, true);
        let plain = if early.iter().any(|&e| e) {
            body_first_order(model, false).0
        } else {
            Vec::new()
        };
        Ok(KktPattern {
            n,
            m,
            lower_slot: (0..values.len() as u32).collect(),
            lower,
            values,
            body_slots,
            rows: RowMap {
                body_start: row_body_start,
                bodies: row_bodies,
                slot_start: row_slot_start,
                slots: row_slots,
            },
            forward,
            early,
            plain,
        })
    }

    /// Number of stored entries of the lower triangle.
    pub fn nnz(&self) -> usize {
        self.values.len()
    }

    /// The value of the `idx`-th stored entry of `lower` (column order).
    #[inline]
    pub fn lower_value(&self, idx: usize) -> f64 {
        self.values[self.lower_slot[idx] as usize]
    }

    /// Moves every value to a new slot, `to[s]` for the value now at slot
    /// `s` (a permutation), and every slot map with it: what makes the
    /// storage order that of the matrix a factorisation reads.
    ///
    /// # Panics
    /// If `to` is not a permutation of the slots.
    pub fn relayout(&mut self, to: &[u32]) {
        assert_eq!(to.len(), self.values.len(), "relayout: one slot per value");
        let mut values = vec![0.0; self.values.len()];
        let mut taken = vec![false; self.values.len()];
        for (&v, &t) in self.values.iter().zip(to) {
            assert!(!taken[t as usize], "relayout: slot {t} taken twice");
            taken[t as usize] = true;
            values[t as usize] = v;
        }
        self.values = values;
        for s in self.lower_slot.iter_mut().chain(self.rows.slots.iter_mut()) {
            *s = to[*s as usize];
        }
        for b in &mut self.body_slots {
            for s in b.iter_mut() {
                *s = to[*s] as usize;
            }
        }
    }

    /// The moving bodies of equation `r` and their positions among its block's bodies.
    #[inline(always)]
    pub fn row_bodies(&self, r: usize) -> &[(u32, u32)] {
        self.rows.bodies(r)
    }

    /// The value slots of equation `r`: 6 per moving body, then the diagonal.
    #[inline(always)]
    pub fn row_slots(&self, r: usize) -> &[u32] {
        self.rows.slots(r)
    }
}

/// Body-first elimination order: the bodies in a fill-reducing order
/// ([`body_elimination_order`]), each body's 6 coordinates followed by the
/// equations of every block whose bodies have all been placed. With this
/// order every constraint pivot is minus a Schur complement G M^-1 G^T
/// block, so an unpivoted LDL^T is exact when G has full row rank.
///
/// With `hubs`, a block joining a hub (a body with at least [`HUB_DEGREE`]
/// neighbours) to other bodies may be placed after the last of those other
/// bodies, before the hub: eliminating the hub's coordinates before its
/// equations would couple every equation of every arm with every other
/// (a dense block, cubic cost). Such an early equation's pivot is a Schur
/// complement of the mechanism with the hub held still, so it is placed
/// early only if the bodies eliminated so far keep at least as many degrees
/// of freedom as it has equations (a count over the elimination tree: 6 per
/// body minus the equations placed, passed on to the next body joined); a
/// shaft already held by its bearing and driver keeps its plate bearing for
/// the hub. The factorisation still checks every early pivot and falls
/// back to the plain order if one is small (or if any equation eliminated
/// before a hub has a regularised pivot). Returns the order
/// (`forward[new] = old`) and which equations are early.
pub fn body_first_order(model: &Model, hubs: bool) -> (Vec<usize>, Vec<bool>) {
    let nb = model.bodies().len();
    let n = 6 * nb;
    let blocks = model.constraint_blocks();
    let (bodies, degree) = body_elimination_order(model);
    let mut position = vec![0usize; nb];
    for (p, &k) in bodies.iter().enumerate() {
        position[k] = p;
    }
    let is_hub = |k: usize| hubs && degree[k] >= HUB_DEGREE;
    // Each block's moving bodies in elimination order.
    let moving: Vec<Vec<usize>> = blocks
        .iter()
        .map(|block| {
            let mut v: Vec<usize> = model
                .block_bodies(block)
                .iter()
                .filter_map(|x| x.moving())
                .collect();
            v.sort_by_key(|&k| position[k]);
            v.dedup();
            v
        })
        .collect();
    // Blocks closing at each body, and candidates to close early at it.
    let mut closes: Vec<Vec<usize>> = vec![Vec::new(); nb];
    let mut candidates: Vec<Vec<usize>> = vec![Vec::new(); nb];
    for (b, v) in moving.iter().enumerate() {
        match v.as_slice() {
            [] => {}
            [.., before, last] if is_hub(*last) && !is_hub(*before) => candidates[*before].push(b),
            [.., last] => closes[*last].push(b),
        }
    }
    let mut early = vec![false; model.equation_count()];
    let mut free = vec![0i64; nb];
    let mut absorbed = vec![false; nb];
    let mut order = Vec::with_capacity(n + model.equation_count());
    for &k in &bodies {
        order.extend(6 * k..6 * k + 6);
        free[k] = 6;
        let place =
            |b: usize, free: &mut Vec<i64>, absorbed: &mut Vec<bool>, order: &mut Vec<usize>| {
                for &c in &moving[b] {
                    if c != k && position[c] < position[k] && !absorbed[c] {
                        absorbed[c] = true;
                        free[k] += free[c];
                    }
                }
                let block = &blocks[b];
                free[k] -= block.rows as i64;
                order.extend((block.first_row..block.first_row + block.rows).map(|r| n + r));
            };
        for &b in &closes[k] {
            place(b, &mut free, &mut absorbed, &mut order);
        }
        for &b in &candidates[k] {
            let others: i64 = moving[b]
                .iter()
                .filter(|&&c| c != k && position[c] < position[k] && !absorbed[c])
                .map(|&c| free[c])
                .sum();
            let block = &blocks[b];
            if free[k] + others >= block.rows as i64 {
                early[block.first_row..block.first_row + block.rows].fill(true);
                place(b, &mut free, &mut absorbed, &mut order);
            } else {
                let hub = *moving[b].last().expect("a candidate has a hub");
                closes[hub].push(b);
            }
        }
    }
    (order, early)
}

/// The order in which bodies are eliminated, and each body's degree in the
/// body graph (two bodies adjacent when an equation joins them).
///
/// Approximate minimum degree on the body graph, so that leaves go first: a
/// piston at the end of a rod is eliminated before the rod and the rod before
/// the plate it hangs from. Hubs (at least [`HUB_DEGREE`] neighbours) are
/// moved to the end, so that the equations joining them close at their
/// neighbours.
pub fn body_elimination_order(model: &Model) -> (Vec<usize>, Vec<usize>) {
    let nb = model.bodies().len();
    let edges = constraint_edges(model);
    let mut degree = vec![0usize; nb];
    for &(i, j) in &edges {
        degree[i] += 1;
        degree[j] += 1;
    }
    let mut perm = minimum_degree_order(nb, &edges);
    // Hubs last (stable: the others keep their minimum-degree order).
    perm.sort_by_key(|&k| degree[k] >= HUB_DEGREE);
    (perm, degree)
}

/// The edges of the body graph (two moving bodies adjacent when an equation
/// joins them), each once as `(smaller, larger)`, sorted.
pub fn constraint_edges(model: &Model) -> Vec<(usize, usize)> {
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for block in model.constraint_blocks() {
        let moving: Vec<usize> = model
            .block_bodies(block)
            .iter()
            .filter_map(|x| x.moving())
            .collect();
        for (a, &i) in moving.iter().enumerate() {
            for &j in &moving[a + 1..] {
                if i != j {
                    edges.push((i.min(j), i.max(j)));
                }
            }
        }
    }
    edges.sort_unstable();
    edges.dedup();
    edges
}

/// Approximate minimum-degree order (faer's AMD) of a graph of `nb`
/// vertices given by its `edges` (each once, `(smaller, larger)`):
/// `order[position] = vertex`. The identity when there is nothing to order.
pub fn minimum_degree_order(nb: usize, edges: &[(usize, usize)]) -> Vec<usize> {
    let mut perm: Vec<usize> = (0..nb).collect();
    if nb >= 2 && !edges.is_empty() {
        let (graph, _) = csc_from_entries(nb, nb, edges);
        let mut perm_inv = vec![0usize; nb];
        let req = faer::sparse::linalg::amd::order_scratch::<usize>(nb, graph.val().len());
        let mut buffer = faer::dyn_stack::MemBuffer::new(req);
        // No "dense" rows: a hub must keep its edges, so that the bodies
        // joined to it count them and go after the leaves beyond them.
        let control = faer::sparse::linalg::amd::Control {
            dense: f64::INFINITY,
            ..Default::default()
        };
        let ordered = faer::sparse::linalg::amd::order(
            &mut perm,
            &mut perm_inv,
            graph.symbolic(),
            control,
            faer::dyn_stack::MemStack::new(&mut buffer),
        );
        if ordered.is_err() {
            // Index overflow only: fall back to the given order.
            perm = (0..nb).collect();
        }
    }
    perm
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
        let (order, _) = body_elimination_order(&model);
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
        // Every unknown appears once, and equations follow all their bodies
        // or, joining the hub, all but the hub.
        for hubs in [false, true] {
            let (full, early) = body_first_order(&model, hubs);
            let mut seen = full.clone();
            seen.sort_unstable();
            assert_eq!(seen, (0..full.len()).collect::<Vec<_>>());
            assert!(!early.iter().any(|&e| e), "5 arms: no hub");
        }
    }
}
