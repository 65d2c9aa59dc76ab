//! The local model of figures of merit at a design point, step by step:
//! what the trust-region optimiser linearises.
//!
//! A peak is the largest of a signal over the revolution's steps, and most
//! signals are the length of a vector (a joint's force or moment). The
//! length is not smooth where the vector passes through zero (a balanced
//! bearing), and the peak is not smooth where two steps tie. Both kinks
//! come from the outer operations (length, largest), not from the vectors,
//! which are smooth functions of the parameters. So a figure is modelled
//! as its reduction (largest or smallest) over pieces, one per step and
//! signal, each piece the vector and its Jacobian:
//!
//!   f(x + d) ~ max_k |v_k + J_k d|   (or min_k, or a signed v_k + J_k d),
//!
//! exact at d = 0 and first-order accurate in the vectors, so that the
//! kinks are kept where they are. A figure that is no such reduction
//! (a mean, the steam work, the mass, a contact interface's figure) is one
//! signed piece, its value and gradient; a first harmonic's magnitude is
//! one piece, the harmonic's two components.

use super::figure::{Components, Figure, Signal};
use super::harmonic::FirstHarmonic;
use super::merit::{MeritBuilder, Reduction};
use crate::error::ExpanderError;
use crate::revolution::StepRecord;

/// One piece of a figure's model: a signal's vector at one step and its
/// derivatives with respect to the design variables.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// The piece's value is the vector's length (else its one component).
    pub norm: bool,
    /// The vector (1 to 3 components) [unit of the figure].
    pub value: Vec<f64>,
    /// d value / d x, row-major: component i, variable j at `i * n + j`
    /// [unit of the figure per unit of the variable].
    pub jacobian: Vec<f64>,
}

impl Piece {
    /// The piece's value: the length, or the signed component.
    pub fn scalar(&self) -> f64 {
        if self.norm {
            self.value.iter().map(|v| v * v).sum::<f64>().sqrt()
        } else {
            self.value[0]
        }
    }

    /// The variables' count of the Jacobian.
    fn variables(&self) -> usize {
        self.jacobian.len() / self.value.len().max(1)
    }

    /// The linear model of the vector at the step `dx`: v + J dx.
    pub fn vector_at(&self, dx: &[f64]) -> Vec<f64> {
        let n = self.variables();
        (self.value.iter().enumerate())
            .map(|(i, v)| {
                v + (0..n)
                    .map(|j| self.jacobian[i * n + j] * dx[j])
                    .sum::<f64>()
            })
            .collect()
    }

    /// The model of the piece's value at the step `dx`.
    pub fn scalar_at(&self, dx: &[f64]) -> f64 {
        let v = self.vector_at(dx);
        if self.norm {
            v.iter().map(|x| x * x).sum::<f64>().sqrt()
        } else {
            v[0]
        }
    }

    /// The gradient of the piece's value at d = 0 (0 for a vector of
    /// length 0, where it has none).
    pub fn gradient(&self) -> Vec<f64> {
        let n = self.variables();
        let length = self.scalar();
        (0..n)
            .map(|j| {
                if !self.norm {
                    return self.jacobian[j];
                }
                if length == 0.0 {
                    return 0.0;
                }
                (self.value.iter().enumerate())
                    .map(|(i, v)| v * self.jacobian[i * n + j])
                    .sum::<f64>()
                    / length
            })
            .collect()
    }

    fn is_finite(&self) -> bool {
        self.value
            .iter()
            .chain(&self.jacobian)
            .all(|v| v.is_finite())
    }
}

/// The model of one figure: the largest (or smallest) of its pieces.
#[derive(Debug, Clone, PartialEq)]
pub struct FigureModel {
    /// The figure's name.
    pub name: String,
    /// The figure is the smallest of the pieces (else the largest).
    pub smallest: bool,
    /// The pieces; at d = 0 their extreme is the figure's value.
    pub pieces: Vec<Piece>,
}

impl FigureModel {
    /// The model's value at the step `dx`.
    pub fn value_at(&self, dx: &[f64]) -> f64 {
        let values = self.pieces.iter().map(|p| p.scalar_at(dx));
        if self.smallest {
            values.fold(f64::INFINITY, f64::min)
        } else {
            values.fold(f64::NEG_INFINITY, f64::max)
        }
    }

    /// The index of the piece that gives the figure's value at d = 0 (the
    /// first of equal ones, as the figures take it).
    pub fn active(&self) -> usize {
        let mut best = 0;
        for (k, p) in self.pieces.iter().enumerate() {
            let (a, b) = (p.scalar(), self.pieces[best].scalar());
            if (self.smallest && a < b) || (!self.smallest && a > b) {
                best = k;
            }
        }
        best
    }

    /// The single signed piece of a figure's value and gradient.
    pub fn smooth(name: &str, value: f64, gradient: &[f64]) -> Self {
        FigureModel {
            name: name.to_string(),
            smallest: false,
            pieces: vec![Piece {
                norm: false,
                value: vec![value],
                jacobian: gradient.to_vec(),
            }],
        }
    }

    /// `Ok` if every number is finite (a figure without a derivative has
    /// NaN slopes).
    pub fn is_finite(&self) -> bool {
        self.pieces.iter().all(Piece::is_finite)
    }
}

/// What a figure's model is made of while the steps come in.
enum Collect {
    /// A reduction over the steps of some signals: every step's vectors.
    Steps {
        smallest: bool,
        signals: Vec<Signal>,
        pieces: Vec<Piece>,
    },
    /// The first harmonic of the shaft bearing's moment (0) or force (1),
    /// and of its derivatives.
    Harmonic {
        force: bool,
        value: FirstHarmonic,
        rates: Vec<FirstHarmonic>,
    },
    /// Anything else: its value and gradient, given when finished.
    Smooth,
}

/// Builds the models of some figures from a revolution's step records and,
/// when differentiated, the records of their derivatives.
pub struct ModelBuilder {
    names: Vec<String>,
    collect: Vec<Collect>,
}

/// The vector of `c` as a slice.
fn slice(c: &Components) -> &[f64] {
    &c.v[..c.len]
}

impl ModelBuilder {
    /// For the figures `used` of the machine whose figures `merit` reduces.
    pub fn new(merit: &MeritBuilder, used: &[&str]) -> Self {
        let collect = used
            .iter()
            .map(|name| match merit.reduction_of(name) {
                Some((Reduction::Max, signals)) | Some((Reduction::Min, signals)) => {
                    Collect::Steps {
                        smallest: matches!(merit.reduction_of(name), Some((Reduction::Min, _))),
                        signals: signals.to_vec(),
                        pieces: Vec::new(),
                    }
                }
                Some((Reduction::Mean, _)) => Collect::Smooth,
                None => match MeritBuilder::HARMONICS.iter().position(|h| h == name) {
                    Some(k) => Collect::Harmonic {
                        force: k == 1,
                        value: FirstHarmonic::default(),
                        rates: Vec::new(),
                    },
                    None => Collect::Smooth,
                },
            })
            .collect();
        ModelBuilder {
            names: used.iter().map(|s| s.to_string()).collect(),
            collect,
        }
    }

    /// Adds a step: its record and the records of its derivatives with
    /// respect to each variable (none for the values alone).
    pub fn add(&mut self, rec: &StepRecord, rates: &[StepRecord]) {
        let n = rates.len();
        for c in &mut self.collect {
            match c {
                Collect::Steps {
                    signals, pieces, ..
                } => {
                    for s in signals.iter() {
                        let v = s.components(rec);
                        let mut jacobian = vec![0.0; v.len * n];
                        for (j, rate) in rates.iter().enumerate() {
                            for (i, d) in slice(&s.components(rate)).iter().enumerate() {
                                jacobian[i * n + j] = *d;
                            }
                        }
                        pieces.push(Piece {
                            norm: v.norm,
                            value: slice(&v).to_vec(),
                            jacobian,
                        });
                    }
                }
                Collect::Harmonic {
                    force,
                    value,
                    rates: h,
                } => {
                    let of = |r: &StepRecord| {
                        let b = r.shaft_bearing();
                        if *force {
                            b.force_on_i_w_n
                        } else {
                            b.torque_on_i_w_nm
                        }
                    };
                    value.add(rec.phi_rad, of(rec));
                    h.resize(n, FirstHarmonic::default());
                    for (h, rate) in h.iter_mut().zip(rates) {
                        h.add(rec.phi_rad, of(rate));
                    }
                }
                Collect::Smooth => {}
            }
        }
    }

    /// The models, in the order of the figures asked for; a smooth figure
    /// takes its value from `figures` and its gradient from `gradient`
    /// (`gradient(name)`, the slopes with respect to each variable).
    pub fn finish(
        self,
        figures: &[Figure],
        gradient: impl Fn(&str) -> Vec<f64>,
    ) -> Result<Vec<FigureModel>, ExpanderError> {
        (self.names.into_iter().zip(self.collect))
            .map(|(name, c)| {
                Ok(match c {
                    Collect::Steps {
                        smallest, pieces, ..
                    } => FigureModel {
                        name,
                        smallest,
                        pieces,
                    },
                    Collect::Harmonic { value, rates, .. } => {
                        let amplitude = value.amplitude();
                        let n = rates.len();
                        let mut jacobian = vec![0.0; 2 * n];
                        for (j, r) in rates.iter().enumerate() {
                            let [re, im] = r.amplitude();
                            jacobian[j] = re;
                            jacobian[n + j] = im;
                        }
                        FigureModel {
                            name,
                            smallest: false,
                            pieces: vec![Piece {
                                norm: true,
                                value: amplitude.to_vec(),
                                jacobian,
                            }],
                        }
                    }
                    Collect::Smooth => {
                        let value = figures
                            .iter()
                            .find(|f| f.name == name)
                            .map(|f| f.value)
                            .ok_or_else(|| ExpanderError::UnknownFigure {
                                name: name.clone(),
                                nearest: None,
                            })?;
                        let g = gradient(&name);
                        FigureModel::smooth(&name, value, &g)
                    }
                })
            })
            .collect()
    }
}

/// The models at a point from models of the values alone (no Jacobians)
/// at that point and at difference points: the Jacobian column j is
/// `sum_p weight[j][p] (value at point p - value at the point)` over each
/// piece's vector. Every model must have the same pieces (the same steps
/// and signals), as revolutions of one step count do.
pub fn differenced(
    centre: &[FigureModel],
    points: &[Vec<FigureModel>],
    weights: &[Vec<(usize, f64)>],
) -> Vec<FigureModel> {
    let n = weights.len();
    centre
        .iter()
        .enumerate()
        .map(|(f, model)| FigureModel {
            name: model.name.clone(),
            smallest: model.smallest,
            pieces: (model.pieces.iter().enumerate())
                .map(|(k, piece)| {
                    let len = piece.value.len();
                    let mut jacobian = vec![0.0; len * n];
                    for (j, w) in weights.iter().enumerate() {
                        for &(p, weight) in w {
                            let other = &points[p][f].pieces[k].value;
                            for i in 0..len {
                                jacobian[i * n + j] += weight * (other[i] - piece.value[i]);
                            }
                        }
                    }
                    Piece {
                        norm: piece.norm,
                        value: piece.value.clone(),
                        jacobian,
                    }
                })
                .collect(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_model_lengths_and_their_extremes() {
        // v = (3, 4) + [[1, 0], [0, 2]] d
        let p = Piece {
            norm: true,
            value: vec![3.0, 4.0],
            jacobian: vec![1.0, 0.0, 0.0, 2.0],
        };
        assert_eq!(p.scalar(), 5.0);
        assert_eq!(p.scalar_at(&[-3.0, -2.0]), 0.0);
        assert_eq!(p.gradient(), vec![0.6, 1.6]);
        let q = Piece {
            norm: false,
            value: vec![-7.0],
            jacobian: vec![1.0, 1.0],
        };
        let m = FigureModel {
            name: "x".into(),
            smallest: false,
            pieces: vec![q.clone(), p.clone()],
        };
        assert_eq!(m.active(), 1);
        assert_eq!(m.value_at(&[0.0, 0.0]), 5.0);
        // at d = (-3, -2) the vector vanishes and the signed piece, -12, is below
        assert_eq!(m.value_at(&[-3.0, -2.0]), 0.0);
        let smallest = FigureModel {
            smallest: true,
            ..m
        };
        assert_eq!(smallest.active(), 0);
        assert_eq!(smallest.value_at(&[1.0, 1.0]), -5.0);
    }
}
