//! `sweep.json`: what a sweep was, so that it can be repeated, and its shards
//! checked to belong together before they are merged.

use super::design::{Axis, Design, Sampling, Shard};
use super::SweepError;
use crate::ExpanderParams;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// One varied parameter as recorded: the axis as given, and the values of
/// a grid axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VariedRecord {
    #[serde(flatten)]
    pub axis: Axis,
    /// The grid values in order (empty for a Latin hypercube's range).
    pub grid_values: Vec<f64>,
}

/// One shard of a merged sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardRun {
    pub shard: Shard,
    /// The shard's file, as given to the merge.
    pub file: String,
    pub cases_run: usize,
    pub failures: usize,
    pub run_time_s: f64,
    pub threads: usize,
}

/// The contents of `sweep.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepRecord {
    /// `expander`.
    pub program: String,
    /// The program's version (the package version).
    pub version: String,
    /// Every parameter of the base case (the parameter file's form).
    pub base_parameters: ExpanderParams,
    /// The varied parameters, first varied slowest in a grid.
    pub varied: Vec<VariedRecord>,
    /// Grid or Latin hypercube (with its sample count and seed).
    pub sampling: Sampling,
    /// Cases of the whole sweep.
    pub cases: usize,
    /// The columns of `sweep.csv`.
    pub columns: Vec<String>,
    /// The shard this run was (`null` for the whole sweep or a merge).
    pub shard: Option<Shard>,
    /// Cases this run computed (a merge: all of them).
    pub cases_run: usize,
    /// Cases that failed (a row with an error message).
    pub failures: usize,
    /// Wall-clock time of the run [s] (a merge: the sum over its shards).
    pub run_time_s: f64,
    /// Threads the run used (a merge: the most of any shard).
    pub threads: usize,
    /// For a merge, the shards it joined, in shard order; empty otherwise.
    pub merged_from: Vec<ShardRun>,
}

impl SweepRecord {
    /// The record of a run of `design` on `base` before it ran (no failures,
    /// no time); the caller fills those in. `shard` is `None` for a whole
    /// sweep (a `--shard 1/1` is a shard, which `sweep merge` takes).
    pub fn new(
        base: &ExpanderParams,
        design: &Design,
        columns: Vec<String>,
        shard: Option<Shard>,
    ) -> Self {
        SweepRecord {
            program: "expander".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            base_parameters: base.clone(),
            varied: design
                .axes
                .iter()
                .map(|a| VariedRecord {
                    axis: a.clone(),
                    grid_values: a.values(),
                })
                .collect(),
            sampling: design.sampling.clone(),
            cases: design.case_count(),
            columns,
            shard,
            cases_run: 0,
            failures: 0,
            run_time_s: 0.0,
            threads: 0,
            merged_from: Vec::new(),
        }
    }

    /// The record as pretty JSON text with a final line break.
    pub fn to_json(&self) -> Result<Vec<u8>, SweepError> {
        let mut text = serde_json::to_vec_pretty(self).map_err(|e| SweepError::File {
            path: "sweep.json".into(),
            line: None,
            reason: e.to_string(),
        })?;
        text.push(b'\n');
        Ok(text)
    }

    /// Reads a record (its base parameters validated).
    pub fn read(path: &Path) -> Result<Self, SweepError> {
        let fail = |line: Option<usize>, reason: String| SweepError::File {
            path: path.to_path_buf(),
            line,
            reason,
        };
        let text = std::fs::read(path).map_err(|e| fail(None, e.to_string()))?;
        let r: SweepRecord =
            serde_json::from_slice(&text).map_err(|e| fail(Some(e.line()), e.to_string()))?;
        r.base_parameters
            .validate()
            .map_err(|e| fail(None, format!("base parameters: {e}")))?;
        Ok(r)
    }

    /// The design the record describes (for a Latin hypercube, its samples
    /// drawn again from the seed).
    pub fn design(&self) -> Result<Design, SweepError> {
        Design::new(
            self.varied.iter().map(|v| v.axis.clone()).collect(),
            self.sampling.clone(),
        )
    }
}
