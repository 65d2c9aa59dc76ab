//! The Python extension module `ranotor._native`: model files (the `mbs`
//! schema: check, run, convert; kinematics, inverse dynamics and
//! sensitivities at listed times) and the Ranotor expander (a case, sweeps,
//! sensitivities, tribology, free running, optimisation) as functions of
//! plain data that return numpy arrays. The Python package `ranotor` builds
//! its model builder, tables and progress bar on these.
//!
//! Every function runs its work with the GIL released, calls the Python
//! `progress(done, total)` at most every 0.1 s (when it checks for Ctrl-C:
//! a pending `KeyboardInterrupt` stops the run at its next row or step, in
//! forward dynamics between integration steps), and turns every error, and
//! any panic, into a Python exception of the package's hierarchy with the
//! library's message.

mod errors;
mod expander_api;
mod expander_studies;
mod model_api;
mod progress;
mod times_api;

use pyo3::prelude::*;

/// The extension module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    model_api::register(m)?;
    expander_api::register(m)?;
    times_api::register(m)?;
    expander_studies::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
