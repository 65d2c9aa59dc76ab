//! The bare linear algebra a step is measured against.

use multibody::{bare, Workspace};

/// One refill of the KKT matrix with `values`, its numeric factorisation
/// and one solve of `rhs` (reset to ones): returns an entry of the
/// solution, for the benchmark to keep.
pub fn refill_factorize_solve(ws: &mut Workspace, values: &[f64], rhs: &mut [f64]) -> f64 {
    bare::set_kkt_values(ws, values);
    bare::factorize(ws).unwrap();
    rhs.fill(1.0);
    bare::solve(ws, rhs);
    rhs[0]
}
