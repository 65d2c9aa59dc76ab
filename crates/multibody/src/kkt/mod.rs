//! The one linear system of every analysis:
//!
//! ```text
//! [ M  G^T ] [ x ]   [ a ]
//! [ G  0   ] [ y ] = [ b ]
//! ```
//!
//! with equation rows scaled so that each row's G M^-1 G^T diagonal is 1
//! (well-defined pivot thresholds, whatever the units). `pattern` is built once
//! per model, the factorisation's symbolic part once, and each step refills
//! values and refactorises numerically without allocating.

pub mod ldlt;
pub mod pattern;

pub use ldlt::LdltSolver;
pub use pattern::KktPattern;
