//! SVG charts on plotters: line series and marker sets in a grid of panels.
//! Plotters draws the axes, ticks, labels and legend; this module adds only
//! what it lacks:
//!
//! * a legend that avoids the data: of the places along the plotting area's
//!   edges, the first that covers no drawn point (lines are sampled every
//!   few pixels); if each covers some, the range grows (upwards, or
//!   symmetrically for equal aspect) until one is free;
//! * ticks at multiples of 15, 30, 45, 60, 90 or 180 for an axis whose label
//!   contains `[deg]`;
//! * equal aspect: the same data units per pixel on both axes, ranges
//!   symmetric around 0 (for loci such as radial against tangential force).
//!
//! Non-finite points are skipped and break their line.
//!
//! [`render_bars`] draws a bar chart of named values (one bar per category).
//! [`render_heat_map`] draws a grid of values as coloured cells with a colour bar.

use crate::number::short_number;
use crate::OutputError;
use plotters::chart::MeshStyle;
use plotters::coord::ranged1d::{
    DefaultFormatting, IntoSegmentedCoord, KeyPointHint, Ranged, SegmentValue, ValueFormatter,
};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::MultiLineText;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A marker shape: circle, hollow rhomb (square on its corner), square,
/// diamond (a tall rhomb).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MarkerShape {
    Circle,
    Rhomb,
    Square,
    Diamond,
}

/// A labelled line, or with a `shape`, a labelled set of points drawn as
/// markers. Lines take the first colours, marker sets the next.
#[derive(Debug, Clone, Default)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub shape: Option<MarkerShape>,
}

/// One panel of a figure; an empty title draws no caption, an empty label
/// leaves the entry out of the legend.
#[derive(Debug, Clone)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub equal_aspect: bool,
}

const FONT: &str = "sans-serif";
const MARGIN: u32 = 12;
const X_AREA: u32 = 48;
const Y_AREA: u32 = 80;
const LEGEND_FONT: f64 = 15.0;

/// Tableau-10: series take the first colours, marker sets the next.
const PALETTE: [RGBColor; 10] = [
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
];

fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// A linear axis with the given ticks (plotters' own f64 axis chooses its ticks).
struct Axis {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

impl Ranged for Axis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;
    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(v, limit)
    }
    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }
    fn range(&self) -> std::ops::Range<f64> {
        self.linear.range()
    }
}

fn err<E: std::fmt::Display>(e: E) -> OutputError {
    OutputError::Plot(e.to_string())
}

impl Axis {
    /// The axis over `lo..hi` with ticks at `ticks`.
    fn new(lo: f64, hi: f64, ticks: Vec<f64>) -> Self {
        Axis {
            linear: (lo..hi).into(),
            ticks,
        }
    }
}

/// A chart on `area` with the figures' margin and x label area,
/// `y_area` pixels for the y labels, over the axes `x` and `y`.
fn chart_on<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    y_area: u32,
    x: Axis,
    y: Axis,
) -> Result<ChartContext<'_, DB, Cartesian2d<Axis, Axis>>, OutputError> {
    ChartBuilder::on(area)
        .margin(MARGIN)
        .x_label_area_size(X_AREA)
        .y_label_area_size(y_area)
        .build_cartesian_2d(x, y)
        .map_err(err)
}

/// A chart's mesh in the figures' fonts (14 pt tick labels, 16 pt axis
/// descriptions), for the caller to label and draw.
fn mesh<'a, 'b, X, Y, XT, YT, DB>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
) -> MeshStyle<'a, 'b, X, Y, DB>
where
    X: Ranged<ValueType = XT> + ValueFormatter<XT>,
    Y: Ranged<ValueType = YT> + ValueFormatter<YT>,
    DB: DrawingBackend,
{
    let mut mesh = chart.configure_mesh();
    mesh.label_style((FONT, 14)).axis_desc_style((FONT, 16));
    mesh
}

/// A figure of `rows` x `cols` panels (row-major), `width` x `height`
/// pixels, with an overall `title` (none if empty), as SVG text.
pub fn render(
    title: &str,
    rows: usize,
    cols: usize,
    panels: &[Panel],
    width: u32,
    height: u32,
) -> Result<String, OutputError> {
    if rows == 0 || cols == 0 || panels.len() > rows * cols || width == 0 || height == 0 {
        return Err(OutputError::Plot(format!(
            "{} panels do not fit a grid of {rows} x {cols} of {width} x {height} pixels",
            panels.len()
        )));
    }
    svg_figure(width, height, title, 26, |body| {
        for (panel, cell) in panels.iter().zip(body.split_evenly((rows, cols))) {
            draw_panel(&cell, panel)?;
        }
        Ok(())
    })
}

/// A bar chart: one bar per (category, value), labelled below and with its
/// value above, from 0 (bars may be negative), `width` x `height` pixels,
/// as SVG text. Non-finite values draw no bar.
pub fn render_bars(
    title: &str,
    y_label: &str,
    bars: &[(String, f64)],
    width: u32,
    height: u32,
) -> Result<String, OutputError> {
    if bars.is_empty() || width == 0 || height == 0 {
        return Err(OutputError::Plot(format!(
            "{} bars do not fit {width} x {height} pixels",
            bars.len()
        )));
    }
    let finite = || bars.iter().map(|b| b.1).filter(|v| v.is_finite());
    let (lo, hi) = finite().fold((0f64, 0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    // Room above (and below) the bars for their values.
    let (y0, y1) = padded(lo, hi, 0.12);
    let (y0, y1) = (
        if lo < 0.0 { y0 } else { 0.0 },
        if hi > 0.0 || lo == hi { y1 } else { 0.0 },
    );
    svg_figure(width, height, title, 22, |area| {
        let n = bars.len() as i32;
        let mut chart = ChartBuilder::on(area)
            .margin(MARGIN)
            .x_label_area_size(X_AREA)
            .y_label_area_size(Y_AREA)
            .build_cartesian_2d((0..n).into_segmented(), y0..y1)
            .map_err(err)?;
        let category = |v: &SegmentValue<i32>| match v {
            SegmentValue::CenterOf(k) | SegmentValue::Exact(k) => {
                bars.get(*k as usize).map_or(String::new(), |b| b.0.clone())
            }
            SegmentValue::Last => String::new(),
        };
        let fmt = |v: &f64| short_number(*v, 6);
        mesh(&mut chart)
            .disable_x_mesh()
            .x_labels(bars.len())
            .x_label_formatter(&category)
            .y_desc(y_label)
            .y_label_formatter(&fmt)
            .bold_line_style(BLACK.mix(0.12))
            .draw()
            .map_err(err)?;
        let drawn = bars.iter().enumerate().filter(|(_, b)| b.1.is_finite());
        chart
            .draw_series(drawn.clone().map(|(k, b)| {
                let k = k as i32;
                let mut bar = Rectangle::new(
                    [
                        (SegmentValue::Exact(k), 0.0),
                        (SegmentValue::Exact(k + 1), b.1),
                    ],
                    colour(0).filled(),
                );
                bar.set_margin(0, 0, 12, 12);
                bar
            }))
            .map_err(err)?;
        chart
            .draw_series(drawn.map(|(k, b)| {
                let at = (SegmentValue::CenterOf(k as i32), b.1);
                let style = TextStyle::from((FONT, 14).into_font()).pos(Pos::new(
                    HPos::Center,
                    if b.1 < 0.0 { VPos::Top } else { VPos::Bottom },
                ));
                Text::new(short_number(b.1, 4), at, style)
            }))
            .map_err(err)?;
        Ok(())
    })
}

/// The finite runs of a line (a non-finite point ends a run).
fn runs(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    points
        .split(|p| !(p.0.is_finite() && p.1.is_finite()))
        .filter(|r| !r.is_empty())
        .map(<[_]>::to_vec)
        .collect()
}

/// A marker's outline in pixels around its point (the rhomb is a ring).
fn outline(shape: MarkerShape) -> Vec<(i32, i32)> {
    let rhomb = |sx: i32, sy: i32| vec![(0, -sy), (sx, 0), (0, sy), (-sx, 0), (0, -sy)];
    match shape {
        MarkerShape::Circle => (0..16)
            .map(|k| {
                let a = std::f64::consts::TAU * f64::from(k) / 16.0;
                (
                    (5.5 * a.cos()).round() as i32,
                    (5.5 * a.sin()).round() as i32,
                )
            })
            .collect(),
        MarkerShape::Square => vec![(-4, -4), (4, -4), (4, 4), (-4, 4)],
        MarkerShape::Rhomb => {
            let mut ring = rhomb(7, 7);
            ring.extend(rhomb(-4, 4));
            ring
        }
        MarkerShape::Diamond => rhomb(4, 8),
    }
}

/// Ticks over `lo..hi` for an axis `px` pixels long.
fn ticks(lo: f64, hi: f64, px: f64, degrees: bool) -> Vec<f64> {
    let n = (px / 70.0).max(2.0);
    let step = [15.0, 30.0, 45.0, 60.0, 90.0, 180.0]
        .into_iter()
        .find(|s| (hi - lo) / s <= n);
    match step {
        // Multiples of 15 deg and more only when at least two steps fit.
        Some(s) if degrees && (hi - lo) / s >= 2.0 => {
            let first = (lo / s).ceil() as i64;
            let last = (hi / s).floor() as i64;
            (first..=last).map(|k| k as f64 * s).collect()
        }
        _ => {
            // The key points are multiples of the step summed in floating
            // point: the one at zero can come out as +-1e-18 (a label of
            // "-3.46945e-18"); it is zero.
            let round_off = 1e-9 * (hi - lo).abs();
            RangedCoordf64::from(lo..hi)
                .key_points(n as usize)
                .into_iter()
                .map(|t| if t.abs() <= round_off { 0.0 } else { t })
                .collect()
        }
    }
}

fn padded(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    let span = hi - lo;
    if span > 0.0 {
        (lo - frac * span, hi + frac * span)
    } else {
        let d = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        (lo - d, hi + d)
    }
}

type Range2 = ((f64, f64), (f64, f64));

/// The axis ranges that show every point, for a `pw` x `ph` plotting area.
fn ranges(points: &[(f64, f64)], equal_aspect: bool, pw: f64, ph: f64) -> Range2 {
    if equal_aspect {
        let (ax, ay) = points.iter().fold((0f64, 0f64), |m, p| {
            (m.0.max(p.0.abs()), m.1.max(p.1.abs()))
        });
        let mut k = 1.08 * (ax / (0.5 * pw)).max(ay / (0.5 * ph));
        if !(k > 0.0 && k.is_finite()) {
            k = 2.0 / pw.min(ph);
        }
        return ((-0.5 * k * pw, 0.5 * k * pw), (-0.5 * k * ph, 0.5 * k * ph));
    }
    let Some(first) = points.first() else {
        return ((0.0, 1.0), (0.0, 1.0));
    };
    let b = points.iter().fold((*first, *first), |(lo, hi), p| {
        (
            (lo.0.min(p.0), lo.1.min(p.1)),
            (hi.0.max(p.0), hi.1.max(p.1)),
        )
    });
    (padded(b.0 .0, b.1 .0, 0.02), padded(b.0 .1, b.1 .1, 0.06))
}

/// Pixel samples (plotting-area coordinates) of the lines and markers.
fn samples(panel: &Panel, r: Range2, pw: f64, ph: f64) -> Vec<(f64, f64)> {
    let ((x0, x1), (y0, y1)) = r;
    let map = |p: &(f64, f64)| ((p.0 - x0) / (x1 - x0) * pw, (y1 - p.1) / (y1 - y0) * ph);
    let mut out = Vec::new();
    let (lines, marks): (Vec<&Series>, Vec<&Series>) =
        panel.series.iter().partition(|s| s.shape.is_none());
    for run in lines.iter().flat_map(|s| runs(&s.points)) {
        out.push(map(&run[0]));
        for w in run.windows(2) {
            let (a, b) = (map(&w[0]), map(&w[1]));
            let n = ((b.0 - a.0).hypot(b.1 - a.1) / 3.0)
                .ceil()
                .clamp(1.0, 500.0) as usize;
            out.extend((1..=n).map(|k| {
                let t = k as f64 / n as f64;
                (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
            }));
        }
    }
    out.extend(marks.iter().flat_map(|m| m.points.iter().map(map)));
    out
}

/// The legend's box in pixels, as plotters lays it out (text, 30 px of
/// sample, 10 px margins).
fn legend_size(labels: &[&str]) -> (f64, f64) {
    let mut text = MultiLineText::<_, &str>::new((0, 0), (FONT, LEGEND_FONT));
    for l in labels {
        text.push_line(*l);
    }
    let (w, h) = text
        .estimate_dimension()
        .unwrap_or((200, 20 * labels.len() as i32));
    (f64::from(w + 50), f64::from(h + 20))
}

/// The first legend place that covers no sample, if any.
fn free_place(
    pts: &[(f64, f64)],
    size: (f64, f64),
    pw: f64,
    ph: f64,
) -> Option<SeriesLabelPosition> {
    use SeriesLabelPosition::*;
    let (w, h) = size;
    let (right, mid_x, bottom, mid_y) =
        (pw - w - 5.0, 0.5 * (pw - w), ph - h - 5.0, 0.5 * (ph - h));
    [
        (UpperRight, right, 5.0),
        (UpperLeft, 5.0, 5.0),
        (LowerRight, right, bottom),
        (LowerLeft, 5.0, bottom),
        (UpperMiddle, mid_x, 5.0),
        (LowerMiddle, mid_x, bottom),
        (MiddleRight, right, mid_y),
        (MiddleLeft, 5.0, mid_y),
    ]
    .into_iter()
    .find(|(_, x, y)| {
        !pts.iter()
            .any(|p| p.0 >= x - 4.0 && p.0 <= x + w + 4.0 && p.1 >= y - 4.0 && p.1 <= y + h + 4.0)
    })
    .map(|(pos, _, _)| pos)
}

/// A `width` x `height` SVG figure on white with a bold `title` of `size`
/// points (none if empty), `draw` drawing the area under it, as SVG text.
fn svg_figure(
    width: u32,
    height: u32,
    title: &str,
    size: u32,
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), OutputError>,
) -> Result<String, OutputError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        draw(&titled(&root, title, size)?)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// The area under a bold title of `size` points, or all of `root` when the
/// title is empty.
fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    size: u32,
) -> Result<DrawingArea<DB, Shift>, OutputError> {
    if title.is_empty() {
        Ok(root.clone())
    } else {
        root.titled(title, (FONT, size).into_font().style(FontStyle::Bold))
            .map_err(err)
    }
}

fn draw_panel<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    p: &Panel,
) -> Result<(), OutputError> {
    let area = if p.title.is_empty() {
        cell.clone()
    } else {
        cell.titled(&p.title, (FONT, 20).into_font().style(FontStyle::Bold))
            .map_err(err)?
    };
    let (w, h) = area.dim_in_pixel();
    let pw = f64::from(w) - f64::from(2 * MARGIN + Y_AREA);
    let ph = f64::from(h) - f64::from(2 * MARGIN + X_AREA);
    if pw < 40.0 || ph < 40.0 {
        return Ok(()); // too small to draw anything readable
    }
    let points: Vec<(f64, f64)> = p
        .series
        .iter()
        .flat_map(|s| &s.points)
        .copied()
        .filter(|q| q.0.is_finite() && q.1.is_finite())
        .collect();
    let labels: Vec<&str> = p
        .series
        .iter()
        .map(|s| s.label.as_str())
        .filter(|l| !l.is_empty())
        .collect();
    let legend = legend_size(&labels);
    let mut r = ranges(&points, p.equal_aspect, pw, ph);
    let mut place = SeriesLabelPosition::UpperRight;
    for _ in 0..12 {
        if labels.is_empty() {
            break;
        }
        if let Some(free) = free_place(&samples(p, r, pw, ph), legend, pw, ph) {
            place = free;
            break;
        }
        let ((x0, x1), (y0, y1)) = r;
        r = if p.equal_aspect {
            ((1.15 * x0, 1.15 * x1), (1.15 * y0, 1.15 * y1))
        } else {
            ((x0, x1), (y0, y1 + (y1 - y0) * (legend.1 + 10.0) / ph))
        };
    }
    let ((x0, x1), (y0, y1)) = r;
    let degrees = |label: &str| label.contains("[deg]");
    let mut chart = chart_on(
        &area,
        Y_AREA,
        Axis::new(x0, x1, ticks(x0, x1, pw, degrees(&p.x_label))),
        Axis::new(y0, y1, ticks(y0, y1, ph * 70.0 / 45.0, degrees(&p.y_label))),
    )?;
    let fmt = |v: &f64| short_number(*v, 6);
    mesh(&mut chart)
        .x_desc(p.x_label.as_str())
        .y_desc(p.y_label.as_str())
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .bold_line_style(BLACK.mix(0.12))
        .draw()
        .map_err(err)?;
    if p.equal_aspect {
        let axis = BLACK.mix(0.35);
        chart
            .draw_series([
                PathElement::new(vec![(x0, 0.0), (x1, 0.0)], axis),
                PathElement::new(vec![(0.0, y0), (0.0, y1)], axis),
            ])
            .map_err(err)?;
    }
    let (lines, marks): (Vec<&Series>, Vec<&Series>) =
        p.series.iter().partition(|s| s.shape.is_none());
    for (i, s) in lines.iter().enumerate() {
        let c = colour(i);
        for (k, run) in runs(&s.points).into_iter().enumerate() {
            let drawn = chart
                .draw_series(LineSeries::new(run, c.stroke_width(2)))
                .map_err(err)?;
            if k == 0 && !s.label.is_empty() {
                drawn.label(s.label.as_str()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3))
                });
            }
        }
    }
    for (j, m) in marks.iter().enumerate() {
        let (c, sh) = (
            colour(lines.len() + j),
            m.shape.unwrap_or(MarkerShape::Circle),
        );
        let pts = m
            .points
            .iter()
            .copied()
            .filter(|q| q.0.is_finite() && q.1.is_finite());
        let drawn = chart
            .draw_series(pts.map(|q| EmptyElement::at(q) + Polygon::new(outline(sh), c.filled())))
            .map_err(err)?;
        if !m.label.is_empty() {
            drawn.label(m.label.as_str()).legend(move |(x, y)| {
                let at = outline(sh)
                    .into_iter()
                    .map(|(dx, dy)| (x + 12 + dx, y + dy));
                Polygon::new(at.collect::<Vec<_>>(), c.filled())
            });
        }
    }
    if !labels.is_empty() {
        chart
            .configure_series_labels()
            .position(place)
            .label_font((FONT, LEGEND_FONT))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK.mix(0.5))
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

/// A heat map: one cell per (x, y) pair of a grid, coloured by its value
/// (viridis, with a colour bar); a non-finite value is a grey cell. Cells
/// are equal in size whatever the spacing of the values, and each axis is
/// labelled with its values (every k-th when there are many).
#[derive(Debug, Clone)]
pub struct HeatMap {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// The colour bar's label.
    pub value_label: String,
    /// Values of the columns, left to right.
    pub x_values: Vec<f64>,
    /// Values of the rows, bottom to top.
    pub y_values: Vec<f64>,
    /// `values[ix][iy]`, the value at (`x_values[ix]`, `y_values[iy]`).
    pub values: Vec<Vec<f64>>,
}

/// Viridis at 9 evenly spaced points (matplotlib's table).
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];

/// Viridis at `t` in [0, 1], linear between the table's points.
fn viridis(t: f64) -> RGBColor {
    let x = t.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let k = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    let mix = |p: u8, q: u8| (f64::from(p) + f * (f64::from(q) - f64::from(p))).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Positions (cell centres k + 1/2) of at most about `most` labelled cells.
fn cell_ticks(n: usize, most: usize) -> Vec<f64> {
    let every = n.div_ceil(most.max(1)).max(1);
    (0..n).step_by(every).map(|k| k as f64 + 0.5).collect()
}

/// The heat map as SVG text, `width` x `height` pixels.
pub fn render_heat_map(map: &HeatMap, width: u32, height: u32) -> Result<String, OutputError> {
    let (nx, ny) = (map.x_values.len(), map.y_values.len());
    if nx == 0 || ny == 0 || map.values.len() != nx || map.values.iter().any(|c| c.len() != ny) {
        return Err(OutputError::Plot(format!(
            "a heat map of {nx} x {ny} cells needs {nx} columns of {ny} values"
        )));
    }
    const BAR: u32 = 150;
    if width < BAR + 2 * (MARGIN + Y_AREA) || height < 2 * (MARGIN + X_AREA) + 40 {
        return Err(OutputError::Plot(format!(
            "{width} x {height} pixels is too small for a heat map"
        )));
    }
    let finite: Vec<f64> = map
        .values
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = if finite.is_empty() {
        (0.0, 1.0)
    } else if hi > lo {
        (lo, hi)
    } else {
        padded(lo, hi, 0.0)
    };
    let t_of = |v: f64| (v - lo) / (hi - lo);
    svg_figure(width, height, &map.title, 22, |body| {
        let (bw, _) = body.dim_in_pixel();
        let (cells, bar) = body.split_horizontally(bw - BAR);
        let (cw, ch) = cells.dim_in_pixel();
        let pw = f64::from(cw) - f64::from(2 * MARGIN + Y_AREA);
        let ph = f64::from(ch) - f64::from(2 * MARGIN + X_AREA);
        let label = |values: &[f64]| {
            let values = values.to_vec();
            move |v: &f64| {
                let k = v.floor().max(0.0) as usize;
                values.get(k).map_or(String::new(), |x| short_number(*x, 4))
            }
        };
        let (x_fmt, y_fmt) = (label(&map.x_values), label(&map.y_values));
        let mut chart = chart_on(
            &cells,
            Y_AREA,
            Axis::new(0.0, nx as f64, cell_ticks(nx, (pw / 60.0) as usize)),
            Axis::new(0.0, ny as f64, cell_ticks(ny, (ph / 30.0) as usize)),
        )?;
        mesh(&mut chart)
            .disable_mesh()
            .x_desc(map.x_label.as_str())
            .y_desc(map.y_label.as_str())
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .draw()
            .map_err(err)?;
        let grey = RGBColor(200, 200, 200);
        let mut rects = Vec::new();
        let mut texts = Vec::new();
        // Values are written in the cells when each cell has room for them.
        let room = pw / nx as f64 >= 44.0 && ph / ny as f64 >= 18.0;
        for (i, column) in map.values.iter().enumerate() {
            for (j, &v) in column.iter().enumerate() {
                let (x, y) = (i as f64, j as f64);
                let fill = if v.is_finite() {
                    viridis(t_of(v))
                } else {
                    grey
                };
                rects.push(Rectangle::new([(x, y), (x + 1.0, y + 1.0)], fill.filled()));
                if room {
                    let (text, ink): (String, &'static RGBColor) = if v.is_finite() {
                        let ink = if t_of(v) < 0.6 { &WHITE } else { &BLACK };
                        (short_number(v, 3), ink)
                    } else {
                        ("failed".to_string(), &BLACK)
                    };
                    let style = TextStyle::from((FONT, 12).into_font())
                        .color(ink)
                        .pos(Pos::new(HPos::Center, VPos::Center));

                    texts.push(Text::new(text, (x + 0.5, y + 0.5), style));
                }
            }
        }
        chart.draw_series(rects).map_err(err)?;
        chart.draw_series(texts).map_err(err)?;
        // The colour bar: 100 bands from lo to hi, labelled like a y axis.
        let (_, bh) = bar.dim_in_pixel();
        let bar_ph = f64::from(bh) - f64::from(2 * MARGIN + X_AREA);
        let mut scale = chart_on(
            &bar,
            BAR - 2 * MARGIN - 36,
            Axis::new(0.0, 1.0, Vec::new()),
            Axis::new(lo, hi, ticks(lo, hi, bar_ph * 70.0 / 45.0, false)),
        )?;
        let fmt = |v: &f64| short_number(*v, 6);
        mesh(&mut scale)
            .disable_mesh()
            .y_desc(map.value_label.as_str())
            .y_label_formatter(&fmt)
            .draw()
            .map_err(err)?;
        let bands = (0..100).map(|k| {
            let (a, b) = (f64::from(k) / 100.0, f64::from(k + 1) / 100.0);
            let (za, zb) = (lo + a * (hi - lo), lo + b * (hi - lo));
            Rectangle::new([(0.0, za), (1.0, zb)], viridis(0.5 * (a + b)).filled())
        });
        scale.draw_series(bands).map_err(err)?;
        Ok(())
    })
}

/// One bar of a horizontal bar chart: its label and its signed length.
#[derive(Debug, Clone, PartialEq)]
pub struct Bar {
    pub label: String,
    pub value: f64,
}

/// A horizontal bar chart (a tornado: the first bar on top), bars from 0,
/// positive ones in the first colour and negative ones in the second, a
/// vertical line at 0, as SVG text. The label area fits the longest label.
pub fn render_tornado(
    title: &str,
    x_label: &str,
    bars: &[Bar],
    width: u32,
    height: u32,
) -> Result<String, OutputError> {
    if width == 0 || height == 0 {
        return Err(OutputError::Plot(format!(
            "a bar chart of {width} x {height} pixels"
        )));
    }
    svg_figure(width, height, title, 20, |area| {
        let finite: Vec<f64> = bars
            .iter()
            .map(|b| b.value)
            .filter(|v| v.is_finite())
            .collect();
        let lo = finite.iter().fold(0f64, |m, v| m.min(*v));
        let hi = finite.iter().fold(0f64, |m, v| m.max(*v));
        let (x0, x1) = padded(lo, hi, 0.05);
        let n = bars.len().max(1) as f64;
        let label_px = bars
            .iter()
            .map(|b| {
                (FONT, 14)
                    .into_font()
                    .box_size(&b.label)
                    .map_or(8 * b.label.len() as u32, |s| s.0)
            })
            .max()
            .unwrap_or(0)
            + 16;
        let (w, _) = area.dim_in_pixel();
        let pw = f64::from(w) - f64::from(2 * MARGIN + label_px);
        let mut chart = chart_on(
            area,
            label_px,
            Axis::new(x0, x1, ticks(x0, x1, pw.max(70.0), false)),
            Axis::new(-0.5, n - 0.5, (0..bars.len()).map(|k| k as f64).collect()),
        )?;
        // Bar k is drawn at y = n - 1 - k (the first on top).
        let label_of = |y: &f64| {
            let k = (n - 1.0 - y).round();
            if k >= 0.0 && (k as usize) < bars.len() && (n - 1.0 - y - k).abs() < 1e-9 {
                bars[k as usize].label.clone()
            } else {
                String::new()
            }
        };
        mesh(&mut chart)
            .x_desc(x_label)
            .x_label_formatter(&|v: &f64| short_number(*v, 6))
            .y_label_formatter(&label_of)
            .bold_line_style(BLACK.mix(0.12))
            .draw()
            .map_err(err)?;
        let shapes = bars.iter().enumerate().filter(|(_, b)| b.value.is_finite());
        chart
            .draw_series(shapes.map(|(k, b)| {
                let y = n - 1.0 - k as f64;
                let c = if b.value >= 0.0 { colour(0) } else { colour(1) };
                Rectangle::new([(0.0, y - 0.35), (b.value, y + 0.35)], c.filled())
            }))
            .map_err(err)?;
        chart
            .draw_series([PathElement::new(
                vec![(0.0, -0.5), (0.0, n - 0.5)],
                BLACK.mix(0.6),
            )])
            .map_err(err)?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The key points of [-0.001, 0.0237] over 310 px step by 0.01 from
    /// -0.0 and reach -1.7e-18 where the tick is 0: it is 0, printed "0".
    #[test]
    fn the_tick_at_zero_is_zero() {
        for (lo, hi, px) in [(-0.001, 0.0237, 310.0), (-0.001, 0.0437, 495.0)] {
            let t = ticks(lo, hi, px, false);
            assert!(t.len() >= 3, "{t:?}");
            assert!(
                t.iter().all(|&x| x == 0.0 || x.abs() > 1e-6 * (hi - lo)),
                "{t:?}"
            );
            assert!(t.iter().any(|&x| x == 0.0 && x.is_sign_positive()), "{t:?}");
        }
    }

    fn locus(a: f64) -> Vec<(f64, f64)> {
        (0..=200)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / 200.0;
                (a * (2.0 * t).cos() + 0.4 * a, a * (2.0 * t).sin())
            })
            .collect()
    }

    #[test]
    fn the_legend_avoids_the_data_and_bad_points_are_skipped() {
        // A curve filling the top of the panel: no corner is free at first.
        let high: Vec<(f64, f64)> = (0..=360)
            .map(|d| (f64::from(d), if d < 300 { 25.0 } else { 0.0 }))
            .collect();
        let mut panel = Panel {
            title: "p".into(),
            x_label: "shaft angle [deg]".into(),
            y_label: "pressure [MPa]".into(),
            series: vec![
                Series {
                    label: "cylinder 1".into(),
                    points: high,
                    shape: None,
                },
                Series {
                    label: "end of filling".into(),
                    points: vec![(90.0, 25.0), (f64::NAN, 1.0)],
                    shape: Some(MarkerShape::Rhomb),
                },
            ],
            equal_aspect: false,
        };
        let (pw, ph) = (500.0, 400.0);
        let pts: Vec<(f64, f64)> = panel.series[0].points.clone();
        let r = ranges(&pts, false, pw, ph);
        let size = legend_size(&["cylinder 1", "end of filling"]);
        // The curve is along the top and the drop to zero along the bottom right.
        assert!(
            free_place(&samples(&panel, r, pw, ph), size, pw, ph).is_some_and(|p| matches!(
                p,
                SeriesLabelPosition::LowerLeft | SeriesLabelPosition::LowerMiddle
            ))
        );
        panel.series[0].points.push((f64::INFINITY, 3.0));
        let svg = render(
            "t",
            2,
            1,
            &[
                panel.clone(),
                Panel {
                    equal_aspect: true,
                    series: vec![Series {
                        label: "l".into(),
                        points: locus(10.0),
                        shape: None,
                    }],
                    ..panel
                },
            ],
            700,
            900,
        )
        .unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("cylinder 1") && svg.contains(">\n90\n<"));
        assert!(render("t", 0, 1, &[], 100, 100).is_err());
        // Degree ticks: multiples of 60 over a revolution on 500 px, 45 on 700 px.
        let multiples = |s: f64, n: i32| (0..=n).map(|k| s * f64::from(k)).collect::<Vec<_>>();
        assert_eq!(ticks(-7.0, 366.0, 500.0, true), multiples(60.0, 6));
        assert_eq!(ticks(-7.0, 366.0, 700.0, true), multiples(45.0, 8));
        // A range of 15 deg is not left with one tick at 15.
        assert!(ticks(9.7, 25.3, 500.0, true).len() >= 3);
    }

    /// The colour of a cell is the colour map at its value's place between
    /// the smallest and largest value: the smallest gets viridis' first
    /// colour, the largest its last; a failed cell is grey.
    #[test]
    fn heat_map_cells_take_the_colour_of_their_value() {
        let map = HeatMap {
            title: "m".into(),
            x_label: "operation.speed_rpm [rpm]".into(),
            y_label: "operation.filling_deg [deg]".into(),
            value_label: "v [N]".into(),
            x_values: vec![1000.0, 2000.0, 3000.0],
            y_values: vec![15.0, 45.0],
            values: vec![vec![1.0, 2.0], vec![3.0, f64::NAN], vec![5.0, 9.0]],
        };
        let svg = render_heat_map(&map, 900, 600).unwrap();
        let fill = |c: RGBColor| format!("fill=\"#{:02X}{:02X}{:02X}\"", c.0, c.1, c.2);
        assert!(svg.contains(&fill(RGBColor(68, 1, 84))), "lowest");
        assert!(svg.contains(&fill(RGBColor(253, 231, 37))), "highest");
        assert!(svg.contains(&fill(viridis(0.5))), "the middle value 5");
        assert!(svg.contains(&fill(RGBColor(200, 200, 200))), "failed");
        assert!(
            svg.contains(">\n2000\n<") && svg.contains(">\n45\n<"),
            "axis labels"
        );
        assert!(svg.contains(">\nfailed\n<"));
        assert_eq!(viridis(0.125), RGBColor(71, 44, 122));
        assert_eq!(
            cell_ticks(100, 10),
            (0..10).map(|k| 10.0 * k as f64 + 0.5).collect::<Vec<_>>()
        );
        let bad = HeatMap {
            values: vec![vec![1.0]],
            ..map
        };
        assert!(render_heat_map(&bad, 900, 600).is_err());
    }

    #[test]
    fn tornado_bars_are_labelled_in_order_and_bad_sizes_refused() {
        let bars = [
            Bar {
                label: "first.path".into(),
                value: 0.8,
            },
            Bar {
                label: "second.path".into(),
                value: -0.3,
            },
        ];
        let svg = render_tornado("t", "relative change [1]", &bars, 700, 300).unwrap();
        let (a, b) = (svg.find("first.path"), svg.find("second.path"));
        assert!(svg.starts_with("<svg") && a.is_some() && b.is_some());
        // Two filled rectangles, one per colour.
        assert!(
            svg.contains("fill=\"#1F77B4\"") && svg.contains("fill=\"#FF7F0E\""),
            "{svg}"
        );
        assert!(render_tornado("t", "x", &bars, 0, 300).is_err());
    }

    /// A bar per category, each labelled and with its value; a non-finite
    /// value draws no bar, and no bars is an error.
    #[test]
    fn bars_are_labelled_with_their_categories_and_values() {
        let bars = [
            ("shaft bearing".to_string(), 12.5),
            ("gear mesh".to_string(), 0.25),
            ("skirts".to_string(), f64::NAN),
            ("balls".to_string(), -3.0),
        ];
        let svg = render_bars("losses", "energy [J]", &bars, 800, 500).unwrap();
        for label in [
            "shaft bearing",
            "gear mesh",
            "skirts",
            "balls",
            "12.5",
            "0.25",
            "-3",
        ] {
            assert!(svg.contains(&format!(">\n{label}\n<")), "{label}");
        }
        // Three bars: one filled rectangle each, besides the background.
        let filled = svg.matches("<rect").count();
        let empty = render_bars("losses", "energy [J]", &bars[2..3], 800, 500).unwrap();
        assert_eq!(filled - empty.matches("<rect").count(), 3, "{svg}");
        assert!(render_bars("t", "y", &[], 100, 100).is_err());
    }
}
