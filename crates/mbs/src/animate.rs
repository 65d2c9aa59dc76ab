//! `mbs run --animate`: the first time history of a run (kinematics,
//! inverse or forward dynamics) as a 3-D animation: the bodies with their
//! `visual` shapes (or boxes of their inertia) and the glyphs of the joints'
//! markers, sampled at every row, and the reaction forces of chosen joints
//! as arrows; written as `animation.glb` and `animation.html` with the
//! run's other files.

use crate::build::Built;
use crate::error::{invalid, Result};
use crate::run::Recorder;
use crate::schema::{AnalysisSpec, ModelFile};
use crate::visual::{inertia_box, joint_glyphs, visuals};
use animation::{Arrow, Body, Pose, Row, Samples, Scene, Store};
use multibody::{BodyId, JointId, MarkerId, Vec3};
use nalgebra::{Quaternion, UnitQuaternion};
use std::path::PathBuf;

/// Which joints' reactions are drawn.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum ForceArrows {
    /// None.
    #[default]
    None,
    /// Every joint between two markers.
    All,
    /// The joints of these names.
    Joints(Vec<String>),
}

/// What `--animate` asks for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AnimateOptions {
    /// The folder mesh files are named from (the model file's).
    pub dir: PathBuf,
    /// The force arrows.
    pub forces: ForceArrows,
}

/// The file names an animation adds to a run's files.
pub const GLB_FILE: &str = "animation.glb";
/// The page beside it.
pub const HTML_FILE: &str = "animation.html";

/// An animation being recorded: the bodies and arrows, and the samples of
/// the analysis it follows (in a store, a scratch file of the run's output
/// set, from [`Recording::start`] on).
#[derive(Debug)]
pub struct Recording {
    /// The analysis it follows (its index in the file).
    pub analysis: usize,
    bodies: Vec<BodyId>,
    forces: Vec<(JointId, MarkerId)>,
    /// The column of the angle shown beside the time.
    angle_column: Option<usize>,
    /// The columns the file plots for this analysis: the page plots them
    /// first.
    plotted: Vec<String>,
    /// The column of each signal.
    signal_columns: Vec<usize>,
    /// The scene's fixed parts until the recording starts.
    scene: Option<Scene>,
    /// The moving bodies among the scene's.
    moving: Vec<usize>,
    samples: Option<Samples>,
    // One row's values, kept between rows.
    poses: Vec<Pose>,
    arrows: Vec<(Vec3, Vec3)>,
    signals: Vec<f64>,
}

/// Whether an analysis gives a time history to animate.
fn over_time(a: &AnalysisSpec) -> bool {
    matches!(
        a,
        AnalysisSpec::Kinematics { .. }
            | AnalysisSpec::InverseDynamics { .. }
            | AnalysisSpec::ForwardDynamics { .. }
    )
}

impl Recording {
    /// The recording of `file`'s first time history, its shapes checked
    /// and mesh files read (errors at their field paths, before a run
    /// writes anything).
    pub fn new(file: &ModelFile, built: &Built, options: &AnimateOptions) -> Result<Recording> {
        let Some(analysis) = file.analyses.iter().position(over_time) else {
            return Err(invalid(
                "analyses",
                "--animate needs a kinematics, inverse_dynamics or forward_dynamics analysis to animate",
            ));
        };
        let model = &built.model;
        let shapes = visuals(file, Some(&options.dir))?;
        // The mechanism's size before it moves: its bodies and markers.
        let mut points: Vec<Vec3> = model.bodies().iter().map(|b| b.position_w).collect();
        for m in model.markers() {
            let origin = match m.body.moving().and_then(|k| model.bodies().get(k)) {
                Some(b) => b.position_w + b.rot_wb * m.position_b,
                None => m.position_b,
            };
            points.push(origin);
        }
        let size = extent(&points);
        let mut glyphs = joint_glyphs(built, size);
        let mut bodies = Vec::new();
        let mut scene_bodies = Vec::new();
        let ground = std::mem::take(&mut glyphs[0]);
        if !ground.is_empty() {
            scene_bodies.push(Body {
                name: "ground".into(),
                visuals: ground,
                poses: Vec::new(),
                rest: Pose::identity(),
            });
        }
        for (k, b) in model.bodies().iter().enumerate() {
            let id = built.bodies.get(&b.name).copied().ok_or_else(|| {
                invalid(
                    "bodies",
                    format!("body '{}' is not in the built model", b.name),
                )
            })?;
            let file_index = file.bodies.iter().position(|s| s.name == b.name);
            let mut v = file_index.map(|i| shapes[i].clone()).unwrap_or_default();
            if v.is_empty() {
                if let Some(shape) = inertia_box(model, id, 0.02 * size) {
                    v.push(animation::Visual::at(
                        shape,
                        Vec3::zeros(),
                        [0.62, 0.66, 0.72, 1.0],
                    ));
                }
            }
            v.append(&mut glyphs[k + 1]);
            bodies.push(id);
            scene_bodies.push(Body {
                name: b.name.clone(),
                visuals: v,
                poses: Vec::new(),
                rest: Pose::identity(),
            });
        }
        let dynamic = !matches!(file.analyses[analysis], AnalysisSpec::Kinematics { .. });
        let names: Vec<String> = match &options.forces {
            ForceArrows::None => Vec::new(),
            ForceArrows::All => model
                .joints()
                .iter()
                .filter(|j| j.markers().len() == 2)
                .map(|j| j.name.clone())
                .collect(),
            ForceArrows::Joints(names) => names.clone(),
        };
        if !names.is_empty() && !dynamic {
            return Err(invalid(
                format!("analyses[{analysis}].type"),
                "--animate-forces needs reactions: the animated analysis is kinematics, which computes none",
            ));
        }
        let mut forces = Vec::new();
        let mut arrows = Vec::new();
        for name in names {
            let joint = built.joints.get(&name).copied().ok_or_else(|| {
                invalid(
                    "--animate-forces",
                    format!(
                        "no joint named \"{name}\"; joints are: {}",
                        file.joints
                            .iter()
                            .map(|j| j.name())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
            })?;
            let markers = model.joints()[joint.index()].markers();
            let Some(&marker_i) = markers.first().filter(|_| markers.len() == 2) else {
                return Err(invalid(
                    "--animate-forces",
                    format!("joint \"{name}\" does not join two markers: it has no point to draw its force at"),
                ));
            };
            forces.push((joint, marker_i));
            arrows.push(Arrow {
                name,
                points_w: Vec::new(),
                forces_w: Vec::new(),
            });
        }
        let a = &file.analyses[analysis];
        let moving = (scene_bodies.len() - bodies.len()..scene_bodies.len()).collect();
        Ok(Recording {
            moving,
            samples: None,
            poses: Vec::with_capacity(bodies.len()),
            arrows: Vec::with_capacity(forces.len()),
            signals: Vec::new(),
            analysis,
            bodies,
            forces,
            angle_column: None,
            plotted: file
                .plots
                .iter()
                .filter(|p| p.analysis == a.name())
                .flat_map(|p| p.y.iter().cloned())
                .collect(),
            signal_columns: Vec::new(),
            scene: Some(Scene {
                name: file.name.clone(),
                clip: a.name().to_string(),
                times: Vec::new(),
                period: None,
                bodies: scene_bodies,
                arrows,
                signals: Vec::new(),
                angle: None,
                up: up(file.gravity),
            }),
        })
    }

    /// Starts recording into `store`.
    pub fn start(&mut self, store: Box<dyn Store>) {
        if let Some(scene) = self.scene.take() {
            self.samples = Some(Samples::new(scene, self.moving.clone(), store));
        }
    }

    /// `recorder` reading what this recording needs beside its columns.
    pub fn recorder(&self, recorder: Recorder) -> Recorder {
        recorder.with_animation(&self.bodies, &self.forces)
    }

    /// Adds the sample of one row: its columns (`columns` names them) and
    /// what the recorder read after them (nothing before [`Recording::start`]).
    pub fn add(&mut self, columns: &[String], row: &[f64]) {
        let Some(samples) = self.samples.as_mut() else {
            return;
        };
        let n = columns.len();
        let (values, hidden) = row.split_at(n.min(row.len()));
        if samples.rows() == 0 {
            let mut order: Vec<usize> = (1..n).collect();
            order.sort_by_key(|&k| !self.plotted.contains(&columns[k]));
            let names = order.iter().map(|&k| columns[k].clone()).collect();
            self.signal_columns = order;
            self.angle_column = columns.iter().position(|c| c.ends_with(".rotation_rad"));
            let angle = self
                .angle_column
                .map(|k| columns[k].replace("_rad", "_deg"));
            samples.set_signals(names, angle);
        }
        self.signals.clear();
        self.signals
            .extend(self.signal_columns.iter().map(|&k| values[k]));
        self.poses.clear();
        for c in hidden.chunks_exact(7).take(self.bodies.len()) {
            let rot_wb = UnitQuaternion::from_quaternion(Quaternion::new(c[3], c[4], c[5], c[6]));
            self.poses.push(Pose {
                position_w: Vec3::new(c[0], c[1], c[2]),
                rot_wb,
            });
        }
        let forces = &hidden[(7 * self.bodies.len()).min(hidden.len())..];
        self.arrows.clear();
        for c in forces.chunks_exact(6).take(self.forces.len()) {
            self.arrows
                .push((Vec3::new(c[3], c[4], c[5]), Vec3::new(c[0], c[1], c[2])));
        }
        samples.push(&Row {
            time_s: values.first().copied().unwrap_or(f64::NAN),
            poses: &self.poses,
            arrows: &self.arrows,
            signals: &self.signals,
            angle: self.angle_column.map(|k| values[k].to_degrees()),
        });
    }

    /// The rows recorded.
    pub fn rows(&self) -> usize {
        self.samples.as_ref().map_or(0, Samples::rows)
    }

    /// Writes `animation.glb` and `animation.html` into `set`, from the
    /// samples' store (neither file held whole).
    pub fn write_files(&mut self, set: &mut outputs::files::OutputSet) -> Result<()> {
        let fail = |e: animation::AnimationError| crate::error::MbsError::Output {
            what: GLB_FILE.into(),
            message: e.to_string(),
        };
        let samples = self.samples.as_mut().ok_or_else(|| {
            fail(animation::AnimationError::Scene(
                "no samples to animate".into(),
            ))
        })?;
        let mut f = set.file(GLB_FILE)?;
        animation::glb::write_glb(samples, &mut f).map_err(fail)?;
        set.close(GLB_FILE, f)?;
        let mut f = set.file(HTML_FILE)?;
        animation::page::write_page(samples, &mut f).map_err(fail)?;
        set.close(HTML_FILE, f)?;
        Ok(())
    }

    /// The files in memory: `animation.glb` and `animation.html`.
    pub fn files(&mut self) -> Result<Vec<(&'static str, Vec<u8>)>> {
        let fail = |e: animation::AnimationError| crate::error::MbsError::Output {
            what: GLB_FILE.into(),
            message: e.to_string(),
        };
        let samples = self.samples.as_mut().ok_or_else(|| {
            fail(animation::AnimationError::Scene(
                "no samples to animate".into(),
            ))
        })?;
        let mut glb = Vec::new();
        animation::glb::write_glb(samples, &mut glb).map_err(fail)?;
        let mut html = Vec::new();
        animation::page::write_page(samples, &mut html).map_err(fail)?;
        Ok(vec![(GLB_FILE, glb), (HTML_FILE, html)])
    }
}

/// Up, against `gravity` (the world's z without gravity).
fn up(gravity: [f64; 3]) -> [f64; 3] {
    let g = Vec3::new(gravity[0], gravity[1], gravity[2]);
    if g.norm() > 0.0 && g.iter().all(|x| x.is_finite()) {
        let u = -g.normalize();
        [u.x, u.y, u.z]
    } else {
        [0.0, 0.0, 1.0]
    }
}

/// The diagonal of the box around `points` (1 m for none or one point).
fn extent(points: &[Vec3]) -> f64 {
    let mut lo = Vec3::repeat(f64::INFINITY);
    let mut hi = Vec3::repeat(f64::NEG_INFINITY);
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let d = (hi - lo).norm();
    if d.is_finite() && d > 0.0 {
        d
    } else {
        1.0
    }
}
