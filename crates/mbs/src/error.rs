//! The crate's error type: every variant says where the fault is (a line
//! and column of the file, a field path, an element's name, a path on disk).

use thiserror::Error;

/// Errors of reading, checking, running and writing a model file.
#[derive(Debug, Error)]
pub enum MbsError {
    /// The text is not valid TOML or JSON, or does not fit the schema.
    #[error("line {line}, column {column}: {}{message}", path_prefix(.path))]
    Parse {
        /// 1-based line.
        line: usize,
        /// 1-based column (characters).
        column: usize,
        /// The field path where it was found (empty at the top).
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A value that parses but cannot be right, at a field path.
    #[error("{path}: {message}")]
    Invalid {
        /// The field path, e.g. `joints[3].marker_i`.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// An analysis failed.
    #[error("analyses[{index}] ('{name}'): {}", in_file_terms(.source))]
    Analysis {
        /// Its position in `analyses`.
        index: usize,
        /// Its name.
        name: String,
        /// The solver's error, which names the element.
        source: Box<multibody::MultibodyError>,
    },
    /// An analysis failed: the files of the run up to there were written,
    /// its table with the rows computed before the failure.
    #[error("{source}; {}", stopped_where(*.rows, *.last_time, .table))]
    Stopped {
        /// The analysis's error.
        source: Box<MbsError>,
        /// The rows written before it stopped.
        rows: usize,
        /// The time of the last row written [s], if any.
        last_time: Option<f64>,
        /// The table's path.
        table: String,
    },
    /// `mbs check` could not assemble the mechanism.
    #[error("the mechanism does not assemble at t = {time} s{what}: {}", in_file_terms(.source))]
    Check {
        /// The time of the assembly [s].
        time: f64,
        /// " without its drivers" when the joints alone were assembled.
        what: &'static str,
        /// The solver's error, which names the equations.
        source: Box<multibody::MultibodyError>,
    },
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The file's name says neither TOML nor JSON.
    #[error("{path}: unknown format (the name must end in .toml or .json)")]
    UnknownFormat {
        /// The file.
        path: String,
    },
    /// A directory where a model file was expected.
    #[error("{path}: is a directory, not a model file (.toml or .json)")]
    Directory {
        /// The directory.
        path: String,
    },
    /// A file beyond the largest a model file may have (the file
    /// module's `MAX_FILE_BYTES`), refused before parsing.
    #[error("{path}: larger than the {limit} bytes (4 MiB) a model file may have ({bytes} bytes)")]
    TooLarge {
        /// The file.
        path: String,
        /// Its size, or as much of it as was read.
        bytes: u64,
        /// The largest size a model file may have [bytes].
        limit: u64,
    },
    /// Writing a file's text or a plot failed.
    #[error("{what}: {message}")]
    Output {
        /// What was being written.
        what: String,
        /// The cause.
        message: String,
    },
    /// A co-simulation unit's fault: a refused input, a failed step, an
    /// archive that cannot be made.
    #[error("{0}")]
    Fmu(String),
}

impl From<outputs::OutputError> for MbsError {
    fn from(e: outputs::OutputError) -> Self {
        match e {
            outputs::OutputError::Io { path, source } => MbsError::Io {
                path: path.display().to_string(),
                source,
            },
            outputs::OutputError::Plot(message) => MbsError::Output {
                what: "a plot".into(),
                message,
            },
            outputs::OutputError::Table { path, message } => MbsError::Output {
                what: path.display().to_string(),
                message,
            },
        }
    }
}

impl MbsError {
    /// Whether the message begins with the path of the file at fault (so
    /// that the command does not name it twice).
    pub fn names_its_file(&self) -> bool {
        matches!(
            self,
            MbsError::Io { .. }
                | MbsError::UnknownFormat { .. }
                | MbsError::Directory { .. }
                | MbsError::TooLarge { .. }
        )
    }
}

/// The solver's message with the file's field for its Rust option: the
/// redundancy policy of an analysis is `redundancy` in the file.
fn in_file_terms(e: &multibody::MultibodyError) -> String {
    let text = e.to_string().replace(
        "set the workspace's policy (Workspace::set_redundancy) to RedundancyPolicy::DropDependentRows",
        "set redundancy = \"drop_dependent_rows\" in this analysis",
    );
    cut_quoted(&text)
}

/// The most characters of the file's text a message quotes.
pub const QUOTE_CHARS: usize = 100;

/// `text` with every quotation (between `"` or backticks) and every word
/// longer than [`QUOTE_CHARS`] cut to that length: a message quotes a
/// bounded part of what the file holds, however long a line or string.
pub fn cut_quoted(text: &str) -> String {
    let mut out = String::with_capacity(text.len().min(4 * QUOTE_CHARS));
    let mut run = 0; // characters of the current quotation or word
    let mut quote: Option<char> = None;
    let mut escaped = false;
    for c in text.chars() {
        let ends = match quote {
            Some(q) => !escaped && c == q,
            None => c.is_whitespace() || matches!(c, '"' | '`' | ':' | ',' | ';'),
        };
        if ends {
            if run > QUOTE_CHARS {
                out.push_str("...");
            }
            run = 0;
            quote = match quote {
                Some(_) => None,
                None if c == '"' || c == '`' => Some(c),
                None => None,
            };
            out.push(c);
            escaped = false;
            continue;
        }
        escaped = quote == Some('"') && c == '\\' && !escaped;
        run += 1;
        if run <= QUOTE_CHARS {
            out.push(c);
        }
    }
    if run > QUOTE_CHARS {
        out.push_str("...");
    }
    out
}

/// Where a failed run stopped and where its rows are.
fn stopped_where(rows: usize, last_time: Option<f64>, table: &str) -> String {
    match last_time {
        Some(t) => format!(
            "the run stopped after the row at t = {} s; its {rows} row(s) up to there are in {table} and summary.json marks the failure",
            outputs::number::num(t)
        ),
        None => format!(
            "the run stopped before its first row; {table} holds the header only and summary.json marks the failure"
        ),
    }
}

fn path_prefix(path: &str) -> String {
    if path.is_empty() || path == "." {
        String::new()
    } else {
        format!("{path}: ")
    }
}

/// An [`MbsError::Invalid`] at `path`, its quotations of the file cut.
pub(crate) fn invalid(path: impl Into<String>, message: impl Into<String>) -> MbsError {
    MbsError::Invalid {
        path: cut_quoted(&path.into()),
        message: cut_quoted(&message.into()),
    }
}

/// An [`MbsError::Analysis`].
pub(crate) fn analysis_error(
    index: usize,
    name: &str,
    source: multibody::MultibodyError,
) -> MbsError {
    MbsError::Analysis {
        index,
        name: cut_quoted(name),
        source: Box::new(source),
    }
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, MbsError>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_quotations_and_words_are_cut() {
        let long = "x".repeat(1000);
        assert_eq!(
            cut_quoted(&format!("invalid type: string \"{long}\", expected f64")),
            format!(
                "invalid type: string \"{}...\", expected f64",
                &long[..QUOTE_CHARS]
            )
        );
        assert_eq!(
            cut_quoted(&format!(
                "bodies[0].{long}: unknown field `{long}`, expected `name`"
            )),
            format!(
                "bodies[0].{}...: unknown field `{}...`, expected `name`",
                &long[..QUOTE_CHARS - 10],
                &long[..QUOTE_CHARS]
            )
        );
        // An escaped quote does not end a quotation.
        let text = "string \"a\\\"b\", short `c`";
        assert_eq!(cut_quoted(text), text);
    }
}
