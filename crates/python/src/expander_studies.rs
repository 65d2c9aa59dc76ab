//! The expander's studies from Python, each the library function its
//! `expander` subcommand calls and the same numbers as its files:
//! sensitivities (`expander sensitivity`: the three derivative tables and
//! the figures' table), tribology load cycles (`expander tribology`: one
//! table per interface and the summary), free running (`expander free`:
//! the speed samples and the summary) and optimisation with counterweights
//! (`expander optimize`: the optimum, its history and report).

use crate::errors::{expander_error, guard, optimize_error, param_error, RanotorError};
use crate::expander_api::{case_params, stopped};
use crate::model_api::table;
use crate::progress::{run_stoppable, stop_now, Watch};
use expander::params::{Counterweight, MAX_COUNTERWEIGHTS};
use expander::report::free;
use expander::report::table::columns;
use expander::study::gradient::{CentralDifferences, ExactSensitivities, GradientSource};
use expander::study::optimize::{optimize, Limit, Problem, Relation, Settings, Term, Variable};
use expander::study::sensitivity::{
    check_figure, default_paths, path_parameter, run_revolution_sensitivities_with,
};
use expander::study::sensitivity_report::{path_slug, SensitivityReport, FAMILIES};
use expander::tribology::cycle::run_cycle_with;
use expander::tribology::output::{column_names, COMMON_COLUMNS};
use expander::{ExpanderError, ExpanderParams};
use pyo3::prelude::*;
use std::cell::RefCell;
use std::f64::consts::TAU;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(expander_sensitivity, m)?)?;
    m.add_function(wrap_pyfunction!(expander_tribology, m)?)?;
    m.add_function(wrap_pyfunction!(expander_free, m)?)?;
    m.add_function(wrap_pyfunction!(expander_optimize, m)?)?;
    Ok(())
}

/// A named table: (file name, columns, rows).
type NamedTable<'py> = (String, Vec<String>, Bound<'py, PyAny>);

/// Runs `f` without the GIL, Ctrl-C (seen by the watch) stopping it; the
/// run's error, or the interrupt.
fn detached<T: Send>(
    py: Python<'_>,
    progress: Option<Py<PyAny>>,
    f: impl FnOnce(&RefCell<Watch>) -> Result<T, ExpanderError> + Send,
) -> PyResult<T> {
    let watch = Watch::new(progress);
    let (run, mut watch) = py.detach(move || {
        let watch = RefCell::new(watch);
        let run = run_stoppable(|| f(&watch));
        (run, watch.into_inner())
    });
    if let Some(e) = watch.interrupt.0.take() {
        return Err(e);
    }
    match run {
        Some(r) => r.map_err(|e| stopped(&mut watch, e)),
        None => Err(RanotorError::new_err("the run was stopped")),
    }
}

/// The interrupt as the run's own error, from a callback that can return one.
fn interrupted(watch: &RefCell<Watch>) -> Result<(), ExpanderError> {
    if watch.borrow().interrupt.0.is_some() {
        return Err(ExpanderError::Output("interrupted".into()));
    }
    Ok(())
}

/// Sensitivities of one revolution: (the three tables, as
/// `sensitivity_{pistons,machine,joints}.csv`; `sensitivity_figures.json`'s
/// text). `wrt` the paths (default: every continuous path that changes the
/// revolution); `tornado` the figure the command charts, checked as it is.
#[pyfunction]
#[pyo3(signature = (text=None, sets=Vec::new(), rpm=None, fill=None, no_steam=false, steps=None, wrt=None, tornado=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn expander_sensitivity<'py>(
    py: Python<'py>,
    text: Option<&str>,
    sets: Vec<(String, f64)>,
    rpm: Option<f64>,
    fill: Option<f64>,
    no_steam: bool,
    steps: Option<usize>,
    wrt: Option<Vec<String>>,
    tornado: Option<String>,
    progress: Option<Py<PyAny>>,
) -> PyResult<(Vec<NamedTable<'py>>, String)> {
    guard(|| {
        let p = case_params(text, &sets, rpm, fill, no_steam, steps)?;
        let paths = match wrt {
            Some(list) => list,
            None => default_paths(&p).map_err(|e| expander_error(&e))?,
        };
        for (k, path) in paths.iter().enumerate() {
            if paths[..k].contains(path) {
                return Err(crate::errors::ParameterError::new_err(format!(
                    "wrt: `{path}` is given twice"
                )));
            }
            path_parameter(&p, path).map_err(|e| expander_error(&e))?;
        }
        if let Some(t) = &tornado {
            check_figure(&p, t).map_err(|e| expander_error(&e))?;
        }
        let (tables, json) = detached(py, progress, move |watch| {
            let parameters = paths
                .iter()
                .map(|path| path_parameter(&p, path))
                .collect::<Result<Vec<_>, _>>()?;
            // Per family: its columns' names and the rows.
            let mut families: Vec<(&str, Vec<String>, Vec<f64>)> = Vec::new();
            let mut cols = None;
            let run = run_revolution_sensitivities_with(
                &p,
                &paths,
                |joints, rec, rates| {
                    let all = cols.get_or_insert_with(|| columns(p.geometry.piston_count, joints));
                    if families.is_empty() {
                        for (family, file) in FAMILIES {
                            let mut names = vec!["phi_deg".to_string()];
                            for c in all.iter().filter(|c| c.family == family) {
                                for q in &parameters {
                                    names.push(format!("d_{}_d_{}", c.name, path_slug(&q.path)));
                                }
                                for q in &parameters {
                                    names.push(format!(
                                        "rel_{}_rel_{}",
                                        c.name,
                                        path_slug(&q.path)
                                    ));
                                }
                            }
                            families.push((file, names, Vec::new()));
                        }
                    }
                    for ((family, _), (_, _, values)) in FAMILIES.iter().zip(&mut families) {
                        values.push(rec.phi_rad.to_degrees());
                        for c in all.iter().filter(|c| c.family == *family) {
                            let y = (c.value)(rec);
                            for r in rates {
                                values.push(c.derivative(rec, r));
                            }
                            for (q, r) in parameters.iter().zip(rates) {
                                // An empty field of the CSV (the value is 0).
                                values.push(
                                    q.normalised(y, c.derivative(rec, r)).unwrap_or(f64::NAN),
                                );
                            }
                        }
                    }
                    interrupted(watch)
                },
                |done, total| {
                    watch.borrow_mut().tick(done, total, false);
                },
            )?;
            let json = SensitivityReport::new(&p, &run).to_json()?;
            Ok((families, json))
        })?;
        let mut out = Vec::new();
        for (file, names, values) in tables {
            let (names, array) = table(py, names, values)?;
            out.push((file.to_string(), names, array));
        }
        Ok((out, String::from_utf8_lossy(&json).into_owned()))
    })
}

/// The tribology load cycles of one revolution: (one table per interface,
/// as `{interface}.csv`, in interface order; `summary.json`'s text).
#[pyfunction]
#[pyo3(signature = (text=None, sets=Vec::new(), rpm=None, fill=None, no_steam=false, steps=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn expander_tribology<'py>(
    py: Python<'py>,
    text: Option<&str>,
    sets: Vec<(String, f64)>,
    rpm: Option<f64>,
    fill: Option<f64>,
    no_steam: bool,
    steps: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<(Vec<NamedTable<'py>>, String)> {
    guard(|| {
        let p = case_params(text, &sets, rpm, fill, no_steam, steps)?;
        let (tables, json) = detached(py, progress, move |watch| {
            let mut tables: Vec<(String, Vec<String>, Vec<f64>)> = Vec::new();
            let summary = run_cycle_with(
                &p,
                |rec, contacts, samples| {
                    if tables.is_empty() {
                        for (i, s) in contacts.interfaces().iter().zip(samples) {
                            tables.push((
                                format!("{}.csv", i.name),
                                column_names(&s.detail),
                                Vec::new(),
                            ));
                        }
                    }
                    for ((_, _, values), s) in tables.iter_mut().zip(samples) {
                        values.extend(COMMON_COLUMNS.iter().map(|c| (c.1)(rec, s)));
                        s.detail.for_each(|_, v| values.push(v));
                    }
                    interrupted(watch)
                },
                |done, total| {
                    watch.borrow_mut().tick(done, total, false);
                },
            )?;
            let json = serde_json::to_vec_pretty(&summary)
                .map_err(|e| ExpanderError::Output(format!("JSON: {e}")))?;
            Ok((tables, json))
        })?;
        let mut out = Vec::new();
        for (file, names, values) in tables {
            let (names, array) = table(py, names, values)?;
            out.push((file, names, array));
        }
        Ok((out, String::from_utf8_lossy(&json).into_owned()))
    })
}

/// The free-running machine: (name, the speed samples as `{name}.csv`,
/// `{name}.json`'s text). `fill`, `start_rpm` and `revolutions` replace
/// the parameters' as the command's options do.
#[pyfunction]
#[pyo3(signature = (text=None, sets=Vec::new(), fill=None, start_rpm=None, revolutions=None, progress=None))]
fn expander_free<'py>(
    py: Python<'py>,
    text: Option<&str>,
    sets: Vec<(String, f64)>,
    fill: Option<f64>,
    start_rpm: Option<f64>,
    revolutions: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<(String, Vec<String>, Bound<'py, PyAny>, String)> {
    guard(|| {
        let mut p = crate::expander_api::params_of(text, &sets)?;
        if let Some(f) = fill {
            p.operation.filling_deg = Some(f);
        }
        if let Some(r) = start_rpm {
            p.free_running.start_speed_rpm = r;
        }
        if let Some(n) = revolutions {
            p.free_running.revolutions = n;
        }
        p.validate().map_err(|e| param_error(&e))?;
        let name = match p.operation.filling_deg {
            Some(f) => format!("free_fill{}", expander::error::short_number(f, 6)),
            None => "free_no_steam".to_string(),
        };
        let (values, json) = detached(py, progress, move |watch| {
            let mut values = Vec::new();
            let run = expander::free_running::run_free(
                &p,
                |s| {
                    values.extend_from_slice(&[
                        s.time_s,
                        s.phi_rad.to_degrees(),
                        s.omega_rad_s * 60.0 / TAU,
                        s.brake_torque_nm,
                    ]);
                    interrupted(watch)
                },
                |done, total| {
                    watch.borrow_mut().tick(done, total, false);
                },
            )?;
            Ok((values, free::to_json(&run)?))
        })?;
        let names = ["time_s", "phi_deg", "speed_rpm", "brake_torque_nm"]
            .map(String::from)
            .to_vec();
        let (names, array) = table(py, names, values)?;
        Ok((
            name,
            names,
            array,
            String::from_utf8_lossy(&json).into_owned(),
        ))
    })
}

/// A history row: (pass, iteration, objective, violation, variables).
type HistoryOut = (usize, u64, f64, f64, Vec<f64>);

/// The optimum: (the optimised parameters' TOML, the history,
/// `optimize.json`'s content as JSON text without the run time and
/// program, which the command adds).
type OptimizeOut = (String, Vec<HistoryOut>, String);

/// Minimises the figures of merit `minimize` (`(figure, weight, squared)`)
/// over `vary` (`(path, lower, upper)`) subject to `limits` (`(figure,
/// "<=" or ">=", value)`), with `counterweights` point counterweights of
/// zero mass added as `expander optimize --counterweights` adds them:
/// `expander optimize`'s optimum, history and report. `gradient`:
/// "exact" or "differences".
#[pyfunction]
#[pyo3(signature = (minimize, vary, text=None, sets=Vec::new(), rpm=None, fill=None, no_steam=false, steps=None, limits=Vec::new(), counterweights=0, max_iterations=100, gradient="exact", progress=None))]
#[allow(clippy::too_many_arguments)]
fn expander_optimize(
    py: Python<'_>,
    minimize: Vec<(String, f64, bool)>,
    vary: Vec<(String, f64, f64)>,
    text: Option<&str>,
    sets: Vec<(String, f64)>,
    rpm: Option<f64>,
    fill: Option<f64>,
    no_steam: bool,
    steps: Option<usize>,
    limits: Vec<(String, String, f64)>,
    counterweights: usize,
    max_iterations: u64,
    gradient: &str,
    progress: Option<Py<PyAny>>,
) -> PyResult<OptimizeOut> {
    guard(|| {
        let mut base = crate::expander_api::params_of(text, &sets)?;
        if let Some(r) = rpm {
            base.operation.speed_rpm = r;
        }
        if no_steam {
            base.operation.filling_deg = None;
        } else if let Some(f) = fill {
            base.operation.filling_deg = Some(f);
        }
        if let Some(k) = steps {
            base.operation.steps_per_revolution = k;
        }
        add_counterweights(&mut base, counterweights)?;
        base.validate().map_err(|e| param_error(&e))?;
        let number = |what: String, v: f64| -> PyResult<f64> {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(crate::errors::ParameterError::new_err(format!(
                    "{what}: `{v}` is not a finite number"
                )))
            }
        };
        let mut objective = Vec::new();
        for (figure, weight, squared) in minimize {
            let mut t = Term::parse(&figure, number(format!("weight of `{figure}`"), weight)?);
            t.squared |= squared;
            objective.push(t);
        }
        let variables = vary
            .into_iter()
            .map(|(path, lower, upper)| {
                Ok(Variable {
                    lower: number(format!("lower bound of `{path}`"), lower)?,
                    upper: number(format!("upper bound of `{path}`"), upper)?,
                    path,
                })
            })
            .collect::<PyResult<Vec<_>>>()?;
        let limits = limits
            .into_iter()
            .map(|(figure, relation, value)| {
                let relation = match relation.as_str() {
                    "<=" => Relation::AtMost,
                    ">=" => Relation::AtLeast,
                    other => {
                        return Err(crate::errors::ParameterError::new_err(format!(
                            "limit on `{figure}`: the relation is '<=' or '>=', got '{other}'"
                        )))
                    }
                };
                Ok(Limit {
                    value: number(format!("limit on `{figure}`"), value)?,
                    figure,
                    relation,
                })
            })
            .collect::<PyResult<Vec<_>>>()?;
        let source: Box<dyn GradientSource + Send> = match gradient {
            "exact" => Box::new(ExactSensitivities),
            "differences" => Box::new(CentralDifferences::default()),
            other => {
                return Err(crate::errors::ParameterError::new_err(format!(
                    "gradient '{other}': 'exact' or 'differences'"
                )))
            }
        };
        let problem = Problem {
            base,
            variables,
            objective,
            limits,
        };
        let settings = Settings {
            max_iterations,
            ..Settings::default()
        };
        let watch = Watch::new(progress);
        let (run, mut watch) = py.detach(move || {
            let watch = RefCell::new(watch);
            let mut iterations = 0;
            // Ctrl-C is seen after each iteration; the optimiser cannot be
            // stopped from there but by unwinding its stack.
            let run = run_stoppable(|| {
                optimize(&problem, source.as_ref(), &settings, &|| {}, &mut |_| {
                    iterations += 1;
                    if watch
                        .borrow_mut()
                        .tick(iterations, settings.max_iterations as usize, false)
                    {
                        stop_now();
                    }
                })
                .map(|outcome| {
                    (
                        expander::study::optimize::report(&problem, &outcome),
                        outcome,
                    )
                })
            });
            (run, watch.into_inner())
        });
        if let Some(e) = watch.interrupt.0.take() {
            return Err(e);
        }
        let (json, outcome) = run
            .ok_or_else(|| RanotorError::new_err("the run was stopped"))?
            .map_err(|e| optimize_error(&e))?;
        let toml = outcome
            .params
            .to_toml_string()
            .map_err(|e| param_error(&e))?;
        let history = outcome
            .history
            .iter()
            .map(|r| (r.outer, r.iteration, r.objective, r.violation, r.x.clone()))
            .collect();
        Ok((toml, history, json.to_string()))
    })
}

/// Adds `k` point counterweights of zero mass, as the command's
/// `--counterweights K`: at the plate radius and z = +-(l_pr + R) / 2,
/// alternately on the plate's high side (angle 0) and its low side (180 deg).
fn add_counterweights(p: &mut ExpanderParams, k: usize) -> PyResult<()> {
    let (r, l) = (p.geometry.plate_radius_m, p.geometry.rod_length_m);
    let have = p.bodies.counterweights.len();
    if k > MAX_COUNTERWEIGHTS.saturating_sub(have) {
        return Err(crate::errors::ParameterError::new_err(format!(
            "counterweights {k}: at most {MAX_COUNTERWEIGHTS} counterweights in all (the parameters have {have})"
        )));
    }
    for j in 0..k {
        let (z, angle) = if j % 2 == 0 {
            (1.0, 0.0)
        } else {
            (-1.0, 180.0)
        };
        p.bodies
            .counterweights
            .push(Counterweight::point(0.0, r, z * 0.5 * (l + r), angle));
    }
    Ok(())
}
