//! Comparisons against closed forms, with messages that show both values.
#![allow(dead_code)]

use multibody::Vec3;

/// `|got - want| <= tol`.
pub fn close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got:.15e}, want {want:.15e} (|diff| {:.3e} > {tol:.1e})",
        (got - want).abs()
    );
}

/// `|got - want| <= tol` (Euclidean norm).
pub fn close3(what: &str, got: Vec3, want: Vec3, tol: f64) {
    assert!(
        (got - want).norm() <= tol,
        "{what}: got {got:?}, want {want:?} (|diff| {:.3e} > {tol:.1e})",
        (got - want).norm()
    );
}
