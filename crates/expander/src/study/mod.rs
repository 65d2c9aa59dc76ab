//! Design studies over the expander's parameters: figures of merit of a
//! revolution (what a study compares between cases), and their exact
//! sensitivities to the parameters.

pub mod merit;
pub mod sensitivity;

pub use merit::{figures_of_merit, Figure, MeritBuilder, Reduction, Signal};
pub use sensitivity::{
    default_paths, path_parameter, revolution_sensitivities, run_revolution_sensitivities_with,
    Differences, FigureSensitivity, PathParameter, RevolutionSensitivities,
};
