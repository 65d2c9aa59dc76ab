//! References of the IFToMM benchmarks A01, A02, A03 and A05 of
//! `examples/benchmarks/`, computed independently of the solver, and the
//! error of a run's benchmark quantity against them: shared by their tests
//! and the work-precision example (which includes this file by path).
#![allow(dead_code)]

use std::f64::consts::PI;

use mbs::run::AnalysisResult;

/// The values of column `name` of a run.
pub fn column(r: &AnalysisResult, name: &str) -> Vec<f64> {
    r.column(name)
        .unwrap_or_else(|| panic!("no column {name}; columns: {:?}", r.columns))
}

/// sn(u | m) and dn(u | m), m = k^2 < 1, by the arithmetic-geometric mean
/// (Abramowitz and Stegun 16.4.3): u is first reduced by the period 4 K.
pub fn sn_dn(u: f64, m: f64) -> (f64, f64) {
    let (mut a, mut b) = (1.0f64, (1.0 - m).sqrt());
    let mut c = vec![m.sqrt()];
    let mut av = vec![a];
    while c.last().unwrap().abs() > 1e-15 && c.len() < 12 {
        let (an, bn) = ((a + b) / 2.0, (a * b).sqrt());
        c.push((a - b) / 2.0);
        a = an;
        b = bn;
        av.push(a);
    }
    let quarter = PI / (2.0 * a);
    let u = u - 4.0 * quarter * (u / (4.0 * quarter)).round();
    let n = c.len() - 1;
    let mut phi = 2f64.powi(n as i32) * a * u;
    for j in (1..=n).rev() {
        phi = (phi + (c[j] / av[j] * phi.sin()).asin()) / 2.0;
    }
    let sn = phi.sin();
    // dn > 0 for m < 1; cn / cos(phi_1 - phi_0) is 0 / 0 at u = K.
    (sn, (1.0 - m * sn * sn).sqrt())
}

/// K(m) by the arithmetic-geometric mean.
pub fn quarter_period(m: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, (1.0 - m).sqrt());
    for _ in 0..40 {
        let (x, y) = ((a + b) / 2.0, (a * b).sqrt());
        a = x;
        b = y;
    }
    PI / (2.0 * a)
}

/// The simple pendulum of length `l` released at rest horizontal at
/// x = +l (gravity g along -y): the mass's position at `t`. With the angle
/// from the downward vertical phi, sin(phi / 2) = k sn(K - w t), k =
/// sin(pi / 4), w = sqrt(g / l), so x = l sin phi = 2 l k sn dn and
/// y = -l cos phi = -l (1 - 2 k^2 sn^2).
pub fn pendulum_position(t: f64, l: f64, g: f64) -> [f64; 2] {
    let m = 0.5f64;
    let k = m.sqrt();
    let (sn, dn) = sn_dn(quarter_period(m) - (g / l).sqrt() * t, m);
    [2.0 * l * k * sn * dn, -l * (1.0 - 2.0 * m * sn * sn)]
}

/// The largest distance [m] over the rows of A01's mass from the closed
/// form.
pub fn a01_error(r: &AnalysisResult) -> f64 {
    let (t, x, y) = (
        column(r, "time_s"),
        column(r, "p1.position_world_x_m"),
        column(r, "p1.position_world_y_m"),
    );
    (0..t.len())
        .map(|k| {
            let p = pendulum_position(t[k], 1.0, 9.81);
            (x[k] - p[0]).hypot(y[k] - p[1])
        })
        .fold(0.0, f64::max)
}

/// The reference solution of the test set for IVP solvers (F. Mazzia and
/// C. Magherini, University of Bari, problem "andrews", after Hairer and
/// Wanner, "Solving ODEs II", VII.7): beta, theta, gamma, phi, delta,
/// omega, epsilon [rad] at t = 0.03 s, computed by PSIDE at rtol = atol =
/// 1e-14.
pub const ANDREWS_AT_0_03: [f64; 7] = [
    0.1581077119629904e+2,
    -0.1575637105984298e+2,
    0.4082224013073101e-1,
    -0.5347301163226948e+0,
    0.5244099658805304e+0,
    0.5347301163226948e+0,
    0.1048080741042263e+1,
];

/// The seven angles of the test set from the planar joints' absolute
/// angles, at row `k`.
pub fn andrews_angles(r: &AnalysisResult, k: usize) -> [f64; 7] {
    let a = |body: &str| column(r, &format!("{body}_in_plane.rotation_rad"))[k];
    let beta = a("crank_of");
    let delta = a("link_ag");
    let epsilon = a("link_ah");
    [
        beta,
        a("link_fe") - beta,
        a("triangle_bde"),
        a("link_ge") - delta,
        delta,
        a("link_he") - epsilon,
        epsilon,
    ]
}

/// The largest error [rad] of the seven angles at t = 0.03 s, and the
/// row's time.
pub fn a03_error(r: &AnalysisResult) -> (f64, f64) {
    let t = column(r, "time_s");
    let k = t
        .iter()
        .position(|&x| (x - 0.03).abs() < 1e-12)
        .expect("a row at 0.03 s");
    let got = andrews_angles(r, k);
    let e = got
        .iter()
        .zip(ANDREWS_AT_0_03)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    (e, t[k])
}

/// The stiff flyball governor in its minimal coordinates: the rods' angle
/// below the horizontal theta (both alike, by the symmetry of a half turn
/// about the shaft that the initial state has), the slider's height s and
/// the shaft's angle, cyclic: its momentum p = J(theta) w is constant. With
/// A the rods' and balls' inertia about their hinges and J(theta) the
/// whole governor's about the shaft,
/// A theta'' = J'(theta) w^2 / 2 - dV/dtheta - 2 F dl/dtheta,
/// m s'' = -m g - 2 F dl/ds, F = k (l - l0) + c l' the tension of each
/// spring of length l.
pub struct Governor {
    rod: f64,
    rod_long: f64,
    rod_across: f64,
    ball: f64,
    slider: f64,
    fixed_inertia: f64,
    offset: f64,
    length: f64,
    top: f64,
    k: f64,
    c: f64,
    free: f64,
    g: f64,
}

impl Governor {
    pub fn benchmark() -> Governor {
        let rho = 3000.0;
        let rod = rho * 1.0 * 0.01 * 0.01;
        let slider = rho * 0.1f64.powi(3);
        Governor {
            rod,
            rod_long: rod * 2.0 * 0.01 * 0.01 / 12.0,
            rod_across: rod * (1.0 + 0.01 * 0.01) / 12.0,
            ball: 5.0,
            slider,
            // The shaft's and the slider's inertias about the axis.
            fixed_inertia: rod * 2.0 * 0.01 * 0.01 / 12.0 + slider * 2.0 * 0.01 / 12.0,
            offset: 0.05,
            length: 1.0,
            top: 1.0,
            k: 8e5,
            c: 4e4,
            free: 0.5,
            g: 9.81,
        }
    }

    /// J(theta) and its derivative.
    pub fn axial_inertia(&self, th: f64) -> (f64, f64) {
        let (s, c) = th.sin_cos();
        let (a, l) = (self.offset, self.length);
        let rod_arm = a + l / 2.0 * c;
        let ball_arm = a + l * c;
        let j = self.fixed_inertia
            + 2.0
                * (self.rod_long * s * s
                    + self.rod_across * c * c
                    + self.rod * rod_arm * rod_arm
                    + self.ball * ball_arm * ball_arm);
        let dj = 2.0
            * (2.0 * (self.rod_long - self.rod_across) * s * c
                - self.rod * l * s * rod_arm
                - 2.0 * self.ball * l * s * ball_arm);
        (j, dj)
    }

    /// d/dt of (theta, theta', s, s') at momentum `p` about the shaft.
    pub fn rates(&self, y: [f64; 4], p: f64) -> [f64; 4] {
        let [th, thd, s, sd] = y;
        let l = self.length;
        let (sin, cos) = th.sin_cos();
        let hinge_inertia = 2.0 * (self.rod_across + self.rod * l * l / 4.0 + self.ball * l * l);
        let (j, dj) = self.axial_inertia(th);
        let w = p / j;
        let dx = l / 2.0 * cos;
        let dz = self.top - l / 2.0 * sin - s;
        let len = dx.hypot(dz);
        let dl_dth = (-dx * l / 2.0 * sin - dz * l / 2.0 * cos) / len;
        let dl_ds = -dz / len;
        let tension = self.k * (len - self.free) + self.c * (dl_dth * thd + dl_ds * sd);
        let dv_dth = -(2.0 * self.rod * l / 2.0 + 2.0 * self.ball * l) * self.g * cos;
        let thdd = (0.5 * dj * w * w - dv_dth - 2.0 * tension * dl_dth) / hinge_inertia;
        let sdd = (-self.slider * self.g - 2.0 * tension * dl_ds) / self.slider;
        [thd, thdd, sd, sdd]
    }

    /// s at the times 0, dt_out, ..., by classical RK4 at `h` [s] from
    /// theta = 30 degrees, s = 0.5 m, at rest relative to the shaft turning
    /// at 2 pi rad/s.
    pub fn slider_height(&self, h: f64, dt_out: f64, rows: usize) -> Vec<f64> {
        let th0 = PI / 6.0;
        let p = self.axial_inertia(th0).0 * 2.0 * PI;
        let mut y = [th0, 0.0, 0.5, 0.0];
        let per_row = (dt_out / h).round() as usize;
        assert!((per_row as f64 * h - dt_out).abs() < 1e-15);
        let mut out = vec![y[2]];
        let add = |y: [f64; 4], k: [f64; 4], f: f64| [0, 1, 2, 3].map(|i| y[i] + f * k[i]);
        for _ in 1..rows {
            for _ in 0..per_row {
                let k1 = self.rates(y, p);
                let k2 = self.rates(add(y, k1, h / 2.0), p);
                let k3 = self.rates(add(y, k2, h / 2.0), p);
                let k4 = self.rates(add(y, k3, h), p);
                y = [0, 1, 2, 3]
                    .map(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
            }
            out.push(y[2]);
        }
        out
    }
}

/// The reference s at the file's 1001 rows (every 0.01 s over 10 s), at
/// h = 1e-5 s; its own error is bounded by comparing with h = 2e-5 s.
pub fn a05_reference() -> Vec<f64> {
    let g = Governor::benchmark();
    let fine = g.slider_height(1e-5, 0.01, 1001);
    let coarse = g.slider_height(2e-5, 0.01, 1001);
    let own = fine
        .iter()
        .zip(&coarse)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    // RK4: the error at h is 1/15 of the difference from 2h.
    assert!(own < 1e-11, "the reference's steps change it by {own} m");
    fine
}

/// The largest difference [m] over the rows of the slider's height from
/// the reference.
pub fn a05_error(r: &AnalysisResult, reference: &[f64]) -> f64 {
    let s = column(r, "slider.translation_m");
    assert_eq!(s.len(), reference.len());
    s.iter()
        .zip(reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

/// The A02 N-four-bar in its minimal coordinate: the bars' common angle
/// theta from the vertical (B0, the top of bar 0, at (sin theta, cos
/// theta) m), with ((N + 1) / 3 + N) theta'' = g ((N + 1) / 2 + N) sin
/// theta from the bars' rotation about their pivots (m L^2 / 3 each) and
/// the couplers' translation at the bars' tip speed; theta = 0, theta' =
/// 1 rad/s at the start. Classical Runge-Kutta at 1e-5 s (error below
/// 1e-12 m here). B0's position [m] at each of `times`.
pub fn a02_reference(n: usize, times: &[f64]) -> Vec<[f64; 2]> {
    a02_minimal_coordinate(n, times, 0.0)
        .into_iter()
        .map(|[th, _]| [th.sin(), th.cos()])
        .collect()
}

/// The mechanism's inertia [kg m^2] about the minimal coordinate and its
/// energy [J] at angle `theta` and rate `rate` (potential zero with the
/// bars level), for `n` windows of the A02 file.
pub fn a02_energy(n: usize, theta: f64, rate: f64) -> f64 {
    let n = n as f64;
    let inertia = (n + 1.0) / 3.0 + n;
    0.5 * inertia * rate * rate + 9.81 * ((n + 1.0) / 2.0 + n) * theta.cos()
}

/// The minimal coordinate of [`a02_reference`], with a viscous damping
/// `damping` [1/s] added (`theta'' = k sin theta - damping theta'`):
/// theta and theta' at each of `times`.
pub fn a02_minimal_coordinate(n: usize, times: &[f64], damping: f64) -> Vec<[f64; 2]> {
    let n = n as f64;
    let k = 9.81 * ((n + 1.0) / 2.0 + n) / ((n + 1.0) / 3.0 + n);
    let f = |th: f64, om: f64| (om, k * th.sin() - damping * om);
    let (mut t, mut th, mut om) = (0.0, 0.0_f64, 1.0);
    let mut out = Vec::new();
    for &t_out in times {
        while t_out - t > 1e-12 {
            let h = (t_out - t).min(1e-5);
            let (k1t, k1o) = f(th, om);
            let (k2t, k2o) = f(th + 0.5 * h * k1t, om + 0.5 * h * k1o);
            let (k3t, k3o) = f(th + 0.5 * h * k2t, om + 0.5 * h * k2o);
            let (k4t, k4o) = f(th + h * k3t, om + h * k3o);
            th += h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
            om += h / 6.0 * (k1o + 2.0 * k2o + 2.0 * k3o + k4o);
            t += h;
        }
        out.push([th, om]);
    }
    out
}

/// The largest distance [m] over the rows of B0 from the minimal
/// coordinate of [`a02_reference`] with `n` windows: B0 is twice the
/// centre of bar 0 (`bar_0.position_world_*` of the files' body poses),
/// whose foot is pinned at the origin.
pub fn a02_error(r: &AnalysisResult, n: usize) -> f64 {
    let (t, x, y) = (
        column(r, "time_s"),
        column(r, "bar_0.position_world_x_m"),
        column(r, "bar_0.position_world_y_m"),
    );
    let reference = a02_reference(n, &t);
    (0..t.len())
        .map(|k| (2.0 * x[k] - reference[k][0]).hypot(2.0 * y[k] - reference[k][1]))
        .fold(0.0, f64::max)
}
