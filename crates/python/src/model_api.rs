//! Model files (the `mbs` schema) from Python: check, run (every analysis
//! of the file, each table a numpy array with the CSV's column names) and
//! convert between TOML and JSON. The Python model builder writes this
//! schema, so that a model built in Python and its file are one thing.

use crate::errors::{guard, mbs_error};
use crate::progress::{run_stoppable, stop_now, Watch};
use mbs::{Format, MbsError, ModelFile};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::cell::RefCell;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(model_check, m)?)?;
    m.add_function(wrap_pyfunction!(model_convert, m)?)?;
    m.add_function(wrap_pyfunction!(model_run, m)?)?;
    Ok(())
}

fn format(name: &str) -> PyResult<Format> {
    match name {
        "toml" => Ok(Format::Toml),
        "json" => Ok(Format::Json),
        other => Err(crate::errors::ModelError::new_err(format!(
            "unknown format '{other}': 'toml' or 'json'"
        ))),
    }
}

fn parse(text: &str, fmt: &str) -> PyResult<ModelFile> {
    mbs::parse(text, format(fmt)?).map_err(|e| mbs_error(&e))
}

/// A table as (columns, 2-D float64 array of rows).
pub fn table<'py>(
    py: Python<'py>,
    columns: Vec<String>,
    values: Vec<f64>,
) -> PyResult<(Vec<String>, Bound<'py, PyAny>)> {
    let n = columns.len().max(1);
    let rows = values.len() / n;
    let array = PyArray1::from_vec(py, values).reshape([rows, n])?;
    Ok((columns, array.into_any()))
}

/// Checks a model file's text: the report's text and its figures.
#[pyfunction]
fn model_check<'py>(
    py: Python<'py>,
    text: &str,
    fmt: &str,
) -> PyResult<(String, Bound<'py, PyDict>)> {
    guard(|| {
        let file = parse(text, fmt)?;
        let report = py
            .detach(|| mbs::check::check(&file))
            .map_err(|e| mbs_error(&e))?;
        let d = PyDict::new(py);
        d.set_item("model", &report.model)?;
        d.set_item("bodies", report.bodies)?;
        d.set_item("markers", report.markers)?;
        d.set_item("joints", report.joints.len())?;
        d.set_item("drivers", report.drivers)?;
        d.set_item("forces", report.forces)?;
        d.set_item("joint_equations", report.joint_equations)?;
        d.set_item("driver_equations", report.driver_equations)?;
        d.set_item("mobility_formula_dof", report.mobility_formula_dof)?;
        d.set_item("rank_dof", report.rank_dof)?;
        d.set_item("free_dof_with_drivers", report.free_dof_with_drivers)?;
        let names = |v: &[multibody::EquationRef]| -> Vec<String> {
            v.iter().map(|e| e.to_string()).collect()
        };
        d.set_item("redundant", names(&report.redundant))?;
        d.set_item(
            "redundant_with_drivers",
            names(&report.redundant_with_drivers),
        )?;
        Ok((report.to_string(), d))
    })
}

/// A model file's text in the other format (checked against the schema).
#[pyfunction]
fn model_convert(text: &str, from: &str, to: &str) -> PyResult<String> {
    guard(|| {
        let file = parse(text, from)?;
        mbs::to_text(&file, format(to)?).map_err(|e| mbs_error(&e))
    })
}

/// One analysis's output: its name, type, columns, rows and summary facts (JSON).
type AnalysisOut<'py> = (String, String, Vec<String>, Bound<'py, PyAny>, String);

/// Builds a model file's text and runs its analyses (all, or those named
/// in `only`), in order. `progress(done, total)` is called as rows are
/// made, and every 0.1 s within forward dynamics' steps; Ctrl-C stops the
/// run there with `KeyboardInterrupt`.
#[pyfunction]
#[pyo3(signature = (text, fmt, only=None, progress=None))]
fn model_run<'py>(
    py: Python<'py>,
    text: &str,
    fmt: &str,
    only: Option<Vec<String>>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Vec<AnalysisOut<'py>>> {
    guard(|| {
        let file = parse(text, fmt)?;
        if let Some(names) = &only {
            for n in names {
                if !file.analyses.iter().any(|a| a.name() == n) {
                    return Err(crate::errors::ModelError::new_err(format!(
                        "no analysis named '{n}'; analyses are: {}",
                        file.analyses
                            .iter()
                            .map(|a| a.name())
                            .collect::<Vec<_>>()
                            .join(", ")
                    )));
                }
            }
        }
        let watch = Watch::new(progress);
        let (run, watch) = py.detach(move || {
            let watch = RefCell::new(watch);
            let run = run_stoppable(|| run_file(&file, only.as_deref(), &watch));
            (run, watch.into_inner())
        });
        let mut watch = watch;
        if let Some(e) = watch.interrupt.0.take() {
            return Err(e);
        }
        let results = run
            .ok_or_else(|| crate::errors::RanotorError::new_err("the run was stopped"))?
            .map_err(|e| mbs_error(&e))?;
        watch.tick(1, 1, true);
        if let Some(e) = watch.interrupt.0.take() {
            return Err(e);
        }
        let mut out = Vec::new();
        for r in results {
            let facts: serde_json::Map<String, serde_json::Value> = r.facts.into_iter().collect();
            let (columns, array) = table(py, r.columns, r.values)?;
            out.push((
                r.name,
                r.kind.to_string(),
                columns,
                array,
                serde_json::Value::Object(facts).to_string(),
            ));
        }
        Ok(out)
    })
}

/// Runs the file's analyses (those in `only`, if given), each table in memory.
fn run_file(
    file: &ModelFile,
    only: Option<&[String]>,
    watch: &RefCell<Watch>,
) -> Result<Vec<mbs::run::AnalysisResult>, MbsError> {
    let built = mbs::build::build(file, true)?;
    mbs::run::require_analyses(file)?;
    let recorders = mbs::run::prepare(file, &built)?;
    let mut results = Vec::new();
    for (k, r) in recorders.iter().enumerate() {
        let a = &file.analyses[k];
        if let Some(names) = only {
            if !names.iter().any(|n| n == a.name()) {
                continue;
            }
        }
        let mut values = Vec::new();
        let total = mbs::run::row_count(a);
        let outcome = mbs::run::run_analysis(
            file,
            &built,
            r,
            k,
            &mut |row| {
                values.extend_from_slice(row);
                let rows = values.len() / row.len().max(1);
                if watch.borrow_mut().tick(rows, total, false) {
                    return Err(MbsError::Output {
                        what: format!("analysis '{}'", a.name()),
                        message: "interrupted".into(),
                    });
                }
                Ok(())
            },
            // Called within the integrator's step loop too (every 50 ms):
            // Ctrl-C stops a run whose output rows are far apart there.
            &mut |done, total| {
                if watch.borrow_mut().tick(done, total, false) {
                    stop_now();
                }
            },
        )?;
        results.push(mbs::run::AnalysisResult {
            name: a.name().to_string(),
            kind: outcome.kind,
            columns: r.columns().to_vec(),
            values,
            facts: outcome.facts,
        });
    }
    Ok(results)
}
