//! The Newton iteration matrix of implicit integration,
//!
//! ```text
//! [ H    G^T S ]        H = M + c_v C + c_q K
//! [ S G  0     ]
//! ```
//!
//! with `K` and `C` the stiffness and damping matrices of the residual of
//! the equations of motion (constraint forces at fixed multipliers, applied
//! forces, the gyroscopic term), which couple the bodies an equation or a
//! force joins: besides the KKT pattern of the masses ([`super::KktPattern`])
//! it has full 6 x 6 body blocks and a block for every pair of bodies whose
//! coupling is not structurally zero. Built once per model (pattern,
//! body-first order, symbolic factorisation), values refilled per
//! iteration matrix, so that the KKT system of the other analyses is not
//! changed by it.

use super::ldlt::LdltSolver;
use super::pattern::{constraint_edges, csc_from_entries, minimum_degree_order};
use super::FactorError;
use crate::error::{MultibodyError, Result};
use crate::model::Model;
use faer::sparse::SparseColMat;

/// Marks an entry that the pattern does not store.
pub const ABSENT: u32 = u32::MAX;

/// The pattern of the iteration matrix and where every contribution goes.
#[derive(Debug, Clone)]
pub struct IterationPattern {
    /// Number of velocity coordinates (6 per body).
    pub n: usize,
    /// Number of equations.
    pub m: usize,
    /// The lower triangle's structure (its values are kept by the user of
    /// the pattern, [`IterationPattern::nnz`] of them, in its storage order).
    pub lower: SparseColMat<usize, f64>,
    /// Per body: the value slot of entry `(i, j)` of its 6 x 6 block at
    /// `6 i + j` (both triangles name the one stored entry).
    pub body_blocks: Vec<[u32; 36]>,
    /// The coupled body pairs `(a, b)`, `a > b`, sorted.
    pub pairs: Vec<(u32, u32)>,
    /// Per pair: the slot of entry (row `6 a + i`, column `6 b + j`) at `6 i + j`.
    pub pair_blocks: Vec<[u32; 36]>,
    /// Per equation, where its slots are in `row_slots` (m + 1 entries).
    row_start: Vec<u32>,
    /// Per equation: its moving bodies with their positions among the
    /// block's bodies, then in `row_slots` 6 slots per such body and the
    /// diagonal.
    row_bodies: Vec<(u32, u32)>,
    row_body_start: Vec<u32>,
    row_slots: Vec<u32>,
    /// The body-first elimination order, `forward[new] = old`.
    pub forward: Vec<usize>,
}

impl IterationPattern {
    /// The pattern of `model` with body blocks for the coupled `pairs`
    /// (moving body indices, any order, duplicates allowed).
    pub fn new(model: &Model, pairs: &[(usize, usize)]) -> Result<Self> {
        let nb = model.bodies().len();
        let (n, m) = (6 * nb, model.equation_count());
        let mut pairs: Vec<(u32, u32)> = pairs
            .iter()
            .filter(|(a, b)| a != b)
            .map(|&(a, b)| (a.max(b) as u32, a.min(b) as u32))
            .collect();
        pairs.sort_unstable();
        pairs.dedup();
        let mut entries = Vec::with_capacity(21 * nb + 36 * pairs.len() + 13 * m);
        for k in 0..nb {
            for i in 0..6 {
                for j in 0..=i {
                    entries.push((6 * k + i, 6 * k + j));
                }
            }
        }
        for &(a, b) in &pairs {
            let (a, b) = (a as usize, b as usize);
            for i in 0..6 {
                for j in 0..6 {
                    entries.push((6 * a + i, 6 * b + j));
                }
            }
        }
        let rows_from = entries.len();
        let mut row_start = Vec::with_capacity(m + 1);
        let mut row_body_start = Vec::with_capacity(m + 1);
        let mut row_bodies = Vec::new();
        for block in model.constraint_blocks() {
            let bodies = model.block_bodies(block);
            for r in block.first_row..block.first_row + block.rows {
                row_start.push((entries.len() - rows_from) as u32);
                row_body_start.push(row_bodies.len() as u32);
                for (local, body) in bodies.iter().enumerate() {
                    if let Some(k) = body.moving() {
                        row_bodies.push((k as u32, local as u32));
                        entries.extend((0..6).map(|c| (n + r, 6 * k + c)));
                    }
                }
                entries.push((n + r, n + r));
            }
        }
        row_start.push((entries.len() - rows_from) as u32);
        row_body_start.push(row_bodies.len() as u32);
        let (lower, slots) = csc_from_entries(n + m, n + m, &entries);
        if u32::try_from(lower.val().len()).is_err() || u32::try_from(n + m).is_err() {
            return Err(MultibodyError::LinearSolver(format!(
                "the iteration matrix ({} unknowns, {} entries) exceeds 32-bit indices",
                n + m,
                lower.val().len()
            )));
        }
        let mut body_blocks = vec![[ABSENT; 36]; nb];
        let mut e = 0;
        for block in body_blocks.iter_mut() {
            for i in 0..6 {
                for j in 0..=i {
                    block[6 * i + j] = slots[e] as u32;
                    block[6 * j + i] = slots[e] as u32;
                    e += 1;
                }
            }
        }
        let mut pair_blocks = vec![[ABSENT; 36]; pairs.len()];
        for block in pair_blocks.iter_mut() {
            for slot in block.iter_mut() {
                *slot = slots[e] as u32;
                e += 1;
            }
        }
        let row_slots = slots[rows_from..].iter().map(|&s| s as u32).collect();
        let forward = body_first(model, &pairs);
        Ok(IterationPattern {
            n,
            m,
            lower,
            body_blocks,
            pairs,
            pair_blocks,
            row_start,
            row_bodies,
            row_body_start,
            row_slots,
            forward,
        })
    }

    /// The index of the pair of bodies `a` and `b` (any order) in
    /// [`IterationPattern::pairs`], if the pattern couples them.
    pub fn pair(&self, a: usize, b: usize) -> Option<usize> {
        let key = (a.max(b) as u32, a.min(b) as u32);
        self.pairs.binary_search(&key).ok()
    }

    /// The moving bodies of equation `r` (with their positions among its
    /// block's bodies).
    #[inline(always)]
    pub fn row_bodies(&self, r: usize) -> &[(u32, u32)] {
        &self.row_bodies[self.row_body_start[r] as usize..self.row_body_start[r + 1] as usize]
    }

    /// The value slots of equation `r`: 6 per moving body, then the diagonal.
    #[inline(always)]
    pub fn row_slots(&self, r: usize) -> &[u32] {
        &self.row_slots[self.row_start[r] as usize..self.row_start[r + 1] as usize]
    }

    /// Stored entries of the lower triangle.
    pub fn nnz(&self) -> usize {
        self.lower.val().len()
    }
}

/// Body-first order over the body graph of the equations and the coupled
/// pairs: bodies in minimum-degree order, each body's coordinates followed
/// by the equations whose moving bodies have all been placed (equations
/// with none at the end). No hub treatment: a matrix with coupled body
/// blocks has no cheap early elimination of a hub's equations.
fn body_first(model: &Model, pairs: &[(u32, u32)]) -> Vec<usize> {
    let nb = model.bodies().len();
    let n = 6 * nb;
    let mut edges = constraint_edges(model);
    edges.extend(pairs.iter().map(|&(a, b)| (b as usize, a as usize)));
    edges.sort_unstable();
    edges.dedup();
    let bodies = minimum_degree_order(nb, &edges);
    let mut position = vec![0usize; nb];
    for (p, &k) in bodies.iter().enumerate() {
        position[k] = p;
    }
    let mut closes: Vec<Vec<usize>> = vec![Vec::new(); nb];
    let mut unplaced = Vec::new();
    for (b, block) in model.constraint_blocks().iter().enumerate() {
        let last = model
            .block_bodies(block)
            .iter()
            .filter_map(|x| x.moving())
            .max_by_key(|&k| position[k]);
        match last {
            Some(k) => closes[k].push(b),
            None => unplaced.push(b),
        }
    }
    let blocks = model.constraint_blocks();
    let mut order = Vec::with_capacity(n + model.equation_count());
    let rows = |b: usize| {
        let block = &blocks[b];
        (block.first_row..block.first_row + block.rows).map(|r| n + r)
    };
    for &k in &bodies {
        order.extend(6 * k..6 * k + 6);
        for &b in &closes[k] {
            order.extend(rows(b));
        }
    }
    for b in unplaced {
        order.extend(rows(b));
    }
    order
}

/// The LDL^T of the iteration matrix in the pattern's body-first order.
/// The (1,1) block `H` may be indefinite (a compressed member's geometric
/// stiffness at a large step), so pivots are not forced to a sign.
#[derive(Debug)]
pub struct IterationSolver {
    ldlt: LdltSolver,
}

impl IterationSolver {
    /// Symbolic analysis of `pattern`.
    pub fn new(pattern: &IterationPattern) -> Result<Self> {
        Ok(IterationSolver {
            ldlt: LdltSolver::from_lower(
                pattern.lower.symbolic(),
                None,
                pattern.n,
                &pattern.forward,
                false,
            )?,
        })
    }

    /// Numeric factorisation of the lower-triangle `values` (no
    /// regularisation: the masses set the scale of the body pivots, and
    /// dependent equations are removed from the matrix beforehand).
    pub fn factorize(&mut self, values: &[f64]) -> std::result::Result<(), FactorError> {
        self.ldlt.factorize_values(values, false)
    }

    /// Solves in place with the last factorisation.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        self.ldlt.solve_in_place(rhs)
    }
}
