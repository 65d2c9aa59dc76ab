//! Output files: CSV, JSON summary, SVG plots.
