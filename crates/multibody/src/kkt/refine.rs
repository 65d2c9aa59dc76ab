//! Iterative refinement with residuals accumulated in double-double
//! arithmetic, for KKT systems whose pivots reveal ill-conditioning (bodies
//! whose masses differ by many orders of magnitude).
//!
//! The scaled KKT matrix of a mechanism with a mass ratio of 1e12 has a
//! condition number of about that size: its factorisation alone gives the
//! multipliers that the light bodies transmit with a relative error of
//! about 1e-4. Each refinement step computes the residual `b - K x` of the
//! stored matrix without rounding error (products and sums carried in two
//! doubles) and corrects `x` with the same factorisation, gaining about
//! `-log10(cond * eps)` digits, until the correction is at round-off.

use super::pattern::KktPattern;
use faer::sparse::SymbolicSparseColMatRef;

/// The most refinement steps per solve (each gains about
/// `-log10(cond * eps)` digits; 1e12 mass ratios need two or three).
pub const MAX_STEPS: usize = 6;

/// Refinement is switched on when an active equation's pivot (rows scaled
/// to a unit Schur diagonal) is smaller than this. A small pivot from a
/// mass ratio costs the unrefined solve more digits than `-log10(pivot)`:
/// over 1500 random trees with masses across six decades
/// (`crates/multibody/tests/random_mechanisms.rs`), the unrefined velocities' relative error
/// was up to 7e-14 for pivots from 1e-2 to 1e-1, 8e-12 from 1e-3 to 1e-2,
/// 5e-10 from 1e-4 to 1e-3 and 2e-9 from 1e-5 to 1e-4. The expander (0.13),
/// long chains (0.08) and the hub bench's steps stay above it.
pub const REFINE_BELOW: f64 = 1e-3;

/// Refinement is also switched on when the bodies' masses and inertias
/// (over the length scale squared, the dependency test's unit metric)
/// spread over more than this ratio, whatever the pivots: a light body
/// coupled to heavy ones loses about `log10(spread)` digits while every
/// pivot stays above [`REFINE_BELOW`] (a 1.3 g crank driving a 16 t slider
/// through a 0.7 kg rod: pivots above 1.7e-3, reactions off by 4.5e-10 of
/// the forces). The expander's spread is 620.
pub const SPREAD_REFINE_ABOVE: f64 = 1e4;

/// The ratio of the largest to the smallest of the bodies' masses and
/// principal inertias over `length_scale^2` (1 for a model without bodies).
pub fn mass_spread(model: &crate::model::Model) -> f64 {
    let l2 = model.length_scale() * model.length_scale();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for b in model.bodies() {
        let e = b.inertia_b.symmetric_eigenvalues();
        for v in [b.mass, e[0] / l2, e[1] / l2, e[2] / l2] {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if hi > 0.0 && lo > 0.0 {
        hi / lo
    } else {
        1.0
    }
}

/// `a + b` as a double-double (value, error).
#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `a * b` as a double-double (value, error), with a fused multiply-add.
#[inline(always)]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// Adds `-(v * x)` to the double-double accumulator `(hi, lo)`.
#[inline(always)]
fn sub_product(hi: &mut f64, lo: &mut f64, v: f64, x: f64) {
    let (p, pe) = two_prod(v, x);
    let (s, se) = two_sum(*hi, -p);
    let e = se + *lo - pe;
    let t = s + e;
    *lo = e - (t - s);
    *hi = t;
}

/// `r = b - K x` for the KKT matrix of `pattern`, accumulated in
/// double-double and rounded once. `lo` is scratch of the same length.
pub fn residual(pattern: &KktPattern, x: &[f64], b: &[f64], r: &mut [f64], lo: &mut [f64]) {
    residual_of(
        pattern.lower.as_ref(),
        |idx| pattern.lower_value(idx),
        x,
        b,
        r,
        lo,
    )
}

/// [`residual`] for the symmetric matrix of lower triangle `lower`, the
/// value of its `idx`-th entry `value(idx)`.
fn residual_of(
    lower: SymbolicSparseColMatRef<'_, usize>,
    value: impl Fn(usize) -> f64,
    x: &[f64],
    b: &[f64],
    r: &mut [f64],
    lo: &mut [f64],
) {
    r.copy_from_slice(b);
    lo.fill(0.0);
    let s = lower;
    let (cp, ri) = (s.col_ptr(), s.row_idx());
    for c in 0..s.ncols() {
        let range = cp[c]..cp[c + 1];
        for (idx, &row) in range.clone().zip(&ri[range]) {
            let v = value(idx);
            sub_product(&mut r[row], &mut lo[row], v, x[c]);
            if row != c {
                sub_product(&mut r[c], &mut lo[c], v, x[row]);
            }
        }
    }
    for (a, e) in r.iter_mut().zip(lo.iter()) {
        *a += *e;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kkt::pattern::csc_from_entries;

    /// The residual of an exact solution of a matrix with entries spanning 24
    /// orders of magnitude is zero, where plain summation leaves round-off.
    #[test]
    fn residual_is_exact_for_an_exact_solution() {
        // [1e12 1; 1 1e-12] x = b with x = (1, 3): b = (1e12 + 3, 1 + 3e-12)
        let (mut m, slots) = csc_from_entries(2, 2, &[(0, 0), (1, 0), (1, 1)]);
        let v = m.val_mut();
        v[slots[0]] = 1e12;
        v[slots[1]] = 1.0;
        v[slots[2]] = 1e-12;
        let x = [1.0, 3.0];
        // b computed exactly in double-double and rounded:
        let b = [1e12 + 3.0, 1.0 + 3e-12];
        let (mut r, mut lo) = ([0.0; 2], [0.0; 2]);
        residual_of(m.symbolic(), |i| m.val()[i], &x, &b, &mut r, &mut lo);
        // The residual is the rounding error of b only.
        assert!(r[0].abs() <= 1e12 * f64::EPSILON);
        assert!(r[1].abs() <= 1e-15, "{r:?}");
    }
}
