//! Design studies over the expander's parameters: figures of merit of a
//! revolution (what a study compares between cases), and sweeps of them
//! over grids and Latin hypercubes of parameter values.

pub mod merit;
pub mod sweep;

pub use merit::{figures_of_merit, Figure, MeritBuilder, Reduction, Signal};
