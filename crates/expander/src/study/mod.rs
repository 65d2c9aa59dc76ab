//! Design studies over the expander's parameters: figures of merit of a
//! revolution (what a study compares between cases).

pub mod merit;

pub use merit::{figures_of_merit, Figure, MeritBuilder, Reduction, Signal};
