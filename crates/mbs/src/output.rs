//! What `mbs run` writes: one CSV table per analysis, a JSON summary, the
//! SVG plots the file asks for, all into a directory whole or not at all
//! (the output directory writer and the plots are the `outputs` crate's).

use crate::error::{MbsError, Result};
use crate::run::AnalysisResult;
use crate::schema::{ModelFile, PlotSpec};
use outputs::files::{write_atomic, OutputSet};
use outputs::plot::{render, Panel, Series};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::Path;

/// A CSV field, quoted when it holds a comma, a quote or a line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The CSV table of one analysis: a header of unique names ending in their
/// units, then one row per output time. Numbers are written in the
/// shortest form that reads back to the same `f64` (in exponent notation
/// below 1e-5 and from 1e16 on).
pub fn csv_text(result: &AnalysisResult) -> String {
    let mut s = String::new();
    let header: Vec<String> = result.columns.iter().map(|c| csv_field(c)).collect();
    s.push_str(&header.join(","));
    s.push('\n');
    for row in result.values.chunks(result.columns.len().max(1)) {
        for (k, v) in row.iter().enumerate() {
            if k > 0 {
                s.push(',');
            }
            let _ = if *v == 0.0 {
                write!(s, "0")
            } else if (1e-5..1e16).contains(&v.abs()) || !v.is_finite() {
                write!(s, "{v}")
            } else {
                write!(s, "{v:e}")
            };
        }
        s.push('\n');
    }
    s
}

fn number(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

/// The JSON summary: per analysis, its facts and each column's minimum,
/// maximum (with their times) and mean.
pub fn summary_json(file: &ModelFile, results: &[AnalysisResult]) -> String {
    let analyses: Vec<Value> = results
        .iter()
        .map(|r| {
            let time = r.column("time_s").unwrap_or_default();
            let columns: Vec<Value> = r
                .columns
                .iter()
                .skip(1)
                .map(|c| {
                    let v = r.column(c).unwrap_or_default();
                    let (mut lo, mut hi) = (0, 0);
                    for k in 0..v.len() {
                        if v[k] < v[lo] {
                            lo = k;
                        }
                        if v[k] > v[hi] {
                            hi = k;
                        }
                    }
                    let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
                    json!({
                        "name": c,
                        "min": number(v.get(lo).copied().unwrap_or(f64::NAN)),
                        "time_of_min_s": number(time.get(lo).copied().unwrap_or(f64::NAN)),
                        "max": number(v.get(hi).copied().unwrap_or(f64::NAN)),
                        "time_of_max_s": number(time.get(hi).copied().unwrap_or(f64::NAN)),
                        "mean": number(mean),
                    })
                })
                .collect();
            let mut o = serde_json::Map::new();
            o.insert("name".into(), r.name.clone().into());
            o.insert("type".into(), r.kind.into());
            o.insert("rows".into(), r.rows().into());
            o.insert("table".into(), format!("{}.csv", r.name).into());
            for (k, v) in &r.facts {
                o.insert(k.clone(), v.clone());
            }
            o.insert("columns".into(), columns.into());
            Value::Object(o)
        })
        .collect();
    let summary = json!({
        "model": file.name,
        "units": "SI",
        "analyses": analyses,
    });
    serde_json::to_string_pretty(&summary).unwrap_or_default() + "\n"
}

/// An SVG line chart of the plot's columns (non-finite points break the lines).
pub fn svg_plot(plot: &PlotSpec, result: &AnalysisResult) -> Result<String> {
    let x = result.column(&plot.x).unwrap_or_default();
    let series = plot
        .y
        .iter()
        .map(|c| Series {
            label: c.clone(),
            points: x
                .iter()
                .copied()
                .zip(result.column(c).unwrap_or_default())
                .collect(),
            shape: None,
        })
        .collect();
    let panel = Panel {
        title: String::new(),
        x_label: plot.x.clone(),
        y_label: plot.y.join(", "),
        series,
        equal_aspect: false,
    };
    let title = plot.title.as_deref().unwrap_or(&plot.file);
    render(title, 1, 1, &[panel], 800, 500).map_err(|e| MbsError::Output {
        what: plot.file.clone(),
        message: e.to_string(),
    })
}

/// Writes one file whole or not at all.
pub fn write_file(path: &Path, text: &str) -> Result<()> {
    Ok(write_atomic(path, text.as_bytes())?)
}

/// Every file of a run: the tables, the summary and the plots.
pub fn run_files(file: &ModelFile, results: &[AnalysisResult]) -> Result<Vec<(String, Vec<u8>)>> {
    let mut files: Vec<(String, Vec<u8>)> = results
        .iter()
        .map(|r| (format!("{}.csv", r.name), csv_text(r).into_bytes()))
        .collect();
    files.push((
        "summary.json".into(),
        summary_json(file, results).into_bytes(),
    ));
    for p in &file.plots {
        if let Some(r) = results.iter().find(|r| r.name == p.analysis) {
            files.push((p.file.clone(), svg_plot(p, r)?.into_bytes()));
        }
    }
    Ok(files)
}

/// Writes `files` into directory `out`, whole or not at all: they appear
/// together when all are written; a failure leaves no file (and no `out` if
/// it did not exist).
pub fn write_all(out: &Path, files: &[(String, Vec<u8>)]) -> Result<()> {
    let existed = out.exists();
    let written = OutputSet::create(out).and_then(|mut set| {
        for (name, bytes) in files {
            set.write(name, bytes)?;
        }
        set.commit()
    });
    if written.is_err() && !existed {
        let _ = std::fs::remove_dir(out);
    }
    Ok(written?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_with_commas_are_quoted() {
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(csv_field("plain.x_m"), "plain.x_m");
    }
}
