//! The load of a constant force whose components a unit's inputs set: the
//! file's constant force, evaluated as the `constant` law of the file does,
//! from values the machine changes between its calls of the integrator
//! (never during one), so that an input changes no part of the model but
//! the load, and the state (with the turns of its unwrapped angles) carries
//! on as it is.

use multibody::force::{ForceAt, ForceInput, ForceLaw, LoadFrame};
use multibody::math::V3;
use multibody::{MarkerId, Real};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// The six components (force x, y, z [N], torque x, y, z [N m]) a machine
/// sets and its load reads.
#[derive(Debug, Default)]
pub struct LoadValues([AtomicU64; 6]);

impl LoadValues {
    /// The values `v`.
    pub fn new(v: [f64; 6]) -> Arc<Self> {
        let values = LoadValues::default();
        values.set(v);
        Arc::new(values)
    }

    /// Sets all six.
    pub fn set(&self, v: [f64; 6]) {
        for (a, x) in self.0.iter().zip(v) {
            a.store(x.to_bits(), Ordering::Relaxed);
        }
    }

    /// The six values.
    pub fn get(&self) -> [f64; 6] {
        std::array::from_fn(|k| f64::from_bits(self.0[k].load(Ordering::Relaxed)))
    }
}

/// A constant force and torque at a marker's origin, from [`LoadValues`].
#[derive(Debug)]
pub struct InputLoad {
    marker: [MarkerId; 1],
    frame: LoadFrame,
    values: Arc<LoadValues>,
}

impl InputLoad {
    /// The load of `values` at `marker`, components in `frame`.
    pub fn new(marker: MarkerId, frame: LoadFrame, values: Arc<LoadValues>) -> Self {
        InputLoad {
            marker: [marker],
            frame,
            values,
        }
    }
}

impl ForceLaw for InputLoad {
    fn kind(&self) -> &'static str {
        "constant load (inputs)"
    }
    fn markers(&self) -> &[MarkerId] {
        &self.marker
    }
    fn evaluate<S: Real>(&self, input: &ForceInput<S>, out: &mut [ForceAt<S>]) {
        let at = &input.markers[0];
        let p = self.values.get().map(S::cst);
        let f = V3::new(p[0], p[1], p[2]);
        let t = V3::new(p[3], p[4], p[5]);
        let (f, t) = match self.frame {
            LoadFrame::World => (f, t),
            LoadFrame::Marker => (at.rot_wm * f, at.rot_wm * t),
        };
        out[0] = ForceAt {
            force_w: f,
            torque_w: t,
        };
    }
}
