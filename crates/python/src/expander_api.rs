//! The Ranotor expander from Python: parameters (TOML text plus
//! `path = value` settings, the paths of `expander params --list`), one
//! revolution as the `expander run` table (the same columns, the same
//! numbers: the table's values are the CSV's before printing), its summary,
//! and sweeps as `expander sweep`'s table.

use crate::errors::{expander_error, guard, param_error};
use crate::model_api::table;
use crate::progress::Watch;
use expander::report::summary::{to_json, SummaryBuilder};
use expander::report::table::columns;
use expander::revolution::run_revolution_with;
use expander::study::sweep::case::figure_columns;
use expander::study::sweep::{run_cases, Axis, Design, Sampling};
use expander::{ExpanderError, ExpanderParams};
use pyo3::prelude::*;
use std::cell::RefCell;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(expander_params, m)?)?;
    m.add_function(wrap_pyfunction!(expander_parameter_list, m)?)?;
    m.add_function(wrap_pyfunction!(expander_run, m)?)?;
    m.add_function(wrap_pyfunction!(expander_sweep, m)?)?;
    Ok(())
}

/// The parameters: `text` (TOML, or the defaults) with `sets` applied.
pub(crate) fn params_of(text: Option<&str>, sets: &[(String, f64)]) -> PyResult<ExpanderParams> {
    let base = match text {
        Some(t) => ExpanderParams::from_toml_str(t).map_err(|e| param_error(&e))?,
        None => ExpanderParams::default(),
    };
    base.with_all(sets).map_err(|e| param_error(&e))
}

/// The parameters of one case, as the command's options make them: `rpm`,
/// `fill` and `steps` replace the parameters' when given; `no_steam`
/// removes the filling. Validated.
pub(crate) fn case_params(
    text: Option<&str>,
    sets: &[(String, f64)],
    rpm: Option<f64>,
    fill: Option<f64>,
    no_steam: bool,
    steps: Option<usize>,
) -> PyResult<ExpanderParams> {
    let mut p = params_of(text, sets)?;
    if let Some(r) = rpm {
        p.operation.speed_rpm = r;
    }
    if no_steam {
        p.operation.filling_deg = None;
    } else if let Some(f) = fill {
        p.operation.filling_deg = Some(f);
    }
    if let Some(k) = steps {
        p.operation.steps_per_revolution = k;
    }
    p.validate().map_err(|e| param_error(&e))?;
    Ok(p)
}

/// The parameters as TOML text, validated.
#[pyfunction]
#[pyo3(signature = (text=None, sets=Vec::new()))]
fn expander_params(text: Option<&str>, sets: Vec<(String, f64)>) -> PyResult<String> {
    guard(|| {
        let p = params_of(text, &sets)?;
        p.validate().map_err(|e| param_error(&e))?;
        p.to_toml_string().map_err(|e| param_error(&e))
    })
}

/// One parameter path: (path, unit, default or None, kind, limits).
type ParameterRow = (String, String, Option<f64>, String, Vec<String>);

/// Every parameter path.
#[pyfunction]
fn expander_parameter_list() -> PyResult<Vec<ParameterRow>> {
    guard(|| {
        let list = expander::params::parameter_paths().map_err(|e| param_error(&e))?;
        Ok(list
            .into_iter()
            .map(|p| {
                (
                    p.path,
                    p.unit.to_string(),
                    p.default,
                    format!("{:?}", p.kind).to_lowercase(),
                    p.limits,
                )
            })
            .collect())
    })
}

/// The run's error, or the interrupt that stopped it.
pub(crate) fn stopped(watch: &mut Watch, e: ExpanderError) -> PyErr {
    match watch.interrupt.0.take() {
        Some(i) => i,
        None => expander_error(&e),
    }
}

/// One revolution: (case name, columns, rows, summary JSON). `rpm`,
/// `fill` and `steps` replace the parameters' when given; `no_steam`
/// removes the filling.
#[pyfunction]
#[pyo3(signature = (text=None, sets=Vec::new(), rpm=None, fill=None, no_steam=false, steps=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn expander_run<'py>(
    py: Python<'py>,
    text: Option<&str>,
    sets: Vec<(String, f64)>,
    rpm: Option<f64>,
    fill: Option<f64>,
    no_steam: bool,
    steps: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<(String, Vec<String>, Bound<'py, PyAny>, String)> {
    guard(|| {
        let p = case_params(text, &sets, rpm, fill, no_steam, steps)?;
        let pistons = p.geometry.piston_count;
        let watch = Watch::new(progress);
        let (run, mut watch) = py.detach(move || {
            let watch = RefCell::new(watch);
            let mut names: Vec<String> = Vec::new();
            let mut cols = None;
            let mut values = Vec::new();
            let mut summary = SummaryBuilder::new(pistons);
            let info = run_revolution_with(
                &p,
                |joints, rec| {
                    let c = cols.get_or_insert_with(|| columns(pistons, joints));
                    if names.is_empty() {
                        names = c.iter().map(|c| c.name.clone()).collect();
                    }
                    values.extend(c.iter().map(|c| (c.value)(rec)));
                    summary.add(rec);
                    // Ctrl-C (seen by the progress check) stops the run at this step.
                    if watch.borrow().interrupt.0.is_some() {
                        return Err(ExpanderError::Output("interrupted".into()));
                    }
                    Ok(())
                },
                |done, total| {
                    watch.borrow_mut().tick(done, total, false);
                },
            );
            let run = info.and_then(|info| {
                let s = summary.finish(&info)?;
                Ok((p.case_name(), names, values, to_json(&s)?))
            });
            (run, watch.into_inner())
        });
        if let Some(e) = watch.interrupt.0.take() {
            return Err(e);
        }
        let (case, names, values, json) = run.map_err(|e| stopped(&mut watch, e))?;
        let (names, array) = table(py, names, values)?;
        Ok((
            case,
            names,
            array,
            String::from_utf8_lossy(&json).into_owned(),
        ))
    })
}

/// A sweep row: case, varied values, figures (None where a case has none), error.
type SweepRow = (usize, Vec<f64>, Vec<Option<f64>>, Option<String>);

/// A sweep of `vary` (the `--vary` arguments: `path=a:b:n`, `path=v1,v2`)
/// on the parameters: (columns, rows in case order).
#[pyfunction]
#[pyo3(signature = (vary, text=None, sets=Vec::new(), steps=None, samples=None, seed=0, threads=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn expander_sweep(
    py: Python<'_>,
    vary: Vec<String>,
    text: Option<&str>,
    sets: Vec<(String, f64)>,
    steps: Option<usize>,
    samples: Option<usize>,
    seed: u64,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<(Vec<String>, Vec<SweepRow>)> {
    guard(|| {
        let mut base = params_of(text, &sets)?;
        if let Some(k) = steps {
            base.operation.steps_per_revolution = k;
        }
        base.validate().map_err(|e| param_error(&e))?;
        let fail = |e: ExpanderError| expander_error(&e);
        let axes = vary
            .iter()
            .map(|a| Axis::parse(a, &base))
            .collect::<Result<Vec<Axis>, _>>()
            .map_err(|e| fail(e.into()))?;
        let sampling = match samples {
            Some(samples) => Sampling::LatinHypercube { samples, seed },
            None => Sampling::Grid,
        };
        let design = Design::new(axes, sampling).map_err(|e| fail(e.into()))?;
        let figures = figure_columns(&base, &design).map_err(fail)?;
        let cols = expander::study::sweep::table::columns(&design.paths(), &figures)
            .map_err(|e| fail(e.into()))?;
        let total = design.case_count();
        let watch = Watch::new(progress);
        let (run, rows, mut watch) = py.detach(move || {
            let watch = RefCell::new(watch);
            let mut rows: Vec<SweepRow> = Vec::with_capacity(total);
            let run = run_cases(&base, &design, 0..total, threads, &|| {}, |o| {
                let (figs, error) = match &o.figures {
                    Ok(fs) => (
                        figures
                            .iter()
                            .map(|n| fs.iter().find(|f| &f.name == n).map(|f| f.value))
                            .collect(),
                        None,
                    ),
                    Err(m) => (vec![None; figures.len()], Some(m.clone())),
                };
                rows.push((o.case, o.values, figs, error));
                if watch.borrow_mut().tick(rows.len(), total, false) {
                    return Err(ExpanderError::Output("interrupted".into()));
                }
                Ok(())
            });
            (run, rows, watch.into_inner())
        });
        if let Some(e) = watch.interrupt.0.take() {
            return Err(e);
        }
        run.map_err(|e| stopped(&mut watch, e))?;
        watch.tick(total, total, true);
        if let Some(e) = watch.interrupt.0.take() {
            return Err(e);
        }
        Ok((cols, rows))
    })
}
