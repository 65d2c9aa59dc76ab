//! The step limit of a simulation: a run whose steps are too small to reach
//! its last output time within its limit of steps (`ForwardOptions::max_steps`) stops early,
//! naming the time reached and the step, instead of running for hours (a
//! speed of 1e12 rad/s, a self-locking friction coefficient, a fixed step
//! of 1e-12 s or an end time of 1e300 s).

use crate::error::{MultibodyError, Result};

/// Steps taken against the limit.
pub(crate) struct StepBudget {
    start: f64,
    end: f64,
    limit: usize,
    judge_after: usize,
    taken: usize,
}

impl StepBudget {
    /// The budget of a run from `start` to `end` of at most `limit` steps;
    /// an error up front when a fixed step `fixed_step` cannot reach the end
    /// within the limit.
    pub(crate) fn new(limit: usize, fixed_step: Option<f64>, start: f64, end: f64) -> Result<Self> {
        let end = end.max(start);
        let budget = StepBudget {
            start,
            end,
            limit,
            // The mean step of the first steps can be far below the rest's
            // (a transient), so the projection waits for a thousandth of the
            // limit (10 000 steps by default).
            judge_after: (limit / 1000).max(100),
            taken: 0,
        };
        if let Some(h) = fixed_step {
            let needed = (end - start) / h;
            if needed > budget.limit as f64 {
                return Err(budget.exceeded(start, h, needed));
            }
        }
        Ok(budget)
    }

    /// Counts one attempted step of `h` from the time `t` reached: an error
    /// once the steps so far, at their mean length, project beyond the
    /// limit (or time stands still), or the limit is reached.
    pub(crate) fn charge(&mut self, t: f64, h: f64) -> Result<()> {
        self.taken += 1;
        if self.taken < self.judge_after && self.taken <= self.limit {
            return Ok(());
        }
        let needed = self.taken as f64 * (self.end - self.start) / (t - self.start);
        if self.taken > self.limit || needed > self.limit as f64 {
            return Err(self.exceeded(t, h, needed));
        }
        Ok(())
    }

    fn exceeded(&self, t: f64, h: f64, needed: f64) -> MultibodyError {
        MultibodyError::StepLimit {
            time: t,
            step: h,
            taken: self.taken,
            needed: if needed.is_nan() {
                f64::INFINITY
            } else {
                needed
            },
            end: self.end,
            limit: self.limit,
        }
    }
}
