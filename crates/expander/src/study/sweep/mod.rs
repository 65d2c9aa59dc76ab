//! Parameter sweeps: many revolutions over a grid or a Latin hypercube of
//! parameter values, each case reduced to its figures of merit.
//!
//! * [`design`]: what is varied (`--vary PATH=START:STOP:N`, `PATH=v1,v2`),
//!   the cases of a full grid or a Latin hypercube ([`lhs`]) and the shards
//!   that split them between machines;
//! * [`case`]: one case's figures (the extension point for figures of
//!   other analyses) and the cases run in parallel, in case order;
//! * [`table`]: `sweep.csv`, one row per case, its text a function of the
//!   case alone (so shards join into the unsharded table byte for byte);
//! * [`record`]: `sweep.json`, what the sweep was (base, varied values,
//!   sampling, version, run time, failures);
//! * [`merge`]: shards joined, after checking that they belong together;
//! * [`plots`]: figures of merit against one parameter, heat maps over two.

pub mod case;
pub mod design;
pub mod lhs;
pub mod merge;
pub mod plots;
pub mod record;
pub mod table;

pub use case::{case_figure_names, case_figures, run_cases, CaseOutcome};
pub use design::{Axis, Design, Sampling, Shard, Spread};
pub use record::SweepRecord;

/// Why a sweep cannot be set up, read or merged. Each message names the
/// argument, file or shard at fault.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// A `--vary` argument that cannot be read.
    #[error("--vary `{arg}`: {reason}")]
    Vary { arg: String, reason: String },
    /// A `--shard` argument that cannot be read.
    #[error("--shard `{arg}`: {reason}")]
    Shard { arg: String, reason: String },
    /// The varied paths and the sampling do not make a sweep.
    #[error("{0}")]
    Design(String),
    /// A figure of merit asked for by name that the sweep does not have.
    #[error("--plot `{name}`: no such figure of merit{}", nearest.as_ref().map(|n| format!("; did you mean `{n}`?")).unwrap_or_default())]
    UnknownFigure {
        name: String,
        nearest: Option<String>,
    },
    /// A sweep file that cannot be read back (`line` 1 is the header).
    #[error("{}{}: {reason}", path.display(), line.map(|l| format!(", line {l}")).unwrap_or_default())]
    File {
        path: std::path::PathBuf,
        line: Option<usize>,
        reason: String,
    },
    /// Shards that do not make one sweep.
    #[error("cannot merge: {0}")]
    Merge(String),
    /// Every case of the run failed (the table with the messages is written).
    #[error("every case failed ({cases} of {cases}; see {}); the first, case {first_case}: {first_message}", table.display())]
    AllFailed {
        cases: usize,
        first_case: usize,
        first_message: String,
        table: std::path::PathBuf,
    },
}
