//! Latin hypercube samples, reproducible from a seed on every platform.
//!
//! The generator is ChaCha8 (the `chacha20` crate) keyed with the seed's 8
//! little-endian bytes followed by 24 zero bytes, stream 0; the rest is
//! spelled out here so that the samples depend on nothing but that stream:
//!
//! * for each axis in turn, a permutation of the strata 0..N by
//!   Fisher-Yates (for i = N-1 down to 1, swap i with j uniform in 0..=i,
//!   j drawn by rejection from `next_u64`);
//! * then for each sample s, a uniform u in [0, 1) from the top 53 bits of
//!   `next_u64`, and the value START + (perm[s] + u) / N (STOP - START).
//!
//! So each of the N equal strata of every axis holds exactly one sample.

use chacha20::rand_core::{Rng, SeedableRng};
use chacha20::ChaCha8Rng;

/// The generator of `seed`.
fn generator(seed: u64) -> ChaCha8Rng {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    ChaCha8Rng::from_seed(key)
}

/// Uniform in 0..n (n >= 1), unbiased: draws below the largest multiple of
/// n that fits in 2^64 are kept.
fn below(rng: &mut ChaCha8Rng, n: u64) -> u64 {
    let zone = u64::MAX - u64::MAX % n;
    loop {
        let x = rng.next_u64();
        if x < zone {
            return x % n;
        }
    }
}

/// Uniform in [0, 1) on the 2^53 doubles k 2^-53.
fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// `samples` points over the `(start, stop)` ranges, `[sample][axis]`.
pub fn latin_hypercube(ranges: &[(f64, f64)], samples: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = generator(seed);
    let n = samples;
    let mut out = vec![Vec::with_capacity(ranges.len()); n];
    for &(start, stop) in ranges {
        let mut perm: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let j = below(&mut rng, i as u64 + 1) as usize;
            perm.swap(i, j);
        }
        let (lo, hi) = (start.min(stop), start.max(stop));
        for (s, row) in out.iter_mut().enumerate() {
            let t = (perm[s] as f64 + unit(&mut rng)) / n as f64;
            row.push((start + t * (stop - start)).clamp(lo, hi));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each of the N strata of each axis holds one sample: sorted, sample k
    /// lies in stratum k (within rounding of the stratum's edges).
    #[test]
    fn every_stratum_of_every_axis_holds_one_sample() {
        let ranges = [(1000.0, 6000.0), (90.0, 15.0), (0.0, 1e-3)];
        for n in [1, 2, 7, 50] {
            let s = latin_hypercube(&ranges, n, 42);
            assert_eq!(s.len(), n);
            for (a, &(start, stop)) in ranges.iter().enumerate() {
                let (lo, hi) = (start.min(stop), start.max(stop));
                let mut v: Vec<f64> = s.iter().map(|r| r[a]).collect();
                v.sort_by(f64::total_cmp);
                let w = (hi - lo) / n as f64;
                for (k, x) in v.iter().enumerate() {
                    let eps = 1e-12 * (hi - lo);
                    assert!(
                        *x >= lo + k as f64 * w - eps && *x <= lo + (k + 1) as f64 * w + eps,
                        "axis {a}, n {n}: sample {x} not in stratum {k}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_seed_gives_the_same_samples_and_another_seed_others() {
        let r = [(0.0, 1.0), (-5.0, 5.0)];
        assert_eq!(latin_hypercube(&r, 20, 7), latin_hypercube(&r, 20, 7));
        assert_ne!(latin_hypercube(&r, 20, 7), latin_hypercube(&r, 20, 8));
    }

    /// The draws are uniform: over 60 000 draws of `below(3)` each value's
    /// count is within 5 standard deviations (sqrt(n p (1 - p)) = 115) of
    /// 20 000, and `unit` has mean 1/2 within 5 sigma (sigma = 1/sqrt(12 n)).
    #[test]
    fn draws_are_uniform() {
        let mut rng = generator(3);
        let mut counts = [0usize; 3];
        for _ in 0..60_000 {
            counts[below(&mut rng, 3) as usize] += 1;
        }
        for c in counts {
            assert!((c as f64 - 20_000.0).abs() < 5.0 * 115.5, "{counts:?}");
        }
        let n = 100_000;
        let mean = (0..n).map(|_| unit(&mut rng)).sum::<f64>() / n as f64;
        assert!(
            (mean - 0.5).abs() < 5.0 / (12.0 * n as f64).sqrt(),
            "{mean}"
        );
    }
}
