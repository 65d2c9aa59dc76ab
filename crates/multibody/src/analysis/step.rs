//! One kinematic/inverse-dynamics step of a driven mechanism: predict the state
//! at the new time, assemble (chord Newton on the last factorisation), project
//! velocities, solve accelerations and reactions. About one numeric
//! factorisation per step; no allocation after the first step.

use super::assemble::{assemble, AssemblyOptions, AssemblyReport};
use super::dynamics::{inverse_dynamics_factorized, project_velocities_factorized};
use super::solution::Solution;
use crate::error::Result;
use crate::math::{exp_rotation, Vec3};
use crate::model::Model;
pub use crate::state::AccelerationHistory;
use crate::state::{State, HISTORY};
use crate::workspace::Workspace;

impl AccelerationHistory {
    /// Pushes the accelerations at time `t` (the oldest entry is dropped).
    fn push(&mut self, t: f64, linear: &[Vec3], angular: &[Vec3]) {
        self.times.rotate_right(1);
        self.linear.rotate_right(1);
        self.angular.rotate_right(1);
        self.times[0] = Some(t);
        self.linear[0].copy_from_slice(linear);
        self.angular[0].copy_from_slice(angular);
    }

    /// The number of entries usable at `t0`: times strictly decreasing below it.
    fn usable(&self, t0: f64) -> usize {
        let mut last = t0;
        for (k, t) in self.times.iter().enumerate() {
            match t {
                Some(t) if *t < last => last = *t,
                _ => return k,
            }
        }
        HISTORY
    }

    /// The entries used to predict a step `dt` from `t0`: only those within
    /// `2 HISTORY dt` of `t0`, and none when the step grew more than fourfold
    /// (a polynomial extrapolated far past its data is worse than none).
    fn usable_for_step(&self, t0: f64, dt: f64) -> usize {
        let k = self.usable(t0);
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // a NaN step uses no history
        if !(dt > 0.0) || k == 0 || t0 - self.times[0].unwrap_or(t0) < 0.25 * dt {
            return 0;
        }
        let span = 2.0 * HISTORY as f64 * dt;
        (0..k)
            .take_while(|&i| self.times[i].is_some_and(|ti| t0 - ti <= span))
            .count()
    }
}

/// Moves the state to time `t` by a second-order Taylor prediction of poses and
/// a first-order prediction of velocities (on the Lie group for rotations).
pub fn predict(state: &mut State, t: f64) {
    predict_from_history(state, t, None);
}

/// The acceleration over the step as a polynomial in `sigma = s / dt`,
/// `a(sigma) = a0 + sum_m c[m] sigma^(m+1)`, through the current acceleration
/// and the `k` earlier ones (at `sigma_i = (t_i - t0) / dt < 0`).
/// `weights[m][i]` gives `c[m] = sum_i weights[m][i] (a_i - a0)`.
fn fit_weights(sigmas: &[f64]) -> [[f64; HISTORY]; HISTORY] {
    let k = sigmas.len();
    // Vandermonde rows (sigma_i^1 .. sigma_i^k), inverted by Gauss-Jordan with
    // partial pivoting; k <= HISTORY and the nodes are distinct.
    let mut a = [[0.0; HISTORY]; HISTORY];
    let mut inv = [[0.0; HISTORY]; HISTORY];
    for (i, (row, sigma)) in a.iter_mut().zip(sigmas).enumerate() {
        for (m, x) in row.iter_mut().enumerate().take(k) {
            *x = sigma.powi(m as i32 + 1);
        }
        inv[i][i] = 1.0;
    }
    for col in 0..k {
        let pivot = (col..k)
            .max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))
            .unwrap_or(col);
        a.swap(col, pivot);
        inv.swap(col, pivot);
        let d = a[col][col];
        for m in 0..k {
            a[col][m] /= d;
            inv[col][m] /= d;
        }
        for r in 0..k {
            if r != col {
                let f = a[r][col];
                for m in 0..k {
                    a[r][m] -= f * a[col][m];
                    inv[r][m] -= f * inv[col][m];
                }
            }
        }
    }
    // a * c = rhs  =>  c = inv * rhs: inv[m][i] is the weight of sample i in c[m].
    inv
}

/// The sixth-order Magnus approximation of the body-frame rotation vector
/// over a step `dt`, from the body angular velocity at the three Gauss-Legendre
/// nodes `1/2 - sqrt(15)/10, 1/2, 1/2 + sqrt(15)/10` of the step: the new
/// orientation is `R0 exp(theta)` to O(dt^7).
pub fn magnus6(w: [Vec3; 3], dt: f64) -> Vec3 {
    // The standard formula is for Y' = A Y; R' = R [w]x is that form for R^T
    // with A = -[w]x, and R(dt) = R0 exp(-Omega).
    let a = w.map(|x| -dt * x);
    let r15 = 15f64.sqrt();
    let alpha1 = a[1];
    let alpha2 = (r15 / 3.0) * (a[2] - a[0]);
    let alpha3 = (10.0 / 3.0) * (a[2] - 2.0 * a[1] + a[0]);
    let c1 = alpha1.cross(&alpha2);
    let c2 = -(1.0 / 60.0) * alpha1.cross(&(2.0 * alpha3 + c1));
    let omega = alpha1
        + alpha3 / 12.0
        + (1.0 / 240.0) * (-20.0 * alpha1 - alpha3 + c1).cross(&(alpha2 + c2));
    -omega
}

/// The prediction of every body's pose and velocity at `t`: the acceleration
/// (linear and body angular) is the polynomial through the current value and
/// up to four earlier ones, integrated twice for positions and with the
/// sixth-order Magnus formula for orientations. With a full history the pose
/// error is O(dt^7), so the prediction usually meets the tolerance without
/// any correction.
fn predict_from_history(state: &mut State, t: f64, history: Option<&AccelerationHistory>) {
    let dt = t - state.time;
    let k = history.map_or(0, |h| h.usable_for_step(state.time, dt));
    let mut sigmas = [0.0; HISTORY];
    if let Some(h) = history {
        for (sigma, t) in sigmas.iter_mut().zip(&h.times).take(k) {
            *sigma = (t.unwrap_or(state.time) - state.time) / dt;
        }
    }
    let weights = fit_weights(&sigmas[..k]);
    let r15 = 15f64.sqrt();
    let nodes = [0.5 - r15 / 10.0, 0.5, 0.5 + r15 / 10.0];
    // With a(sigma) = a0 + sum_m c_m sigma^(m+1) and c_m = sum_i w[m][i] d_i
    // (d_i = a_i - a0), the integrals of a over [0, sigma] and twice over
    // [0, 1] are a0 sigma + sum_i d_i once(sigma)_i and a0 / 2 + sum_i d_i
    // twice_i: the same coefficients for every body, computed once here.
    let once = |sigma: f64| -> [f64; HISTORY] {
        std::array::from_fn(|i| {
            (0..k)
                .map(|m| weights[m][i] * sigma.powi(m as i32 + 2) / (m as f64 + 2.0))
                .sum()
        })
    };
    let once_end = once(1.0);
    let once_nodes = nodes.map(once);
    let twice: [f64; HISTORY] = std::array::from_fn(|i| {
        (0..k)
            .map(|m| weights[m][i] / ((m as f64 + 2.0) * (m as f64 + 3.0)))
            .sum()
    });
    for b in 0..state.position_w.len() {
        let (a0, wd0) = (state.acceleration_w[b], state.angular_acceleration_b[b]);
        let mut dl = [Vec3::zeros(); HISTORY];
        let mut da = [Vec3::zeros(); HISTORY];
        if let Some(h) = history {
            for i in 0..k {
                dl[i] = h.linear[i][b] - a0;
                da[i] = h.angular[i][b] - wd0;
            }
        }
        let combine = |d: &[Vec3; HISTORY], coef: &[f64; HISTORY]| {
            (0..k).fold(Vec3::zeros(), |acc, i| acc + d[i] * coef[i])
        };
        let v0 = state.velocity_w[b];
        state.position_w[b] += v0 * dt + (a0 * 0.5 + combine(&dl, &twice)) * (dt * dt);
        state.velocity_w[b] = v0 + (a0 + combine(&dl, &once_end)) * dt;
        let w0 = state.angular_velocity_b[b];
        let w_at: [Vec3; 3] =
            std::array::from_fn(|j| w0 + (wd0 * nodes[j] + combine(&da, &once_nodes[j])) * dt);
        state.rot_wb[b] *= exp_rotation(&magnus6(w_at, dt));
        state.angular_velocity_b[b] = w0 + (wd0 + combine(&da, &once_end)) * dt;
    }
    state.time = t;
}

/// Whether every predicted pose and velocity is finite (a NaN or an
/// infinity anywhere makes the sum so).
fn predicted_finite(state: &State) -> bool {
    let mut sum = 0.0;
    for k in 0..state.position_w.len() {
        sum += state.position_w[k].sum()
            + state.rot_wb[k].coords.sum()
            + state.velocity_w[k].sum()
            + state.angular_velocity_b[k].sum();
    }
    sum.is_finite()
}

/// Predicts, assembles, projects velocities and solves inverse dynamics at
/// time `t`; returns the solution (the assembly's report in
/// [`Solution::assembly`]).
pub fn inverse_dynamics_step<'a>(
    model: &'a Model,
    state: &'a mut State,
    ws: &'a mut Workspace,
    t: f64,
    options: &AssemblyOptions,
) -> Result<Solution<'a>> {
    let report = step_to(model, state, ws, t, options)?;
    Ok(Solution::new(model, state, ws, Some(report)))
}

/// [`inverse_dynamics_step`] returning the assembly's report alone (the
/// driver over time lends the state and workspace on to its output).
pub(crate) fn step_to(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    t: f64,
    options: &AssemblyOptions,
) -> Result<AssemblyReport> {
    // Before the prediction moves the state.
    super::assemble::check_objects(model, state, ws)?;
    let t_now = state.time;
    ws.step.save_motion(state);
    // Taken out for the prediction and put back (an empty history does not allocate).
    let mut history = std::mem::take(&mut state.history);
    predict_from_history(state, t, Some(&history));
    if !predicted_finite(state) {
        // A step so long that the extrapolation overflows (a shaft at 1e-300
        // rpm): start the assembly from the last configuration instead.
        ws.step.restore_motion(state);
    }
    // The accelerations of t_now (still in the state) join the history.
    history.push(t_now, &state.acceleration_w, &state.angular_acceleration_b);
    state.history = history;
    let mut opts = *options;
    opts.reuse_factorization = true;
    // The assembly leaves the workspace factorised at the assembled state.
    let report = assemble(model, state, ws, &opts)?;
    project_velocities_factorized(model, state, ws)?;
    inverse_dynamics_factorized(model, state, ws)?;
    super::rank::compute_null_vectors(model, ws);
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Rot;
    use crate::model::{Body, ModelBuilder};

    /// An analytic motion with non-commuting rotations: position
    /// (sin t, cos 2t, t^3), orientation Rz(t) Rx(t^2/2), whose body angular
    /// velocity is (t, sin(t^2/2), cos(t^2/2)).
    fn motion(t: f64) -> (Vec3, Vec3, Vec3, Rot, Vec3, Vec3) {
        let x = Vec3::new(t.sin(), (2.0 * t).cos(), t * t * t);
        let v = Vec3::new(t.cos(), -2.0 * (2.0 * t).sin(), 3.0 * t * t);
        let a = Vec3::new(-t.sin(), -4.0 * (2.0 * t).cos(), 6.0 * t);
        let th = 0.5 * t * t;
        let r = exp_rotation(&Vec3::new(0.0, 0.0, t)) * exp_rotation(&Vec3::new(th, 0.0, 0.0));
        let w = Vec3::new(t, th.sin(), th.cos());
        let wd = Vec3::new(1.0, t * th.cos(), -t * th.sin());
        (x, v, a, r, w, wd)
    }

    /// Errors (position, rotation angle, velocity, angular velocity) of one
    /// prediction over `h` from a full history of steps `h`.
    fn prediction_errors(h: f64) -> [f64; 4] {
        let mut b = ModelBuilder::new();
        b.add_body(Body::new("body", 1.0, [1.0, 2.0, 3.0])).unwrap();
        let model = b.build().unwrap();
        let mut state = State::initial(&model);
        let mut history = AccelerationHistory::new(1);
        let t0 = 0.7;
        for k in (1..=HISTORY).rev() {
            let (_, _, a, _, _, wd) = motion(t0 - k as f64 * h);
            history.push(t0 - k as f64 * h, &[a], &[wd]);
        }
        let (x, v, a, r, w, wd) = motion(t0);
        state.time = t0;
        state.position_w[0] = x;
        state.velocity_w[0] = v;
        state.acceleration_w[0] = a;
        state.rot_wb[0] = r;
        state.angular_velocity_b[0] = w;
        state.angular_acceleration_b[0] = wd;
        predict_from_history(&mut state, t0 + h, Some(&history));
        let (x1, v1, _, r1, w1, _) = motion(t0 + h);
        [
            (state.position_w[0] - x1).norm(),
            (r1.inverse() * state.rot_wb[0]).angle(),
            (state.velocity_w[0] - v1).norm(),
            (state.angular_velocity_b[0] - w1).norm(),
        ]
    }

    /// With four earlier accelerations the acceleration polynomial is
    /// quartic, so one prediction is O(h^7) in poses and O(h^6) in
    /// velocities; the rotation uses the sixth-order Magnus formula (local
    /// error O(h^7)). Halving the step must divide the errors by about 128
    /// and 64 (allowing for the next terms).
    #[test]
    fn prediction_is_seventh_order_in_poses_and_sixth_in_velocities() {
        let coarse = prediction_errors(0.02);
        let fine = prediction_errors(0.01);
        let order: Vec<f64> = (0..4).map(|i| (coarse[i] / fine[i]).log2()).collect();
        assert!(order[0] > 6.6 && order[1] > 6.6, "pose orders {order:?}");
        assert!(
            order[2] > 5.6 && order[3] > 5.6,
            "velocity orders {order:?}"
        );
        assert!(fine[0] < 1e-12 && fine[1] < 1e-12, "errors {fine:?}");
    }

    /// The history ignores entries that are not strictly earlier (a state
    /// stepped twice from the same time uses no history).
    #[test]
    fn history_entries_must_be_strictly_earlier() {
        let mut h = AccelerationHistory::new(1);
        assert_eq!(h.usable(1.0), 0);
        h.push(0.6, &[Vec3::zeros()], &[Vec3::zeros()]);
        h.push(0.5, &[Vec3::zeros()], &[Vec3::zeros()]);
        // Newest 0.5, then 0.6: only the newest is a consistent history.
        assert_eq!(h.usable(1.0), 1);
        h.push(0.8, &[Vec3::zeros()], &[Vec3::zeros()]);
        assert_eq!(h.usable(0.8), 0);
        assert_eq!(h.usable(0.9), 2);
        // A step more than four times the last spacing, or backwards, uses none;
        // entries further back than 2 HISTORY steps are left out.
        assert_eq!(h.usable_for_step(0.9, 0.1), 2);
        assert_eq!(h.usable_for_step(0.9, 0.5), 0);
        assert_eq!(h.usable_for_step(0.9, -0.1), 0);
        assert_eq!(h.usable_for_step(0.9, 0.04), 1);
    }
}
