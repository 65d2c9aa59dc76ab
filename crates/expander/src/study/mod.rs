//! Design studies over the expander's parameters: figures of merit of a
//! revolution (what a study compares between cases), and their optimisation.

pub mod gradient;
pub mod harmonic;
pub mod merit;
pub mod optimize;

pub use merit::{figures_of_merit, Figure, MeritBuilder, Reduction, Signal};
