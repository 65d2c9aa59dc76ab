//! A run's samples kept out of memory as they come: each row (time, the
//! moving bodies' poses, the arrows' points and forces, the signals) goes
//! into a store (a scratch file of the output set), so that the memory of
//! an animated run does not grow with its rows; the `.glb` and page
//! writers read the store back channel by channel when they write.
//!
//! Rows are gathered in blocks of [`BLOCK`] and each block is stored column
//! by column: one channel's values are read back in runs of a block, and
//! the files are written in one pass with a block's values in memory.

use crate::error::AnimationError;
use crate::scene::{Pose, Scene};
use crate::shape::{rotation_between, Vec3};
use nalgebra::{Quaternion, UnitQuaternion};
use std::io::{Cursor, Read, Seek, SeekFrom, Write};

/// Where the samples go: a file, or memory for a scene that is in memory
/// already.
pub trait Store: Read + Write + Seek {}
impl<T: Read + Write + Seek> Store for T {}

/// Rows per block.
pub const BLOCK: usize = 1024;

/// The values per row of a moving body (position, quaternion x y z w) and
/// of an arrow (point, quaternion of +y to the force, the force's
/// magnitude).
const BODY_WIDTH: usize = 7;
const ARROW_WIDTH: usize = 8;

/// A scene's fixed parts (the bodies' shapes and rests, the arrows' and
/// signals' names) and its samples in a store.
pub struct Samples {
    scene: Scene,
    moving: Vec<usize>,
    store: Box<dyn Store>,
    block: Vec<f64>,
    bytes: Vec<u8>,
    in_block: usize,
    rows: usize,
    sealed: bool,
    first: Vec<f64>,
    last_time: f64,
    lo: Vec3,
    hi: Vec3,
    peaks: Vec<f64>,
    previous: Vec<[f64; 4]>,
    problem: Option<AnimationError>,
}

impl std::fmt::Debug for Samples {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Samples")
            .field("scene", &self.scene.name)
            .field("rows", &self.rows)
            .finish_non_exhaustive()
    }
}

/// One row's values of a sample, as [`Samples::push`] takes them.
#[derive(Debug, Clone, Copy)]
pub struct Row<'a> {
    /// The time [s].
    pub time_s: f64,
    /// The poses of the moving bodies, in the order given to
    /// [`Samples::new`].
    pub poses: &'a [Pose],
    /// Each arrow's point of application and force, world [m], [N].
    pub arrows: &'a [(Vec3, Vec3)],
    /// Each signal's value.
    pub signals: &'a [f64],
    /// The angle shown beside the time [deg], if the scene has one.
    pub angle: Option<f64>,
}

/// `q` as [x, y, z, w], on the same side as `previous`.
fn continued(q: &UnitQuaternion<f64>, previous: Option<[f64; 4]>) -> [f64; 4] {
    let c = q.coords;
    let v = [c.x, c.y, c.z, c.w];
    match previous {
        Some(p) if p.iter().zip(&v).map(|(a, b)| a * b).sum::<f64>() < 0.0 => v.map(|x| -x),
        _ => v,
    }
}

impl Samples {
    /// A recorder of `scene`'s fixed parts (its samples, if any, are not
    /// taken: push them) whose bodies `moving` (indices into
    /// `scene.bodies`) have a pose per row, the others drawn at rest.
    pub fn new(mut scene: Scene, moving: Vec<usize>, store: Box<dyn Store>) -> Samples {
        scene.times.clear();
        for b in &mut scene.bodies {
            b.poses.clear();
        }
        for a in &mut scene.arrows {
            a.points_w.clear();
            a.forces_w.clear();
        }
        for s in scene.signals.iter_mut().chain(scene.angle.as_mut()) {
            s.values.clear();
        }
        let arrows = scene.arrows.len();
        Samples {
            peaks: vec![0.0; arrows],
            previous: Vec::with_capacity(moving.len() + arrows),
            scene,
            moving,
            store,
            block: Vec::new(),
            bytes: Vec::new(),
            in_block: 0,
            rows: 0,
            sealed: false,
            first: Vec::new(),
            last_time: f64::NAN,
            lo: Vec3::repeat(f64::INFINITY),
            hi: Vec3::repeat(f64::NEG_INFINITY),
            problem: None,
        }
    }

    /// A recorder holding `scene`'s samples in memory (every body with
    /// poses moving).
    pub fn from_scene(scene: &Scene) -> Result<Samples, AnimationError> {
        scene.check()?;
        let moving: Vec<usize> = (0..scene.bodies.len())
            .filter(|&k| !scene.bodies[k].poses.is_empty())
            .collect();
        let mut r = Samples::new(
            scene.clone(),
            moving.clone(),
            Box::new(Cursor::new(Vec::new())),
        );
        let mut poses = Vec::with_capacity(moving.len());
        let mut arrows = Vec::with_capacity(scene.arrows.len());
        let mut signals = Vec::with_capacity(scene.signals.len());
        for (k, &t) in scene.times.iter().enumerate() {
            poses.clear();
            poses.extend(moving.iter().map(|&b| scene.bodies[b].poses[k]));
            arrows.clear();
            arrows.extend(scene.arrows.iter().map(|a| (a.points_w[k], a.forces_w[k])));
            signals.clear();
            signals.extend(scene.signals.iter().map(|s| s.values[k]));
            r.push(&Row {
                time_s: t,
                poses: &poses,
                arrows: &arrows,
                signals: &signals,
                angle: scene.angle.as_ref().map(|a| a.values[k]),
            });
        }
        Ok(r)
    }

    /// The fixed parts of the scene (its sample vectors empty).
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The moving bodies (indices into the scene's bodies).
    pub fn moving(&self) -> &[usize] {
        &self.moving
    }

    /// The rows pushed.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Names the signals and the angle, before the first row (a run that
    /// knows its columns only then).
    pub fn set_signals(&mut self, signals: Vec<String>, angle: Option<String>) {
        if self.rows > 0 {
            self.fail("the signals are named after the first row".into());
            return;
        }
        let signal = |name| crate::Signal {
            name,
            values: Vec::new(),
        };
        self.scene.signals = signals.into_iter().map(signal).collect();
        self.scene.angle = angle.map(signal);
    }

    /// Makes the motion periodic: after `period` it repeats (one more
    /// sample closes the loop with the first poses).
    pub fn set_period(&mut self, period: f64) {
        self.scene.period = Some(period);
    }

    fn fail(&mut self, message: String) {
        if self.problem.is_none() {
            self.problem = Some(AnimationError::Scene(message));
        }
    }

    fn width(&self) -> usize {
        1 + BODY_WIDTH * self.moving.len()
            + ARROW_WIDTH * self.scene.arrows.len()
            + self.scene.signals.len()
            + usize::from(self.scene.angle.is_some())
    }

    /// The first column of moving body `m`'s values.
    pub(crate) fn body_column(&self, m: usize) -> usize {
        1 + BODY_WIDTH * m
    }

    /// The first column of arrow `a`'s values.
    pub(crate) fn arrow_column(&self, a: usize) -> usize {
        1 + BODY_WIDTH * self.moving.len() + ARROW_WIDTH * a
    }

    /// The column of signal `s` (the angle's is the one after the last).
    pub(crate) fn signal_column(&self, s: usize) -> usize {
        1 + BODY_WIDTH * self.moving.len() + ARROW_WIDTH * self.scene.arrows.len() + s
    }

    /// Adds one row. A row that does not fit (a count that is not the
    /// scene's, a time not after the last as a 32-bit float, a non-finite
    /// pose, point or force) is not taken, and writing the files fails
    /// naming the first such row.
    pub fn push(&mut self, row: &Row<'_>) {
        if self.problem.is_some() {
            return;
        }
        if self.sealed {
            return self.fail("a sample after the files were written".into());
        }
        let t = row.time_s;
        if row.poses.len() != self.moving.len()
            || row.arrows.len() != self.scene.arrows.len()
            || row.signals.len() != self.scene.signals.len()
            || row.angle.is_some() != self.scene.angle.is_some()
        {
            return self.fail(format!(
                "the sample at t = {t} s has {} poses, {} forces and {} signals for {}, {} and {}",
                row.poses.len(),
                row.arrows.len(),
                row.signals.len(),
                self.moving.len(),
                self.scene.arrows.len(),
                self.scene.signals.len()
            ));
        }
        if !t.is_finite() {
            return self.fail(format!("a sample time is not finite ({t} s)"));
        }
        // The times are written as 32-bit floats: they must stay apart.
        if self.rows > 0 && (t as f32) <= (self.last_time as f32) {
            return self.fail(format!(
                "sample times must increase (as 32-bit floats): {} s then {t} s",
                self.last_time
            ));
        }
        for (&b, p) in self.moving.iter().zip(row.poses) {
            if !(p.position_w.iter().all(|x| x.is_finite())
                && p.rot_wb.coords.iter().all(|x| x.is_finite()))
            {
                let name = &self.scene.bodies[b].name;
                return self.fail(format!("body '{name}' has a non-finite pose at t = {t} s"));
            }
        }
        for (a, (p, f)) in self.scene.arrows.iter().zip(row.arrows) {
            if !(p.iter().all(|x| x.is_finite()) && f.iter().all(|x| x.is_finite())) {
                let name = &a.name;
                return self.fail(format!("the force of '{name}' is not finite at t = {t} s"));
            }
        }
        let width = self.width();
        if self.block.len() != BLOCK * width {
            self.block = vec![0.0; BLOCK * width];
        }
        let start = self.in_block * width;
        let values = &mut self.block[start..start + width];
        values[0] = t;
        let mut c = 1;
        let has_previous = self.rows > 0;
        for (m, p) in row.poses.iter().enumerate() {
            values[c..c + 3].copy_from_slice(p.position_w.as_slice());
            let q = continued(&p.rot_wb, has_previous.then(|| self.previous[m]));
            values[c + 3..c + 7].copy_from_slice(&q);
            if has_previous {
                self.previous[m] = q;
            } else {
                self.previous.push(q);
            }
            self.lo = self.lo.inf(&p.position_w);
            self.hi = self.hi.sup(&p.position_w);
            c += BODY_WIDTH;
        }
        let n = self.moving.len();
        for (a, (p, f)) in row.arrows.iter().enumerate() {
            values[c..c + 3].copy_from_slice(p.as_slice());
            let rot = rotation_between(Vec3::y(), *f);
            let q = continued(&rot, has_previous.then(|| self.previous[n + a]));
            values[c + 3..c + 7].copy_from_slice(&q);
            if has_previous {
                self.previous[n + a] = q;
            } else {
                self.previous.push(q);
            }
            values[c + 7] = f.norm();
            self.peaks[a] = self.peaks[a].max(f.norm());
            c += ARROW_WIDTH;
        }
        values[c..c + row.signals.len()].copy_from_slice(row.signals);
        c += row.signals.len();
        if let Some(angle) = row.angle {
            values[c] = angle;
        }
        if self.rows == 0 {
            self.first = values.to_vec();
        }
        self.last_time = t;
        self.rows += 1;
        self.in_block += 1;
        if self.in_block == BLOCK {
            if let Err(e) = self.flush_block() {
                self.problem = Some(e);
            }
        }
    }

    /// Stores the rows of the block, column by column.
    fn flush_block(&mut self) -> Result<(), AnimationError> {
        if self.in_block == 0 {
            return Ok(());
        }
        let width = self.width();
        self.bytes.clear();
        for c in 0..width {
            for r in 0..self.in_block {
                self.bytes
                    .extend_from_slice(&self.block[r * width + c].to_le_bytes());
            }
        }
        let at = ((self.rows - self.in_block) * width * 8) as u64;
        self.store.seek(SeekFrom::Start(at)).map_err(store_error)?;
        self.store.write_all(&self.bytes).map_err(store_error)?;
        self.in_block = 0;
        Ok(())
    }

    /// Ends the recording: the last block stored; the first problem of the
    /// rows, or no rows, is the error.
    pub(crate) fn seal(&mut self) -> Result<(), AnimationError> {
        if let Some(e) = self.problem.take() {
            return Err(e);
        }
        if !self.sealed {
            self.flush_block()?;
            self.store.flush().map_err(store_error)?;
            self.sealed = true;
        }
        if self.rows == 0 {
            return Err(AnimationError::Scene("no samples to animate".into()));
        }
        if let Some(p) = self.scene.period {
            let last = self.last_time;
            if !(p.is_finite() && (p as f32) > (last as f32)) {
                return Err(AnimationError::Scene(format!(
                    "the period {p} s must come after the last sample at {last} s"
                )));
            }
        }
        Ok(())
    }

    /// The first row's values.
    pub(crate) fn first(&self) -> &[f64] {
        &self.first
    }

    /// The time of the first and of the last row [s].
    pub(crate) fn time_span(&self) -> (f64, f64) {
        (
            self.first.first().copied().unwrap_or(f64::NAN),
            self.last_time,
        )
    }

    /// The last quaternion stored at `column` (a moving body's or an
    /// arrow's rotation), for the loop's closing sample.
    pub(crate) fn last_quaternion(&self, column: usize) -> [f64; 4] {
        let n = self.moving.len();
        let k = if column < self.arrow_column(0) {
            (column - 1) / BODY_WIDTH
        } else {
            n + (column - self.arrow_column(0)) / ARROW_WIDTH
        };
        self.previous[k]
    }

    /// The peak force of each arrow over the run [N].
    pub(crate) fn peaks(&self) -> &[f64] {
        &self.peaks
    }

    /// The pose of moving body `m` at the first row.
    pub(crate) fn first_pose(&self, m: usize) -> Pose {
        let c = self.body_column(m);
        let v = &self.first[c..c + BODY_WIDTH];
        Pose {
            position_w: Vec3::new(v[0], v[1], v[2]),
            rot_wb: UnitQuaternion::new_unchecked(Quaternion::new(v[6], v[3], v[4], v[5])),
        }
    }

    /// The mechanism's size: the diagonal of the box around every body's
    /// origins over the run and every shape's origin at the first sample
    /// (or at rest) [m] (1 m for a mechanism that is a point), as
    /// [`Scene::size`].
    pub fn size(&self) -> f64 {
        let mut lo = self.lo;
        let mut hi = self.hi;
        let mut add = |p: Vec3| {
            if p.iter().all(|x| x.is_finite()) {
                lo = lo.inf(&p);
                hi = hi.sup(&p);
            }
        };
        for (k, b) in self.scene.bodies.iter().enumerate() {
            let first = match self.moving.iter().position(|&m| m == k) {
                Some(m) if self.rows > 0 => self.first_pose(m),
                _ => b.rest,
            };
            for v in &b.visuals {
                add(first.position_w + first.rot_wb * v.position_b);
            }
            add(b.rest.position_w);
        }
        let d = (hi - lo).norm();
        if d.is_finite() && d > 0.0 {
            d
        } else {
            1.0
        }
    }

    /// The largest force of the arrows over the run [N] (0 without any).
    pub fn largest_force(&self) -> f64 {
        self.peaks.iter().copied().fold(0.0, f64::max)
    }

    /// Calls `each` with the values of columns `column..column + width`
    /// of every row, in order, a block at a time (row after row, `width`
    /// values each).
    pub(crate) fn read(
        &mut self,
        column: usize,
        width: usize,
        mut each: impl FnMut(&[f64]) -> Result<(), AnimationError>,
    ) -> Result<(), AnimationError> {
        let total = self.width();
        let mut raw = vec![0u8; BLOCK * 8];
        let mut values = vec![0.0; BLOCK * width];
        for b in 0..self.rows.div_ceil(BLOCK) {
            let n = BLOCK.min(self.rows - b * BLOCK);
            for j in 0..width {
                let at = ((b * BLOCK * total + (column + j) * n) * 8) as u64;
                self.store.seek(SeekFrom::Start(at)).map_err(store_error)?;
                self.store
                    .read_exact(&mut raw[..n * 8])
                    .map_err(store_error)?;
                for (r, x) in raw[..n * 8].chunks_exact(8).enumerate() {
                    let mut le = [0u8; 8];
                    le.copy_from_slice(x);
                    values[r * width + j] = f64::from_le_bytes(le);
                }
            }
            each(&values[..n * width])?;
        }
        Ok(())
    }
}

fn store_error(e: std::io::Error) -> AnimationError {
    AnimationError::Scene(format!("the samples' scratch file: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Arrow, Body, Signal};

    /// A scene of 2.5 blocks' rows (two full blocks and a partial one)
    /// written through a file store reads back, with the `gltf` crate, as
    /// its poses, times and arrows, every row in its place; the page holds
    /// every signal value.
    #[test]
    fn rows_across_blocks_read_back_in_order() {
        let n = 2 * BLOCK + BLOCK / 2;
        let times: Vec<f64> = (0..n).map(|k| 1e-3 * k as f64).collect();
        let pose = |k: usize| Pose {
            position_w: Vec3::new(k as f64 * 1e-4, (k as f64 * 0.01).sin(), 0.5),
            rot_wb: UnitQuaternion::from_axis_angle(&Vec3::z_axis(), 0.003 * k as f64),
        };
        let scene = Scene {
            name: "test".into(),
            clip: "rows".into(),
            times: times.clone(),
            period: None,
            bodies: vec![Body {
                name: "link".into(),
                visuals: Vec::new(),
                poses: (0..n).map(pose).collect(),
                rest: Pose::identity(),
            }],
            arrows: vec![Arrow {
                name: "pin".into(),
                points_w: (0..n).map(|k| pose(k).position_w).collect(),
                forces_w: (0..n).map(|k| Vec3::new(1.0, k as f64, 0.0)).collect(),
            }],
            signals: vec![Signal {
                name: "k".into(),
                values: (0..n).map(|k| k as f64).collect(),
            }],
            angle: None,
            up: [0.0, 0.0, 1.0],
        };
        let dir = std::env::temp_dir().join(format!("animation-rows-{}", std::process::id()));
        let file = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(true)
            .open(&dir)
            .unwrap();
        let mut s = Samples::new(scene.clone(), vec![0], Box::new(file));
        for (k, &time_s) in times.iter().enumerate() {
            s.push(&Row {
                time_s,
                poses: &[pose(k)],
                arrows: &[(scene.arrows[0].points_w[k], scene.arrows[0].forces_w[k])],
                signals: &[k as f64],
                angle: None,
            });
        }
        let mut glb = Vec::new();
        crate::glb::write_glb(&mut s, &mut glb).unwrap();
        let _ = std::fs::remove_file(&dir);
        assert_eq!(
            glb,
            crate::glb::to_glb(&scene).unwrap(),
            "file and memory stores"
        );
        let g = gltf::Gltf::from_slice(&glb).unwrap();
        let blob = g.blob.as_deref().unwrap();
        let animation = g.animations().next().unwrap();
        let mut seen = 0;
        for c in animation.channels() {
            let r = c.reader(|_| Some(blob));
            let t: Vec<f32> = r.read_inputs().unwrap().collect();
            assert_eq!(t, times.iter().map(|&x| x as f32).collect::<Vec<_>>());
            let node = c.target().node().name().unwrap().to_string();
            match r.read_outputs().unwrap() {
                gltf::animation::util::ReadOutputs::Translations(p) => {
                    for (k, p) in p.enumerate() {
                        let want = pose(k).position_w.map(|x| x as f32);
                        assert_eq!(p, [want.x, want.y, want.z], "{node}: row {k}");
                    }
                    seen += 1;
                }
                gltf::animation::util::ReadOutputs::Rotations(q) if node == "link" => {
                    for (k, q) in q.into_f32().enumerate() {
                        let half = 0.0015 * k as f64;
                        assert!((q[2] as f64 - half.sin()).abs() < 1e-6, "row {k}");
                        assert!((q[3] as f64 - half.cos()).abs() < 1e-6, "row {k}");
                    }
                    seen += 1;
                }
                gltf::animation::util::ReadOutputs::Scales(s) => {
                    // The largest force (at the last row) is 0.35 of the size.
                    let size = Samples::from_scene(&scene).unwrap().size();
                    let largest = scene.arrows[0].forces_w[n - 1].norm();
                    for (k, s) in s.enumerate() {
                        let f = scene.arrows[0].forces_w[k].norm();
                        let want = f * 0.35 * size / largest;
                        assert!((s[1] as f64 - want).abs() < 1e-6 * want, "row {k}");
                    }
                    seen += 1;
                }
                _ => {}
            }
        }
        assert_eq!(seen, 4);
        let page = crate::page::page(&scene).unwrap();
        let values: Vec<String> = (0..n).map(|k| format!("{k}.0")).collect();
        let list = format!("\"values\":[{}]", values.join(","));
        assert!(page.contains(&list), "every signal value in order");
    }
}
