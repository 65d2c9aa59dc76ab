//! A pendulum's period: the closed form of a rigid pendulum, and the one
//! measured from sampled angles.
#![allow(dead_code)]

/// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
pub fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut g) = (1.0, (1.0 - k * k).sqrt());
    for _ in 0..40 {
        let an = 0.5 * (a + g);
        g = (a * g).sqrt();
        a = an;
    }
    std::f64::consts::PI / (2.0 * a)
}

/// The period from samples `(time, angle)` of a swing through zero: twice
/// the time between its first two zero crossings, each interpolated
/// linearly (at the bottom the angle's second derivative vanishes, so the
/// error is O(theta''' dt^3)). `None` with fewer than two crossings.
pub fn period_from_zero_crossings(samples: &[(f64, f64)]) -> Option<f64> {
    let crossings: Vec<f64> = samples
        .windows(2)
        .filter(|w| w[0].1.signum() != w[1].1.signum())
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .collect();
    (crossings.len() >= 2).then(|| 2.0 * (crossings[1] - crossings[0]))
}
