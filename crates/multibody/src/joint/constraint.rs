//! The one trait every constraint implements: built-in joints, gears,
//! couplers and drivers, and constraints users define in their own crates.
//!
//! A constraint reads the world frames of its markers and writes, for each
//! of its equations, the residual, the Jacobian row against the velocities
//! of its bodies (world linear and world angular parts, one block per body),
//! the velocity right-hand side and the acceleration right-hand side
//! `gamma = -(dG/dt) nu - (explicit time terms)`. Its multipliers become
//! reactions through the same rows: equation rows with multipliers `lambda`
//! act on body k with force `-sum lambda_r lin_r` at its centre of mass and
//! torque `-sum lambda_r ang_r`, reported at the constraint's points.
//!
//! The evaluation is generic over [`Real`] so that the solver can take exact
//! derivatives (sensitivities, tangent matrices) with dual numbers; write it
//! with the operations of `Real` and nalgebra's vector algebra.

use crate::ids::{BodyId, MarkerId};
use crate::kinematics::MarkerKin;
use crate::math::{Dual, OverScalar, Real, Which, V3};
use std::fmt::Debug;

/// The unit of an equation's residual or of a coordinate: it sets the
/// equation's tolerance (lengths relative to the mechanism's size).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// Metres.
    Length,
    /// Radians, or a dimensionless quantity (a cosine).
    Angle,
}

/// One scalar equation of a constraint, for error messages and tolerances.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Equation {
    /// What the equation says, e.g. "ball: origins coincide along world x".
    pub description: &'static str,
    /// The unit of its residual.
    pub unit: Unit,
}

/// A scalar coordinate of a joint (a revolute's angle, a prismatic's
/// displacement) that drivers and couplers can act on and outputs report.
/// Angles are reported unwrapped over any motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Coordinate {
    /// Its name: "rotation", "translation", "x", "y", ...
    pub name: &'static str,
    /// Metres or radians; radians wrap at pi and are unwrapped by the solver.
    pub unit: Unit,
}

/// One constructor per [`Unit`] for a named quantity with a unit:
/// `Type { field }: /// doc  constructor => Unit, ...`.
macro_rules! unit_constructors {
    ($type:ident { $field:ident }: $($(#[$doc:meta])* $constructor:ident => $unit:ident,)+) => {
        impl $type {
            $(
                $(#[$doc])*
                pub const fn $constructor($field: &'static str) -> Self {
                    $type {
                        $field,
                        unit: Unit::$unit,
                    }
                }
            )+
        }
    };
}

unit_constructors!(Equation { description }:
    /// An equation with a residual in metres.
    length => Length,
    /// An equation with a residual in radians (or dimensionless).
    angle => Angle,
);

unit_constructors!(Coordinate { name }:
    /// A coordinate in metres.
    length => Length,
    /// A coordinate in radians.
    angle => Angle,
);

/// What an evaluation computes: a step evaluates the position level
/// (residual, Jacobian, velocity right-hand side) at the new poses, and,
/// after the velocity projection, the acceleration right-hand side alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Need {
    /// Residual, Jacobian rows and velocity right-hand side.
    Positions,
    /// The acceleration right-hand side gamma.
    Gamma,
    /// Everything.
    All,
    /// The residual; the Jacobian rows and velocity right-hand side may be
    /// skipped (the parameter derivative of the residual at fixed poses,
    /// which is all a sensitivity's position level reads). A constraint
    /// that ignores the difference and computes them as for `Positions`
    /// is still right.
    Residual,
}

impl Need {
    /// Whether residuals (and, unless only the residual is asked for,
    /// Jacobian rows and velocity right-hand sides) are computed.
    #[inline(always)]
    pub fn positions(self) -> bool {
        self != Need::Gamma
    }
    /// Whether Jacobian rows and velocity right-hand sides are needed.
    #[inline(always)]
    pub fn jacobian(self) -> bool {
        matches!(self, Need::Positions | Need::All)
    }
    /// Whether gamma is computed.
    #[inline(always)]
    pub fn gamma(self) -> bool {
        matches!(self, Need::Gamma | Need::All)
    }
}

/// What a constraint reads to evaluate itself.
#[derive(Debug)]
pub struct ConstraintInput<'a, S: Real> {
    /// The frames of [`Constraint::markers`], in that order (without axes,
    /// NaN, when [`Constraint::needs_marker_axes`] is false).
    pub markers: &'a [MarkerKin<S>],
    /// Time [s].
    pub time: S,
    /// The values of [`Constraint::parameters`], in that order.
    pub params: &'a [S],
    /// The constraint's own memory ([`Constraint::memory_len`] values), as
    /// committed at the last converged configuration.
    pub memory: &'a [f64],
    /// What to compute.
    pub need: Need,
}

/// One block of a Jacobian row: the coefficients of one body's centre-of-mass
/// velocity and angular velocity, both world components.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Jac<S: Real> {
    /// Against the centre-of-mass velocity.
    pub lin_w: V3<S>,
    /// Against the angular velocity.
    pub ang_w: V3<S>,
}

/// One evaluated equation between two bodies, i (the first) and j.
#[derive(Debug, Clone, Copy, Default)]
pub struct Row2<S: Real> {
    /// Position-level residual.
    pub phi: S,
    /// Velocity right-hand side: G nu = vel_rhs.
    pub vel_rhs: S,
    /// Acceleration right-hand side: G nu' = gamma.
    pub gamma: S,
    /// Body i's block.
    pub i: Jac<S>,
    /// Body j's block.
    pub j: Jac<S>,
}

/// The buffers the equations of a constraint are written into, one entry
/// per equation (named, so that the three scalar parts cannot be swapped).
#[derive(Debug)]
pub struct RowBuffers<'a, S: Real> {
    /// Position-level residuals.
    pub phi: &'a mut [S],
    /// Velocity right-hand sides.
    pub vel_rhs: &'a mut [S],
    /// Acceleration right-hand sides.
    pub gamma: &'a mut [S],
    /// Jacobian blocks, row-major: `jac[row * bodies + body]`.
    pub jac: &'a mut [Jac<S>],
}

/// Where a constraint writes its equations. Parts that the evaluation's
/// [`Need`] does not ask for are left as they are.
#[derive(Debug)]
pub struct ConstraintRows<'a, S: Real> {
    need: Need,
    buffers: RowBuffers<'a, S>,
    /// Jacobian blocks per equation.
    bodies: usize,
    /// The memory the constraint would commit at this configuration.
    memory: &'a mut [f64],
}

impl<'a, S: Real> ConstraintRows<'a, S> {
    /// Rows over `buffers`, with `bodies` Jacobian blocks per equation.
    pub fn new(
        need: Need,
        buffers: RowBuffers<'a, S>,
        bodies: usize,
        memory: &'a mut [f64],
    ) -> Self {
        debug_assert_eq!(buffers.jac.len(), buffers.phi.len() * bodies);
        ConstraintRows {
            need,
            buffers,
            bodies,
            memory,
        }
    }

    /// What the evaluation computes.
    #[inline(always)]
    pub fn need(&self) -> Need {
        self.need
    }

    /// Writes a two-body equation (bodies 0 and 1 of the constraint).
    #[inline(always)]
    pub fn put(&mut self, row: usize, r: &Row2<S>) {
        if self.need.positions() {
            self.buffers.phi[row] = r.phi;
            self.buffers.vel_rhs[row] = r.vel_rhs;
            self.buffers.jac[row * self.bodies] = r.i;
            self.buffers.jac[row * self.bodies + 1] = r.j;
        }
        if self.need.gamma() {
            self.buffers.gamma[row] = r.gamma;
        }
    }

    /// Writes the residual of `row` (position level only).
    #[inline(always)]
    pub fn put_phi(&mut self, row: usize, phi: S) {
        put_if(self.need.positions(), self.buffers.phi, row, phi);
    }

    /// Writes the velocity right-hand side of `row` (position level only).
    #[inline(always)]
    pub fn put_vel_rhs(&mut self, row: usize, v: S) {
        put_if(self.need.positions(), self.buffers.vel_rhs, row, v);
    }

    /// Writes gamma of `row` (when asked for).
    #[inline(always)]
    pub fn put_gamma(&mut self, row: usize, g: S) {
        put_if(self.need.gamma(), self.buffers.gamma, row, g);
    }

    /// Writes value `k` of the memory to commit if this configuration is the
    /// converged one (position level only; ignored where no memory is kept,
    /// as in derivative evaluations). Constraints with memory write all of
    /// it at every position-level evaluation.
    #[inline(always)]
    pub fn put_memory(&mut self, k: usize, value: f64) {
        if self.need.positions() {
            if let Some(m) = self.memory.get_mut(k) {
                *m = value;
            }
        }
    }

    /// Writes body `body`'s Jacobian block of `row` (position level only).
    #[inline(always)]
    pub fn put_jac(&mut self, row: usize, body: usize, jac: Jac<S>) {
        if self.need.positions() {
            self.buffers.jac[row * self.bodies + body] = jac;
        }
    }
}

/// Writes `value` into `row` of one part of the rows when the evaluation
/// asks for that part.
#[inline(always)]
fn put_if<S: Copy>(wanted: bool, part: &mut [S], row: usize, value: S) {
    if wanted {
        part[row] = value;
    }
}

/// A coordinate's value and velocity row at one state, for two bodies.
#[derive(Debug, Clone, Copy)]
pub struct CoordinateRow<S: Real> {
    /// The value; an angle wrapped into (-pi, pi] (the solver unwraps it).
    pub value: S,
    /// Its rate is `i . nu_i + j . nu_j`: the blocks of bodies 0 and 1.
    pub i: Jac<S>,
    /// Body 1's block.
    pub j: Jac<S>,
    /// Minus the rate of the row applied to the velocities, so that the
    /// coordinate's second derivative is `G nu' - gamma`.
    pub gamma: S,
}

/// A coordinate's call in scalar `S`: the input, and where the row goes.
struct CoordinateCall<'a, 'b>(std::marker::PhantomData<(&'a (), &'b ())>);

impl<'a, 'b: 'a> OverScalar for CoordinateCall<'a, 'b> {
    type Of<S: Real> = (&'a ConstraintInput<'b, S>, &'a mut CoordinateRow<S>);
}

/// Coordinate `index` of a stored constraint, in the scalar of the caller
/// (generic code such as a driver or a coupler reaches the stored
/// constraint's entry point for that scalar).
#[inline(always)]
pub(crate) fn coordinate_dyn<S: Real>(
    c: &dyn DynConstraint,
    input: &ConstraintInput<S>,
    index: usize,
) -> CoordinateRow<S> {
    let mut row = CoordinateRow {
        value: S::zero(),
        i: Jac::default(),
        j: Jac::default(),
        gamma: S::zero(),
    };
    match S::which::<CoordinateCall<'_, '_>>((input, &mut row)) {
        Which::F64((input, row)) => *row = c.coordinate_f64(input, index),
        Which::Dual((input, row)) => *row = c.coordinate_dual(input, index),
    }
    row
}

/// A constraint of a mechanism. Implement it to add a joint kind in your
/// own crate; `ModelBuilder::add_constraint` adds it to a model.
pub trait Constraint: Send + Sync + Debug + 'static {
    /// The kind's name, e.g. "revolute".
    fn kind(&self) -> &'static str;
    /// The markers whose frames the evaluation reads.
    fn markers(&self) -> &[MarkerId];
    /// The bodies of the Jacobian blocks, in order (the ground allowed).
    /// Two-body joints list the body of marker 0 then that of marker 1; the
    /// reaction is then the action ON body 0 BY body 1.
    fn bodies(&self) -> &[BodyId];
    /// The equations, in order.
    fn equations(&self) -> &[Equation];
    /// `false` when only the marker origins are read (the axes are then not
    /// computed: a ball joint).
    fn needs_marker_axes(&self) -> bool {
        true
    }
    /// The contacts a friction element on this joint may have
    /// (`ModelBuilder::add_friction` refuses others), its default
    /// first; none by default.
    fn friction_contacts(&self) -> &'static [crate::friction::FrictionContact] {
        &[]
    }
    /// Scalar parameters the evaluation reads through [`ConstraintInput::params`]
    /// (names and values), so that sensitivities can be taken with respect to them.
    fn parameters(&self) -> Vec<(&'static str, f64)> {
        Vec::new()
    }
    /// Evaluates the equations.
    fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>);
    /// The coordinates this constraint offers (two-body constraints only).
    fn coordinates(&self) -> &[Coordinate] {
        &[]
    }
    /// Evaluates coordinate `index` of [`Constraint::coordinates`].
    fn coordinate<S: Real>(&self, input: &ConstraintInput<S>, index: usize) -> CoordinateRow<S> {
        let _ = (input, index);
        unreachable!("{} joints have no coordinates", self.kind())
    }
    /// Number of values of the constraint's own memory (unwrapped angles):
    /// it reads them in [`ConstraintInput::memory`] and writes their values
    /// at the evaluated configuration with [`ConstraintRows::put_memory`];
    /// the solver commits those of the converged configuration.
    /// [`crate::math::AngleTrack`] follows an angle over any number of turns
    /// and long steps (value, rate and time: three values).
    fn memory_len(&self) -> usize {
        0
    }
    /// Sets the memory at the model's initial state.
    fn init_memory(&self, input: &ConstraintInput<f64>, memory: &mut [f64]) {
        let _ = input;
        memory.fill(0.0);
    }
    /// The marker (an index into [`Constraint::markers`]) at whose origin
    /// the reaction on body `body` is reported, when not the first marker on
    /// that body (the default; the body's centre of mass if it has none).
    fn reaction_marker(&self, body: usize) -> Option<usize> {
        let _ = body;
        None
    }
}

/// [`Constraint`] with one entry point per scalar: what the model stores.
pub trait DynConstraint: Send + Sync + Debug {
    /// See [`Constraint::kind`].
    fn kind(&self) -> &'static str;
    /// See [`Constraint::markers`].
    fn markers(&self) -> &[MarkerId];
    /// See [`Constraint::bodies`].
    fn bodies(&self) -> &[BodyId];
    /// See [`Constraint::equations`].
    fn equations(&self) -> &[Equation];
    /// See [`Constraint::needs_marker_axes`].
    fn needs_marker_axes(&self) -> bool;
    /// See [`Constraint::friction_contacts`].
    fn friction_contacts(&self) -> &'static [crate::friction::FrictionContact];
    /// See [`Constraint::parameters`].
    fn parameters(&self) -> Vec<(&'static str, f64)>;
    /// [`Constraint::evaluate`] in `f64`.
    fn evaluate_f64(&self, input: &ConstraintInput<f64>, rows: &mut ConstraintRows<f64>);
    /// [`Constraint::evaluate`] in dual numbers.
    fn evaluate_dual(&self, input: &ConstraintInput<Dual>, rows: &mut ConstraintRows<Dual>);
    /// See [`Constraint::coordinates`].
    fn coordinates(&self) -> &[Coordinate];
    /// [`Constraint::coordinate`] in `f64`.
    fn coordinate_f64(&self, input: &ConstraintInput<f64>, index: usize) -> CoordinateRow<f64>;
    /// [`Constraint::coordinate`] in dual numbers.
    fn coordinate_dual(&self, input: &ConstraintInput<Dual>, index: usize) -> CoordinateRow<Dual>;
    /// See [`Constraint::memory_len`].
    fn memory_len(&self) -> usize;
    /// See [`Constraint::init_memory`].
    fn init_memory(&self, input: &ConstraintInput<f64>, memory: &mut [f64]);
    /// See [`Constraint::reaction_marker`].
    fn reaction_marker(&self, body: usize) -> Option<usize>;
}

impl<C: Constraint> DynConstraint for C {
    fn kind(&self) -> &'static str {
        Constraint::kind(self)
    }
    fn markers(&self) -> &[MarkerId] {
        Constraint::markers(self)
    }
    fn bodies(&self) -> &[BodyId] {
        Constraint::bodies(self)
    }
    fn equations(&self) -> &[Equation] {
        Constraint::equations(self)
    }
    fn needs_marker_axes(&self) -> bool {
        Constraint::needs_marker_axes(self)
    }
    fn friction_contacts(&self) -> &'static [crate::friction::FrictionContact] {
        Constraint::friction_contacts(self)
    }
    fn parameters(&self) -> Vec<(&'static str, f64)> {
        Constraint::parameters(self)
    }
    fn evaluate_f64(&self, input: &ConstraintInput<f64>, rows: &mut ConstraintRows<f64>) {
        self.evaluate(input, rows)
    }
    fn evaluate_dual(&self, input: &ConstraintInput<Dual>, rows: &mut ConstraintRows<Dual>) {
        self.evaluate(input, rows)
    }
    fn coordinates(&self) -> &[Coordinate] {
        Constraint::coordinates(self)
    }
    fn coordinate_f64(&self, input: &ConstraintInput<f64>, index: usize) -> CoordinateRow<f64> {
        self.coordinate(input, index)
    }
    fn coordinate_dual(&self, input: &ConstraintInput<Dual>, index: usize) -> CoordinateRow<Dual> {
        self.coordinate(input, index)
    }
    fn memory_len(&self) -> usize {
        Constraint::memory_len(self)
    }
    fn init_memory(&self, input: &ConstraintInput<f64>, memory: &mut [f64]) {
        Constraint::init_memory(self, input, memory)
    }
    fn reaction_marker(&self, body: usize) -> Option<usize> {
        Constraint::reaction_marker(self, body)
    }
}
