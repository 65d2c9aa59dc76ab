//! Reading and writing model files: TOML or JSON, chosen by the file name,
//! with parse errors located by line, column and field path.

use crate::error::{MbsError, Result};
use crate::schema::ModelFile;
use std::path::Path;

/// A file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// TOML.
    Toml,
    /// JSON.
    Json,
}

impl Format {
    /// The format a file name says (`.toml` or `.json`).
    pub fn of_path(path: &Path) -> Result<Format> {
        match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("toml") => Ok(Format::Toml),
            Some(e) if e.eq_ignore_ascii_case("json") => Ok(Format::Json),
            _ => Err(MbsError::UnknownFormat {
                path: path.display().to_string(),
            }),
        }
    }
}

/// The 1-based line and column (in characters) of byte `offset` of `text`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |k| k + 1);
    (line, before[start..].chars().count() + 1)
}

/// Reads a model from text in `format`.
pub fn parse(text: &str, format: Format) -> Result<ModelFile> {
    match format {
        Format::Toml => parse_toml(text),
        Format::Json => parse_json(text),
    }
}

/// The field path of a parse error, without serde_path_to_error's `?` for
/// a position it could not name.
fn field_path(path: &serde_path_to_error::Path) -> String {
    let p = path.to_string();
    let p = p.trim_end_matches(".?").trim_end_matches('?');
    if p == "." {
        String::new()
    } else {
        p.to_string()
    }
}

fn parse_toml(text: &str) -> Result<ModelFile> {
    let located = |e: &toml::de::Error, path: String| {
        let (line, column) = e.span().map_or((1, 1), |s| line_column(text, s.start));
        MbsError::Parse {
            line,
            column,
            path,
            message: e.message().trim_end().to_string(),
        }
    };
    let de = toml::de::Deserializer::parse(text).map_err(|e| located(&e, String::new()))?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = field_path(e.path());
        located(e.inner(), path)
    })
}

fn parse_json(text: &str) -> Result<ModelFile> {
    let mut de = serde_json::Deserializer::from_str(text);
    let model: ModelFile = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = field_path(e.path());
        json_error(e.inner(), path)
    })?;
    de.end().map_err(|e| json_error(&e, String::new()))?;
    Ok(model)
}

fn json_error(e: &serde_json::Error, path: String) -> MbsError {
    // serde_json appends " at line L column C" to its message: it is given apart.
    let text = e.to_string();
    let message = match text.rfind(" at line ") {
        Some(k) => text[..k].to_string(),
        None => text,
    };
    MbsError::Parse {
        line: e.line().max(1),
        column: e.column().max(1),
        path,
        message,
    }
}

/// Writes a model as text in `format`.
pub fn to_text(model: &ModelFile, format: Format) -> Result<String> {
    let failed = |message: String| MbsError::Output {
        what: "model file".into(),
        message,
    };
    match format {
        Format::Toml => toml::to_string(model).map_err(|e| failed(e.to_string())),
        Format::Json => serde_json::to_string_pretty(model)
            .map(|s| s + "\n")
            .map_err(|e| failed(e.to_string())),
    }
}

/// Reads a model file (its format from its name).
pub fn read(path: &Path) -> Result<ModelFile> {
    let format = Format::of_path(path)?;
    let text = std::fs::read_to_string(path).map_err(|source| MbsError::Io {
        path: path.display().to_string(),
        source,
    })?;
    parse(&text, format)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_count_characters() {
        let text = "a\nbé c\n";
        assert_eq!(line_column(text, 0), (1, 1));
        assert_eq!(line_column(text, 2), (2, 1));
        // 'c' is after "bé " (4 bytes, 3 characters).
        assert_eq!(line_column(text, 6), (2, 4));
    }
}
