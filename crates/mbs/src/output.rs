//! What `mbs run` writes: one CSV table per analysis, a JSON summary, the
//! SVG plots the file asks for, all into a directory whole or not at all
//! (the output directory writer and the plots are the `outputs` crate's).

use crate::animate::{AnimateOptions, Recording};
use crate::build::build;
use crate::error::{MbsError, Result};
use crate::run::{
    analysis_kind, prepare, require_analyses, row_count, run_analysis, AnalysisResult, Outcome,
};
use crate::schema::{ModelFile, PlotSpec};
use outputs::files::{write_atomic, OutputSet};
use outputs::plot::{render, Panel, Series};
use outputs::table::CsvWriter;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// The summary's figures of one column, kept as the rows arrive: the first
/// minimum and maximum with their times, and the sum for the mean.
#[derive(Debug, Clone, Copy)]
struct Figures {
    min: f64,
    time_of_min: f64,
    max: f64,
    time_of_max: f64,
    sum: f64,
}

impl Figures {
    fn first(v: f64, t: f64) -> Figures {
        // The sum starts where the standard library's float sum starts.
        let zero: f64 = std::iter::empty::<f64>().sum();
        Figures {
            min: v,
            time_of_min: t,
            max: v,
            time_of_max: t,
            sum: zero + v,
        }
    }
    fn add(&mut self, v: f64, t: f64) {
        if v < self.min {
            self.min = v;
            self.time_of_min = t;
        }
        if v > self.max {
            self.max = v;
            self.time_of_max = t;
        }
        self.sum += v;
    }
}

/// What the summary says of one analysis's table.
#[derive(Debug, Clone)]
pub struct TableSummary {
    /// The analysis's name.
    pub name: String,
    /// Its type, as in the file.
    pub kind: &'static str,
    /// Column names.
    pub columns: Vec<String>,
    /// The number of rows.
    pub rows: usize,
    /// Facts (iterations, steps, dropped equations).
    pub facts: Vec<(String, serde_json::Value)>,
    figures: Vec<Figures>,
}

/// Beyond this many rows a plot keeps, of each run of rows, only those that
/// shape its lines (first, last, lowest, highest, first gap), so that its
/// memory and its SVG stay bounded; the tables keep every row.
pub const PLOT_ROWS: usize = 20_000;

/// A plot's SVG text and its index in the file's plots.
type Svg = (usize, String);

/// A point kept for a plot and the row it came from.
type Kept = (usize, f64, f64);

/// The points of one series of a plot, gathered as the rows arrive.
#[derive(Debug)]
struct SeriesPoints {
    column: usize,
    points: Vec<(f64, f64)>,
    /// In the current run of rows: first, last, lowest, highest, first gap.
    run: [Option<Kept>; 5],
}

/// The points of one plot of an analysis.
#[derive(Debug)]
struct PlotPoints {
    plot: usize,
    x: usize,
    series: Vec<SeriesPoints>,
    /// Rows per run (1: every row is kept).
    per_run: usize,
}

impl PlotPoints {
    fn add(&mut self, k: usize, row: &[f64]) {
        let x = row[self.x];
        for s in &mut self.series {
            let y = row[s.column];
            if self.per_run == 1 {
                s.points.push((x, y));
                continue;
            }
            if k % self.per_run == 0 {
                s.flush();
            }
            let p = Some((k, x, y));
            if s.run[0].is_none() {
                s.run[0] = p;
            }
            s.run[1] = p;
            if x.is_finite() && y.is_finite() {
                if s.run[2].is_none_or(|(_, _, lo)| y < lo) {
                    s.run[2] = p;
                }
                if s.run[3].is_none_or(|(_, _, hi)| y > hi) {
                    s.run[3] = p;
                }
            } else if s.run[4].is_none() {
                s.run[4] = p;
            }
        }
    }
}

impl SeriesPoints {
    /// Moves the current run's kept points, in row order, to `points`.
    fn flush(&mut self) {
        let mut kept: Vec<Kept> = self.run.iter_mut().filter_map(Option::take).collect();
        kept.sort_by_key(|p| p.0);
        kept.dedup_by_key(|p| p.0);
        self.points.extend(kept.into_iter().map(|(_, x, y)| (x, y)));
    }
}

/// One analysis's table written to `out` row by row, with the running
/// figures of the summary and the points of its plots: what a run holds
/// does not grow with its rows (but for plots up to [`PLOT_ROWS`]).
#[derive(Debug)]
pub struct TableWriter<W: std::io::Write> {
    csv: CsvWriter<W>,
    rows: usize,
    last_time: Option<f64>,
    figures: Vec<Figures>,
    plots: Vec<PlotPoints>,
}

impl<W: std::io::Write> TableWriter<W> {
    /// Writes the header (unique names ending in their units) of the table
    /// of `analysis` in `file`, with `columns` and about `rows` rows;
    /// `path` names the table in errors.
    pub fn new(
        out: W,
        path: PathBuf,
        file: &ModelFile,
        analysis: &str,
        columns: &[String],
        rows: usize,
    ) -> Result<Self> {
        let csv = CsvWriter::new(out, path, columns.to_vec())?;
        let at = |name: &str| columns.iter().position(|c| c == name);
        let per_run = if rows <= PLOT_ROWS {
            1
        } else {
            rows.div_ceil(PLOT_ROWS / 5)
        };
        let plots = file
            .plots
            .iter()
            .enumerate()
            .filter(|(_, p)| p.analysis == analysis)
            .filter_map(|(k, p)| {
                Some(PlotPoints {
                    plot: k,
                    x: at(&p.x)?,
                    series: p
                        .y
                        .iter()
                        .map(|c| {
                            Some(SeriesPoints {
                                column: at(c)?,
                                points: Vec::new(),
                                run: [None; 5],
                            })
                        })
                        .collect::<Option<_>>()?,
                    per_run,
                })
            })
            .collect();
        Ok(TableWriter {
            csv,
            rows: 0,
            last_time: None,
            figures: Vec::new(),
            plots,
        })
    }

    /// Writes one row (time first).
    pub fn row(&mut self, row: &[f64]) -> Result<()> {
        let t = row.first().copied().unwrap_or(f64::NAN);
        self.csv.row(row.iter().copied(), || {
            format!("t = {} s", outputs::number::num(t))
        })?;
        if self.rows == 0 {
            self.figures = row.iter().skip(1).map(|&v| Figures::first(v, t)).collect();
        } else {
            for (f, &v) in self.figures.iter_mut().zip(row.iter().skip(1)) {
                f.add(v, t);
            }
        }
        for p in &mut self.plots {
            p.add(self.rows, row);
        }
        self.rows += 1;
        self.last_time = Some(t);
        Ok(())
    }

    /// The rows written so far and the time of the last.
    pub fn written(&self) -> (usize, Option<f64>) {
        (self.rows, self.last_time)
    }

    /// The writer, the table's summary and its plots (by their index in
    /// the file's plots).
    pub fn finish(
        self,
        name: &str,
        columns: &[String],
        outcome: Outcome,
        file: &ModelFile,
    ) -> Result<(W, TableSummary, Vec<Svg>)> {
        let mut svgs = Vec::new();
        for mut p in self.plots {
            for s in &mut p.series {
                s.flush();
            }
            let spec = &file.plots[p.plot];
            let points = p.series.into_iter().map(|s| s.points).collect();
            svgs.push((p.plot, svg_of(spec, points)?));
        }
        let summary = TableSummary {
            name: name.to_string(),
            kind: outcome.kind,
            columns: columns.to_vec(),
            rows: self.rows,
            facts: outcome.facts,
            figures: self.figures,
        };
        Ok((self.csv.finish()?, summary, svgs))
    }
}

fn number(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

/// The JSON summary: per analysis, its facts and each column's minimum,
/// maximum (with their times) and mean.
pub fn summary_json(file: &ModelFile, tables: &[TableSummary]) -> String {
    let analyses: Vec<Value> = tables
        .iter()
        .map(|r| {
            let columns: Vec<Value> = r
                .columns
                .iter()
                .skip(1)
                .enumerate()
                .map(|(k, c)| {
                    let f = r.figures.get(k).copied().unwrap_or(Figures {
                        min: f64::NAN,
                        time_of_min: f64::NAN,
                        max: f64::NAN,
                        time_of_max: f64::NAN,
                        sum: 0.0,
                    });
                    json!({
                        "name": c,
                        "min": number(f.min),
                        "time_of_min_s": number(f.time_of_min),
                        "max": number(f.max),
                        "time_of_max_s": number(f.time_of_max),
                        "mean": number(f.sum / r.rows.max(1) as f64),
                    })
                })
                .collect();
            let mut o = serde_json::Map::new();
            o.insert("name".into(), r.name.clone().into());
            o.insert("type".into(), r.kind.into());
            o.insert("rows".into(), r.rows.into());
            o.insert("table".into(), format!("{}.csv", r.name).into());
            for (k, v) in &r.facts {
                o.insert(k.clone(), v.clone());
            }
            o.insert("columns".into(), columns.into());
            Value::Object(o)
        })
        .collect();
    let mut summary = json!({
        "model": file.name,
        "units": "SI",
        "analyses": analyses,
    });
    if let Some(failed) = tables
        .iter()
        .find(|t| t.facts.iter().any(|(k, _)| k == "failure"))
    {
        summary["failed_analysis"] = failed.name.clone().into();
    }
    serde_json::to_string_pretty(&summary).unwrap_or_default() + "\n"
}

/// An SVG line chart of the plot's series, `points[k]` for `plot.y[k]`
/// (non-finite points break the lines).
fn svg_of(plot: &PlotSpec, points: Vec<Vec<(f64, f64)>>) -> Result<String> {
    let series = plot
        .y
        .iter()
        .zip(points)
        .map(|(c, points)| Series {
            label: c.clone(),
            points,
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

/// Every file of a run held in memory: the tables, the summary and the plots.
pub fn run_files(file: &ModelFile, results: &[AnalysisResult]) -> Result<Vec<(String, Vec<u8>)>> {
    let mut files = Vec::new();
    let mut tables = Vec::new();
    let mut svgs = Vec::new();
    for r in results {
        let name = PathBuf::from(format!("{}.csv", r.name));
        let mut t = TableWriter::new(Vec::new(), name, file, &r.name, &r.columns, r.rows())?;
        for row in r.values.chunks(r.columns.len().max(1)) {
            t.row(row)?;
        }
        let outcome = Outcome {
            kind: r.kind,
            facts: r.facts.clone(),
        };
        let (csv, summary, plots) = t.finish(&r.name, &r.columns, outcome, file)?;
        files.push((format!("{}.csv", r.name), csv));
        tables.push(summary);
        svgs.extend(plots);
    }
    files.push((
        "summary.json".into(),
        summary_json(file, &tables).into_bytes(),
    ));
    svgs.sort_by_key(|p| p.0);
    for (k, svg) in svgs {
        files.push((file.plots[k].file.clone(), svg.into_bytes()));
    }
    Ok(files)
}

/// What [`run_into`] wrote.
#[derive(Debug, Clone)]
pub struct Written {
    /// Each analysis's table: its name, rows and columns.
    pub tables: Vec<(String, usize, usize)>,
    /// The number of files.
    pub files: usize,
    /// Warnings for the user: the given body velocities each analysis's
    /// start changed.
    pub warnings: Vec<String>,
}

/// Builds `file`, runs its analyses and writes their files into directory
/// `out`, whole or not at all: each table is streamed to its file as its
/// rows are computed; the summary and the plots follow; all appear together
/// when all are written. A failure leaves no file (and no `out` if it did
/// not exist), but for a failed analysis (an [`MbsError::Analysis`]): then
/// the files up to it are written, its table with the rows computed before
/// the failure, and the summary marks it (`failure` in the analysis,
/// `failed_analysis` at the top); the error returned is
/// [`MbsError::Stopped`]. `progress(analysis, done, total)` after each row.
pub fn run_into(
    file: &ModelFile,
    out: &Path,
    progress: &mut dyn FnMut(&str, usize, usize),
) -> Result<Written> {
    run_into_with(file, out, None, progress)
}

/// [`run_into`], and with `animate` the animation of the first time
/// history among the files ([`crate::animate`]): its shapes, mesh files
/// and force joints checked before anything is written.
pub fn run_into_with(
    file: &ModelFile,
    out: &Path,
    animate: Option<&AnimateOptions>,
    progress: &mut dyn FnMut(&str, usize, usize),
) -> Result<Written> {
    let built = build(file, true)?;
    require_analyses(file)?;
    let mut recorders = prepare(file, &built)?;
    let mut recording = animate
        .map(|o| Recording::new(file, &built, o))
        .transpose()?;
    if let Some(r) = &recording {
        let k = r.analysis;
        recorders[k] = r.recorder(recorders[k].clone());
    }
    let existed = out.exists();
    let written = OutputSet::create(out)
        .map_err(MbsError::from)
        .and_then(|mut set| {
            if let Some(r) = recording.as_mut() {
                // The animation's samples wait in a scratch file of the set.
                r.start(Box::new(set.scratch("animation.samples")?));
            }
            let mut stopped = None;
            let mut tables = Vec::new();
            let mut svgs = Vec::new();
            for (k, recorder) in recorders.iter().enumerate() {
                let a = &file.analyses[k];
                let name = format!("{}.csv", a.name());
                let path = set.final_path(&name);
                let f = set.file(&name)?;
                let columns = recorder.columns();
                let mut table = TableWriter::new(f, path, file, a.name(), columns, row_count(a))?;
                let animated = recording.as_mut().filter(|r| r.analysis == k);
                let outcome = match animated {
                    Some(r) => run_analysis(
                        file,
                        &built,
                        recorder,
                        k,
                        &mut |row| {
                            r.add(columns, row);
                            table.row(&row[..columns.len()])
                        },
                        &mut |d, t| progress(a.name(), d, t),
                    ),
                    None => run_analysis(
                        file,
                        &built,
                        recorder,
                        k,
                        &mut |row| table.row(row),
                        &mut |d, t| progress(a.name(), d, t),
                    ),
                };
                // A failed analysis keeps its rows: its table, the summary
                // (which marks the failure) and the plots so far are
                // written as a complete run's are, and the run stops.
                let (outcome, failure) = match outcome {
                    Ok(o) => (o, None),
                    Err(e @ MbsError::Analysis { .. }) => {
                        let (rows, last_time) = table.written();
                        let failure = json!({
                            "message": e.to_string(),
                            "rows": rows,
                            "last_time_s": last_time.map_or(Value::Null, number),
                        });
                        let outcome = Outcome {
                            kind: analysis_kind(a),
                            facts: vec![("failure".into(), failure)],
                        };
                        let stopped = MbsError::Stopped {
                            source: Box::new(e),
                            rows,
                            last_time,
                            table: out.join(&name).display().to_string(),
                        };
                        (outcome, Some(stopped))
                    }
                    Err(e) => return Err(e),
                };
                progress(a.name(), 1, 1);
                let (f, summary, plots) = table.finish(a.name(), columns, outcome, file)?;
                set.close(&name, f)?;
                tables.push(summary);
                svgs.extend(plots);
                if failure.is_some() {
                    stopped = failure;
                    break;
                }
            }
            set.write("summary.json", summary_json(file, &tables).as_bytes())?;
            svgs.sort_by_key(|p| p.0);
            for (k, svg) in &svgs {
                set.write(&file.plots[*k].file, svg.as_bytes())?;
            }
            let mut files = tables.len() + 1 + svgs.len();
            if let Some(r) = recording.as_mut().filter(|r| r.rows() > 0) {
                r.write_files(&mut set)?;
                files += 2;
            }
            set.commit()?;
            if let Some(e) = stopped {
                return Err(e);
            }
            let warnings = tables
                .iter()
                .flat_map(|t| {
                    t.facts
                        .iter()
                        .filter(|(k, _)| k == crate::run::INITIAL_CHANGES)
                        .filter_map(|(_, v)| v.as_array())
                        .flatten()
                        .filter_map(|m| m.as_str())
                        .map(move |m| format!("analysis '{}': {m}", t.name))
                })
                .collect();
            Ok(Written {
                tables: tables
                    .iter()
                    .map(|t| (t.name.clone(), t.rows, t.columns.len()))
                    .collect(),
                files,
                warnings,
            })
        });
    if written
        .as_ref()
        .is_err_and(|e| !matches!(e, MbsError::Stopped { .. }))
        && !existed
    {
        let _ = std::fs::remove_dir(out);
    }
    written
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A plot of 10^6 rows keeps at most PLOT_ROWS points, among them the
    /// first and last rows, a one-row spike (the highest point) and a gap.
    #[test]
    fn a_long_plot_keeps_its_shape_in_bounded_points() {
        let file = crate::parse(
            "name = \"m\"\n[[plots]]\nfile = \"p.svg\"\nanalysis = \"a\"\ny = [\"y\"]\n",
            crate::Format::Toml,
        )
        .unwrap();
        let columns = ["time_s".to_string(), "y".to_string()];
        let rows = 1_000_000;
        let mut t =
            TableWriter::new(std::io::sink(), "a.csv".into(), &file, "a", &columns, rows).unwrap();
        for k in 0..rows {
            let y = match k {
                654_321 => 10.0,
                700_000 => f64::NAN,
                _ => (k as f64 * 1e-4).sin(),
            };
            t.row(&[k as f64, y]).unwrap();
        }
        let mut p = t.plots.pop().unwrap();
        let s = &mut p.series[0];
        s.flush();
        assert!(s.points.len() <= PLOT_ROWS, "{}", s.points.len());
        assert_eq!(s.points[0], (0.0, 0.0));
        assert_eq!(s.points.last().unwrap().0, (rows - 1) as f64);
        assert!(s.points.contains(&(654_321.0, 10.0)));
        assert!(s.points.iter().any(|p| p.0 == 700_000.0 && p.1.is_nan()));
        assert!(s.points.windows(2).all(|w| w[0].0 < w[1].0));
    }
}
