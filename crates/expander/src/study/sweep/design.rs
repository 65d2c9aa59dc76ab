//! What a sweep varies and its cases: `--vary PATH=START:STOP:N` (N values
//! evenly spaced, both ends included), `--vary PATH=v1,v2,...` (a list),
//! `--vary PATH=START:STOP` (a range for a Latin hypercube). Several axes
//! make the full grid, the first axis varying slowest; case `c` of a grid of
//! counts n_0, n_1, ... takes value i_k of axis k where
//! c = ((i_0 n_1 + i_1) n_2 + i_2) ... . Cases are numbered from 0.

use super::lhs::latin_hypercube;
use super::SweepError;
use crate::error::num;
use crate::params::{unit_of, ValueKind};
use crate::ExpanderParams;
use serde::{Deserialize, Serialize};

/// The most cases a sweep may have (a grid's product of counts, or samples).
pub const MAX_CASES: usize = 10_000_000;

/// The table of parameters a constant-speed revolution does not read.
const UNUSED_BY_A_REVOLUTION: &str = "free_running.";

/// How the values of one axis are given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Spread {
    /// `START:STOP:N`: N >= 2 values evenly spaced from START to STOP (either
    /// order), both included exactly.
    Linear { start: f64, stop: f64, count: usize },
    /// `v1,v2,...`: the values as given, in their order.
    List { values: Vec<f64> },
    /// `START:STOP`: a range sampled by a Latin hypercube.
    Range { start: f64, stop: f64 },
}

/// One varied parameter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// The parameter's TOML path (`operation.speed_rpm`).
    pub path: String,
    /// Its SI unit (from the name's suffix; `1` for dimensionless values).
    pub unit: String,
    /// Its values.
    #[serde(flatten)]
    pub spread: Spread,
}

fn number(text: &str, what: &str) -> Result<f64, String> {
    let t = text.trim();
    if t.is_empty() {
        return Err(format!("{what} is empty"));
    }
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("{what} `{t}` is not a finite number")),
        Err(_) => Err(format!("{what} `{t}` is not a number")),
    }
}

impl Axis {
    /// Reads `PATH=START:STOP:N`, `PATH=START:STOP` or `PATH=v1,v2,...`; the
    /// path must be one of `base`'s (else the error suggests the nearest),
    /// and a whole-number path takes whole numbers only.
    pub fn parse(arg: &str, base: &ExpanderParams) -> Result<Self, SweepError> {
        let fail = |reason: String| SweepError::Vary {
            arg: arg.to_string(),
            reason,
        };
        let Some((path, spec)) = arg.split_once('=') else {
            return Err(fail(
                "expected PATH=START:STOP:N, PATH=START:STOP or PATH=v1,v2,...".into(),
            ));
        };
        let path = path.trim();
        let kind = base.kind_of(path).map_err(|e| fail(e.to_string()))?;
        if path.starts_with(UNUSED_BY_A_REVOLUTION) {
            return Err(fail(format!(
                "`{path}` belongs to the free-running machine (`expander free`); the \
                 revolutions of a sweep run at constant speed and do not read it"
            )));
        }
        let unit = unit_of(path).unwrap_or("1").to_string();
        let spread = if spec.contains(':') {
            let parts: Vec<&str> = spec.split(':').collect();
            match parts[..] {
                [a, b] => Spread::Range {
                    start: number(a, "START").map_err(fail)?,
                    stop: number(b, "STOP").map_err(fail)?,
                },
                [a, b, n] => {
                    let count = match n.trim().parse::<usize>() {
                        Ok(c) if c > MAX_CASES => {
                            return Err(fail(format!(
                                "N = {c} values, more than the {MAX_CASES} cases a sweep may have"
                            )))
                        }
                        Ok(c) if c >= 2 => c,
                        Ok(c) => {
                            return Err(fail(format!(
                            "N = {c}: a range needs N >= 2 values (give one value as `{path}=v`)"
                        )))
                        }
                        Err(_) => {
                            return Err(fail(format!(
                                "N `{}` is not a whole number of values",
                                n.trim()
                            )))
                        }
                    };
                    Spread::Linear {
                        start: number(a, "START").map_err(fail)?,
                        stop: number(b, "STOP").map_err(fail)?,
                        count,
                    }
                }
                _ => {
                    return Err(fail(
                        "expected START:STOP:N or START:STOP, not more fields".into(),
                    ))
                }
            }
        } else {
            let values = spec
                .split(',')
                .enumerate()
                .map(|(k, v)| number(v, &format!("value {}", k + 1)))
                .collect::<Result<Vec<f64>, String>>()
                .map_err(fail)?;
            Spread::List { values }
        };
        let axis = Axis {
            path: path.to_string(),
            unit,
            spread,
        };
        if kind == ValueKind::Integer {
            if let Spread::Range { .. } = axis.spread {
                return Err(fail(format!(
                    "`{path}` is a whole number: a Latin hypercube samples real values only"
                )));
            }
            if let Some(v) = axis.values().into_iter().find(|v| v.fract() != 0.0) {
                return Err(fail(format!(
                    "`{path}` takes whole numbers, and these values include {}",
                    num(v)
                )));
            }
        }
        Ok(axis)
    }

    /// The number of values of a grid axis (0 for a range), without making them.
    pub fn count(&self) -> usize {
        match &self.spread {
            Spread::Linear { count, .. } => *count,
            Spread::List { values } => values.len(),
            Spread::Range { .. } => 0,
        }
    }

    /// The values of a grid axis (empty for a range).
    pub fn values(&self) -> Vec<f64> {
        match &self.spread {
            Spread::Linear { start, stop, count } => (0..*count)
                .map(|k| {
                    if k + 1 == *count {
                        *stop
                    } else {
                        start + (stop - start) * k as f64 / (count - 1) as f64
                    }
                })
                .collect(),
            Spread::List { values } => values.clone(),
            Spread::Range { .. } => Vec::new(),
        }
    }
}

/// How the cases are chosen from the axes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "mode", rename_all = "snake_case")]
pub enum Sampling {
    /// Every combination of the axes' values.
    Grid,
    /// `samples` points of a Latin hypercube over the axes' ranges, from
    /// `seed` ([`super::lhs`]).
    LatinHypercube { samples: usize, seed: u64 },
}

/// The axes and the sampling: the cases of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    pub axes: Vec<Axis>,
    pub sampling: Sampling,
    /// Per-axis values of a grid, or the hypercube's samples (`[case][axis]`).
    grid: Vec<Vec<f64>>,
    samples: Vec<Vec<f64>>,
    cases: usize,
}

impl Design {
    /// Checks that the axes make a sweep of this sampling: at least one, no
    /// path twice, ranges for a hypercube and values for a grid, at most
    /// [`MAX_CASES`] cases.
    pub fn new(axes: Vec<Axis>, sampling: Sampling) -> Result<Self, SweepError> {
        let bad = |m: String| Err(SweepError::Design(m));
        if axes.is_empty() {
            return bad("a sweep needs at least one --vary PATH=...".into());
        }
        for (k, a) in axes.iter().enumerate() {
            if axes[..k].iter().any(|b| b.path == a.path) {
                return bad(format!("`{}` is varied twice", a.path));
            }
        }
        let mut design = Design {
            axes,
            sampling: sampling.clone(),
            grid: Vec::new(),
            samples: Vec::new(),
            cases: 0,
        };
        match sampling {
            Sampling::Grid => {
                // Counted (as a real number, which a product of counts
                // cannot overflow) before any value is made.
                let mut cases = 1.0f64;
                for a in &design.axes {
                    if let Spread::Range { .. } = a.spread {
                        return bad(format!(
                            "`{}` is given as START:STOP: a grid needs START:STOP:N \
                             or a list (or ask for a Latin hypercube with --samples N)",
                            a.path
                        ));
                    }
                    cases *= a.count() as f64;
                }
                if cases > MAX_CASES as f64 {
                    let counts: Vec<String> =
                        design.axes.iter().map(|a| a.count().to_string()).collect();
                    return bad(format!(
                        "the grid has {} cases ({}), more than {MAX_CASES}",
                        case_count_text(cases),
                        counts.join(" x ")
                    ));
                }
                for a in &design.axes {
                    design.grid.push(a.values());
                }
                design.cases = cases as usize;
            }
            Sampling::LatinHypercube { samples, seed } => {
                if samples == 0 || samples > MAX_CASES {
                    return bad(format!(
                        "--samples {samples}: a Latin hypercube takes 1 to {MAX_CASES} samples"
                    ));
                }
                let mut ranges = Vec::new();
                for a in &design.axes {
                    match a.spread {
                        Spread::Range { start, stop } => ranges.push((start, stop)),
                        _ => {
                            return bad(format!(
                                "`{}`: with --samples every --vary is a range START:STOP",
                                a.path
                            ))
                        }
                    }
                }
                design.samples = latin_hypercube(&ranges, samples, seed);
                design.cases = samples;
            }
        }
        Ok(design)
    }

    /// Number of cases.
    pub fn case_count(&self) -> usize {
        self.cases
    }

    /// The varied values of case `case` (one per axis, in axis order).
    pub fn case_values(&self, case: usize) -> Vec<f64> {
        match self.sampling {
            Sampling::Grid => {
                let mut rest = case;
                let mut out = vec![0.0; self.grid.len()];
                for (k, values) in self.grid.iter().enumerate().rev() {
                    out[k] = values[rest % values.len()];
                    rest /= values.len();
                }
                out
            }
            Sampling::LatinHypercube { .. } => self.samples[case].clone(),
        }
    }

    /// The paths, in axis order.
    pub fn paths(&self) -> Vec<&str> {
        self.axes.iter().map(|a| a.path.as_str()).collect()
    }
}

/// A number of cases in words: exact up to 1e15, else as a power of ten
/// (`1e21`).
fn case_count_text(cases: f64) -> String {
    if cases < 1e15 {
        format!("{cases:.0}")
    } else {
        crate::error::short_number(cases, 6)
    }
}

/// Every `count`-th case from case `index - 1`: shard `index` of `count`
/// (1-based, as a Slurm array's task ids `1..=count`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// The whole sweep: shard 1 of 1.
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Reads `K/N` with 1 <= K <= N.
    pub fn parse(arg: &str) -> Result<Self, SweepError> {
        let fail = |reason: &str| SweepError::Shard {
            arg: arg.to_string(),
            reason: reason.to_string(),
        };
        let (k, n) = arg
            .split_once('/')
            .ok_or_else(|| fail("expected K/N, shard K of N (1 <= K <= N)"))?;
        let whole = |s: &str| s.trim().parse::<usize>().ok();
        let (Some(index), Some(count)) = (whole(k), whole(n)) else {
            return Err(fail("K and N must be whole numbers (K/N, 1 <= K <= N)"));
        };
        if count == 0 || index == 0 || index > count {
            return Err(fail(
                "K must be in 1..=N (shards are numbered from 1, as Slurm array tasks 1-N)",
            ));
        }
        Ok(Shard { index, count })
    }

    /// The cases of this shard among `total`, in order.
    pub fn cases(&self, total: usize) -> impl Iterator<Item = usize> {
        (self.index - 1..total).step_by(self.count)
    }

    /// Whether this is the whole sweep.
    pub fn is_whole(&self) -> bool {
        self.count == 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(arg: &str) -> Result<Axis, SweepError> {
        Axis::parse(arg, &ExpanderParams::default())
    }

    #[test]
    fn linear_axes_include_both_ends_and_lists_keep_their_order() {
        let a = axis("operation.speed_rpm=1000:6000:11").unwrap();
        assert_eq!(a.unit, "rpm");
        let v = a.values();
        assert_eq!(v.len(), 11);
        for (k, x) in v.iter().enumerate() {
            // 500 k + 1000 is exact in binary for these k
            assert_eq!(*x, 1000.0 + 500.0 * k as f64);
        }
        let down = axis("geometry.tilt_deg=20:10:3").unwrap().values();
        assert_eq!(down, [20.0, 15.0, 10.0]);
        let third = axis("geometry.tilt_deg=0.1:0.3:3").unwrap().values();
        assert_eq!((third[0], third[2]), (0.1, 0.3));
        let list = axis("operation.filling_deg=90, 15,45").unwrap().values();
        assert_eq!(list, [90.0, 15.0, 45.0]);
    }

    #[test]
    fn bad_arguments_name_the_argument_and_the_fault() {
        for (arg, fault) in [
            ("operation.speed_rpm", "expected PATH="),
            (
                "operation.sped_rpm=1:2:3",
                "did you mean `operation.speed_rpm`",
            ),
            ("operation.speed_rpm=1000:6000:1", "N >= 2"),
            (
                "operation.speed_rpm=1000:6000:x",
                "N `x` is not a whole number",
            ),
            ("operation.speed_rpm=1000:6000:2.5", "N `2.5`"),
            ("operation.speed_rpm=a:6000:3", "START `a` is not a number"),
            (
                "operation.speed_rpm=1000:inf:3",
                "STOP `inf` is not a finite number",
            ),
            ("operation.speed_rpm=1:2:3:4", "not more fields"),
            ("operation.speed_rpm=", "value 1 is empty"),
            ("operation.speed_rpm=1000,,2000", "value 2 is empty"),
            (
                "operation.speed_rpm=1000,nan",
                "value 2 `nan` is not a finite",
            ),
            ("geometry.piston_count=3:7:4", "whole numbers"),
            ("geometry.piston_count=3,4.5", "4.5"),
            ("geometry.piston_count=3:7", "Latin hypercube"),
            ("free_running.revolutions=1,2", "do not read it"),
        ] {
            let e = axis(arg).unwrap_err().to_string();
            assert!(
                e.starts_with(&format!("--vary `{arg}`: ")) && e.contains(fault),
                "{arg}: {e}"
            );
        }
        assert_eq!(
            axis("geometry.piston_count=3:7:5").unwrap().values(),
            [3.0, 4.0, 5.0, 6.0, 7.0]
        );
    }

    #[test]
    fn grid_cases_vary_the_first_axis_slowest() {
        let a = axis("operation.speed_rpm=1000:3000:3").unwrap();
        let b = axis("operation.filling_deg=15,45").unwrap();
        let d = Design::new(vec![a, b], Sampling::Grid).unwrap();
        assert_eq!(d.case_count(), 6);
        let all: Vec<Vec<f64>> = (0..6).map(|c| d.case_values(c)).collect();
        assert_eq!(
            all,
            [
                [1000.0, 15.0],
                [1000.0, 45.0],
                [2000.0, 15.0],
                [2000.0, 45.0],
                [3000.0, 15.0],
                [3000.0, 45.0]
            ]
        );
    }

    #[test]
    fn designs_refuse_what_is_not_a_sweep() {
        let a = || axis("operation.speed_rpm=1000:3000:3").unwrap();
        let r = || axis("operation.speed_rpm=1000:3000").unwrap();
        let msg = |d: Result<Design, SweepError>| d.unwrap_err().to_string();
        assert!(msg(Design::new(vec![], Sampling::Grid)).contains("at least one"));
        assert!(msg(Design::new(vec![a(), a()], Sampling::Grid)).contains("twice"));
        assert!(msg(Design::new(vec![r()], Sampling::Grid)).contains("START:STOP:N"));
        let lhs = |samples| Sampling::LatinHypercube { samples, seed: 1 };
        assert!(msg(Design::new(vec![a()], lhs(4))).contains("range START:STOP"));
        assert!(msg(Design::new(vec![r()], lhs(0))).contains("1 to"));
        let rpm = axis("operation.speed_rpm=1000:3000:100000").unwrap();
        let tilt = axis("geometry.tilt_deg=10:30:100000").unwrap();
        let e = msg(Design::new(vec![rpm, tilt], Sampling::Grid));
        assert!(e.contains("10000000000 cases"), "{e}");
        // a count beyond the limit is refused before its values are made
        let e = axis("operation.speed_rpm=1000:6000:100000000000")
            .unwrap_err()
            .to_string();
        assert!(e.contains("N = 100000000000 values, more than"), "{e}");
        // three axes of 1e7 values: 1e21 cases, not a wrapped integer
        let big = |path: &str| axis(&format!("{path}=10:20:10000000")).unwrap();
        let three = [
            "operation.speed_rpm",
            "operation.filling_deg",
            "geometry.tilt_deg",
        ];
        let e = msg(Design::new(three.map(big).to_vec(), Sampling::Grid));
        assert!(e.contains("the grid has 1e21 cases"), "{e}");
    }

    #[test]
    fn shards_split_the_cases_without_overlap() {
        assert_eq!(Shard::parse("2/3").unwrap(), Shard { index: 2, count: 3 });
        for bad in ["0/3", "4/3", "1/0", "a/3", "3", "1/2/3", "-1/3"] {
            let e = Shard::parse(bad).unwrap_err().to_string();
            assert!(e.starts_with(&format!("--shard `{bad}`")), "{e}");
        }
        let total = 11;
        let mut seen: Vec<usize> = (1..=3)
            .flat_map(|k| Shard { index: k, count: 3 }.cases(total))
            .collect();
        seen.sort();
        assert_eq!(seen, (0..total).collect::<Vec<_>>());
        assert_eq!(
            Shard { index: 2, count: 3 }
                .cases(total)
                .collect::<Vec<_>>(),
            [1, 4, 7, 10]
        );
        assert_eq!(Shard { index: 5, count: 5 }.cases(3).count(), 0);
    }
}
