//! The page beside the `.glb`: one self-contained HTML file that plays it.
//! The `.glb` is embedded as base64 and the viewer script inlined (three.js
//! with its glTF loader, bundled from the npm registry's packages by
//! `viewer/`'s locked build into `viewer/dist/viewer.js`), so the page opens
//! from disk without a network; with it the run's times and signals, for
//! the plot whose cursor follows the animation.

use crate::error::AnimationError;
use crate::glb::ARROW_LENGTH;
use crate::record::Samples;
use crate::scene::Scene;
use serde_json::{json, Value};
use std::io::Write;

/// The bundled viewer (built by `npm run build` in `viewer/`, checked to
/// be the build of its lock file).
pub const VIEWER: &str = include_str!("../viewer/dist/viewer.js");

/// The shortest animation the page plays, in seconds of the clock: a run
/// shorter than this (a revolution at 2000 rpm lasts 30 ms) is slowed down.
const SHORTEST_PLAY_S: f64 = 6.0;

/// A number for the page's data: 7 significant digits (the plot's), null
/// when not finite.
fn short(x: f64) -> Value {
    if x.is_finite() {
        let v: f64 = format!("{x:.6e}").parse().unwrap_or(x);
        json!(v)
    } else {
        Value::Null
    }
}

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The page's text for `scene` (with its `.glb` inlined).
pub fn page(scene: &Scene) -> Result<String, AnimationError> {
    let mut r = Samples::from_scene(scene)?;
    let mut out = Vec::new();
    write_page(&mut r, &mut out)?;
    String::from_utf8(out).map_err(|e| AnimationError::Scene(format!("the page: {e}")))
}

/// JSON text that may stand inside a script element ("</" would end it).
fn in_script(v: &Value) -> String {
    v.to_string().replace("</", "<\\/")
}

/// The page for the recorder's scene into `out`: the run's times and
/// signals read back from its store column by column, then its `.glb`
/// written through a base64 encoder, so that neither is held whole.
pub fn write_page(rec: &mut Samples, out: &mut dyn Write) -> Result<(), AnimationError> {
    rec.seal()?;
    let io = |e: std::io::Error| AnimationError::Scene(format!("writing the page: {e}"));
    let scene = rec.scene().clone();
    let (t0, t1) = rec.time_span();
    let last = scene.period.unwrap_or(t1);
    let duration = last - t0;
    let title = escape_html(&format!("{}: {}", scene.name, scene.clip));
    write!(
        out,
        r#"<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<style>
html, body {{ margin: 0; height: 100%; font: 14px sans-serif; color: #222; background: #fff; }}
body {{ display: flex; flex-direction: column; }}
h1 {{ font-size: 15px; margin: 6px 10px; font-weight: 600; }}
#view {{ flex: 1 1 auto; min-height: 300px; }}
#panel {{ display: flex; gap: 10px; align-items: center; padding: 6px 10px; border-top: 1px solid #ddd; }}
#time {{ flex: 1 1 auto; }}
#clock {{ font-variant-numeric: tabular-nums; min-width: 16em; }}
#plot {{ height: 170px; width: 100%; display: block; border-top: 1px solid #ddd; }}
</style>
</head>
<body>
<h1>{title}</h1>
<div id="view"></div>
<div id="panel"></div>
<canvas id="plot"></canvas>
<script type="application/json" id="run-data">"#
    )
    .map_err(io)?;
    // The data's keys in order (as a JSON object's are written), the
    // columns streamed.
    let values = |rec: &mut Samples, column: usize, out: &mut dyn Write| {
        out.write_all(b"[").map_err(io)?;
        let mut first = true;
        rec.read(column, 1, |v| {
            for &x in v {
                if !first {
                    out.write_all(b",").map_err(io)?;
                }
                first = false;
                out.write_all(short(x).to_string().as_bytes()).map_err(io)?;
            }
            Ok(())
        })?;
        out.write_all(b"]").map_err(io)
    };
    let signal = |rec: &mut Samples, name: &str, column: usize, out: &mut dyn Write| {
        write!(out, "{{\"name\":{},\"values\":", in_script(&json!(name))).map_err(io)?;
        values(rec, column, out)?;
        out.write_all(b"}").map_err(io)
    };
    out.write_all(b"{\"angle\":").map_err(io)?;
    let signals = scene.signals.len();
    match &scene.angle {
        Some(a) => signal(rec, &a.name, rec.signal_column(signals), out)?,
        None => out.write_all(b"null").map_err(io)?,
    }
    write!(
        out,
        ",\"clip\":{},\"largest_arrow_m\":{},\"name\":{},\"period\":{},\"signals\":[",
        in_script(&json!(scene.clip)),
        json!(ARROW_LENGTH * rec.size()),
        in_script(&json!(scene.name)),
        json!(scene.period),
    )
    .map_err(io)?;
    for (k, s) in scene.signals.iter().enumerate() {
        if k > 0 {
            out.write_all(b",").map_err(io)?;
        }
        signal(rec, &s.name, rec.signal_column(k), out)?;
    }
    let slowdown = if duration > 0.0 {
        (SHORTEST_PLAY_S / duration).max(1.0)
    } else {
        1.0
    };
    write!(out, "],\"slowdown\":{},\"times\":", json!(slowdown)).map_err(io)?;
    values(rec, 0, out)?;
    write!(
        out,
        ",\"up\":{}}}</script>\n<script type=\"text/plain\" id=\"model-data\">",
        json!(scene.up)
    )
    .map_err(io)?;
    {
        let mut model = base64::write::EncoderWriter::new(
            &mut *out,
            &base64::engine::general_purpose::STANDARD,
        );
        crate::glb::write_glb(rec, &mut model)?;
        model.finish().map_err(io)?;
    }
    let viewer = VIEWER.replace("</script", "<\\/script");
    write!(
        out,
        "</script>\n<script>{viewer}</script>\n</body>\n</html>\n"
    )
    .map_err(io)
}
