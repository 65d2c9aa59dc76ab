//! SVG charts for reports: line series and marker sets in a grid of panels.
//!
//! Plain data in, one SVG file out, drawn with `plotters` (SVG backend only, no
//! font files needed: text is left to the SVG viewer, and its size is
//! estimated here for the layout).
//!
//! * Non-finite points (and points with a coordinate beyond ±1e300) are skipped;
//!   a line is broken where such a point was, so a gap shows.
//! * A panel without any finite point is drawn as an empty chart (axes, grid,
//!   labels and legend) over the range 0..1 (or -1..1 for `equal_aspect`).
//! * Ticks are chosen here ("nice" steps 1, 2, 2.5, 5 × 10ⁿ; for an axis whose
//!   label contains `[deg]` or `[°]`, steps of 15, 30, 45, 60, 90 or 180);
//!   numbers of magnitude ≥ 1e5 or < 1e-3 are written as `1.5e6`.
//! * The legend of each panel is put in whichever corner (or edge middle) of
//!   the plotting area covers the least data; if every place is covered, the
//!   y range is extended upwards to make room for it (not for `equal_aspect`,
//!   where the range grows symmetrically instead).
//! * The file is written to a temporary file in the same directory and renamed
//!   into place, so it is written whole or not at all.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::Shift;
use plotters::prelude::*;

/// A marker shape for special points.
///
/// * `Circle`: filled circle.
/// * `Rhomb`: hollow (white-filled) square rotated by 45°, thick coloured outline.
/// * `Square`: filled axis-aligned square.
/// * `Diamond`: filled rhombus, taller than wide (a stretched rotated square).
///
/// Filled shapes have a thin dark edge so they stand out on top of lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MarkerShape {
    Circle,
    Rhomb,
    Square,
    Diamond,
}

/// A labelled line.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// A labelled set of special points drawn as markers (no line).
#[derive(Debug, Clone)]
pub struct Markers {
    pub label: String,
    pub shape: MarkerShape,
    pub points: Vec<(f64, f64)>,
}

/// One panel of a figure.
///
/// `equal_aspect`: the same scale (data units per pixel) on both axes and a
/// range symmetric around 0 on each, with the same tick step on both axes
/// (for loci such as radial against tangential force).
/// An empty `title` draws no caption; an empty label leaves the entry out of
/// the legend.
#[derive(Debug, Clone)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub markers: Vec<Markers>,
    pub equal_aspect: bool,
}

/// Writes a figure of `rows` x `cols` panels (row-major) to `path` as SVG,
/// `width` x `height` pixels, with an overall `title` (none if empty).
///
/// Fewer panels than `rows * cols` leave the last cells blank; more panels,
/// a zero `rows`, `cols`, `width` or `height` are errors. Every error message
/// names `path`.
pub fn write_figure(
    path: &Path,
    title: &str,
    rows: usize,
    cols: usize,
    panels: &[Panel],
    width: u32,
    height: u32,
) -> Result<(), String> {
    let fail = |msg: String| format!("cannot write figure {}: {msg}", path.display());
    if rows == 0 || cols == 0 {
        return Err(fail(format!(
            "a grid of {rows} x {cols} panels has no cell"
        )));
    }
    if panels.len() > rows.saturating_mul(cols) {
        return Err(fail(format!(
            "{} panels do not fit in a grid of {rows} x {cols}",
            panels.len()
        )));
    }
    if width == 0 || height == 0 {
        return Err(fail(format!("size {width} x {height} pixels is empty")));
    }
    let svg = render(title, rows, cols, panels, width, height).map_err(fail)?;
    write_whole(path, svg.as_bytes()).map_err(fail)
}

/// Writes `bytes` to a temporary file beside `path`, then renames it to `path`.
fn write_whole(path: &Path, bytes: &[u8]) -> Result<(), String> {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let name = path
        .file_name()
        .ok_or_else(|| "the path has no file name".to_string())?
        .to_string_lossy()
        .into_owned();
    let tmp = path.with_file_name(format!(
        ".{name}.{}.{}.tmp",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    if let Err(e) = std::fs::write(&tmp, bytes) {
        let _ = std::fs::remove_file(&tmp);
        return Err(format!("writing {}: {e}", tmp.display()));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        format!("renaming {} into place: {e}", tmp.display())
    })
}

// ---------------------------------------------------------------------------
// Style

const FONT: &str = "sans-serif";

/// Tableau-10 colours, then ten darker ones, in order; series take them
/// first, marker sets next (colours repeat after twenty).
const PALETTE: [RGBColor; 20] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(40, 40, 40),
    RGBColor(0, 0, 139),
    RGBColor(128, 128, 0),
    RGBColor(0, 128, 128),
    RGBColor(128, 0, 0),
    RGBColor(85, 107, 47),
    RGBColor(75, 0, 130),
    RGBColor(205, 133, 63),
    RGBColor(199, 21, 133),
    RGBColor(70, 130, 180),
];

fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Font sizes in plotters units (the SVG font size is this / 1.24) and other
/// pixel sizes, scaled to the panel.
#[derive(Debug, Clone, Copy)]
struct Sizes {
    caption: f64,
    desc: f64,
    tick: f64,
    legend: f64,
    line: u32,
    marker: i32,
}

impl Sizes {
    fn for_cell(w: u32, h: u32) -> Self {
        let s = (f64::from(w) / 520.0)
            .min(f64::from(h) / 400.0)
            .clamp(0.8, 1.6);
        Sizes {
            caption: 20.0 * s,
            desc: 18.0 * s,
            tick: 16.0 * s,
            legend: 16.0 * s,
            line: (2.0 * s).round().max(1.0) as u32,
            marker: (5.0 * s).round().max(3.0) as i32,
        }
    }
}

/// Rendered height in pixels of text of plotters size `size`.
fn text_px(size: f64) -> f64 {
    size / 1.24
}

/// Estimated rendered width in pixels (generous: DejaVu Sans is wide).
fn text_width(size: f64, text: &str) -> f64 {
    text.chars().count() as f64 * 0.62 * text_px(size)
}

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

// ---------------------------------------------------------------------------
// Figure

fn render(
    title: &str,
    rows: usize,
    cols: usize,
    panels: &[Panel],
    width: u32,
    height: u32,
) -> Result<String, String> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let body = if title.trim().is_empty() {
            root.clone()
        } else {
            // A little larger than the panel captions.
            let per = |n: usize| u32::try_from(n).unwrap_or(u32::MAX).max(1);
            let cell = Sizes::for_cell(width / per(cols), height / per(rows));
            let font = (FONT, cell.caption * 1.25)
                .into_font()
                .style(FontStyle::Bold);
            let titled = root.titled(title, font).map_err(err)?;
            // A little air below the title.
            titled.margin(4, 0, 0, 0)
        };
        let cells = body.split_evenly((rows, cols));
        for (panel, cell) in panels.iter().zip(cells.iter()) {
            draw_panel(cell, panel)?;
        }
        root.present().map_err(err)?;
    }
    Ok(buf)
}

/// The finite points of a panel: each series as a list of unbroken runs, and
/// each marker set.
struct Data {
    runs: Vec<Vec<Vec<(f64, f64)>>>,
    marks: Vec<Vec<(f64, f64)>>,
}

fn usable(p: &(f64, f64)) -> bool {
    p.0.is_finite() && p.1.is_finite() && p.0.abs() <= 1e300 && p.1.abs() <= 1e300
}

impl Data {
    fn of(panel: &Panel) -> Self {
        let runs = panel
            .series
            .iter()
            .map(|s| {
                let mut runs = vec![];
                let mut run = vec![];
                for p in &s.points {
                    if usable(p) {
                        run.push(*p);
                    } else if !run.is_empty() {
                        runs.push(std::mem::take(&mut run));
                    }
                }
                if !run.is_empty() {
                    runs.push(run);
                }
                runs
            })
            .collect();
        let marks = panel
            .markers
            .iter()
            .map(|m| m.points.iter().copied().filter(usable).collect())
            .collect();
        Data { runs, marks }
    }

    fn points(&self) -> impl Iterator<Item = &(f64, f64)> {
        self.runs
            .iter()
            .flatten()
            .flatten()
            .chain(self.marks.iter().flatten())
    }

    /// (x min, x max, y min, y max), if there is any point.
    fn bounds(&self) -> Option<(f64, f64, f64, f64)> {
        let mut it = self.points();
        let first = it.next()?;
        Some(it.fold((first.0, first.0, first.1, first.1), |b, p| {
            (b.0.min(p.0), b.1.max(p.0), b.2.min(p.1), b.3.max(p.1))
        }))
    }
}

/// Pads `lo..hi` by `frac` of its span on each side (or a unit-ish amount if
/// the span is zero).
fn padded(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    let span = hi - lo;
    if span > 0.0 && span.is_finite() {
        (lo - frac * span, hi + frac * span)
    } else {
        let d = if lo.abs() > 0.0 { lo.abs() * 0.1 } else { 1.0 };
        (lo - d, hi + d)
    }
}

// ---------------------------------------------------------------------------
// Ticks

#[derive(Debug, Clone)]
struct Axis {
    lo: f64,
    hi: f64,
    step: f64,
    ticks: Vec<f64>,
    minor: Vec<f64>,
    sci: bool,
}

fn is_angle(label: &str) -> bool {
    label.contains("[deg]") || label.contains("[°]")
}

/// A nice step at least `raw`, and how many minor intervals to split it into.
fn nice_step(raw: f64, angle: bool) -> (f64, usize) {
    if !(raw.is_finite() && raw > 0.0) {
        return (1.0, 5);
    }
    if angle && (7.5..=180.0).contains(&raw) {
        for s in [15.0, 30.0, 45.0, 60.0, 90.0, 120.0, 180.0] {
            if s >= raw {
                return (s, 3);
            }
        }
    }
    let mag = 10f64.powf(raw.log10().floor());
    let n = raw / mag;
    let (m, minor) = if n <= 1.0 + 1e-9 {
        (1.0, 5)
    } else if n <= 2.0 + 1e-9 {
        (2.0, 4)
    } else if n <= 2.5 + 1e-9 {
        (2.5, 5)
    } else if n <= 5.0 + 1e-9 {
        (5.0, 5)
    } else {
        (10.0, 5)
    };
    (m * mag, minor)
}

fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let i0 = (lo / step - 1e-9).ceil();
    let i1 = (hi / step + 1e-9).floor();
    if !(i0.is_finite() && i1.is_finite()) || i1 < i0 || i1 - i0 > 2000.0 {
        return vec![];
    }
    (0..=(i1 - i0) as i64)
        .map(|k| (i0 + k as f64) * step)
        .collect()
}

impl Axis {
    /// Ticks over `lo..hi` with at most about one per `px_per_tick` pixels;
    /// with `label_size`, also at least a label's width (plus a gap) apart.
    fn new(
        lo: f64,
        hi: f64,
        px: f64,
        px_per_tick: f64,
        angle: bool,
        label_size: Option<f64>,
    ) -> Self {
        let mut n = (px / px_per_tick).floor().max(2.0);
        loop {
            let (step, minor_n) = nice_step((hi - lo) / n, angle);
            let axis = Self::with_step(lo, hi, step, minor_n, px);
            let fits = match label_size {
                Some(size) => axis.widest_label(size) + 16.0 <= px * step / (hi - lo),
                None => true,
            };
            if fits || n <= 2.0 {
                return axis;
            }
            n -= 1.0;
        }
    }

    fn with_step(lo: f64, hi: f64, step: f64, minor_n: usize, px: f64) -> Self {
        let ticks = multiples(lo, hi, step);
        let minor_step = step / minor_n as f64;
        let minor = if px * minor_step / (hi - lo) >= 8.0 {
            multiples(lo, hi, minor_step)
        } else {
            vec![]
        };
        let biggest = ticks.iter().fold(0f64, |m, t| m.max(t.abs()));
        let sci = biggest >= 1e5 || (biggest > 0.0 && biggest < 1e-3);
        Axis {
            lo,
            hi,
            step,
            ticks,
            minor,
            sci,
        }
    }

    fn label(&self, v: f64) -> String {
        format_tick(v, self.step, self.sci)
    }

    fn widest_label(&self, size: f64) -> f64 {
        self.ticks
            .iter()
            .map(|t| text_width(size, &self.label(*t)))
            .fold(0.0, f64::max)
    }
}

/// Smallest number of decimals that writes `x` exactly (to 1e-6), at most 12.
impl Ranged for Axis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let span = self.hi - self.lo;
        let t = (*v - self.lo) / span;
        if span <= 0.0 || !span.is_finite() || !t.is_finite() {
            return (limit.0 + limit.1) / 2;
        }
        let px = f64::from(limit.0) + f64::from(limit.1 - limit.0) * t;
        px.round().clamp(-1e9, 1e9) as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.minor.clone()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

fn decimals_of(x: f64) -> usize {
    (0..=12)
        .find(|&d| {
            let y = x * 10f64.powi(d as i32);
            (y - y.round()).abs() < 1e-6 * y.abs().max(1.0)
        })
        .unwrap_or(12)
}

fn format_tick(v: f64, step: f64, sci: bool) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let v = if v.abs() < step.abs() * 1e-6 { 0.0 } else { v };
    if !sci {
        return format!("{:.*}", decimals_of(step).min(12), v);
    }
    if v == 0.0 {
        return "0".to_string();
    }
    let mut e = v.abs().log10().floor() as i32;
    let se = step.abs().log10().floor() as i32;
    let extra = decimals_of(step.abs() / 10f64.powi(se)) as i32;
    let d = (e - se + extra).clamp(0, 12) as usize;
    let mut m = v / 10f64.powi(e);
    let rounded: f64 = format!("{:.*}", d, m).parse().unwrap_or(m);
    if rounded.abs() >= 10.0 {
        e += 1;
        m /= 10.0;
    }
    let mut s = format!("{:.*}", d, m);
    if s.contains('.') {
        s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    format!("{s}e{e}")
}

// ---------------------------------------------------------------------------
// Legend

struct Entry<'a> {
    label: &'a str,
    colour: RGBColor,
    /// None: a line sample.
    shape: Option<MarkerShape>,
}

fn entries(panel: &Panel) -> Vec<Entry<'_>> {
    let n = panel.series.len();
    let mut out = vec![];
    for (i, s) in panel.series.iter().enumerate() {
        if !s.label.trim().is_empty() {
            out.push(Entry {
                label: &s.label,
                colour: colour(i),
                shape: None,
            });
        }
    }
    for (j, m) in panel.markers.iter().enumerate() {
        if !m.label.trim().is_empty() {
            out.push(Entry {
                label: &m.label,
                colour: colour(n + j),
                shape: Some(m.shape),
            });
        }
    }
    out
}

#[derive(Debug, Clone, Copy)]
struct LegendBox {
    w: i32,
    h: i32,
    row: i32,
    pad: i32,
    sample: i32,
}

impl LegendBox {
    fn new(entries: &[Entry<'_>], sz: &Sizes) -> Self {
        let row = (text_px(sz.legend) * 1.45).ceil() as i32;
        let pad = 6;
        let sample = 30;
        let text = entries
            .iter()
            .map(|e| text_width(sz.legend, e.label))
            .fold(0.0, f64::max)
            .ceil() as i32;
        LegendBox {
            w: pad + sample + 8 + text + pad,
            h: pad + row * entries.len() as i32 + pad - 4,
            row,
            pad,
            sample,
        }
    }

    /// Candidate top-left corners in plotting-area pixels, best first.
    fn places(&self, pw: i32, ph: i32) -> Vec<(i32, i32)> {
        let m = 8;
        let (l, r) = (m, pw - self.w - m);
        let (t, b) = (m, ph - self.h - m);
        let (cx, cy) = ((pw - self.w) / 2, (ph - self.h) / 2);
        vec![
            (r, t),
            (l, t),
            (r, b),
            (l, b),
            (cx, t),
            (cx, b),
            (r, cy),
            (l, cy),
        ]
    }
}

/// Pixel samples (plotting-area coordinates) of everything drawn in a panel.
fn samples(data: &Data, x: &Axis, y: &Axis, pw: f64, ph: f64) -> Vec<(f64, f64)> {
    let map = |p: &(f64, f64)| {
        (
            (p.0 - x.lo) / (x.hi - x.lo) * pw,
            (y.hi - p.1) / (y.hi - y.lo) * ph,
        )
    };
    let mut out = vec![];
    for run in data.runs.iter().flatten() {
        let mut prev: Option<(f64, f64)> = None;
        for p in run {
            let q = map(p);
            if let Some(a) = prev {
                let len = ((q.0 - a.0).powi(2) + (q.1 - a.1).powi(2)).sqrt();
                let n = (len / 3.0).ceil().clamp(1.0, 400.0) as usize;
                for k in 1..=n {
                    let t = k as f64 / n as f64;
                    out.push((a.0 + t * (q.0 - a.0), a.1 + t * (q.1 - a.1)));
                }
            } else {
                out.push(q);
            }
            prev = Some(q);
        }
    }
    out.extend(data.marks.iter().flatten().map(map));
    out
}

/// The best place for the legend and how many samples it covers.
fn best_place(lb: &LegendBox, pts: &[(f64, f64)], pw: i32, ph: i32) -> ((i32, i32), usize) {
    let mut best = ((8, 8), usize::MAX);
    for (x0, y0) in lb.places(pw, ph) {
        let (x0f, y0f) = (f64::from(x0) - 5.0, f64::from(y0) - 5.0);
        let (x1f, y1f) = (f64::from(x0 + lb.w) + 5.0, f64::from(y0 + lb.h) + 5.0);
        let n = pts
            .iter()
            .filter(|p| p.0 >= x0f && p.0 <= x1f && p.1 >= y0f && p.1 <= y1f)
            .count();
        if n < best.1 {
            best = ((x0, y0), n);
        }
    }
    best
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry<'_>],
    lb: &LegendBox,
    at: (i32, i32),
    sz: &Sizes,
) -> Result<(), String> {
    let (x0, y0) = at;
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + lb.w, y0 + lb.h)],
        WHITE.mix(0.88).filled(),
    ))
    .map_err(err)?;
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + lb.w, y0 + lb.h)],
        BLACK.mix(0.45).stroke_width(1),
    ))
    .map_err(err)?;
    let font = (FONT, sz.legend).into_font().color(&BLACK);
    let style = font.pos(plotters::style::text_anchor::Pos::new(
        plotters::style::text_anchor::HPos::Left,
        plotters::style::text_anchor::VPos::Center,
    ));
    for (i, e) in entries.iter().enumerate() {
        let cy = y0 + lb.pad + lb.row * i as i32 + lb.row / 2 - 2;
        let sx = x0 + lb.pad;
        match e.shape {
            None => area
                .draw(&PathElement::new(
                    vec![(sx, cy), (sx + lb.sample, cy)],
                    e.colour.stroke_width(sz.line + 1),
                ))
                .map_err(err)?,
            Some(shape) => draw_marker(area, (sx + lb.sample / 2, cy), shape, e.colour, sz.marker)?,
        }
        area.draw_text(e.label, &style, (sx + lb.sample + 8, cy))
            .map_err(err)?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Markers

fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    shape: MarkerShape,
    c: RGBColor,
    r: i32,
) -> Result<(), String> {
    let edge = BLACK.mix(0.75).stroke_width(1);
    match shape {
        MarkerShape::Circle => {
            area.draw(&Circle::new((x, y), r, c.filled()))
                .map_err(err)?;
            area.draw(&Circle::new((x, y), r, edge)).map_err(err)?;
        }
        MarkerShape::Square => {
            let s = r - r / 5;
            let rect = [(x - s, y - s), (x + s, y + s)];
            area.draw(&Rectangle::new(rect, c.filled())).map_err(err)?;
            area.draw(&Rectangle::new(rect, edge)).map_err(err)?;
        }
        MarkerShape::Rhomb => {
            let s = r + 1;
            let pts = vec![(x, y - s), (x + s, y), (x, y + s), (x - s, y), (x, y - s)];
            area.draw(&Polygon::new(pts.clone(), WHITE.filled()))
                .map_err(err)?;
            area.draw(&PathElement::new(pts, c.stroke_width(2)))
                .map_err(err)?;
        }
        MarkerShape::Diamond => {
            let (sx, sy) = (r - r / 4, r + r / 2);
            let pts = vec![
                (x, y - sy),
                (x + sx, y),
                (x, y + sy),
                (x - sx, y),
                (x, y - sy),
            ];
            area.draw(&Polygon::new(pts.clone(), c.filled()))
                .map_err(err)?;
            area.draw(&PathElement::new(pts, edge)).map_err(err)?;
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Panel

fn draw_panel<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), String> {
    let (cw, ch) = cell.dim_in_pixel();
    let sz = Sizes::for_cell(cw, ch);
    let inner = if panel.title.trim().is_empty() {
        cell.clone()
    } else {
        let font = (FONT, sz.caption).into_font().style(FontStyle::Bold);
        cell.titled(&panel.title, font).map_err(err)?
    };
    let (iw, ih) = inner.dim_in_pixel();
    let (iw, ih) = (f64::from(iw), f64::from(ih));

    let data = Data::of(panel);
    let entries = entries(panel);
    let lb = LegendBox::new(&entries, &sz);

    // Margins around the chart and the label areas.
    let (mt, mr, mb, ml) = (8.0, (text_px(sz.tick) * 1.6).ceil() + 6.0, 6.0, 6.0);
    let tick_gap = 10.0;
    let has_x_desc = !panel.x_label.trim().is_empty();
    let has_y_desc = !panel.y_label.trim().is_empty();
    let x_area = (text_px(sz.tick)
        + tick_gap
        + 4.0
        + if has_x_desc {
            text_px(sz.desc) + 8.0
        } else {
            0.0
        })
    .ceil();
    let y_area_for = |y: &Axis| {
        (y.widest_label(sz.tick)
            + tick_gap
            + 4.0
            + if has_y_desc {
                text_px(sz.desc) + 10.0
            } else {
                0.0
            })
        .ceil()
    };
    let ph = ih - mt - mb - x_area;
    if ph < 20.0 || iw - mr - ml < 60.0 {
        // Too small to draw anything readable: leave the cell (and caption) only.
        return Ok(());
    }

    let x_px_per_tick = 70.0 * (sz.tick / 15.0);
    let y_px_per_tick = 45.0 * (sz.tick / 15.0);
    let angle_x = is_angle(&panel.x_label);
    let angle_y = is_angle(&panel.y_label);

    // Works out the axes for a given y label area width; returns (x, y, pw).
    let axes = |y_area: f64, grow: f64, headroom: f64| -> (Axis, Axis, f64) {
        let pw = (iw - mr - ml - y_area).max(20.0);
        if panel.equal_aspect {
            let (ax, ay) = data.points().fold((0f64, 0f64), |m, p| {
                (m.0.max(p.0.abs()), m.1.max(p.1.abs()))
            });
            // Data units per pixel.
            let mut k = (ax / (pw / 2.0)).max(ay / (ph / 2.0)) * 1.08 * grow;
            if !(k.is_finite() && k > 0.0) {
                k = 2.0 / pw.min(ph);
            }
            let (rx, ry) = (k * pw / 2.0, k * ph / 2.0);
            let (step, minor) = nice_step(k * x_px_per_tick.min(y_px_per_tick) * 1.2, false);
            (
                Axis::with_step(-rx, rx, step, minor, pw),
                Axis::with_step(-ry, ry, step, minor, ph),
                pw,
            )
        } else {
            let (x0, x1, y0, y1) = match data.bounds() {
                Some((x0, x1, y0, y1)) => {
                    let (x0, x1) = padded(x0, x1, 0.02);
                    let (y0, y1) = padded(y0, y1, 0.06);
                    (x0, x1, y0, y1)
                }
                None => (0.0, 1.0, 0.0, 1.0),
            };
            let y1 = y1 + headroom * (y1 - y0);
            (
                Axis::new(x0, x1, pw, x_px_per_tick, angle_x, Some(sz.tick)),
                Axis::new(y0, y1, ph, y_px_per_tick, angle_y, None),
                pw,
            )
        }
    };
    let settle = |grow: f64, headroom: f64| {
        let mut y_area = 60.0;
        let mut out = axes(y_area, grow, headroom);
        for _ in 0..3 {
            let need = y_area_for(&out.1);
            if (need - y_area).abs() < 1.0 {
                break;
            }
            y_area = need;
            out = axes(y_area, grow, headroom);
        }
        (out, y_area)
    };

    // Axes, y label area width, legend place and how much data it covers.
    let layout = |grow: f64, headroom: f64| {
        let ((x, y, pw), y_area) = settle(grow, headroom);
        let (place, covered) = if entries.is_empty() {
            ((8, 8), 0)
        } else {
            best_place(&lb, &samples(&data, &x, &y, pw, ph), pw as i32, ph as i32)
        };
        (x, y, y_area, place, covered, pw)
    };
    let (mut xa, mut ya, mut y_area, mut place, covered, pw) = layout(1.0, 0.0);
    let fits = f64::from(lb.h + 16) < ph && f64::from(lb.w + 16) < pw;
    if covered > 0 && fits {
        if panel.equal_aspect {
            // Zoom out until a place is free (or give up).
            let mut grow = 1.0;
            for _ in 0..8 {
                grow *= 1.12;
                let (x, y, ya2, p, n, _) = layout(grow, 0.0);
                (xa, ya, y_area, place) = (x, y, ya2, p);
                if n == 0 {
                    break;
                }
            }
        } else {
            // Free a strip at the top as tall as the legend.
            let frac = f64::from(lb.h + 14) / (ph - f64::from(lb.h + 14));
            let (x, y, ya2, p, _, _) = layout(1.0, frac);
            (xa, ya, y_area, place) = (x, y, ya2, p);
        }
    }

    let mut chart = ChartBuilder::on(&inner)
        .margin_top(mt as u32)
        .margin_right(mr as u32)
        .margin_bottom(mb as u32)
        .margin_left(ml as u32)
        .x_label_area_size(x_area as u32)
        .y_label_area_size(y_area as u32)
        .build_cartesian_2d(xa.clone(), ya.clone())
        .map_err(err)?;

    let fx = |v: &f64| xa.label(*v);
    let fy = |v: &f64| ya.label(*v);
    let tick_font = (FONT, sz.tick).into_font().color(&BLACK.mix(0.85));
    let desc_font = (FONT, sz.desc).into_font().color(&BLACK);
    let mut mesh = chart.configure_mesh();
    mesh.x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .label_style(tick_font)
        .axis_desc_style(desc_font)
        .bold_line_style(BLACK.mix(0.16).stroke_width(1))
        .light_line_style(BLACK.mix(0.05).stroke_width(1))
        .axis_style(BLACK.mix(0.8).stroke_width(1))
        .set_all_tick_mark_size(5);
    if has_x_desc {
        mesh.x_desc(panel.x_label.as_str());
    }
    if has_y_desc {
        mesh.y_desc(panel.y_label.as_str());
    }
    mesh.draw().map_err(err)?;

    // Lines: zero (0, 0) axes for equal-aspect loci.
    if panel.equal_aspect {
        let axis_style = BLACK.mix(0.35).stroke_width(1);
        chart
            .draw_series([
                PathElement::new(vec![(xa.lo, 0.0), (xa.hi, 0.0)], axis_style),
                PathElement::new(vec![(0.0, ya.lo), (0.0, ya.hi)], axis_style),
            ])
            .map_err(err)?;
    }
    for (i, runs) in data.runs.iter().enumerate() {
        let c = colour(i);
        for run in runs {
            let degenerate = run.iter().all(|p| *p == run[0]);
            if degenerate {
                chart
                    .draw_series(std::iter::once(Circle::new(
                        run[0],
                        sz.line + 1,
                        c.filled(),
                    )))
                    .map_err(err)?;
            } else {
                chart
                    .draw_series(LineSeries::new(
                        run.iter().copied(),
                        c.stroke_width(sz.line),
                    ))
                    .map_err(err)?;
            }
        }
    }

    let plot = chart.plotting_area().strip_coord_spec();
    let base = plot.get_base_pixel();
    let n_series = panel.series.len();
    for (j, (m, pts)) in panel.markers.iter().zip(&data.marks).enumerate() {
        let c = colour(n_series + j);
        for p in pts {
            let (bx, by) = chart.backend_coord(p);
            draw_marker(&plot, (bx - base.0, by - base.1), m.shape, c, sz.marker)?;
        }
    }
    if !entries.is_empty() {
        draw_legend(&plot, &entries, &lb, place, &sz)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn temp_dir(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("plot-test-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn assert_svg(path: &Path) {
        let text = std::fs::read_to_string(path).unwrap();
        assert!(
            text.starts_with("<svg") || text.starts_with("<?xml"),
            "{} is no SVG",
            path.display()
        );
    }

    fn lp(a: f64, b: f64) -> Vec<(f64, f64)> {
        (0..=200)
            .map(|i| {
                let t = 2.0 * PI * i as f64 / 200.0;
                (a * (2.0 * t).cos() + b, a * (2.0 * t).sin())
            })
            .collect()
    }

    fn loops() -> Vec<Series> {
        [(10.0, "2000 rpm"), (40.0, "4000 rpm"), (90.0, "6000 rpm")]
            .iter()
            .map(|&(a, l)| Series {
                label: l.to_string(),
                points: lp(a, 0.4 * a),
            })
            .collect()
    }

    fn locus_panel(title: &str) -> Panel {
        Panel {
            title: title.to_string(),
            x_label: "radial force [N]".to_string(),
            y_label: "tangential force [N]".to_string(),
            series: loops(),
            markers: vec![],
            equal_aspect: true,
        }
    }

    fn pressure_panel(title: &str, p_max: f64) -> Panel {
        let p = |a: f64| {
            let p_low = 1.2e5;
            if a < 30.0 {
                p_low + (p_max - p_low) * a / 30.0
            } else if a < 110.0 {
                p_max
            } else if a < 180.0 {
                p_max * (110.0f64 / a).powf(1.3 * 3.0)
            } else if a < 300.0 {
                p_low
            } else {
                p_low + (p_max * 0.3 - p_low) * ((a - 300.0) / 60.0).powi(2)
            }
        };
        let pts: Vec<(f64, f64)> = (0..=360).map(|i| (i as f64, p(i as f64))).collect();
        let at = |a: f64| vec![(a, p(a))];
        Panel {
            title: title.to_string(),
            x_label: "shaft angle [deg]".to_string(),
            y_label: "pressure [Pa]".to_string(),
            series: vec![Series {
                label: "cylinder pressure".to_string(),
                points: pts,
            }],
            markers: vec![
                Markers {
                    label: "end of filling".into(),
                    shape: MarkerShape::Circle,
                    points: at(110.0),
                },
                Markers {
                    label: "steam outlet".into(),
                    shape: MarkerShape::Rhomb,
                    points: at(180.0),
                },
                Markers {
                    label: "start of recompression".into(),
                    shape: MarkerShape::Square,
                    points: at(300.0),
                },
                Markers {
                    label: "end of recompression".into(),
                    shape: MarkerShape::Diamond,
                    points: at(359.0),
                },
            ],
            equal_aspect: false,
        }
    }

    #[test]
    fn writes_figures() {
        let dir = temp_dir("figs");

        let f8 = dir.join("fig8.svg");
        write_figure(
            &f8,
            "Force on the piston",
            1,
            1,
            &[locus_panel("lateral force")],
            700,
            650,
        )
        .unwrap();
        assert_svg(&f8);

        let panels = vec![
            pressure_panel("cylinder 1", 2.0e6),
            pressure_panel("cylinder 2", 1.5e6),
            pressure_panel("cylinder 3", 1.0e6),
            locus_panel("2000-6000 rpm"),
            locus_panel(""),
            Panel {
                series: vec![],
                ..locus_panel("empty")
            },
        ];
        let f9 = dir.join("fig9.svg");
        write_figure(
            &f9,
            "Cylinder pressure and lateral forces",
            2,
            3,
            &panels,
            1500,
            950,
        )
        .unwrap();
        assert_svg(&f9);

        let torque: Vec<(f64, f64)> = (0..=720)
            .map(|i| {
                let a = i as f64 * 0.5;
                (a, 12.0 + 3.0 * (a.to_radians() * 3.0).sin())
            })
            .collect();
        let panel = Panel {
            title: String::new(),
            x_label: "shaft angle [deg]".into(),
            y_label: "brake torque [N m]".into(),
            series: vec![Series {
                label: "brake torque".into(),
                points: torque,
            }],
            markers: vec![],
            equal_aspect: false,
        };
        let ft = dir.join("torque.svg");
        write_figure(&ft, "Brake torque", 1, 1, &[panel], 800, 500).unwrap();
        assert_svg(&ft);

        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn survives_bad_data() {
        let dir = temp_dir("bad");
        let nan = f64::NAN;
        let panels = vec![
            Panel {
                title: "nothing".into(),
                x_label: "x [m]".into(),
                y_label: "y [m]".into(),
                series: vec![Series {
                    label: "empty".into(),
                    points: vec![],
                }],
                markers: vec![Markers {
                    label: "none".into(),
                    shape: MarkerShape::Rhomb,
                    points: vec![(nan, 1.0)],
                }],
                equal_aspect: false,
            },
            Panel {
                title: "gaps".into(),
                x_label: "x [m]".into(),
                y_label: "y [m]".into(),
                series: vec![Series {
                    label: "with NaN and inf".into(),
                    points: vec![
                        (0.0, 1.0),
                        (1.0, nan),
                        (2.0, 2.0),
                        (3.0, 3.0),
                        (f64::INFINITY, 0.0),
                        (5.0, 5.0),
                    ],
                }],
                markers: vec![],
                equal_aspect: true,
            },
            Panel {
                title: "one point, constant".into(),
                x_label: String::new(),
                y_label: String::new(),
                series: vec![Series {
                    label: "c".into(),
                    points: vec![(3.0, 7.0), (3.0, 7.0)],
                }],
                markers: vec![],
                equal_aspect: false,
            },
        ];
        let f = dir.join("bad.svg");
        write_figure(&f, "", 2, 2, &panels, 600, 500).unwrap();
        assert_svg(&f);
        // Tiny figure and impossible grid.
        let tiny = dir.join("tiny.svg");
        write_figure(&tiny, "tiny", 1, 1, &panels[1..2], 30, 20).unwrap();
        assert_svg(&tiny);
        let e = write_figure(&f, "x", 0, 1, &panels, 100, 100).unwrap_err();
        assert!(e.contains("bad.svg"), "{e}");
        let e = write_figure(&dir.join("no/such/dir.svg"), "x", 1, 1, &[], 100, 100).unwrap_err();
        assert!(e.contains("dir.svg"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
