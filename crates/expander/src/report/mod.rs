//! Output files of a run: the per-step CSV table, the JSON summary and the SVG
//! figures, and the tables and tornado of a sensitivity run. Every file is written whole or not at all (temporary file, then rename).

pub mod figures;
pub mod files;
pub mod free;
pub mod plot;
pub mod sensitivity;
pub mod summary;
pub mod table;
