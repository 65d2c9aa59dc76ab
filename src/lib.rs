//! Umbrella package: it exists so that the workspace-level `tests/` and
//! `benches/` folders are compiled and run by `cargo test` and `cargo bench`.
//! It re-exports the two library crates.
pub use expander;
pub use multibody;
