//! Tables of a function of one variable (a coordinate against time, a force
//! against a crank angle): piecewise-linear or natural cubic-spline
//! interpolation, evaluated with its derivatives so that drivers get their
//! rates and accelerations and dual numbers their exact derivatives.
//!
//! Beyond its ends a table continues along its end tangent (a natural
//! spline's second derivative is zero there, so the continuation keeps it
//! twice continuously differentiable). A periodic table covers one period:
//! its last abscissa is the first plus the period and its last value equals
//! the first; any abscissa is reduced into that period.

use super::real::Real;
use thiserror::Error;

/// How a table interpolates between its points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    /// Straight lines between the points (continuous value only).
    Linear,
    /// The natural cubic spline (zero second derivative at both ends):
    /// continuous value, slope and curvature.
    CubicSpline,
}

/// Why a table cannot be made.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TableError {
    /// No points at all.
    #[error("is empty")]
    Empty,
    /// One point gives no slope.
    #[error("has {count} point; at least 2 are needed")]
    TooFewPoints {
        /// The number of points.
        count: usize,
    },
    /// Abscissae and values differ in number.
    #[error("has {x} abscissae but {y} values")]
    LengthMismatch {
        /// Number of abscissae.
        x: usize,
        /// Number of values.
        y: usize,
    },
    /// A non-finite entry.
    #[error("has a non-finite entry at index {index}")]
    NonFinite {
        /// The entry's index.
        index: usize,
    },
    /// Abscissae must increase strictly.
    #[error("abscissae must increase strictly: x[{index}] = {value} does not exceed x[{previous_index}] = {previous}", previous_index = .index - 1)]
    NotIncreasing {
        /// The first offending index.
        index: usize,
        /// Its value.
        value: f64,
        /// The value before it.
        previous: f64,
    },
    /// A periodic table's ends differ.
    #[error("is periodic but its last value {last} differs from its first {first}")]
    PeriodicEnds {
        /// The first value.
        first: f64,
        /// The last value.
        last: f64,
    },
}

/// A tabulated function `y(x)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the points (zero for linear interpolation).
    curvature: Vec<f64>,
    interpolation: Interpolation,
    periodic: bool,
}

impl Table {
    /// A table through the points `(x[k], y[k])`, `x` strictly increasing.
    pub fn new(
        x: Vec<f64>,
        y: Vec<f64>,
        interpolation: Interpolation,
        periodic: bool,
    ) -> Result<Self, TableError> {
        if x.len() != y.len() {
            return Err(TableError::LengthMismatch {
                x: x.len(),
                y: y.len(),
            });
        }
        match x.len() {
            0 => return Err(TableError::Empty),
            1 => return Err(TableError::TooFewPoints { count: 1 }),
            _ => {}
        }
        if let Some(index) = (0..x.len()).find(|&k| !(x[k].is_finite() && y[k].is_finite())) {
            return Err(TableError::NonFinite { index });
        }
        if let Some(index) = (1..x.len()).find(|&k| x[k] <= x[k - 1]) {
            return Err(TableError::NotIncreasing {
                index,
                value: x[index],
                previous: x[index - 1],
            });
        }
        let (first, last) = (y[0], y[y.len() - 1]);
        if periodic && first != last {
            return Err(TableError::PeriodicEnds { first, last });
        }
        let curvature = match interpolation {
            Interpolation::Linear => vec![0.0; x.len()],
            Interpolation::CubicSpline => natural_spline_curvature(&x, &y),
        };
        Ok(Table {
            x,
            y,
            curvature,
            interpolation,
            periodic,
        })
    }

    /// The abscissae.
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// The values.
    pub fn y(&self) -> &[f64] {
        &self.y
    }
    /// The interpolation.
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }
    /// Whether the table repeats with period `x[last] - x[0]`.
    pub fn periodic(&self) -> bool {
        self.periodic
    }

    /// The value and its first three derivatives at `x`.
    pub fn eval(&self, x: f64) -> [f64; 4] {
        let n = self.x.len();
        let (x0, xn) = (self.x[0], self.x[n - 1]);
        let x = if self.periodic {
            let period = xn - x0;
            let r = x0 + (x - x0).rem_euclid(period);
            if r >= xn {
                x0
            } else {
                r
            }
        } else {
            x
        };
        if x < x0 || x > xn {
            // Continue along the end tangent.
            let end = if x < x0 { 0 } else { n - 1 };
            let seg = if x < x0 { 0 } else { n - 2 };
            let [value, slope, _, _] = self.segment(seg, self.x[end]);
            return [value + slope * (x - self.x[end]), slope, 0.0, 0.0];
        }
        // The segment [x_k, x_k+1] holding x.
        let k = self.x.partition_point(|&xi| xi <= x).clamp(1, n - 1) - 1;
        self.segment(k, x)
    }

    /// The value at `x` as a scalar carrying the derivative along `x`.
    pub fn eval_real<S: Real>(&self, x: S) -> S {
        let [value, slope, _, _] = self.eval(x.re());
        x.lift(value, slope)
    }

    /// Value and derivatives on segment k at x.
    fn segment(&self, k: usize, x: f64) -> [f64; 4] {
        let (xa, xb, ya, yb) = (self.x[k], self.x[k + 1], self.y[k], self.y[k + 1]);
        let h = xb - xa;
        let (ma, mb) = (self.curvature[k], self.curvature[k + 1]);
        let a = (xb - x) / h;
        let b = (x - xa) / h;
        let value = a * ya + b * yb + ((a * a * a - a) * ma + (b * b * b - b) * mb) * h * h / 6.0;
        let slope =
            (yb - ya) / h + (-(3.0 * a * a - 1.0) * ma + (3.0 * b * b - 1.0) * mb) * h / 6.0;
        let curvature = a * ma + b * mb;
        let jerk = (mb - ma) / h;
        [value, slope, curvature, jerk]
    }
}

/// Second derivatives of the natural cubic spline through the points (the
/// tridiagonal system of the slope continuity, solved by elimination).
fn natural_spline_curvature(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    // Rows k = 1..n-2: h_{k-1} m_{k-1} + 2 (h_{k-1} + h_k) m_k + h_k m_{k+1} = 6 (s_k - s_{k-1}).
    let mut diag = vec![0.0; n];
    let mut rhs = vec![0.0; n];
    for k in 1..n - 1 {
        let (h0, h1) = (x[k] - x[k - 1], x[k + 1] - x[k]);
        diag[k] = 2.0 * (h0 + h1);
        rhs[k] = 6.0 * ((y[k + 1] - y[k]) / h1 - (y[k] - y[k - 1]) / h0);
    }
    for k in 2..n - 1 {
        let sub = x[k] - x[k - 1];
        let w = sub / diag[k - 1];
        diag[k] -= w * sub;
        rhs[k] -= w * rhs[k - 1];
    }
    for k in (1..n - 1).rev() {
        let sup = x[k + 1] - x[k];
        m[k] = (rhs[k] - sup * m[k + 1]) / diag[k];
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The defining properties of the natural spline: it passes through the
    /// points, its slope and curvature are continuous at the interior points
    /// (compared 1e-9 either side: the jump allowed is the change of a
    /// continuous derivative over 2e-9 with curvatures of order 2), its
    /// curvature is zero at the ends, and its derivatives are those of its
    /// values (central differences, error O(h^2) = 1e-10).
    #[test]
    fn spline_interpolates_with_continuous_slope_and_curvature() {
        let x: Vec<f64> = vec![0.0, 0.3, 1.0, 1.4, 2.5, 3.0];
        let y: Vec<f64> = x.iter().map(|v| (1.3 * v).sin()).collect();
        let t = Table::new(x.clone(), y.clone(), Interpolation::CubicSpline, false).unwrap();
        for k in 0..x.len() {
            assert!((t.eval(x[k])[0] - y[k]).abs() < 1e-15);
        }
        let e = 1e-9;
        for &xk in &x[1..x.len() - 1] {
            let (l, r) = (t.eval(xk - e), t.eval(xk + e));
            assert!((l[1] - r[1]).abs() < 1e-7, "slope jump at {xk}");
            assert!((l[2] - r[2]).abs() < 1e-7, "curvature jump at {xk}");
        }
        assert!(t.eval(0.0)[2].abs() < 1e-14 && t.eval(3.0)[2].abs() < 1e-12);
        // Derivatives against central differences inside a segment.
        let h = 1e-5;
        let at = 1.2;
        let d = (t.eval(at + h)[0] - t.eval(at - h)[0]) / (2.0 * h);
        assert!((t.eval(at)[1] - d).abs() < 1e-8);
        let d2 = (t.eval(at + h)[1] - t.eval(at - h)[1]) / (2.0 * h);
        assert!((t.eval(at)[2] - d2).abs() < 1e-7);
    }

    /// A line is reproduced by both interpolations, also beyond the ends.
    #[test]
    fn lines_are_exact_and_continue_beyond_the_ends() {
        let x = vec![-1.0, 0.5, 2.0, 4.0];
        let y: Vec<f64> = x.iter().map(|v| 3.0 * v - 2.0).collect();
        for i in [Interpolation::Linear, Interpolation::CubicSpline] {
            let t = Table::new(x.clone(), y.clone(), i, false).unwrap();
            for at in [-3.0, -1.0, 0.0, 1.7, 4.0, 6.5] {
                let [v, s, c, _] = t.eval(at);
                assert!((v - (3.0 * at - 2.0)).abs() < 1e-13, "{i:?} {at}");
                assert!((s - 3.0).abs() < 1e-13 && c.abs() < 1e-13);
            }
        }
    }

    /// A periodic table repeats with its span.
    #[test]
    fn periodic_tables_repeat() {
        let x = vec![0.0, 1.0, 2.0, 4.0];
        let y = vec![1.0, 3.0, -2.0, 1.0];
        let t = Table::new(x, y, Interpolation::Linear, true).unwrap();
        for at in [0.3, 1.5, 3.9] {
            assert!((t.eval(at)[0] - t.eval(at + 8.0)[0]).abs() < 1e-12);
            assert!((t.eval(at)[0] - t.eval(at - 4.0)[0]).abs() < 1e-12);
        }
        assert_eq!(t.eval(4.0)[0], 1.0);
    }

    #[test]
    fn bad_tables_are_refused() {
        let t = |x: Vec<f64>, y: Vec<f64>, p| Table::new(x, y, Interpolation::CubicSpline, p);
        assert_eq!(t(vec![], vec![], false), Err(TableError::Empty));
        assert_eq!(
            t(vec![1.0], vec![1.0], false),
            Err(TableError::TooFewPoints { count: 1 })
        );
        assert_eq!(
            t(vec![1.0, 2.0], vec![1.0], false),
            Err(TableError::LengthMismatch { x: 2, y: 1 })
        );
        assert_eq!(
            t(vec![1.0, 1.0], vec![1.0, 2.0], false)
                .unwrap_err()
                .to_string(),
            "abscissae must increase strictly: x[1] = 1 does not exceed x[0] = 1"
        );
        assert_eq!(
            t(vec![0.0, 1.0], vec![1.0, 2.0], true),
            Err(TableError::PeriodicEnds {
                first: 1.0,
                last: 2.0
            })
        );
        assert_eq!(
            t(vec![0.0, f64::NAN], vec![1.0, 2.0], false),
            Err(TableError::NonFinite { index: 1 })
        );
    }
}
