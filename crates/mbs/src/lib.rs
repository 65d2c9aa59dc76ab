//! Model files for the `multibody` crate: a mechanism, its analyses and its
//! outputs described in TOML or JSON (one schema, [`schema`]), checked into
//! a [`multibody::Model`] with errors located by field path ([`build`]),
//! run ([`run`]) and written as tables, a summary and plots ([`output`]).
//! The `mbs` command is the front end.

pub mod animate;
pub mod build;
pub mod campbell;
pub mod check;
pub mod error;
pub mod file;
pub mod fmi;
pub mod fmu;
pub mod initial;
pub mod linear;
pub mod output;
pub mod run;
pub mod schema;
pub mod template;
pub mod visual;

pub use error::{MbsError, Result};
pub use file::{parse, parse_with, read, read_with, to_text, Format};
pub use schema::ModelFile;
