//! Where the optimiser gets figures of merit and their gradients from:
//! [`GradientSource`], a swappable interface. [`ExactSensitivities`]
//! differentiates one revolution with respect to every varied parameter
//! (the `sensitivity` command's derivatives); [`CentralDifferences`] runs
//! the revolution at x +- h e_j for every varied parameter (in parallel).

use super::local_model::{differenced, FigureModel, ModelBuilder};
use super::merit::{figures_of_merit, Figure, MeritBuilder};
use super::sensitivity::{figure_names, path_parameter, run_revolution_sensitivities_with};
use crate::error::ExpanderError;
use crate::params::{ExpanderParams, ParamError};
use rayon::prelude::*;

/// The parameters being varied: a base set and the paths of the variables.
#[derive(Debug, Clone, Copy)]
pub struct Design<'a> {
    /// Everything not varied.
    pub base: &'a ExpanderParams,
    /// The varied paths (`bodies.counterweights[0].mass_kg`, ...).
    pub paths: &'a [String],
    /// The bounds (lower, upper) of each variable, in its unit: no point
    /// outside them is evaluated, and their range scales difference steps.
    pub bounds: &'a [(f64, f64)],
}

impl Design<'_> {
    /// The base with the variables at `x` (one value per path), validated.
    pub fn params(&self, x: &[f64]) -> Result<ExpanderParams, ParamError> {
        let values: Vec<(&str, f64)> = self
            .paths
            .iter()
            .map(String::as_str)
            .zip(x.iter().copied())
            .collect();
        self.base.with_all(&values)
    }
}

/// Figures of merit at one point, and their gradient if asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Every figure of the revolution at the point.
    pub figures: Vec<Figure>,
    /// `gradient[f][j]`: d figure f / d x_j, figures in the order of
    /// `figures`, variables in the order of the design's paths.
    pub gradient: Option<Vec<Vec<f64>>>,
    /// Revolutions run for this evaluation.
    pub revolutions: usize,
}

/// Figures of merit at one point with the local models of some of them
/// ([`crate::study::local_model`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelEvaluation {
    /// The figures at the point: every figure when `complete`, else at
    /// least the modelled ones.
    pub figures: Vec<Figure>,
    /// `figures` holds every figure of the revolution (the contact
    /// interfaces' included).
    pub complete: bool,
    /// One model per figure asked for, in its order.
    pub models: Vec<FigureModel>,
    /// Revolutions run for this evaluation.
    pub revolutions: usize,
}

/// A provider of figures of merit and their derivatives with respect to the
/// design variables.
pub trait GradientSource: Sync {
    /// A short description for reports ("central differences, h = 1e-6 range").
    fn describe(&self) -> String;

    /// `Ok` if this source can give the gradients of `figures` with
    /// respect to the design's paths, checked before any revolution (the
    /// error names the path, parameter or figure it cannot differentiate).
    fn check(&self, design: &Design, figures: &[&str]) -> Result<(), ExpanderError> {
        let _ = (design, figures);
        Ok(())
    }

    /// The figures at `x`, with their gradient when `with_gradient`.
    /// `progress` is called once per revolution finished (from any thread).
    fn evaluate(
        &self,
        design: &Design,
        x: &[f64],
        with_gradient: bool,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Evaluation, ExpanderError>;

    /// Whether [`GradientSource::evaluate_models`] gives every figure
    /// (else a plain evaluation adds those it lacks where they are reported).
    fn complete_models(&self) -> bool {
        true
    }

    /// The figures at `x` with the local models of `used`. By default each
    /// model is the figure's value and gradient (one smooth piece); the
    /// sources of this module model the peaks step by step.
    fn evaluate_models(
        &self,
        design: &Design,
        x: &[f64],
        used: &[&str],
        progress: &(dyn Fn() + Sync),
    ) -> Result<ModelEvaluation, ExpanderError> {
        let e = self.evaluate(design, x, true, progress)?;
        let gradient = e.gradient.unwrap_or_default();
        let models = used
            .iter()
            .map(|name| {
                let k = (e.figures.iter().position(|f| f.name == *name)).ok_or_else(|| {
                    ExpanderError::UnknownFigure {
                        name: name.to_string(),
                        nearest: None,
                    }
                })?;
                let g = gradient
                    .get(k)
                    .cloned()
                    .unwrap_or_else(|| vec![f64::NAN; x.len()]);
                Ok(FigureModel::smooth(name, e.figures[k].value, &g))
            })
            .collect::<Result<_, ExpanderError>>()?;
        Ok(ModelEvaluation {
            figures: e.figures,
            complete: true,
            models,
            revolutions: e.revolutions,
        })
    }
}

/// A revolution's figures and the models of some of them.
type FiguresAndModels = (Vec<Figure>, Vec<FigureModel>);

/// The difference weights of one variable: (point, weight) pairs.
type Weights = Vec<(usize, f64)>;

/// The figures of every kind of the revolution of `params`, with the models
/// of the values alone (no Jacobians) of `used`, calling `progress` when done.
fn run_with_models(
    params: &ExpanderParams,
    used: &[&str],
    progress: &(dyn Fn() + Sync),
) -> Result<(Vec<Figure>, Vec<FigureModel>), ExpanderError> {
    let mut builders: Option<(MeritBuilder, ModelBuilder)> = None;
    let make = |joints: &[String]| -> Result<(MeritBuilder, ModelBuilder), ExpanderError> {
        let merit = MeritBuilder::with_contacts(params, joints)?;
        let models = ModelBuilder::new(&merit, used);
        Ok((merit, models))
    };
    let info = crate::revolution::run_revolution_with(
        params,
        |joints, rec| {
            if builders.is_none() {
                builders = Some(make(joints)?);
            }
            if let Some((merit, models)) = builders.as_mut() {
                merit.add(rec);
                models.add(rec, &[]);
            }
            Ok(())
        },
        |_, _| {},
    )?;
    let (merit, models) = match builders {
        Some(b) => b,
        None => make(&info.joint_names)?,
    };
    let figures = merit.finish(&info);
    let models = models.finish(&figures, |_| Vec::new())?;
    progress();
    Ok((figures, models))
}

/// Exact gradients: beside the plain revolution that gives every figure,
/// one revolution with the derivatives of every figure with respect to the
/// design's paths ([`run_revolution_sensitivities_with`]: direct
/// differentiation of each step, reusing its factorisation), the two run in
/// parallel. A figure without a derivative (the contact interfaces'
/// figures) gets NaN slopes, which the optimiser refuses for an objective
/// or a limit; sensitivities refuse joint friction.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ExactSensitivities;

impl GradientSource for ExactSensitivities {
    fn describe(&self) -> String {
        "exact sensitivities: one differentiated revolution per gradient".into()
    }

    /// As `sensitivity` refuses them: joint friction on, a path it does not
    /// differentiate, a figure without a derivative.
    fn check(&self, design: &Design, figures: &[&str]) -> Result<(), ExpanderError> {
        let base = design.base;
        if let Some((path, mu)) =
            (base.tribology.coefficients().into_iter()).find(|&(_, mu)| mu != 0.0)
        {
            return Err(ExpanderError::Output(format!(
                "exact gradients differentiate the machine without joint friction, and \
                 `{path}` is {}: set the friction coefficients to 0, or use central \
                 differences (`--gradient differences`)",
                crate::error::num(mu)
            )));
        }
        for path in design.paths {
            path_parameter(base, path)?;
        }
        let names = figure_names(base)?;
        if let Some(f) = figures.iter().find(|f| !names.iter().any(|n| n == *f)) {
            return Err(ExpanderError::Output(format!(
                "`{f}` has no exact derivative (a contact interface's figure): use central \
                 differences (`--gradient differences`)"
            )));
        }
        Ok(())
    }

    fn evaluate(
        &self,
        design: &Design,
        x: &[f64],
        with_gradient: bool,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Evaluation, ExpanderError> {
        let params = design.params(x)?;
        if !with_gradient {
            return Ok(Evaluation {
                figures: run(&params, progress)?,
                gradient: None,
                revolutions: 1,
            });
        }
        let (figures, sensitivities) = rayon::join(
            || run(&params, progress),
            || {
                let s = run_revolution_sensitivities_with(
                    &params,
                    design.paths,
                    |_, _, _| Ok(()),
                    |_, _| {},
                );
                progress();
                s
            },
        );
        let (figures, sensitivities) = (figures?, sensitivities?);
        let gradient = figures
            .iter()
            .map(|f| {
                sensitivities
                    .figures
                    .iter()
                    .find(|d| d.figure.name == f.name)
                    .map_or_else(|| vec![f64::NAN; x.len()], |d| d.derivatives.clone())
            })
            .collect();
        Ok(Evaluation {
            figures,
            gradient: Some(gradient),
            revolutions: 2,
        })
    }

    /// One differentiated revolution alone: every step's vectors with
    /// their derivatives give the models, and its records every figure
    /// (the contact interfaces' too, reduced from the same records as a
    /// plain revolution's).
    fn evaluate_models(
        &self,
        design: &Design,
        x: &[f64],
        used: &[&str],
        progress: &(dyn Fn() + Sync),
    ) -> Result<ModelEvaluation, ExpanderError> {
        let params = design.params(x)?;
        let pistons = params.geometry.piston_count;
        let mut builders: Option<(MeritBuilder, ModelBuilder)> = None;
        let make = |names: &[String]| -> Result<(MeritBuilder, ModelBuilder), ExpanderError> {
            let models = ModelBuilder::new(&MeritBuilder::new(names, pistons), used);
            Ok((MeritBuilder::with_contacts(&params, names)?, models))
        };
        let s = run_revolution_sensitivities_with(
            &params,
            design.paths,
            |names, rec, rates| {
                if builders.is_none() {
                    builders = Some(make(names)?);
                }
                if let Some((merit, models)) = builders.as_mut() {
                    merit.add(rec);
                    models.add(rec, rates);
                }
                Ok(())
            },
            |_, _| {},
        )?;
        progress();
        let (merit, builder) = match builders {
            Some(b) => b,
            None => make(&s.info.joint_names)?,
        };
        let figures = merit.finish(&s.info);
        let models = builder.finish(&figures, |name| {
            s.figure(name)
                .map_or_else(|| vec![f64::NAN; x.len()], |f| f.derivatives.clone())
        })?;
        Ok(ModelEvaluation {
            figures,
            complete: true,
            models,
            revolutions: 1,
        })
    }
}

/// Central differences of whole revolutions: d f / d x_j ~ (f(x + h_j e_j) -
/// f(x - h_j e_j)) / (2 h_j), h_j = `relative_step` times variable j's
/// range; within h_j of a bound the one-sided second-order stencil
/// (-3 f(x) + 4 f(x + h) - f(x + 2 h)) / (2 h) (and its mirror) keeps every
/// point inside. The 2n + 1 revolutions run in parallel. The error is O(h^2)
/// for smooth figures; a peak whose step moves within the stencil gets the
/// slope of the chord, a mean of its two signals' slopes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CentralDifferences {
    /// Step as a fraction of each variable's scale.
    pub relative_step: f64,
}

impl Default for CentralDifferences {
    /// h = 1e-5 of the range: the truncation error (h^2 of the range squared
    /// times the third derivative) and the round-off (1e-13 of a figure over
    /// h) are then both far below the optimiser's tolerances.
    fn default() -> Self {
        CentralDifferences {
            relative_step: 1e-5,
        }
    }
}

/// The figures of the revolution of `params`, calling `progress` when done.
fn run(
    params: &ExpanderParams,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Figure>, ExpanderError> {
    let figures = figures_of_merit(params, |_, _| {})?;
    progress();
    Ok(figures)
}

impl GradientSource for CentralDifferences {
    fn describe(&self) -> String {
        format!(
            "central differences of whole revolutions, step {} of each variable's range",
            self.relative_step
        )
    }

    fn evaluate(
        &self,
        design: &Design,
        x: &[f64],
        with_gradient: bool,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Evaluation, ExpanderError> {
        let n = x.len();
        // the two offsets of each variable's stencil, in steps h_j
        let stencil: Vec<(f64, f64)> = (design.bounds.iter().zip(x))
            .map(|(&(lo, hi), &xj)| {
                let h = self.relative_step * (hi - lo);
                // +1: forward from a lower bound, -1: backward, 0: central
                let side = if xj - h < lo {
                    1.0
                } else if xj + h > hi {
                    -1.0
                } else {
                    0.0
                };
                (h, side)
            })
            .collect();
        // point 0 is x, points 2j + 1 and 2j + 2 are x + a h_j e_j, a the offsets
        let points: Vec<Vec<f64>> = std::iter::once(x.to_vec())
            .chain((0..n * usize::from(with_gradient)).flat_map(|j| {
                let (h, side) = stencil[j];
                let offsets = if side == 0.0 {
                    [1.0, -1.0]
                } else {
                    [side, 2.0 * side]
                };
                offsets.map(|a| {
                    let mut p = x.to_vec();
                    p[j] += a * h;
                    p
                })
            }))
            .collect();
        let runs: Vec<Result<Vec<Figure>, ExpanderError>> = points
            .par_iter()
            .map(|p| run(&design.params(p)?, progress))
            .collect();
        let mut runs = runs.into_iter();
        let figures = runs.next().expect("the centre point is always run")?;
        let revolutions = points.len();
        if !with_gradient {
            return Ok(Evaluation {
                figures,
                gradient: None,
                revolutions,
            });
        }
        let mut gradient = vec![vec![0.0; n]; figures.len()];
        for (j, &(h, side)) in stencil.iter().enumerate() {
            let first = runs.next().expect("two runs per variable")?;
            let second = runs.next().expect("two runs per variable")?;
            for (f, row) in gradient.iter_mut().enumerate() {
                let (a, b, c) = (figures[f].value, first[f].value, second[f].value);
                row[j] = if side == 0.0 {
                    (b - c) / (2.0 * h)
                } else {
                    side * (-3.0 * a + 4.0 * b - c) / (2.0 * h)
                };
            }
        }
        Ok(Evaluation {
            figures,
            gradient: Some(gradient),
            revolutions,
        })
    }

    /// The stencil's revolutions (in parallel), each step's vectors
    /// differenced as the figures are: the models' Jacobians.
    fn evaluate_models(
        &self,
        design: &Design,
        x: &[f64],
        used: &[&str],
        progress: &(dyn Fn() + Sync),
    ) -> Result<ModelEvaluation, ExpanderError> {
        let (points, weights) = self.stencil(design, x);
        let runs: Vec<Result<FiguresAndModels, ExpanderError>> = points
            .par_iter()
            .map(|p| run_with_models(&design.params(p)?, used, progress))
            .collect();
        let runs = runs.into_iter().collect::<Result<Vec<_>, _>>()?;
        let revolutions = runs.len();
        let (figures, centre) = runs[0].clone();
        let models: Vec<Vec<FigureModel>> = runs.iter().map(|(_, m)| m.clone()).collect();
        // a smooth figure's one piece is its value: differenced as the rest
        let models = differenced(&centre, &models, &weights);
        Ok(ModelEvaluation {
            figures,
            complete: true,
            models,
            revolutions,
        })
    }
}

impl CentralDifferences {
    /// The stencil's points (the first is `x`) and, per variable, the
    /// difference weights of its points: d f / d x_j = sum_p w_p (f_p -
    /// f_0).
    fn stencil(&self, design: &Design, x: &[f64]) -> (Vec<Vec<f64>>, Vec<Weights>) {
        let mut points = vec![x.to_vec()];
        let mut weights = Vec::new();
        for (j, (&(lo, hi), &xj)) in design.bounds.iter().zip(x).enumerate() {
            let h = self.relative_step * (hi - lo);
            let side = if xj - h < lo {
                1.0
            } else if xj + h > hi {
                -1.0
            } else {
                0.0
            };
            let (offsets, w) = if side == 0.0 {
                ([1.0, -1.0], [0.5 / h, -0.5 / h])
            } else {
                // (-3 f0 + 4 f1 - f2) / 2h with f0 folded in
                ([side, 2.0 * side], [2.0 * side / h, -0.5 * side / h])
            };
            let first = points.len();
            for a in offsets {
                let mut p = x.to_vec();
                p[j] += a * h;
                points.push(p);
            }
            weights.push(vec![(first, w[0]), (first + 1, w[1])]);
        }
        (points, weights)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The total mass is linear in a counterweight's mass (slope 1) and
    /// does not depend on its angle: central differences give both exactly
    /// (to round-off).
    #[test]
    fn central_differences_of_a_linear_figure() {
        let mut base = ExpanderParams::default();
        base.operation.steps_per_revolution = 8;
        base.operation.filling_deg = None;
        base.bodies
            .counterweights
            .push(crate::params::Counterweight::point(0.2, 0.04, 0.1, 0.0));
        let paths = [
            "bodies.counterweights[0].mass_kg".to_string(),
            "bodies.counterweights[0].angle_deg".to_string(),
        ];
        let design = Design {
            base: &base,
            paths: &paths,
            bounds: &[(0.0, 1.0), (-90.0, 90.0)],
        };
        let count = std::sync::atomic::AtomicUsize::new(0);
        let tick = || {
            count.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        };
        let e = CentralDifferences::default()
            .evaluate(&design, &[0.3, 10.0], true, &tick)
            .unwrap();
        assert_eq!(e.revolutions, 5);
        assert_eq!(count.load(std::sync::atomic::Ordering::Relaxed), 5);
        let k = e
            .figures
            .iter()
            .position(|f| f.name == "total_mass_kg")
            .unwrap();
        let g = &e.gradient.unwrap()[k];
        assert!((g[0] - 1.0).abs() < 1e-9, "{g:?}");
        assert!(g[1].abs() < 1e-9, "{g:?}");
        assert!((e.figures[k].value - (base.total_mass_kg() + 0.1)).abs() < 1e-12);
        // on a bound the stencil is one-sided and stays inside
        let e = CentralDifferences::default()
            .evaluate(&design, &[0.0, 90.0], true, &tick)
            .unwrap();
        let g = &e.gradient.unwrap()[k];
        assert!((g[0] - 1.0).abs() < 1e-9 && g[1].abs() < 1e-9, "{g:?}");
    }
}
