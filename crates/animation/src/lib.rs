//! The motion of a run as a picture. [`scene`] holds it in no file format
//! (bodies with their [`shape`]s and poses at every sample, force arrows,
//! signals to plot); [`record`] keeps a run's samples in a store (a
//! scratch file) as they come; [`glb`] writes them as glTF 2.0 binary and
//! [`page`] as a self-contained HTML viewer around that file. The commands (`mbs`,
//! `expander`) fill a scene from their runs; this crate knows neither.

pub mod error;
pub mod glb;
pub mod page;
pub mod record;
pub mod scene;
pub mod shape;

pub use error::AnimationError;
pub use record::{Row, Samples, Store};
pub use scene::{Arrow, Body, Pose, Scene, Signal};
pub use shape::{Colour, Shape, TriangleMesh, Visual};
