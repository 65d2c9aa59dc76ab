//! Explicit steps placed over a singular position (the N-four-bar with its
//! bars level): the step is chosen so that none of its stages lands at the
//! position.
//!
//! A mechanism moving through a change point keeps finite accelerations
//! there, but the index-1 equations that give them lose rank: within about
//! 1e-5 rad of the position a pivot falls below the dependency threshold
//! and the configuration is reported singular; further out the
//! accelerations come out right with an error that grows as the cube of
//! the inverse distance (measured on A02, `docs/dynamics.md`). No stage
//! needs to be there: the accelerations are smooth along the motion, so a
//! Runge-Kutta step whose stage times straddle the position keeps its
//! order. When a stage (or the projection at a step's end) meets a
//! singular position at time `t*`, the step is taken again with a length
//! that puts `t*` in the middle of the widest gap between its stage times
//! it can reach, or stops short so that the next step does. A genuinely
//! locked mechanism (one that stays at the position) is still reported:
//! after [`MAX_TRIES`] placements without getting past it.

/// Placements of one step around one singular position before the run
/// stops with the singular position's error. Each new placement moves the
/// stages by a quarter of the step or more from the last failing stage
/// time; a position still met after this many is not passed by motion.
pub(crate) const MAX_TRIES: usize = 8;

/// The distinct stage times of classical Runge-Kutta, as fractions of the step.
pub(crate) const RK4_NODES: [f64; 3] = [0.0, 0.5, 1.0];

/// The distinct stage times of Dormand-Prince 5(4), as fractions of the step.
pub(crate) const DP_NODES: [f64; 6] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0];

/// The smallest equation pivot (rows scaled to a unit diagonal of
/// `G M^-1 G^T`) below which a falling pivot is watched: the time where it
/// would vanish is estimated, and the steps are placed for it before a
/// stage gets near. On A02 the pivot is about `25 (t - t*)^2` [s^-2]; this
/// is 20 ms from the position, two steps of Dormand-Prince at rtol 1e-10.
pub(crate) const WATCH_BELOW: f64 = 1e-2;

/// The pivot the stages of a step placed over an announced position keep
/// at least (by the estimate). Nearer, the accelerations lose accuracy
/// (about `1e-17 / pivot^1.5` on A02) and the projections after the steps
/// leave errors across the joints that the motion then carries: over the
/// 14 crossings of A02 (N = 2, revolutes), RK4's error at 1e-3 s was
/// 2.1e-6 m with a clearance pivot of 1e-7 and 1.4e-8 m with 1e-5 (at 1e-4 s
/// 8.4e-4 m and 1.9e-5 m); 1e-4 gave no better than 1e-5.
pub(crate) const CLEAR_PIVOT: f64 = 1e-5;

/// How far, in units of the watch's reach (three steps), the clearance
/// may extend the announcement of a position (RK4 at 1e-4 s on A02: a
/// clearance of 6e-4 s, twice the reach).
const EARLY_REACH: f64 = 16.0;

/// A singular position met or announced ahead and the placements tried
/// around it.
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct Crossing {
    /// Time [s] of the position: of the last stage found at it, or where a
    /// falling pivot would vanish.
    pub at: Option<f64>,
    /// Placements tried since it was met.
    pub tries: usize,
    /// The distance [s] the stages keep from it (0 when not estimated).
    pub clearance: f64,
    /// Whether `at` is an extrapolation of the pivot (refined at each
    /// accepted step), not the time of a stage found singular.
    pub estimated: bool,
    /// A position given up (its time [s]): not placed for again, so that
    /// a run that cannot pass it stops (at the minimum step, or with the
    /// singular position's error) instead of placing steps for ever.
    pub given_up: Option<f64>,
}

impl Crossing {
    /// Counts a placed step rejected by the error estimate; after
    /// [`MAX_TRIES`] of them the placement is given up and the method's own
    /// step control goes on.
    pub(crate) fn rejected(&mut self) {
        if self.at.is_some() {
            self.tries += 1;
            if self.tries > MAX_TRIES {
                self.give_up();
            }
        }
    }

    fn give_up(&mut self) {
        *self = Crossing {
            given_up: self.at,
            ..Crossing::default()
        };
    }

    /// Records a stage (or step end) found singular at `time`; `false` when
    /// the placements are used up (the position is not passed).
    pub(crate) fn met(&mut self, time: f64) -> bool {
        if self.given_up.is_some() {
            return false;
        }
        self.at = Some(time);
        self.estimated = false;
        self.tries += 1;
        if self.tries > MAX_TRIES {
            self.give_up();
            return false;
        }
        true
    }

    /// Watches the smallest equation pivot `p1` at the end `t1` of an
    /// accepted step that started at `t0` with `p0`: a pivot below
    /// [`WATCH_BELOW`] that falls (as the square of the time to go, at a
    /// singular position) announces where it would vanish, when that is
    /// within `reach` [s]; the stages are then kept where the pivot is at
    /// least [`CLEAR_PIVOT`].
    /// With `refine` (steps of an adaptive method), an announced time is
    /// estimated again at each accepted step while the pivot falls.
    /// Returns whether it announced a position (which
    /// [`Crossing::forget`] takes back, when the falling pivot turns out to
    /// be a dependency moving to another row).
    pub(crate) fn watch(
        &mut self,
        (t0, p0): (f64, f64),
        (t1, p1): (f64, f64),
        reach: f64,
        refine: bool,
    ) -> bool {
        if let Some(tg) = self.given_up {
            if t1 > tg {
                self.given_up = None;
            }
        }
        let refining = refine && self.at.is_some() && self.estimated;
        if (self.at.is_some() && !refining)
            || self.given_up.is_some()
            || !(p1 < WATCH_BELOW && p1 < p0 && t1 > t0)
        {
            return false;
        }
        let rate = (p0.sqrt() - p1.sqrt()) / (t1 - t0);
        let ahead = p1.sqrt() / rate;
        let clearance = CLEAR_PIVOT.sqrt() / rate;
        if !ahead.is_finite() {
            return false;
        }
        if refining {
            // Nearer the position the square root of the pivot is nearer
            // linear: the newer estimate is the better one.
            self.at = Some(t1 + ahead);
            self.clearance = clearance;
            return false;
        }
        // Announced before a step could end within the clearance, where
        // the projection after it is as inaccurate as the stages would be;
        // not for a pivot already as small (met by the stages if it is a
        // position) or one that falls too slowly to be one (a small pivot
        // of independent equations moving by round-off).
        let early = p1 >= CLEAR_PIVOT && clearance <= EARLY_REACH * reach;
        if ahead <= reach || (early && ahead <= reach + 2.0 * clearance) {
            self.at = Some(t1 + ahead);
            self.clearance = clearance;
            self.estimated = true;
            return true;
        }
        false
    }

    /// Takes back an announced position.
    pub(crate) fn forget(&mut self) {
        *self = Crossing {
            given_up: self.given_up,
            ..Crossing::default()
        };
    }

    /// The step to take from `t0` instead of `h` (the step the method would
    /// take); a position behind `t0` is forgotten. Each placement after the
    /// first at a position met allows twice the step (a wider gap between
    /// its stages).
    pub(crate) fn step(&mut self, t0: f64, h: f64, nodes: &[f64]) -> f64 {
        match self.at {
            Some(ts) if ts <= t0 => {
                self.forget();
                h
            }
            Some(ts) => {
                let widest = widest_gap(nodes);
                let grown = h * 2f64.powi(self.tries.saturating_sub(1).min(16) as i32);
                let h = grown.max(self.clearance / (0.5 * (widest[1] - widest[0])));
                step_over(t0, h, ts, nodes, self.clearance)
            }
            None => h,
        }
    }
}

/// The widest gap between consecutive stage times.
fn widest_gap(nodes: &[f64]) -> [f64; 2] {
    let w = nodes
        .windows(2)
        .max_by(|x, y| (x[1] - x[0]).total_cmp(&(y[1] - y[0])))
        .expect("at least two stage times");
    [w[0], w[1]]
}

/// A step from `t0` of at most `h` for a method with stage times `nodes`
/// (sorted fractions of the step, 0 and 1 included), placed for the
/// singular position at `ts > t0`: the step whose reachable gap between
/// stage times has `ts` at its middle, the clearance (distance from `ts`
/// to the nearest stage) being the largest over the gaps; when no gap
/// within `h` clears `ts` by `need`, the step that lets the next step of
/// `h` put `ts` in the middle of its widest gap (and `h` itself when `ts`
/// is beyond that).
pub(crate) fn step_over(t0: f64, h: f64, ts: f64, nodes: &[f64], need: f64) -> f64 {
    let ahead = ts - t0;
    let mut best: Option<(f64, f64)> = None;
    for gap in nodes.windows(2) {
        let (a, b) = (gap[0], gap[1]);
        let step = ahead / (0.5 * (a + b));
        if step <= h * (1.0 + 1e-12) {
            let clearance = 0.5 * (b - a) * step;
            if best.is_none_or(|(c, _)| clearance > c) {
                best = Some((clearance, step));
            }
        }
    }
    let widest = widest_gap(nodes);
    let short = ahead - h * 0.5 * (widest[0] + widest[1]);
    match best {
        // Clear enough, or as clear as the next step could be.
        Some((clearance, step)) if clearance >= 0.99 * need || short < 0.05 * h => step,
        _ => short.clamp(0.05 * h, h),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The nearest stage of the placed step, as a fraction of the step.
    fn clearance(t0: f64, h: f64, ts: f64, nodes: &[f64]) -> f64 {
        nodes
            .iter()
            .map(|c| (t0 + c * h - ts).abs())
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn a_reachable_position_falls_in_the_middle_of_a_gap() {
        for nodes in [&RK4_NODES[..], &DP_NODES[..]] {
            for k in 1..200 {
                let ts = 1.0 + k as f64 * 0.5e-5; // 0 .. 1e-3 s ahead
                let h = 1e-3;
                let step = step_over(1.0, h, ts, nodes, 0.0);
                assert!(step > 0.0 && step <= h * (1.0 + 1e-12));
                if step > ts - 1.0 {
                    // Crossed within this step: clear of every stage by at
                    // least a tenth of the widest gap's half (RK4: 0.25).
                    let c = clearance(1.0, step, ts, nodes);
                    assert!(c >= 0.04 * step, "{nodes:?} ts {ts}: {c} of {step}");
                } else {
                    // Stops short: the next step of h crosses with the widest gap.
                    let next = step_over(1.0 + step, h, ts, nodes, 0.0);
                    let c = clearance(1.0 + step, next, ts, nodes);
                    assert!(c >= 0.2 * h, "{nodes:?} ts {ts}: next {c}");
                }
            }
        }
    }

    #[test]
    fn rk4_puts_the_position_a_quarter_step_from_its_stages() {
        // Position 0.3 h ahead: step 0.6 h with stages at 0, 0.3 h, 0.6 h
        // would put it on a stage; the best is a stage gap's middle.
        let h = 1e-4;
        let step = step_over(0.0, h, 0.3 * h, &RK4_NODES, 0.0);
        let c = clearance(0.0, step, 0.3 * h, &RK4_NODES);
        assert!((c - 0.25 * step).abs() < 1e-15, "{step} {c}");
    }

    #[test]
    fn only_a_pivot_falling_toward_a_position_is_announced() {
        // A02's pivot, 25 (t - t*)^2 with t* = 1 s, seen by RK4 at 1e-4 s:
        // announced while the steps still end outside the clearance
        // (sqrt(1e-5) / 5 = 6.3e-4 s from t*), not only three steps ahead.
        let pivot = |t: f64| 25.0 * (t - 1.0f64).powi(2);
        let h = 1e-4;
        let mut crossing = Crossing::default();
        let mut t = 0.99;
        let mut announced = None;
        while t < 1.0 && announced.is_none() {
            if crossing.watch((t, pivot(t)), (t + h, pivot(t + h)), 3.0 * h, false) {
                announced = Some(t + h);
            }
            t += h;
        }
        let at = announced.expect("announced");
        let ts = crossing.at.expect("a time");
        assert!((ts - 1.0).abs() < 1e-9, "{ts}");
        assert!(
            1.0 - at > 2.0 * crossing.clearance,
            "{at} {}",
            crossing.clearance
        );
        // A small pivot of independent equations that moves by round-off
        // (a point mass's, 1e-10 and constant) is not a position ahead.
        let mut crossing = Crossing::default();
        assert!(!crossing.watch((0.0, 2e-5), (h, 2e-5 * (1.0 - 1e-12)), 3.0 * h, true));
        assert!(!crossing.watch((0.0, 1e-10), (h, 1e-10 * (1.0 - 1e-9)), 3.0 * h, true));
        assert!(crossing.at.is_none());
    }

    #[test]
    fn the_placements_run_out() {
        let mut crossing = Crossing::default();
        for _ in 0..MAX_TRIES {
            assert!(crossing.met(1.0));
        }
        // Then the position is given up (the run reports it), and not
        // placed for again until a step ends beyond it.
        assert!(!crossing.met(1.0));
        assert!(crossing.at.is_none() && crossing.given_up == Some(1.0));
        assert!(!crossing.met(1.0));
        crossing.watch((1.1, 1e-4), (1.2, 1e-3), 1.0, true); // a rising pivot
        assert!(crossing.given_up.is_none() && crossing.at.is_none());
        // Past a position, the crossing is forgotten.
        assert!(crossing.met(1.3));
        assert_eq!(crossing.step(1.5, 0.1, &RK4_NODES), 0.1);
        assert!(crossing.at.is_none() && crossing.tries == 0);
    }
}
