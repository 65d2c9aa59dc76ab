//! `expander params`: the default parameters and the parameter paths.

use crate::say;
use expander::error::{short_number, ExpanderError};
use expander::params::{parameter_paths, ValueKind};
use expander::report::files::write_atomic;
use expander::ExpanderParams;
use std::path::Path;

pub(crate) fn params(out: Option<&Path>, list: bool) -> Result<(), ExpanderError> {
    let text = if list {
        path_listing()?
    } else {
        ExpanderParams::default().to_toml_string()?
    };
    match out {
        Some(p) => {
            crate::file_path(p, "params.toml")?;
            Ok(write_atomic(p, text.as_bytes())?)
        }
        None => say(&text),
    }
}

/// One line per parameter path: path, unit, default, kind and limits.
fn path_listing() -> Result<String, ExpanderError> {
    let all = parameter_paths()?;
    let width = all.iter().map(|p| p.path.len()).max().unwrap_or(0);
    let mut text = format!(
        "# {:<width$}  {:<7}  {:<12}  limits (as the validation states them)\n",
        "path", "unit", "default"
    );
    for p in &all {
        // An absent default says what absence means after the limits.
        let (default, absent) = match (p.default, p.absent_means) {
            (Some(d), _) => (short_number(d, 12), String::new()),
            (None, Some(means)) => ("absent".to_string(), format!("; absent: {means}")),
            (None, None) => ("absent".to_string(), String::new()),
        };
        let integer = if p.kind == ValueKind::Integer {
            "whole number; "
        } else {
            ""
        };
        text.push_str(&format!(
            "{:<width$}    {:<7}  {:<12}  {integer}{}{absent}\n",
            p.path,
            p.unit,
            default,
            p.limits.join("; ")
        ));
    }
    Ok(text)
}
