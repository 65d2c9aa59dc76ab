//! Sections of model files (TOML) for the tests that write their models
//! in place: each returns its lines, newline-terminated, to be joined.
#![allow(dead_code)]

/// A body of 1 kg with the principal inertias `inertia` (every axis)
/// [kg m^2], at the world origin.
pub fn body(name: &str, inertia: f64) -> String {
    format!("[[bodies]]\nname = \"{name}\"\nmass = 1.0\ninertia = [{inertia:?}, {inertia:?}, {inertia:?}]\n")
}

/// A marker at the origin of `body`'s frame, unturned.
pub fn marker(name: &str, body: &str) -> String {
    format!("[[markers]]\nname = \"{name}\"\nbody = \"{body}\"\n")
}

/// A two-marker joint of `kind` (its other keys may follow).
pub fn joint(kind: &str, name: &str, marker_i: &str, marker_j: &str) -> String {
    format!(
        "[[joints]]\ntype = \"{kind}\"\nname = \"{name}\"\nmarker_i = \"{marker_i}\"\nmarker_j = \"{marker_j}\"\n"
    )
}

/// A driver of `joint` at the constant speed `rate` (its default
/// coordinate, or the one named by `coordinate`).
pub fn constant_speed(name: &str, joint: &str, coordinate: Option<&str>, rate: f64) -> String {
    let coordinate = coordinate.map_or(String::new(), |c| format!("coordinate = \"{c}\"\n"));
    format!(
        "[[drivers]]\nname = \"{name}\"\njoint = \"{joint}\"\n{coordinate}motion = {{ type = \"constant_speed\", rate = {rate:?} }}\n"
    )
}

/// A kinematic analysis "k" of `steps` steps to `end` [s], writing the
/// coordinates of `joint`.
pub fn kinematics_of(joint: &str, end: f64, steps: usize) -> String {
    format!(
        "[[analyses]]\ntype = \"kinematics\"\nname = \"k\"\ntime = {{ end = {end:?}, steps = {steps} }}\n[outputs]\ncoordinates = [\"{joint}\"]\n"
    )
}
