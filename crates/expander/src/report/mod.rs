//! Output files of a run: the per-step CSV table, the JSON summary and the SVG
//! figures. Every file is written whole or not at all (temporary file, then rename).

pub mod figures;
pub mod files;
pub mod free;
pub mod plot;
pub mod summary;
pub mod table;
