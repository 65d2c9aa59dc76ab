//! Design studies over the expander's parameters: figures of merit of a
//! revolution (what a study compares between cases), sweeps of them
//! over grids and Latin hypercubes of parameter values, and their
//! optimisation.

pub mod gradient;
pub mod harmonic;
pub mod merit;
pub mod optimize;
pub mod sweep;

pub use merit::{figures_of_merit, Figure, MeritBuilder, Reduction, Signal};
