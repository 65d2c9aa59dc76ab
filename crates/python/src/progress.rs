//! Progress and Ctrl-C for runs that hold no GIL: a [`Watch`] is called
//! from the run's row callback; at most every 0.1 s it takes the GIL,
//! checks for signals (a pending `KeyboardInterrupt`) and calls the
//! Python `progress(done, total)`. Its first exception stops the run.

use crate::errors::Interrupt;
use pyo3::prelude::*;
use std::time::{Duration, Instant};

/// The signal and progress check of one run.
pub struct Watch {
    progress: Option<Py<PyAny>>,
    last: Instant,
    /// The exception that stopped the run, if any.
    pub interrupt: Interrupt,
}

const EVERY: Duration = Duration::from_millis(100);

impl Watch {
    /// A watch calling `progress` (None: signals only).
    pub fn new(progress: Option<Py<PyAny>>) -> Self {
        Watch {
            progress,
            last: Instant::now(),
            interrupt: Interrupt::default(),
        }
    }

    /// Whether the run is to stop (an exception is held); checks signals and
    /// reports progress when 0.1 s has passed, or always when `force`.
    pub fn tick(&mut self, done: usize, total: usize, force: bool) -> bool {
        if self.interrupt.0.is_some() {
            return true;
        }
        if !force && self.last.elapsed() < EVERY {
            return false;
        }
        self.last = Instant::now();
        let progress = self.progress.as_ref();
        let result = Python::attach(|py| -> PyResult<()> {
            py.check_signals()?;
            if let Some(p) = progress {
                p.call1(py, (done, total))?;
            }
            Ok(())
        });
        if let Err(e) = result {
            self.interrupt.0 = Some(e);
            return true;
        }
        false
    }
}

/// The payload of the unwind that stops a run from a hook that cannot
/// return an error (the integrator's per-step progress hook): the run's
/// state is dropped with its stack, and [`run_stoppable`] turns it back
/// into the held exception. `resume_unwind` runs no panic hook, so nothing
/// is printed.
struct Stop;

/// Stops the run now (in a closure run by [`run_stoppable`]).
pub fn stop_now() -> ! {
    std::panic::resume_unwind(Box::new(Stop))
}

/// Runs `f`; `None` when [`stop_now`] stopped it. A real panic goes on
/// unwinding (to the boundary's guard, which raises it).
pub fn run_stoppable<T>(f: impl FnOnce() -> T) -> Option<T> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(v) => Some(v),
        Err(payload) if payload.is::<Stop>() => None,
        Err(payload) => std::panic::resume_unwind(payload),
    }
}
