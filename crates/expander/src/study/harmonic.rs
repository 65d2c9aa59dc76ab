//! The first harmonic of a transverse vector over a revolution: the part of
//! a bearing load that turns with the shaft, the part shaft counterweights
//! can cancel.
//!
//! With v = v_x + i v_y sampled at N equally spaced shaft angles phi_k, the
//! forward first harmonic is c_1 = (1/N) sum_k v(phi_k) e^{-i phi_k}: a load
//! c_1 e^{i phi} is a vector of constant length fixed in the shaft. For the
//! expander the load at phi + 2 pi / N_p is the load at phi turned by
//! 2 pi / N_p (N_p pistons), so its harmonics are k = 1 + N_p j: the
//! first, and the 1 - N_p, 1 + N_p, ... harmonics of the piston
//! reciprocation that no mass turning with the shaft can balance.

use multibody::Vec3;

/// The first harmonic being accumulated, one sample at a time.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FirstHarmonic {
    sum: [f64; 2],
    count: usize,
}

impl FirstHarmonic {
    /// Adds the sample `v` (its x and y) at shaft angle `phi_rad`.
    pub fn add(&mut self, phi_rad: f64, v: Vec3) {
        let (s, c) = phi_rad.sin_cos();
        // (v_x + i v_y)(cos phi - i sin phi)
        self.sum[0] += v.x * c + v.y * s;
        self.sum[1] += v.y * c - v.x * s;
        self.count += 1;
    }

    /// c_1 as (re, im): the load's x and y at phi = 0 [unit of the samples].
    pub fn amplitude(&self) -> [f64; 2] {
        let n = self.count.max(1) as f64;
        [self.sum[0] / n, self.sum[1] / n]
    }

    /// |c_1|, the magnitude of the load turning with the shaft.
    pub fn magnitude(&self) -> f64 {
        let [re, im] = self.amplitude();
        re.hypot(im)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// A sum of harmonics sampled at N points: the first harmonic's amplitude
    /// comes out exactly, the others (below N - 1) not at all.
    #[test]
    fn picks_the_forward_first_harmonic() {
        let c1 = [3.0, -1.5];
        let n = 36;
        let mut h = FirstHarmonic::default();
        for k in 0..n {
            let phi = TAU * k as f64 / n as f64;
            // c1 e^{i phi} + 2 e^{-4 i phi} + 0.7 e^{6 i phi} + a constant
            let re = c1[0] * phi.cos() - c1[1] * phi.sin()
                + 2.0 * (4.0 * phi).cos()
                + 0.7 * (6.0 * phi).cos()
                + 5.0;
            let im = c1[0] * phi.sin() + c1[1] * phi.cos() - 2.0 * (4.0 * phi).sin()
                + 0.7 * (6.0 * phi).sin();
            h.add(phi, Vec3::new(re, im, 9.0));
        }
        let [re, im] = h.amplitude();
        assert!(
            (re - c1[0]).abs() < 1e-14 && (im - c1[1]).abs() < 1e-14,
            "{re} {im}"
        );
        assert!((h.magnitude() - 3.0f64.hypot(1.5)).abs() < 1e-14);
    }
}
