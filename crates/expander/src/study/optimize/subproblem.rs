//! One trust-region subproblem: the figures' local models
//! ([`crate::study::local_model`]) around the current point, as a
//! second-order cone program solved by Clarabel.
//!
//! In the step du (scaled variables) the subproblem is
//!
//!   minimise   sum_i w_i t_i (or w_i t_i^2) + rho sum_l e_l
//!   subject to |v_k + J_k dx| <= t_i  for every piece k of a peak term i,
//!              each limit's pieces within its bound plus e_l |bound|, e_l >= 0,
//!              |du|_inf <= radius, 0 <= u + du <= 1,
//!
//! dx = (hi - lo) du: the epigraph form of a peak (t_i above every step's
//! value), with each vector linearised inside its length, so that a cone
//! (a bearing load that can reach zero) stays a cone and its tip is found
//! in one step. The limits enter with slacks e_l at the exact l1 penalty
//! rho, so that the subproblem always has a solution. What is not convex
//! this way (a peak maximised, a smallest value minimised) is linearised at
//! the step that gives the figure's value.

use super::{Problem, Relation};
use crate::study::local_model::{FigureModel, Piece};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

/// A row of the constraints: its (column, coefficient) entries and its
/// right-hand side.
type Row = (Vec<(usize, f64)>, f64);

/// How a figure enters the subproblem.
enum Shape {
    /// The largest of convex pieces (lengths, signed values): t >= each.
    Upper(Vec<Piece>),
    /// The smallest of signed pieces: t <= each.
    Lower(Vec<Piece>),
    /// The figure's value plus its gradient times dx.
    Linear { value: f64, gradient: Vec<f64> },
}

impl Shape {
    fn value_at(&self, dx: &[f64]) -> f64 {
        match self {
            Shape::Upper(p) => p
                .iter()
                .map(|p| p.scalar_at(dx))
                .fold(f64::NEG_INFINITY, f64::max),
            Shape::Lower(p) => p
                .iter()
                .map(|p| p.scalar_at(dx))
                .fold(f64::INFINITY, f64::min),
            Shape::Linear { value, gradient } => {
                value + gradient.iter().zip(dx).map(|(g, d)| g * d).sum::<f64>()
            }
        }
    }

    /// The linearisation of the piece that gives the figure's value.
    fn linear(model: &FigureModel) -> Shape {
        let p = &model.pieces[model.active()];
        Shape::Linear {
            value: p.scalar(),
            gradient: p.gradient(),
        }
    }
}

/// An objective term: `weight` (divided by the start's objective) times
/// the shape's value (or its square).
struct TermModel {
    weight: f64,
    squared: bool,
    shape: Shape,
}

/// A limit: the shape's value within `bound`, violations per `scale`.
struct LimitModel {
    relation: Relation,
    bound: f64,
    scale: f64,
    shape: Shape,
}

impl LimitModel {
    fn violation(&self, dx: &[f64]) -> f64 {
        let f = self.shape.value_at(dx);
        match self.relation {
            Relation::AtMost => (f - self.bound) / self.scale,
            Relation::AtLeast => (self.bound - f) / self.scale,
        }
    }
}

/// The subproblem at the current point.
pub(super) struct Subproblem {
    terms: Vec<TermModel>,
    limits: Vec<LimitModel>,
    /// hi - lo of each variable.
    ranges: Vec<f64>,
    /// The current point, scaled to [0, 1].
    u: Vec<f64>,
}

/// A step of the subproblem.
pub(super) struct Step {
    /// The step in the scaled variables.
    pub du: Vec<f64>,
    /// The model's merit at the point less at the step.
    pub predicted: f64,
    /// The model's largest scaled limit violation at the step.
    pub violation: f64,
}

/// The pieces that can be the largest (`sign` 1; the smallest, -1) of
/// `pieces` somewhere within a step of Euclidean length `reach` (in du,
/// through `ranges`), or pass `floor` (its mirror for -1): the
/// subproblem is the same without the others.
fn prune(pieces: &[Piece], ranges: &[f64], reach: f64, floor: f64, sign: f64) -> Vec<Piece> {
    let n = ranges.len();
    let bound = |p: &Piece| {
        let size: f64 = (p.jacobian.iter().enumerate())
            .map(|(k, j)| (j * ranges[k % n]).powi(2))
            .sum::<f64>()
            .sqrt();
        size * reach
    };
    let lowest = pieces
        .iter()
        .map(|p| sign * p.scalar() - bound(p))
        .fold(sign * floor, f64::max);
    pieces
        .iter()
        .filter(|p| sign * p.scalar() + bound(p) >= lowest)
        .cloned()
        .collect()
}

impl Subproblem {
    /// The subproblem of `problem` at the scaled point `u`, from the models
    /// of its figures (`models[f]` of `used[f]`), the objective divided by
    /// `scale`, for steps within `radius`.
    pub(super) fn new(
        problem: &Problem,
        used: &[&str],
        models: &[FigureModel],
        u: &[f64],
        scale: f64,
        radius: f64,
    ) -> Self {
        let ranges: Vec<f64> = problem
            .variables
            .iter()
            .map(|v| v.upper - v.lower)
            .collect();
        let reach = radius * (ranges.len() as f64).sqrt();
        let model_of = |name: &str| &models[used.iter().position(|u| *u == name).unwrap_or(0)];
        let all_norm = |m: &FigureModel| m.pieces.iter().all(|p| p.norm);
        let all_signed = |m: &FigureModel| m.pieces.iter().all(|p| !p.norm);
        let terms = problem
            .objective
            .iter()
            .map(|t| {
                let m = model_of(&t.figure);
                let weight = t.weight / scale;
                let (squared, shape) =
                    if !m.smallest && weight >= 0.0 && (!t.squared || all_norm(m)) {
                        (
                            t.squared,
                            Shape::Upper(prune(&m.pieces, &ranges, reach, f64::NEG_INFINITY, 1.0)),
                        )
                    } else if m.smallest && weight <= 0.0 && !t.squared && all_signed(m) {
                        (
                            false,
                            Shape::Lower(prune(&m.pieces, &ranges, reach, f64::INFINITY, -1.0)),
                        )
                    } else {
                        let p = &m.pieces[m.active()];
                        if weight >= 0.0 && (p.norm || t.squared) {
                            // a length, or the square of a signed value as a length of one
                            let piece = Piece {
                                norm: true,
                                ..p.clone()
                            };
                            (t.squared, Shape::Upper(vec![piece]))
                        } else if t.squared {
                            // w f^2 with w < 0 is concave: its linearisation
                            let (f, g) = (p.scalar(), p.gradient());
                            let gradient = g.iter().map(|g| 2.0 * f * g).collect();
                            (
                                false,
                                Shape::Linear {
                                    value: f * f,
                                    gradient,
                                },
                            )
                        } else {
                            (false, Shape::linear(m))
                        }
                    };
                TermModel {
                    weight,
                    squared,
                    shape,
                }
            })
            .collect();
        let limits = problem
            .limits
            .iter()
            .map(|l| {
                let m = model_of(&l.figure);
                let scale = if l.value != 0.0 { l.value.abs() } else { 1.0 };
                let shape = match l.relation {
                    Relation::AtMost if !m.smallest => {
                        Shape::Upper(prune(&m.pieces, &ranges, reach, l.value, 1.0))
                    }
                    Relation::AtLeast if m.smallest && all_signed(m) => {
                        Shape::Lower(prune(&m.pieces, &ranges, reach, l.value, -1.0))
                    }
                    Relation::AtMost if m.pieces[m.active()].norm => {
                        Shape::Upper(vec![m.pieces[m.active()].clone()])
                    }
                    _ => Shape::linear(m),
                };
                LimitModel {
                    relation: l.relation,
                    bound: l.value,
                    scale,
                    shape,
                }
            })
            .collect();
        Subproblem {
            terms,
            limits,
            ranges,
            u: u.to_vec(),
        }
    }

    fn dx(&self, du: &[f64]) -> Vec<f64> {
        du.iter().zip(&self.ranges).map(|(d, r)| d * r).collect()
    }

    /// The model's merit at the step `du`: the scaled objective plus
    /// `penalty` times the sum of the limits' violations.
    pub(super) fn merit(&self, du: &[f64], penalty: f64) -> f64 {
        let dx = self.dx(du);
        let objective: f64 = (self.terms.iter())
            .map(|t| {
                let f = t.shape.value_at(&dx);
                t.weight * if t.squared { f * f } else { f }
            })
            .sum();
        let violations: f64 = (self.limits.iter())
            .map(|l| l.violation(&dx).max(0.0))
            .sum();
        objective + penalty * violations
    }

    /// The model's largest scaled limit violation at the step `du`.
    pub(super) fn violation(&self, du: &[f64]) -> f64 {
        let dx = self.dx(du);
        (self.limits.iter())
            .map(|l| l.violation(&dx))
            .fold(0.0, f64::max)
    }

    /// The step minimising the model within `radius` of the point, the
    /// limits at the penalty `penalty`; an error names the solver's status.
    pub(super) fn solve(&self, radius: f64, penalty: f64) -> Result<Step, String> {
        let n = self.ranges.len();
        // columns: delta (du = radius delta), a t per term with a shape
        // bound by pieces, an e per limit
        let mut t_col = Vec::new();
        let mut cols = n;
        for t in &self.terms {
            t_col.push(match t.shape {
                Shape::Upper(_) | Shape::Lower(_) => {
                    cols += 1;
                    Some(cols - 1)
                }
                Shape::Linear { .. } => None,
            });
        }
        let e_col: Vec<usize> = (0..self.limits.len()).map(|l| cols + l).collect();
        cols += self.limits.len();
        let mut q = vec![0.0; cols];
        let mut p_diag: Vec<(usize, f64)> = Vec::new();
        // rows: the linear inequalities (a x <= b), then each cone
        let mut linear: Vec<Row> = Vec::new();
        let mut cones: Vec<Vec<Row>> = Vec::new();
        // d(value)/d(delta_j) of a row of J (in x)
        let jd = |row: &[f64], j: usize| row[j] * self.ranges[j] * radius;
        // the most a piece's vector moves within the region
        let reach = |p: &Piece| {
            (p.jacobian.iter().enumerate())
                .map(|(k, v)| (v * self.ranges[k % n] * radius).powi(2))
                .sum::<f64>()
                .sqrt()
                * (n as f64).sqrt()
        };
        // the rows of a piece's (v + J dx) / s
        let piece_rows = |p: &Piece, s: f64, negate: bool| -> Vec<Row> {
            let sign = if negate { -1.0 } else { 1.0 };
            (0..p.value.len())
                .map(|i| {
                    let row = &p.jacobian[i * n..(i + 1) * n];
                    let a = (0..n).map(|j| (j, sign * jd(row, j) / s)).collect();
                    (a, sign * p.value[i] / s)
                })
                .collect()
        };
        for (t, col) in self.terms.iter().zip(&t_col) {
            match (&t.shape, col) {
                (Shape::Upper(pieces), Some(c)) | (Shape::Lower(pieces), Some(c)) => {
                    // t in units of the largest value the pieces can reach
                    // within the region: the cones' data are then of order
                    // 1, at a cone's tip too
                    let tau = (pieces.iter())
                        .map(|p| p.scalar().abs() + reach(p))
                        .fold(0.0, f64::max);
                    let tau = if tau > 0.0 { tau } else { 1.0 };
                    if t.squared {
                        p_diag.push((*c, 2.0 * t.weight * tau * tau));
                    } else {
                        q[*c] += t.weight * tau;
                    }
                    let upper = matches!(t.shape, Shape::Upper(_));
                    for p in pieces {
                        if p.norm {
                            // (t, (v + J dx) / tau) in the cone: s = b - A x
                            let mut block = vec![(vec![(*c, -1.0)], 0.0)];
                            for (a, b) in piece_rows(p, tau, false) {
                                let a = a.into_iter().map(|(j, v)| (j, -v)).collect();
                                block.push((a, b));
                            }
                            cones.push(block);
                        } else if upper {
                            // (v + J dx) / tau - t <= 0
                            let (mut a, b) = piece_rows(p, tau, false).remove(0);
                            a.push((*c, -1.0));
                            linear.push((a, -b));
                        } else {
                            // t - (v + J dx) / tau <= 0
                            let (mut a, b) = piece_rows(p, tau, true).remove(0);
                            a.push((*c, 1.0));
                            linear.push((a, -b));
                        }
                    }
                }
                (Shape::Linear { gradient, .. }, _) => {
                    for (j, qj) in q.iter_mut().enumerate().take(n) {
                        *qj += t.weight * jd(gradient, j);
                    }
                }
                _ => {}
            }
        }
        for (l, &e) in self.limits.iter().zip(&e_col) {
            q[e] += penalty;
            linear.push((vec![(e, -1.0)], 0.0));
            let s = l.scale;
            let at_most = l.relation == Relation::AtMost;
            match &l.shape {
                Shape::Upper(pieces) => {
                    for p in pieces {
                        if p.norm {
                            let mut block = vec![(vec![(e, -1.0)], l.bound / s)];
                            for (a, b) in piece_rows(p, s, false) {
                                let a = a.into_iter().map(|(j, v)| (j, -v)).collect();
                                block.push((a, b));
                            }
                            cones.push(block);
                        } else {
                            // (v + J dx) / s - e <= bound / s
                            let (mut a, b) = piece_rows(p, s, false).remove(0);
                            a.push((e, -1.0));
                            linear.push((a, l.bound / s - b));
                        }
                    }
                }
                Shape::Lower(pieces) => {
                    for p in pieces {
                        // -(v + J dx) / s - e <= -bound / s
                        let (mut a, b) = piece_rows(p, s, true).remove(0);
                        a.push((e, -1.0));
                        linear.push((a, -l.bound / s - b));
                    }
                }
                Shape::Linear { value, gradient } => {
                    let sign = if at_most { 1.0 } else { -1.0 };
                    let mut a: Vec<(usize, f64)> =
                        (0..n).map(|j| (j, sign * jd(gradient, j) / s)).collect();
                    a.push((e, -1.0));
                    linear.push((a, sign * (l.bound - value) / s));
                }
            }
        }
        // the trust region and the box
        for j in 0..n {
            let hi = (1.0f64).min((1.0 - self.u[j]) / radius);
            let lo = (-1.0f64).max(-self.u[j] / radius);
            linear.push((vec![(j, 1.0)], hi));
            linear.push((vec![(j, -1.0)], -lo));
        }
        // the objective's scale does not move its minimum: its largest
        // coefficient 1, for the solver's relative tolerances
        let largest =
            (q.iter().chain(p_diag.iter().map(|(_, v)| v))).fold(0.0f64, |a, v| a.max(v.abs()));
        if largest > 0.0 && largest.is_finite() {
            q.iter_mut().for_each(|v| *v /= largest);
            p_diag.iter_mut().for_each(|(_, v)| *v /= largest);
        }
        // assemble A, b and the cones
        let (mut rows, mut cols_i, mut vals, mut b) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut push = |entries: &[(usize, f64)], rhs: f64, b: &mut Vec<f64>| {
            let r = b.len();
            for &(c, v) in entries {
                if v != 0.0 {
                    rows.push(r);
                    cols_i.push(c);
                    vals.push(v);
                }
            }
            b.push(rhs);
        };
        let mut kinds = vec![SupportedConeT::NonnegativeConeT(linear.len())];
        for (a, rhs) in &linear {
            push(a, *rhs, &mut b);
        }
        for block in &cones {
            kinds.push(SupportedConeT::SecondOrderConeT(block.len()));
            for (a, rhs) in block {
                push(a, *rhs, &mut b);
            }
        }
        let m = b.len();
        let a = CscMatrix::new_from_triplets(m, cols, rows, cols_i, vals);
        let (pr, pc, pv): (Vec<usize>, Vec<usize>, Vec<f64>) =
            p_diag.iter().map(|&(c, v)| (c, c, v)).fold(
                (Vec::new(), Vec::new(), Vec::new()),
                |(mut r, mut c, mut v), (i, j, x)| {
                    r.push(i);
                    c.push(j);
                    v.push(x);
                    (r, c, v)
                },
            );
        let p = CscMatrix::new_from_triplets(cols, cols, pr, pc, pv);
        let settings = DefaultSettings {
            verbose: false,
            max_iter: 200,
            tol_gap_abs: 1e-11,
            tol_gap_rel: 1e-11,
            tol_feas: 1e-11,
            ..DefaultSettings::default()
        };
        let mut solver = DefaultSolver::new(&p, &q, &a, &b, &kinds, settings)
            .map_err(|e| format!("the subproblem is malformed: {e}"))?;
        solver.solve();
        // A solver stopped short of its tolerances (at the tip of a cone
        // the data are at round-off) still offers a point: the model's
        // merit there decides whether it is a step.
        let status = solver.solution.status;
        let usable = matches!(
            status,
            SolverStatus::Solved
                | SolverStatus::AlmostSolved
                | SolverStatus::InsufficientProgress
                | SolverStatus::MaxIterations
        );
        if !usable || solver.solution.x[..n].iter().any(|x| !x.is_finite()) {
            return Err(format!("the subproblem solver stopped: {status:?}"));
        }
        let du: Vec<f64> = (0..n)
            .map(|j| {
                let d = radius * solver.solution.x[j];
                // within the box despite the solver's tolerance
                (self.u[j] + d).clamp(0.0, 1.0) - self.u[j]
            })
            .collect();
        let zero = vec![0.0; n];
        Ok(Step {
            predicted: self.merit(&zero, penalty) - self.merit(&du, penalty),
            violation: self.violation(&du),
            du,
        })
    }
}
