//! The expander as a 3-D animation (`--animate`): its shapes made from its
//! own geometry parameters (the shaft, the wobble plate's disk, the rods,
//! the pistons in transparent cylinders, the gear pair), so that a change
//! of `geometry.*` or `steam.bore_m` changes the picture; its bodies'
//! poses at every step of a revolution (which loops) and the reactions of
//! chosen joints as arrows (the bearings by default).

use crate::error::ExpanderError;
use crate::geometry::ExpanderGeometry;
use crate::params::ExpanderParams;
use crate::revolution::StepRecord;
use animation::{Arrow, Body, Pose, Row, Samples, Scene, Shape, Signal, Store, Visual};
use multibody::{BodyId, JointId, MarkerId, Model, State, Vec3};
use std::f64::consts::TAU;

/// The joints whose reactions are drawn without `--animate-forces`.
pub const DEFAULT_FORCES: [&str; 2] = ["shaft_bearing", "plate_bearing"];

/// Which joints' reactions are drawn.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ForceArrows {
    /// The bearings ([`DEFAULT_FORCES`]).
    Bearings,
    /// Every joint between two markers.
    All,
    /// These joints.
    Joints(Vec<String>),
}

const STEEL: [f64; 4] = [0.62, 0.66, 0.72, 1.0];
const PLATE: [f64; 4] = [0.30, 0.45, 0.70, 1.0];
const BRONZE: [f64; 4] = [0.80, 0.55, 0.25, 0.75];
const ROD: [f64; 4] = [0.55, 0.58, 0.62, 1.0];
const PISTON: [f64; 4] = [0.85, 0.85, 0.80, 1.0];
const BALL: [f64; 4] = [0.95, 0.55, 0.10, 1.0];
/// Piston 1's ball: the tracked marker, lit by itself.
const TRACKED: [f64; 4] = [1.0, 0.0, 1.0, 1.0];
const GLASS: [f64; 4] = [0.70, 0.80, 0.95, 0.22];

/// A shape placed in the world at the start (phi = 0): its centre and its
/// axis (z of the shape).
struct Placed {
    shape: Shape,
    centre_w: Vec3,
    axis_w: Vec3,
    colour: [f64; 4],
    glow: f64,
}

fn placed(shape: Shape, centre_w: Vec3, axis_w: Vec3, colour: [f64; 4]) -> Placed {
    Placed {
        shape,
        centre_w,
        axis_w,
        colour,
        glow: 0.0,
    }
}

/// The shapes of every body at phi = 0 (world), by body name ("ground"
/// for those that do not move).
fn shapes(params: &ExpanderParams) -> Vec<(String, Placed)> {
    let g = ExpanderGeometry::from_params(params);
    let r = g.plate_radius_m;
    let bore = params.steam.bore_m;
    let z = Vec3::z();
    let mut out = Vec::new();
    let mut add = |body: &str, p: Placed| out.push((body.to_string(), p));
    // The shaft below the plate, out to the brake.
    add(
        "shaft",
        placed(
            Shape::Cylinder {
                radius: 0.16 * r,
                length: 1.4 * r,
            },
            Vec3::new(0.0, 0.0, -0.7 * r),
            z,
            STEEL,
        ),
    );
    // The wobble plate's disk about O, on its normal.
    let n = g.plate_normal(0.0);
    add(
        "plate",
        placed(
            Shape::Cylinder {
                radius: 1.12 * r,
                length: 0.22 * r,
            },
            Vec3::zeros(),
            n,
            PLATE,
        ),
    );
    // The gear pair, touching at the pitch point C: the plate's gear a
    // disk about its normal through C, the crank case's about z.
    let c = g.pitch_point(0.0);
    let on_n = n * c.dot(&n);
    let thickness = 0.06 * r;
    add(
        "plate",
        placed(
            Shape::Cylinder {
                radius: (c - on_n).norm().max(1e-6 * r),
                length: thickness,
            },
            on_n + n * (0.5 * thickness),
            n,
            BRONZE,
        ),
    );
    add(
        "ground",
        placed(
            Shape::Cylinder {
                radius: Vec3::new(c.x, c.y, 0.0).norm().max(1e-6 * r),
                length: thickness,
            },
            Vec3::new(0.0, 0.0, c.z - 0.5 * thickness),
            z,
            BRONZE,
        ),
    );
    let stroke: Vec<f64> = (0..72)
        .map(|k| g.piston_z(TAU * k as f64 / 72.0, 0))
        .collect();
    let (lo, hi) = stroke
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let piston_length = 0.8 * bore;
    let skirt = 0.6 * bore;
    for i in 0..g.piston_count {
        let k = i + 1;
        let plate_ball = g.plate_ball(0.0, i);
        let piston_ball = g.piston_ball(0.0, i);
        let axis = piston_ball - plate_ball;
        // The rod stops at the piston's ball, which stays in sight whole.
        let ball_radius = 0.22 * bore;
        let rod_end = piston_ball - axis.normalize() * ball_radius;
        add(
            &format!("rod{k}"),
            placed(
                Shape::Cylinder {
                    radius: 0.06 * r,
                    length: (rod_end - plate_ball).norm(),
                },
                (plate_ball + rod_end) / 2.0,
                axis,
                ROD,
            ),
        );
        add(
            &format!("rod{k}"),
            placed(Shape::Sphere { radius: 0.11 * r }, plate_ball, z, BALL),
        );
        add(
            &format!("piston{k}"),
            placed(
                Shape::Cylinder {
                    radius: 0.5 * bore,
                    length: piston_length,
                },
                piston_ball + z * (skirt + 0.5 * piston_length),
                z,
                PISTON,
            ),
        );
        let mut ball = placed(
            Shape::Sphere {
                radius: ball_radius,
            },
            piston_ball,
            z,
            if i == 0 { TRACKED } else { BALL },
        );
        if i == 0 {
            ball.glow = 1.0;
        }
        add(&format!("piston{k}"), ball);
        let foot = g.cylinder_axis_point(i);
        let (bottom, top) = (lo + skirt, hi + skirt + piston_length + 0.3 * bore);
        add(
            "ground",
            placed(
                Shape::Cylinder {
                    radius: 0.56 * bore,
                    length: top - bottom,
                },
                Vec3::new(foot.x, foot.y, (bottom + top) / 2.0),
                z,
                GLASS,
            ),
        );
    }
    out
}

/// An animation being recorded from a revolution's or a free run's steps,
/// its samples in a store (a scratch file of the run's output set).
#[derive(Debug)]
pub struct Recording {
    bodies: Vec<BodyId>,
    /// The shaft, whose speed is the first signal of a free run's page.
    speed_of: Option<BodyId>,
    forces: Vec<(JointId, MarkerId)>,
    joint_index: Vec<usize>,
    samples: Samples,
    // One row's values, kept between rows.
    poses: Vec<Pose>,
    arrows: Vec<(Vec3, Vec3)>,
    signals: Vec<f64>,
}

fn animation_error(e: animation::AnimationError) -> ExpanderError {
    ExpanderError::Animation(e.to_string())
}

impl Recording {
    /// The recording of `model` (the expander built for `params`), with the
    /// arrows of `forces`, its samples into `store`: an error names a joint
    /// the model does not have.
    pub fn new(
        params: &ExpanderParams,
        model: &Model,
        forces: &ForceArrows,
        clip: &str,
        store: Box<dyn Store>,
    ) -> Result<Recording, ExpanderError> {
        let mut scene_bodies = vec![Body {
            name: "ground".into(),
            visuals: Vec::new(),
            poses: Vec::new(),
            rest: Pose::identity(),
        }];
        let mut bodies = Vec::new();
        for (id, b) in model.body_ids().zip(model.bodies()) {
            bodies.push(id);
            scene_bodies.push(Body {
                name: b.name.clone(),
                visuals: Vec::new(),
                poses: Vec::new(),
                rest: Pose {
                    position_w: b.position_w,
                    rot_wb: b.rot_wb,
                },
            });
        }
        for (name, p) in shapes(params) {
            let Some(body) = scene_bodies.iter_mut().find(|b| b.name == name) else {
                continue;
            };
            let (o, rot_wb) = (body.rest.position_w, body.rest.rot_wb);
            let rot_ws = animation::shape::rotation_from_z(p.axis_w);
            body.visuals.push(Visual {
                shape: p.shape,
                position_b: rot_wb.inverse() * (p.centre_w - o),
                rot_bs: rot_wb.inverse() * rot_ws,
                colour: p.colour,
                glow: p.glow,
            });
        }
        let joints = model.joints();
        let names: Vec<String> = match forces {
            ForceArrows::Bearings => DEFAULT_FORCES.iter().map(|s| s.to_string()).collect(),
            ForceArrows::All => joints
                .iter()
                .filter(|j| j.markers().len() == 2)
                .map(|j| j.name.clone())
                .collect(),
            ForceArrows::Joints(n) => n.clone(),
        };
        let ids: Vec<JointId> = model.joint_ids().collect();
        let mut arrows = Vec::new();
        let mut force_ids = Vec::new();
        let mut joint_index = Vec::new();
        for name in names {
            let Some(k) = joints.iter().position(|j| j.name == name) else {
                return Err(ExpanderError::Animation(format!(
                    "--animate-forces: the expander has no joint \"{name}\"; its joints are: {}",
                    joints
                        .iter()
                        .map(|j| j.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            };
            let markers = joints[k].markers();
            if markers.len() != 2 {
                return Err(ExpanderError::Animation(format!(
                    "--animate-forces: joint \"{name}\" does not join two markers: it has no point to draw its force at"
                )));
            }
            force_ids.push((ids[k], markers[0]));
            joint_index.push(k);
            arrows.push(Arrow {
                name,
                points_w: Vec::new(),
                forces_w: Vec::new(),
            });
        }
        let moving = (1..=bodies.len()).collect();
        let scene = Scene {
            name: "Ranotor expander".into(),
            clip: clip.into(),
            times: Vec::new(),
            period: None,
            bodies: scene_bodies,
            arrows,
            signals: [
                "piston1.lateral_force_cylinder_radial_n",
                "piston1.lateral_force_cylinder_tangential_n",
                "piston1.pressure_pa",
                "brake_torque_nm",
                "gear.tooth_force_n",
                "shaft_bearing.force_magnitude_n",
                "plate_bearing.force_magnitude_n",
            ]
            .iter()
            .map(|n| Signal {
                name: n.to_string(),
                values: Vec::new(),
            })
            .collect(),
            angle: Some(Signal {
                name: "phi_deg".into(),
                values: Vec::new(),
            }),
            // The shaft's axis is up on screen, whichever way gravity points.
            up: [0.0, 0.0, 1.0],
        };
        Ok(Recording {
            poses: Vec::with_capacity(bodies.len()),
            arrows: Vec::with_capacity(force_ids.len()),
            signals: Vec::with_capacity(scene.signals.len() + 1),
            bodies,
            speed_of: None,
            forces: force_ids,
            joint_index,
            samples: Samples::new(scene, moving, store),
        })
    }

    /// The recording of a free run of `model` (the free-running expander):
    /// as [`Recording::new`], with the speed of its body `shaft`
    /// (`speed_rpm`) as the first signal of the page. A free run does not
    /// loop.
    pub fn free_run(
        params: &ExpanderParams,
        model: &Model,
        forces: &ForceArrows,
        clip: &str,
        store: Box<dyn Store>,
    ) -> Result<Recording, ExpanderError> {
        let shaft = model
            .body_ids()
            .zip(model.bodies())
            .find_map(|(id, b)| (b.name == "shaft").then_some(id))
            .ok_or_else(|| ExpanderError::Animation("the model has no body \"shaft\"".into()))?;
        let mut r = Recording::new(params, model, forces, clip, store)?;
        r.speed_of = Some(shaft);
        let scene = r.samples.scene();
        let mut names = vec!["speed_rpm".to_string()];
        names.extend(scene.signals.iter().map(|s| s.name.clone()));
        let angle = scene.angle.as_ref().map(|a| a.name.clone());
        r.samples.set_signals(names, angle);
        Ok(r)
    }

    /// Adds one step: the bodies' poses at `state`, the arrows' forces from
    /// `rec` and their points at `state`; `time_s` the animation's time.
    pub fn add(
        &mut self,
        model: &Model,
        state: &State,
        rec: &StepRecord,
        time_s: f64,
    ) -> Result<(), ExpanderError> {
        self.poses.clear();
        for &b in &self.bodies {
            self.poses.push(Pose {
                position_w: state.position_w(b)?,
                rot_wb: state.rot_wb(b)?,
            });
        }
        self.arrows.clear();
        for (&(_, marker), &k) in self.forces.iter().zip(&self.joint_index) {
            self.arrows.push((
                state.marker_point_w(model, marker)?,
                rec.joints[k].force_on_i_w_n,
            ));
        }
        self.signals.clear();
        if let Some(shaft) = self.speed_of {
            self.signals
                .push(state.angular_velocity_w(shaft)?.z * 60.0 / TAU);
        }
        self.signals.extend([
            rec.lateral_radial_n[0],
            rec.lateral_tangential_n[0],
            rec.pressure_pa[0],
            rec.brake_torque_nm,
            rec.gear_tooth_force_n,
            rec.shaft_bearing().force_on_i_w_n.norm(),
            rec.plate_bearing().force_on_i_w_n.norm(),
        ]);
        self.samples.push(&Row {
            time_s,
            poses: &self.poses,
            arrows: &self.arrows,
            signals: &self.signals,
            angle: Some(rec.phi_rad.to_degrees().rem_euclid(360.0)),
        });
        Ok(())
    }

    /// Closes the loop: the motion repeats after `period` (the revolution's
    /// time).
    pub fn set_period(&mut self, period: f64) {
        self.samples.set_period(period);
    }

    /// Writes the `.glb` into `out`.
    pub fn write_glb(&mut self, out: &mut dyn std::io::Write) -> Result<(), ExpanderError> {
        animation::glb::write_glb(&mut self.samples, out).map_err(animation_error)
    }

    /// Writes the page (the `.glb` inlined) into `out`.
    pub fn write_page(&mut self, out: &mut dyn std::io::Write) -> Result<(), ExpanderError> {
        animation::page::write_page(&mut self.samples, out).map_err(animation_error)
    }

    /// The `.glb` and the page's text, in memory.
    pub fn files(&mut self) -> Result<(Vec<u8>, String), ExpanderError> {
        let mut glb = Vec::new();
        self.write_glb(&mut glb)?;
        let mut page = Vec::new();
        self.write_page(&mut page)?;
        let page = String::from_utf8(page)
            .map_err(|e| ExpanderError::Animation(format!("the page: {e}")))?;
        Ok((glb, page))
    }

    /// Writes `STEM.glb` and `STEM.html` into `set`.
    pub fn write_files(
        &mut self,
        set: &mut outputs::files::OutputSet,
        stem: &str,
    ) -> Result<(), ExpanderError> {
        for (name, glb) in [
            (format!("{stem}.glb"), true),
            (format!("{stem}.html"), false),
        ] {
            let mut f = set.file(&name)?;
            if glb {
                self.write_glb(&mut f)?;
            } else {
                self.write_page(&mut f)?;
            }
            set.close(&name, f)?;
        }
        Ok(())
    }

    /// The scene's fixed parts (bodies with their shapes, arrows, signals'
    /// names).
    pub fn scene(&self) -> &Scene {
        self.samples.scene()
    }

    /// The mechanism's size over the rows so far [m].
    pub fn size(&self) -> f64 {
        self.samples.size()
    }
}
