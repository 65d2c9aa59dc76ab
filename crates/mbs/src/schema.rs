//! The model file: one serde schema read from TOML or JSON (and exported as
//! JSON Schema by `mbs schema`). Field names are those of the file; every
//! struct rejects unknown keys. SI units throughout: metres, kilograms,
//! seconds, radians, newtons.
//!
//! Conventions: a body's frame has its origin at its centre of mass;
//! `position` of a body is that centre in world coordinates. A marker's
//! `position` is measured from its body's centre of mass in the body frame
//! (on the ground: the world position). Orientations map the frame's
//! components to its parent's (a body's to the world, a marker's to its
//! body). A joint's reaction is the action ON the body of marker_i BY the
//! body of marker_j.

use multibody::{FrictionContact, JointKind};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `name()` of an enum whose every variant (those listed) has a `name` field.
macro_rules! named_variants {
    ($(#[$doc:meta])* $spec:ident: $($variant:ident),+) => {
        impl $spec {
            $(#[$doc])*
            pub fn name(&self) -> &str {
                match self {
                    $($spec::$variant { name, .. })|+ => name,
                }
            }
        }
    };
}

fn is_false(b: &bool) -> bool {
    !*b
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

fn is_zero3(v: &[f64; 3]) -> bool {
    *v == [0.0; 3]
}

/// A mechanism, its analyses and the outputs to write.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    /// The model's name (in messages and the summary).
    pub name: String,
    /// The unit system: only "SI" (m, kg, s, rad, N).
    #[serde(default)]
    pub units: Units,
    /// Gravity acceleration in world components [m/s^2].
    #[serde(default, skip_serializing_if = "is_zero3")]
    pub gravity: [f64; 3],
    /// The moving bodies (the ground is the body named "ground").
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub bodies: Vec<BodySpec>,
    /// Frames fixed on bodies, where joints and forces attach.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub markers: Vec<MarkerSpec>,
    /// Joints, gears and couplers.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub joints: Vec<JointSpec>,
    /// Prescribed motions of joint coordinates.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub drivers: Vec<DriverSpec>,
    /// Applied forces (gravity is set by `gravity`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub forces: Vec<ForceSpec>,
    /// The analyses to run, in order; each starts from the initial state.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub analyses: Vec<AnalysisSpec>,
    /// What each analysis writes in its table.
    #[serde(default, skip_serializing_if = "Outputs::is_empty")]
    pub outputs: Outputs,
    /// SVG plots of table columns.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub plots: Vec<PlotSpec>,
    /// Initial joint rates and marker velocities, which the initial
    /// velocities are made to meet.
    #[serde(default, skip_serializing_if = "InitialConditions::is_empty")]
    pub initial_conditions: InitialConditions,
    /// The file as a co-simulation unit (`mbs fmu`): which forward
    /// dynamics it integrates, its inputs and its outputs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fmu: Option<FmuSpec>,
}

/// The file as an FMI co-simulation unit: the forward dynamics of one
/// analysis (its integrator, options, start time and initial state), with
/// inputs held constant between communication points and outputs read
/// from the analysis's table.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FmuSpec {
    /// The forward_dynamics analysis (optional when the file has one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub analysis: Option<String>,
    /// Values the importer sets.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub inputs: Vec<FmuInputSpec>,
    /// Columns of the analysis's table (`outputs` decides which exist),
    /// by name: `crank.rotation_rad`, `slide.force_world_y_n`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub outputs: Vec<String>,
}

/// An input of the unit: one component of a constant force's load, its
/// start value the file's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FmuInputSpec {
    /// The variable's name (unique among the unit's variables).
    pub name: String,
    /// A force of type `constant`.
    pub force: String,
    /// The component the input sets, in the force's frame.
    pub component: LoadComponent,
}

/// A component of a load vector: force [N] or torque [N m] along x, y, z.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum LoadComponent {
    /// Force along x [N].
    ForceX,
    /// Force along y [N].
    ForceY,
    /// Force along z [N].
    ForceZ,
    /// Torque about x [N m].
    TorqueX,
    /// Torque about y [N m].
    TorqueY,
    /// Torque about z [N m].
    TorqueZ,
}

impl LoadComponent {
    /// Torque (true) or force, and the axis index.
    pub fn split(self) -> (bool, usize) {
        match self {
            LoadComponent::ForceX => (false, 0),
            LoadComponent::ForceY => (false, 1),
            LoadComponent::ForceZ => (false, 2),
            LoadComponent::TorqueX => (true, 0),
            LoadComponent::TorqueY => (true, 1),
            LoadComponent::TorqueZ => (true, 2),
        }
    }
}

/// Conditions on the initial velocities beside the bodies' own: the
/// consistent velocities closest to the bodies' (kinetic-energy norm) that
/// meet them exactly.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InitialConditions {
    /// Rates of joint coordinates.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rates: Vec<InitialRateSpec>,
    /// Velocities of marker origins (world).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub marker_velocities: Vec<InitialMarkerVelocitySpec>,
}

impl InitialConditions {
    /// None given.
    pub fn is_empty(&self) -> bool {
        self.rates.is_empty() && self.marker_velocities.is_empty()
    }
}

/// The initial rate of one joint coordinate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InitialRateSpec {
    /// The joint.
    pub joint: String,
    /// Its coordinate (the only one if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coordinate: Option<String>,
    /// The rate [rad/s or m/s].
    pub rate: f64,
}

/// The initial velocity of a marker's origin.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InitialMarkerVelocitySpec {
    /// The marker (on a moving body).
    pub marker: String,
    /// Its origin's velocity, world components [m/s].
    pub velocity: [f64; 3],
}

/// The unit system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
pub enum Units {
    /// Metres, kilograms, seconds, radians, newtons.
    #[default]
    #[serde(rename = "SI")]
    Si,
}

/// An orientation: a rotation from a frame's components to its parent's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Orientation {
    /// A unit quaternion [w, x, y, z] (normalised when read).
    Quaternion([f64; 4]),
    /// A rotation by `angle` [rad] about `axis` (normalised when read).
    AxisAngle {
        /// The axis, parent components.
        axis: [f64; 3],
        /// The angle [rad], right-handed about the axis.
        angle: f64,
    },
    /// The frame's z axis in parent components; x is chosen orthogonal to it.
    ZAxis([f64; 3]),
    /// The frame's z axis and a direction in its xz plane toward +x (made
    /// orthogonal to z), parent components.
    Axes {
        /// The z axis.
        z: [f64; 3],
        /// A direction toward +x, not parallel to z.
        x: [f64; 3],
    },
}

/// A rigid body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Unique name ("ground" is taken).
    pub name: String,
    /// Mass [kg], positive.
    pub mass: f64,
    /// Principal moments of inertia about the centre of mass [kg m^2],
    /// about the axes `inertia_axes` (the body axes if absent). Give this or
    /// `inertia_tensor`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<[f64; 3]>,
    /// The principal axes of `inertia` in the body frame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_axes: Option<Orientation>,
    /// The full inertia tensor about the centre of mass, body frame, rows
    /// [kg m^2]: symmetric positive definite.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_tensor: Option<[[f64; 3]; 3]>,
    /// Initial (or guessed: the analyses assemble it) centre of mass, world [m].
    #[serde(default)]
    pub position: [f64; 3],
    /// Initial orientation, body to world (identity if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<Orientation>,
    /// Initial centre-of-mass velocity, world [m/s].
    #[serde(default, skip_serializing_if = "is_zero3")]
    pub velocity: [f64; 3],
    /// Initial angular velocity, body frame [rad/s].
    #[serde(default, skip_serializing_if = "is_zero3")]
    pub angular_velocity: [f64; 3],
    /// Shapes the body is drawn with in an animation (`mbs run
    /// --animate`); without them, a box of the body's inertia.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub visual: Vec<VisualSpec>,
}

/// The kind of a body's shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ShapeKind {
    /// A box: `size`.
    Box,
    /// A cylinder along the shape's z axis: `radius`, `length`.
    Cylinder,
    /// A sphere: `radius`.
    Sphere,
    /// A cylinder with hemispherical ends along z: `radius`, `length`
    /// between the ends' centres.
    Capsule,
    /// Triangles from a Wavefront OBJ file: `file`, `scale`.
    Mesh,
}

/// One shape a body is drawn with, placed in the body frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VisualSpec {
    /// The kind of shape.
    pub shape: ShapeKind,
    /// A box's edge lengths along the shape's x, y, z [m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size: Option<[f64; 3]>,
    /// A cylinder's, sphere's or capsule's radius [m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// A cylinder's length, or a capsule's between its ends' centres [m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
    /// A mesh's OBJ file, relative to the model file's folder.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// Metres per unit of the mesh file's coordinates (1 if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<f64>,
    /// The shape's origin from the body's centre of mass, body frame [m].
    #[serde(default, skip_serializing_if = "is_zero3")]
    pub position: [f64; 3],
    /// The shape's orientation, shape to body (identity if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<Orientation>,
    /// Red, green, blue and optionally opacity, each from 0 to 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colour: Option<Vec<f64>>,
}

/// A frame fixed on a body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MarkerSpec {
    /// Unique name.
    pub name: String,
    /// The body it is fixed on, or "ground".
    pub body: String,
    /// Origin from the body's centre of mass, body frame [m] (world on the ground).
    #[serde(default)]
    pub position: [f64; 3],
    /// Orientation, marker to body (identity if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<Orientation>,
}

/// A joint between two markers: marker_i on body i, marker_j on body j.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PairJoint {
    /// Unique name among joints.
    pub name: String,
    /// Marker on body i (the reaction is ON body i BY body j).
    pub marker_i: String,
    /// Marker on body j (the reference).
    pub marker_j: String,
    /// Coulomb friction driven by the joint's reaction (revolute,
    /// cylindrical, ball and prismatic joints only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction: Option<FrictionSpec>,
}

/// Coulomb friction in a joint: the joint's reaction, through the contact
/// geometry, is the normal load N; the friction opposes the sliding at the
/// contact surface with magnitude `mu(s) N s / sqrt(s^2 + v_t^2)`, where
/// `mu(s) = mu_dynamic + (mu_static - mu_dynamic) exp(-(s / v_t)^2)`, s the
/// sliding speed and v_t `transition_speed_mps`. The contact is `contact`,
/// or the joint kind's own: a pin (`radius_m`, `length_m`) for revolute
/// and cylindrical joints, a ball (`radius_m`) for ball joints, a slider
/// (`contact_length_m`) for prismatic joints, a mesh (`sliding_arm_m`) for
/// gears.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrictionSpec {
    /// The contact; the joint kind's own if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact: Option<ContactSpec>,
    /// Static coefficient (at rest), non-negative.
    pub mu_static: f64,
    /// Dynamic coefficient (sliding), non-negative; `mu_static` if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu_dynamic: Option<f64>,
    /// Sliding speed below which friction is regularised, and the
    /// Stribeck speed [m/s], positive.
    pub transition_speed_mps: f64,
    /// A normal load present without any reaction [N], non-negative.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub preload_n: f64,
    /// Radius of a pin, a sleeve or a ball [m], positive.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// Length of a pin (a moment across it adds `2 |M| / length` to the
    /// normal load) or of a sleeve (the distance between its two end
    /// contacts) [m], positive.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// Length over which a slider is guided [m], positive: a moment on the
    /// slider adds `2 |M| / contact_length` to the normal load.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_length_m: Option<f64>,
    /// A mesh's mean distance of the contact from the pitch point along
    /// the path of contact [m], positive: the flanks slide at the relative
    /// rotation times it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sliding_arm_m: Option<f64>,
}

/// The contact of a friction table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ContactSpec {
    /// A pin (`radius_m`, `length_m`): revolute and cylindrical joints.
    Pin,
    /// A sleeve carrying the joint at its two ends, `length_m` apart
    /// (`radius_m`, `length_m`): journal bearings, a piston in its bore;
    /// revolute, cylindrical and prismatic joints.
    Sleeve,
    /// A ball (`radius_m`) sliding at `r |w|`: ball joints.
    Ball,
    /// A ball (`radius_m`) pressed into its socket by the reaction, sliding
    /// at `r |w x n|` (n along the reaction): ball joints.
    LoadedBall,
    /// A slider (`contact_length_m`): prismatic joints.
    Slider,
    /// A gear mesh (`sliding_arm_m`): gears.
    Mesh,
}

impl From<FrictionContact> for ContactSpec {
    fn from(c: FrictionContact) -> Self {
        match c {
            FrictionContact::Pin => ContactSpec::Pin,
            FrictionContact::Sleeve => ContactSpec::Sleeve,
            FrictionContact::Ball => ContactSpec::Ball,
            FrictionContact::LoadedBall => ContactSpec::LoadedBall,
            FrictionContact::Slider => ContactSpec::Slider,
            FrictionContact::Mesh => ContactSpec::Mesh,
        }
    }
}

/// A gear pair on a carrier.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GearJoint {
    /// Unique name among joints.
    pub name: String,
    /// A marker on the carrier whose z axis is gear 1's axis.
    pub carrier_axis_1: String,
    /// A marker on gear 1 (body i of the joint).
    pub gear_1: String,
    /// A marker on the carrier whose z axis is gear 2's axis.
    pub carrier_axis_2: String,
    /// A marker on gear 2.
    pub gear_2: String,
    /// The pitch point in the carrier's frame, from its centre of mass [m]
    /// (world on the ground). Its distances from the two axes are the pitch
    /// radii; on the same side of both axes for an internal gear.
    pub pitch_point: [f64; 3],
    /// Coulomb friction of the mesh, loaded by the tooth force.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction: Option<FrictionSpec>,
}

/// One joint coordinate in a coupler.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CouplerTermSpec {
    /// The joint.
    pub joint: String,
    /// Its coordinate ("rotation", "translation", ...; the only one if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coordinate: Option<String>,
    /// The coefficient [1, m/rad or rad/m], non-zero.
    pub coefficient: f64,
}

/// A linear relation of two or three joint coordinates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CouplerJoint {
    /// Unique name among joints.
    pub name: String,
    /// `sum coefficient q = offset`.
    pub terms: Vec<CouplerTermSpec>,
    /// The right-hand side [m or rad].
    #[serde(default)]
    pub offset: f64,
}

/// A rack (prismatic) driven by a pinion (revolute): x = r theta.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RackAndPinionJoint {
    /// Unique name among joints.
    pub name: String,
    /// The rack's joint (its "translation").
    pub rack: String,
    /// The pinion's joint (its "rotation").
    pub pinion: String,
    /// Pitch radius [m].
    pub pitch_radius: f64,
}

/// A screw on a cylindrical joint: x = lead theta / (2 pi).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ScrewJoint {
    /// Unique name among joints.
    pub name: String,
    /// The cylindrical joint.
    pub joint: String,
    /// Advance per turn [m].
    pub lead: f64,
}

/// A differential: theta_a + theta_b = 2 theta_carrier.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DifferentialJoint {
    /// Unique name among joints.
    pub name: String,
    /// First output's joint.
    pub output_a: String,
    /// Second output's joint.
    pub output_b: String,
    /// The carrier's joint.
    pub carrier: String,
}

/// [`JointSpec`], with one variant per built-in two-marker kind of
/// [`multibody::builtin_joint_kinds!`] (its `type` the kind's
/// [`JointKind::type_name`]), and what lists those variants.
macro_rules! joint_spec {
    ($($variant:ident $module:ident $doc:literal),+) => {
        /// A joint of any built-in kind, tagged by `type`.
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
        #[serde(tag = "type", rename_all = "snake_case")]
        pub enum JointSpec {
            $(
                #[doc = $doc]
                $variant(PairJoint),
            )+
            /// A gear pair on a carrier (1).
            Gear(GearJoint),
            /// A linear relation of joint coordinates (1).
            Coupler(CouplerJoint),
            /// Rack and pinion (1).
            RackAndPinion(RackAndPinionJoint),
            /// Screw (1).
            Screw(ScrewJoint),
            /// Differential (1).
            Differential(DifferentialJoint),
        }

        impl JointSpec {
            /// A two-marker joint of `kind` with the fields `p`.
            pub fn two_marker(kind: JointKind, p: PairJoint) -> JointSpec {
                match kind {
                    $(JointKind::$variant => JointSpec::$variant(p),)+
                }
            }

            /// The built-in kind and fields of a two-marker joint (`None`
            /// for gears and couplings).
            pub fn pair_kind(&self) -> Option<(JointKind, &PairJoint)> {
                match self {
                    $(JointSpec::$variant(p) => Some((JointKind::$variant, p)),)+
                    _ => None,
                }
            }

            /// [`JointSpec::pair`], to change.
            pub fn pair_mut(&mut self) -> Option<&mut PairJoint> {
                match self {
                    $(JointSpec::$variant(p) => Some(p),)+
                    _ => None,
                }
            }
        }
    };
}
multibody::builtin_joint_kinds!(joint_spec);

impl JointSpec {
    /// The kind's name, as `type` in the file.
    pub fn kind_name(&self) -> &'static str {
        match self {
            JointSpec::Gear(_) => "gear",
            JointSpec::Coupler(_) => "coupler",
            JointSpec::RackAndPinion(_) => "rack_and_pinion",
            JointSpec::Screw(_) => "screw",
            JointSpec::Differential(_) => "differential",
            _ => self.pair_kind().map_or("", |(k, _)| k.type_name()),
        }
    }

    /// The joint's friction table, if it has one (two-marker joints and gears).
    pub fn friction(&self) -> Option<&FrictionSpec> {
        match self {
            JointSpec::Gear(g) => g.friction.as_ref(),
            _ => self.pair().and_then(|p| p.friction.as_ref()),
        }
    }

    /// The joint's friction table to set, if it can have one (two-marker
    /// joints and gears).
    pub fn friction_mut(&mut self) -> Option<&mut Option<FrictionSpec>> {
        match self {
            JointSpec::Gear(g) => Some(&mut g.friction),
            _ => self.pair_mut().map(|p| &mut p.friction),
        }
    }

    /// The two-marker joint's fields (`None` for gears and couplings).
    pub fn pair(&self) -> Option<&PairJoint> {
        self.pair_kind().map(|(_, p)| p)
    }

    /// The joint's name.
    pub fn name(&self) -> &str {
        match self {
            JointSpec::Gear(g) => &g.name,
            JointSpec::Coupler(c) => &c.name,
            JointSpec::RackAndPinion(r) => &r.name,
            JointSpec::Screw(s) => &s.name,
            JointSpec::Differential(d) => &d.name,
            _ => self.pair().map_or("", |p| &p.name),
        }
    }
}

/// A prescribed motion of one joint coordinate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DriverSpec {
    /// Unique name among drivers.
    pub name: String,
    /// The driven joint.
    pub joint: String,
    /// Its coordinate ("rotation", "translation", "x", ...; the only one if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coordinate: Option<String>,
    /// The motion q(t) [rad or m].
    pub motion: MotionSpec,
}

/// A motion q(t), tagged by `type`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum MotionSpec {
    /// q = initial + rate t.
    ConstantSpeed {
        /// q at t = 0 [rad or m].
        #[serde(default)]
        initial: f64,
        /// [rad/s or m/s].
        rate: f64,
    },
    /// q = sum coefficients[k] t^k (at most 10 coefficients).
    Polynomial {
        /// From the constant term up.
        coefficients: Vec<f64>,
    },
    /// q = mean + amplitude sin(omega t + phase).
    Harmonic {
        /// [rad or m].
        #[serde(default)]
        mean: f64,
        /// [rad or m].
        amplitude: f64,
        /// [rad/s].
        omega: f64,
        /// [rad].
        #[serde(default)]
        phase: f64,
    },
    /// A natural cubic spline through (time, value) points; beyond the ends
    /// it continues along its end tangent.
    Table {
        /// Times [s], strictly increasing.
        time: Vec<f64>,
        /// Values [rad or m].
        value: Vec<f64>,
    },
}

/// The frame of a load's vectors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum LoadFrameSpec {
    /// World components.
    #[default]
    World,
    /// Components in the marker's frame (the load turns with its body).
    Marker,
}

/// How a table interpolates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum InterpolationSpec {
    /// Natural cubic spline.
    #[default]
    CubicSpline,
    /// Straight lines between points.
    Linear,
}

/// A tabulated function y(x).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TableSpec {
    /// Abscissae, strictly increasing: time [s] or a coordinate [rad or m].
    pub x: Vec<f64>,
    /// Values (dimensionless factors of the load's vectors).
    pub y: Vec<f64>,
    /// Interpolation between the points.
    #[serde(default)]
    pub interpolation: InterpolationSpec,
    /// The table repeats with period x[last] - x[0] (then y[last] = y[0]).
    #[serde(default, skip_serializing_if = "is_false")]
    pub periodic: bool,
}

/// An applied force, tagged by `type`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ForceSpec {
    /// Tension k (L - L0) + c dL/dt between two marker origins.
    SpringDamper {
        /// Unique name among forces.
        name: String,
        /// First end.
        marker_i: String,
        /// Second end.
        marker_j: String,
        /// Stiffness [N/m].
        stiffness: f64,
        /// Damping [N s/m].
        #[serde(default)]
        damping: f64,
        /// Free length L0 [m].
        free_length: f64,
    },
    /// A constant force and torque at a marker's origin.
    Constant {
        /// Unique name among forces.
        name: String,
        /// Where it acts.
        marker: String,
        /// Components in the world or the marker frame.
        #[serde(default)]
        frame: LoadFrameSpec,
        /// Force [N].
        #[serde(default)]
        force: [f64; 3],
        /// Torque [N m].
        #[serde(default)]
        torque: [f64; 3],
    },
    /// mean + amplitude sin(omega t + phase), componentwise, at a marker's origin.
    Harmonic {
        /// Unique name among forces.
        name: String,
        /// Where it acts.
        marker: String,
        /// Components in the world or the marker frame.
        #[serde(default)]
        frame: LoadFrameSpec,
        /// Mean force [N].
        #[serde(default)]
        mean_force: [f64; 3],
        /// Mean torque [N m].
        #[serde(default)]
        mean_torque: [f64; 3],
        /// Force amplitude [N].
        #[serde(default)]
        amplitude_force: [f64; 3],
        /// Torque amplitude [N m].
        #[serde(default)]
        amplitude_torque: [f64; 3],
        /// Angular frequency [rad/s].
        omega: f64,
        /// Phase at t = 0 [rad].
        #[serde(default)]
        phase: f64,
    },
    /// table(t) force and table(t) torque at a marker's origin.
    TimeTable {
        /// Unique name among forces.
        name: String,
        /// Where it acts.
        marker: String,
        /// Components in the world or the marker frame.
        #[serde(default)]
        frame: LoadFrameSpec,
        /// Force per unit table value [N].
        #[serde(default)]
        force: [f64; 3],
        /// Torque per unit table value [N m].
        #[serde(default)]
        torque: [f64; 3],
        /// The factor against time [s].
        table: TableSpec,
    },
    /// A load tabulated against a joint coordinate (its angle read in
    /// (-pi, pi]: make an angle table periodic over 2 pi). With `marker`,
    /// table(q) force and table(q) torque act at that marker; without, the
    /// value acts along the coordinate (a torque about a revolute's axis, a
    /// force along a prismatic's) on body i, with the reaction on body j.
    CoordinateTable {
        /// Unique name among forces.
        name: String,
        /// The joint whose coordinate is read.
        joint: String,
        /// Its coordinate (the only one if absent).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        coordinate: Option<String>,
        /// Where a force and torque act (along the coordinate if absent).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        marker: Option<String>,
        /// Components of force and torque in the world or the marker frame.
        #[serde(default)]
        frame: LoadFrameSpec,
        /// Force per unit table value [N] (with `marker`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        force: Option<[f64; 3]>,
        /// Torque per unit table value [N m] (with `marker`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        torque: Option<[f64; 3]>,
        /// The value against the coordinate [rad or m]: N or N m along the
        /// coordinate, a factor with `marker`.
        table: TableSpec,
    },
}

named_variants!(
    /// The force's name.
    ForceSpec: SpringDamper, Constant, Harmonic, TimeTable, CoordinateTable
);

/// What to do with dependent constraint equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RedundancySpec {
    /// Stop with an error naming them.
    #[default]
    Error,
    /// Remove them: the motion is exact, some reaction components are not unique.
    DropDependentRows,
}

/// Times start, start + (end - start)/steps, ..., end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TimeGrid {
    /// First time [s].
    #[serde(default)]
    pub start: f64,
    /// Last time [s], after start.
    pub end: f64,
    /// Number of intervals (steps + 1 rows).
    pub steps: usize,
}

/// The time integrator of forward dynamics, tagged by `method`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "method", rename_all = "snake_case", deny_unknown_fields)]
pub enum IntegratorSpec {
    /// Classical Runge-Kutta of order 4 with a fixed step.
    Rk4 {
        /// Step [s].
        step: f64,
    },
    /// Dormand-Prince 5(4) with error control.
    DormandPrince {
        /// Relative tolerance.
        #[serde(default = "default_rtol")]
        rtol: f64,
        /// Absolute position tolerance, relative to the mechanism's size.
        #[serde(default = "default_atol")]
        atol_length: f64,
        /// Absolute rotation tolerance [rad].
        #[serde(default = "default_atol")]
        atol_angle: f64,
        /// First step [s].
        #[serde(default = "default_initial_step")]
        initial_step: f64,
        /// Smallest step [s].
        #[serde(default = "default_min_step")]
        min_step: f64,
    },
    /// Generalized-alpha (implicit, second order) on the index-3
    /// equations with Newton iterations: for stiff mechanisms, whose
    /// fastest modes it damps instead of resolving. Joint friction enters
    /// its Newton iterations at each iterate's reactions.
    GeneralizedAlpha {
        /// Spectral radius at an infinite step, in [0, 1]: 1 keeps every
        /// amplitude (no numerical damping), 0 removes the unresolved
        /// modes in one step.
        #[serde(default = "default_spectral_radius")]
        spectral_radius: f64,
        /// The step [s], or with `error_control` the first step tried.
        step: f64,
        /// Step adaptation to a tolerance (fixed steps if absent).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        error_control: Option<ErrorControlSpec>,
        /// When the Newton iteration matrix is formed and factorised.
        #[serde(default)]
        newton: NewtonSpec,
    },
}

/// Error control of generalized-alpha: a step is accepted when its
/// estimated position and rotation errors are within the tolerances.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ErrorControlSpec {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute position tolerance, relative to the mechanism's size
    /// (`1e-3 rtol` if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub atol_length: Option<f64>,
    /// Absolute rotation tolerance [rad] (`1e-3 rtol` if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub atol_angle: Option<f64>,
    /// Smallest step [s].
    #[serde(default = "default_min_step")]
    pub min_step: f64,
}

/// When the implicit method forms and factorises its iteration matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum NewtonSpec {
    /// At every iteration (quadratic convergence, one factorisation each).
    Full,
    /// Only when the iterations converge slowly or the step has changed
    /// by more than a fifth.
    #[default]
    Modified,
}

fn default_spectral_radius() -> f64 {
    0.8
}

fn default_rtol() -> f64 {
    1e-8
}
fn default_atol() -> f64 {
    1e-10
}
fn default_initial_step() -> f64 {
    1e-4
}
fn default_min_step() -> f64 {
    1e-12
}

impl Default for IntegratorSpec {
    fn default() -> Self {
        IntegratorSpec::DormandPrince {
            rtol: default_rtol(),
            atol_length: default_atol(),
            atol_angle: default_atol(),
            initial_step: default_initial_step(),
            min_step: default_min_step(),
        }
    }
}

/// An analysis, tagged by `type`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum AnalysisSpec {
    /// Assemble the mechanism at one time: one row.
    Assemble {
        /// Unique name among analyses (the table is NAME.csv).
        name: String,
        /// The time [s].
        #[serde(default)]
        time: f64,
        /// Dependent equations.
        #[serde(default)]
        redundancy: RedundancySpec,
    },
    /// Positions and velocities over a time grid of a mechanism whose
    /// drivers leave no degree of freedom.
    Kinematics {
        /// Unique name among analyses.
        name: String,
        /// The time grid.
        time: TimeGrid,
        /// Dependent equations.
        #[serde(default)]
        redundancy: RedundancySpec,
    },
    /// Inverse dynamics over a time grid: reactions and driver efforts.
    InverseDynamics {
        /// Unique name among analyses.
        name: String,
        /// The time grid.
        time: TimeGrid,
        /// Dependent equations.
        #[serde(default)]
        redundancy: RedundancySpec,
    },
    /// Forward dynamics, rows at the grid's times.
    ForwardDynamics {
        /// Unique name among analyses.
        name: String,
        /// The output times.
        time: TimeGrid,
        /// The integrator (Dormand-Prince with its defaults if absent).
        #[serde(default)]
        integrator: IntegratorSpec,
        /// Largest step [s].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        max_step: Option<f64>,
        /// The most steps the integrator may take (10 000 000 if absent):
        /// a fixed step beyond it is refused, and an adaptive run stops as
        /// soon as its steps so far project beyond it.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        max_steps: Option<usize>,
        /// Dependent equations.
        #[serde(default)]
        redundancy: RedundancySpec,
    },
    /// Static equilibrium at one time, drivers held: the configuration at
    /// rest nearest the initial one, with one row of the outputs there
    /// (reactions and driver efforts at rest); the summary says whether it
    /// is stable.
    Equilibrium {
        /// Unique name among analyses.
        name: String,
        /// The time [s] (of the drivers and time-dependent loads).
        #[serde(default)]
        time: f64,
        /// Dependent equations.
        #[serde(default)]
        redundancy: RedundancySpec,
        /// Newton iteration limit (100 if absent).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        max_iterations: Option<usize>,
    },
    /// Vibration modes of the mechanism linearised about its static
    /// equilibrium (or about its initial state): one row per mode, in
    /// increasing frequency, with the mode number first.
    Modes {
        /// Unique name among analyses.
        name: String,
        /// The time [s].
        #[serde(default)]
        time: f64,
        /// Dependent equations.
        #[serde(default)]
        redundancy: RedundancySpec,
        /// About the static equilibrium nearest the initial state (true,
        /// the default), or about the initial state as assembled, its
        /// velocities projected (the coefficients frozen there).
        #[serde(default = "yes")]
        equilibrium: bool,
        /// The linear model's independent coordinates, "JOINT.COORDINATE"
        /// each, as many as the degrees of freedom (an orthonormal basis
        /// of the free motions if absent).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        coordinates: Vec<String>,
        /// The linear model's inputs (the columns of B and D).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        inputs: Vec<LinearInputSpec>,
        /// The linear model's outputs (the rows of C and D).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        outputs: Vec<LinearOutputSpec>,
    },
    /// A Campbell table: the modes of the mechanism linearised along the
    /// steady motion of a constant-speed driver, at each of several
    /// speeds, in coordinates that move with the mechanism (the
    /// centrifugal softening and the gyroscopic coupling included): one row
    /// per speed, the modes in increasing frequency.
    Campbell {
        /// Unique name among analyses.
        name: String,
        /// The driver whose speed varies (its motion a `constant_speed`).
        driver: String,
        /// Its speeds [rad/s or m/s], one row each.
        speeds: Vec<f64>,
        /// The time [s] of the operating point on each motion.
        #[serde(default)]
        time: f64,
        /// Dependent equations.
        #[serde(default)]
        redundancy: RedundancySpec,
        /// The independent coordinates, "JOINT.COORDINATE" each, as many as
        /// the degrees of freedom: joint coordinates move with the
        /// mechanism, so that the steady motion is at rest in them.
        coordinates: Vec<String>,
    },
}

/// An input of a modes analysis's linear model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum LinearInputSpec {
    /// An effort [N or N m] along a joint coordinate ("JOINT.COORDINATE"),
    /// doing work u dq: an actuator between the joint's bodies.
    Effort {
        /// "JOINT.COORDINATE".
        coordinate: String,
    },
    /// A driver's effort [N or N m] about its value at the operating point,
    /// the driver released (its coordinate becomes a degree of freedom).
    Driver {
        /// The driver's name.
        driver: String,
    },
    /// A force [N] at a marker's origin along a fixed world direction.
    Force {
        /// The marker.
        marker: String,
        /// The direction, world components.
        direction: [f64; 3],
    },
    /// A torque [N m] on a body about a fixed world axis.
    Torque {
        /// The body.
        body: String,
        /// The axis, world components.
        axis: [f64; 3],
    },
}

/// Which time derivative an output of a linear model is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum DerivativeSpec {
    /// The displacement.
    #[default]
    Position,
    /// Its rate.
    Velocity,
    /// Its second derivative.
    Acceleration,
}

fn is_position(d: &DerivativeSpec) -> bool {
    *d == DerivativeSpec::Position
}

/// An output of a modes analysis's linear model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum LinearOutputSpec {
    /// A joint coordinate ("JOINT.COORDINATE") [m or rad], its rate or its
    /// second derivative.
    Coordinate {
        /// "JOINT.COORDINATE".
        coordinate: String,
        /// position (default), velocity or acceleration.
        #[serde(default, skip_serializing_if = "is_position")]
        derivative: DerivativeSpec,
    },
    /// A sensor: a marker origin's displacement along a fixed world
    /// direction [m], its velocity or its acceleration.
    Sensor {
        /// The marker.
        marker: String,
        /// The direction, world components.
        direction: [f64; 3],
        /// position (default), velocity or acceleration.
        #[serde(default, skip_serializing_if = "is_position")]
        derivative: DerivativeSpec,
    },
    /// The component along a world direction of the force [N] ON a joint's
    /// body i BY its body j.
    Reaction {
        /// The joint.
        joint: String,
        /// The direction, world components.
        direction: [f64; 3],
    },
    /// A driver's effort [N or N m] (the input itself when released).
    Driver {
        /// The driver's name.
        driver: String,
    },
}

named_variants!(
    /// The analysis's name.
    AnalysisSpec: Assemble, Kinematics, InverseDynamics, ForwardDynamics, Equilibrium, Modes,
    Campbell
);

fn yes() -> bool {
    true
}

/// The frame of a reaction's components.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ReactionFrameSpec {
    /// World.
    #[default]
    World,
    /// Body i's frame.
    BodyI,
    /// Body j's frame.
    BodyJ,
    /// Marker i's frame.
    MarkerI,
    /// Marker j's frame.
    MarkerJ,
}

/// One joint's reaction in one frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ReactionOutput {
    /// The joint.
    pub joint: String,
    /// The frame of the components.
    #[serde(default)]
    pub frame: ReactionFrameSpec,
}

/// What the tables hold (time is always the first column).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Outputs {
    /// Joint reactions: force and torque ON body i BY body j at marker i's
    /// origin (a gear's at its pitch point, with the tooth force).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub reactions: Vec<ReactionOutput>,
    /// Joints whose relative motion to write (slip velocity and relative
    /// angular velocity, world; axial speed and rate).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub relative_motion: Vec<String>,
    /// Joints whose coordinates to write (every coordinate of each).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub coordinates: Vec<String>,
    /// Drivers whose effort to write (torque or force ON body i).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub driver_efforts: Vec<String>,
    /// Bodies whose pose to write (centre of mass, world; rotation vector).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub body_poses: Vec<String>,
    /// Bodies whose velocities to write (world).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub body_velocities: Vec<String>,
    /// Joints whose friction to write (dynamic analyses): force and torque
    /// ON body i BY body j at marker i's origin, world; normal load,
    /// sliding speed, dissipated power.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub friction: Vec<String>,
    /// Kinetic and gravity potential energy (forward dynamics: also the
    /// works, the energy dissipated by joint friction, and the balance).
    #[serde(default, skip_serializing_if = "is_false")]
    pub energies: bool,
    /// Sensors: a marker origin's position, velocity and acceleration
    /// relative to the world or to a body's frame.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub sensors: Vec<SensorOutput>,
}

/// What a sensor measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SensorQuantity {
    /// The marker origin's position [m] from the frame's origin.
    Position,
    /// Its velocity as seen from the frame [m/s].
    Velocity,
    /// Its acceleration as seen from the frame [m/s^2].
    Acceleration,
}

fn all_quantities() -> Vec<SensorQuantity> {
    vec![
        SensorQuantity::Position,
        SensorQuantity::Velocity,
        SensorQuantity::Acceleration,
    ]
}

fn is_all_quantities(q: &[SensorQuantity]) -> bool {
    q == all_quantities()
}

fn world_frame() -> String {
    "world".into()
}

fn is_world(f: &str) -> bool {
    f == "world"
}

/// A marker origin's motion relative to a frame: the world, or a moving
/// body's frame (origin at its centre of mass), the time derivatives taken
/// as seen from that frame, components in it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SensorOutput {
    /// The marker whose origin is measured.
    pub marker: String,
    /// "world" or the name of a body.
    #[serde(default = "world_frame", skip_serializing_if = "is_world")]
    pub frame: String,
    /// What to write (all three if absent).
    #[serde(default = "all_quantities", skip_serializing_if = "is_all_quantities")]
    pub quantities: Vec<SensorQuantity>,
}

impl Outputs {
    /// Nothing requested.
    pub fn is_empty(&self) -> bool {
        *self == Outputs::default()
    }
}

/// An SVG plot of table columns against another.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlotSpec {
    /// The file name in the output directory, ending in .svg.
    pub file: String,
    /// The analysis whose table to plot.
    pub analysis: String,
    /// The title (the file name if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub title: Option<String>,
    /// The abscissa's column.
    #[serde(default = "time_column")]
    pub x: String,
    /// The ordinates' columns.
    pub y: Vec<String>,
}

fn time_column() -> String {
    "time_s".into()
}
