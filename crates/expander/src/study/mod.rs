//! Design studies over the expander's parameters: figures of merit of a
//! revolution (what a study compares between cases), sweeps of them
//! over grids and Latin hypercubes of parameter values, their exact
//! sensitivities to the parameters (and their files), and their
//! optimisation. The contacts' figures (`contact_merit`) join the
//! revolution's.

pub mod contact_merit;
pub mod figure;
pub mod gradient;
pub mod harmonic;
pub mod local_model;
pub mod merit;
pub mod optimize;
pub mod sensitivity;
pub mod sensitivity_report;
pub mod sweep;

pub use merit::{figures_of_merit, Figure, MeritBuilder, Reduction, Signal};
pub use sensitivity::{
    default_paths, path_parameter, revolution_sensitivities, run_revolution_sensitivities_with,
    Differences, FigureSensitivity, PathParameter, RevolutionSensitivities,
};
