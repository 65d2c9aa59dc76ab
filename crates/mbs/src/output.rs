//! What `mbs run` writes: one CSV table per analysis, a JSON summary, the
//! SVG plots the file asks for, all into a directory whole or not at all
//! (every file is written into a temporary directory beside the output
//! first, and moved into place only when all are written).

use crate::error::{MbsError, Result};
use crate::run::AnalysisResult;
use crate::schema::{ModelFile, PlotSpec};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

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

/// Ticks at 1, 2 or 5 times a power of ten covering [lo, hi].
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).max(f64::MIN_POSITIVE);
    let raw = span / 6.0;
    let p = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * p);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last.min(first + 20))
        .map(|k| k as f64 * step)
        .collect()
}

fn label(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e5 || v.abs() < 1e-3 {
        format!("{v:.3e}")
    } else {
        let s = format!("{v:.6}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// An SVG line chart of the plot's columns (non-finite points break the lines).
pub fn svg_plot(plot: &PlotSpec, result: &AnalysisResult) -> String {
    const COLOURS: [&str; 8] = [
        "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
    ];
    let (w, h) = (800.0, 500.0);
    let (left, right, top, bottom) = (90.0, 20.0, 40.0, 60.0 + 18.0 * plot.y.len() as f64);
    let x = result.column(&plot.x).unwrap_or_default();
    let ys: Vec<Vec<f64>> = plot
        .y
        .iter()
        .map(|c| result.column(c).unwrap_or_default())
        .collect();
    let range = |vals: &mut dyn Iterator<Item = f64>| {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in vals.filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        if !lo.is_finite() {
            (0.0, 1.0)
        } else if hi - lo <= 1e-12 * hi.abs().max(1e-300) {
            (lo - 0.5 * lo.abs().max(1.0), hi + 0.5 * hi.abs().max(1.0))
        } else {
            (lo, hi)
        }
    };
    let (x0, x1) = range(&mut x.iter().copied());
    let (y0, y1) = range(&mut ys.iter().flatten().copied());
    let pw = w - left - right;
    let ph = h - top - bottom;
    let sx = |v: f64| left + (v - x0) / (x1 - x0) * pw;
    let sy = |v: f64| top + ph - (v - y0) / (y1 - y0) * ph;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let title = plot.title.clone().unwrap_or_else(|| plot.file.clone());
    let _ = writeln!(
        s,
        r#"<text x="{}" y="24" text-anchor="middle" font-size="16">{}</text>"#,
        w / 2.0,
        escape(&title)
    );
    for t in ticks(x0, x1) {
        let px = sx(t);
        let _ = writeln!(
            s,
            r##"<line x1="{px:.2}" y1="{top}" x2="{px:.2}" y2="{:.2}" stroke="#e0e0e0"/><text x="{px:.2}" y="{:.2}" text-anchor="middle">{}</text>"##,
            top + ph,
            top + ph + 16.0,
            label(t)
        );
    }
    for t in ticks(y0, y1) {
        let py = sy(t);
        let _ = writeln!(
            s,
            r##"<line x1="{left}" y1="{py:.2}" x2="{:.2}" y2="{py:.2}" stroke="#e0e0e0"/><text x="{:.2}" y="{:.2}" text-anchor="end">{}</text>"##,
            left + pw,
            left - 6.0,
            py + 4.0,
            label(t)
        );
    }
    let _ = writeln!(
        s,
        r#"<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="none" stroke="black"/>"#
    );
    let _ = writeln!(
        s,
        r#"<text x="{:.2}" y="{:.2}" text-anchor="middle">{}</text>"#,
        left + pw / 2.0,
        top + ph + 36.0,
        escape(&plot.x)
    );
    for (k, y) in ys.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let mut segment: Vec<String> = Vec::new();
        let flush = |segment: &mut Vec<String>, s: &mut String| {
            if segment.len() > 1 {
                let _ = writeln!(
                    s,
                    r#"<polyline fill="none" stroke="{colour}" stroke-width="1.5" points="{}"/>"#,
                    segment.join(" ")
                );
            }
            segment.clear();
        };
        for (xv, yv) in x.iter().zip(y) {
            if xv.is_finite() && yv.is_finite() {
                segment.push(format!("{:.2},{:.2}", sx(*xv), sy(*yv)));
            } else {
                flush(&mut segment, &mut s);
            }
        }
        flush(&mut segment, &mut s);
        let ly = top + ph + 52.0 + 18.0 * k as f64;
        let _ = writeln!(
            s,
            r#"<line x1="{left}" y1="{ly:.2}" x2="{:.2}" y2="{ly:.2}" stroke="{colour}" stroke-width="2"/><text x="{:.2}" y="{:.2}">{}</text>"#,
            left + 30.0,
            left + 36.0,
            ly + 4.0,
            escape(&plot.y[k])
        );
    }
    s.push_str("</svg>\n");
    s
}

/// Writes one file whole or not at all: into a temporary file beside it,
/// then renamed into place.
pub fn write_file(path: &Path, text: &str) -> Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.partial-{}", std::process::id()));
    std::fs::write(&tmp, text)
        .and_then(|_| std::fs::rename(&tmp, path))
        .map_err(|source| {
            let _ = std::fs::remove_file(&tmp);
            MbsError::Io {
                path: path.display().to_string(),
                source,
            }
        })
}

/// Every file of a run: the tables, the summary and the plots.
pub fn run_files(file: &ModelFile, results: &[AnalysisResult]) -> Vec<(String, Vec<u8>)> {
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
            files.push((p.file.clone(), svg_plot(p, r).into_bytes()));
        }
    }
    files
}

/// Writes `files` into directory `out`, whole or not at all: into a fresh
/// directory beside `out` first, then moved into place (the directory at
/// once if `out` does not exist, else file by file, each by a rename).
pub fn write_all(out: &Path, files: &[(String, Vec<u8>)]) -> Result<()> {
    let io = |path: &Path| {
        let path = path.display().to_string();
        move |source| MbsError::Io { path, source }
    };
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(io(&parent))?;
    let base = out
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = parent.join(format!(".{base}.partial-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let staged = (|| -> Result<()> {
        std::fs::create_dir(&tmp).map_err(io(&tmp))?;
        for (name, bytes) in files {
            let p = tmp.join(name);
            std::fs::write(&p, bytes).map_err(io(&p))?;
        }
        Ok(())
    })();
    if let Err(e) = staged {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e);
    }
    if !out.exists() {
        if std::fs::rename(&tmp, out).is_ok() {
            return Ok(());
        }
        std::fs::create_dir_all(out).map_err(io(out))?;
    }
    let moved = files.iter().try_for_each(|(name, _)| {
        let (from, to) = (tmp.join(name), out.join(name));
        std::fs::rename(&from, &to).map_err(io(&to))
    });
    let _ = std::fs::remove_dir_all(&tmp);
    moved
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_cover_the_range_with_round_steps() {
        let t = ticks(0.0, 1.0);
        assert_eq!(t.len(), 6);
        assert!(t
            .iter()
            .enumerate()
            .all(|(k, v)| (v - 0.2 * k as f64).abs() < 1e-15));
        let t = ticks(-3.7, 12.2);
        assert!(t.first().unwrap() >= &-3.7 && t.last().unwrap() <= &12.2);
        assert!((t[1] - t[0] - 5.0).abs() < 1e-12);
    }

    #[test]
    fn csv_fields_with_commas_are_quoted() {
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(csv_field("plain.x_m"), "plain.x_m");
    }
}
