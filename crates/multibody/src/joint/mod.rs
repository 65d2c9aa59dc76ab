//! Constraints: the [`Constraint`] trait, one file per built-in kind over
//! shared primitives, gears, couplers and drivers.
//!
//! A two-marker joint connects marker i (on body i, the first) to marker j
//! (on body j, the reference). Its reaction is reported as the action ON
//! body i BY body j (and the opposite on j).

/// A built-in two-marker joint from what is particular to it:
///
/// ```text
/// two_marker_joint! {
///     /// Its doc.
///     Name, "kind",
///     equations: [Equation::length("kind: ..."), ...],
///     coordinates(pair): [Coordinate::angle("rotation") => pair.twist(), ...],
///     needs_marker_axes: false,
///     evaluate(pair, rows) { pair.put_origins_coincide(rows, 0); ... }
/// }
/// ```
///
/// (coordinates and `needs_marker_axes` optional). It writes the module's
/// `EQUATIONS` and `COORDINATES`, the struct over a [`MarkerPair`] with
/// `new`, and its [`Constraint`] impl, in which `pair` is the input's
/// [`primitives::MarkerPairKin`] and coordinate `k` the `k`-th expression.
macro_rules! two_marker_joint {
    (
        $(#[$attr:meta])*
        $name:ident, $kind:literal,
        equations: [$($equation:expr),+ $(,)?],
        $(coordinates($coordinate_pair:ident): [$($coordinate:expr => $value:expr),+ $(,)?],)?
        $(needs_marker_axes: $needs_marker_axes:literal,)?
        evaluate($pair:ident, $rows:ident) $evaluate:block
    ) => {
        /// What each equation says.
        pub const EQUATIONS: [$crate::joint::Equation; [$(stringify!($equation)),+].len()] =
            [$($equation),+];

        $(
            /// Its coordinates.
            pub const COORDINATES: [$crate::joint::Coordinate; [$(stringify!($coordinate)),+].len()] =
                [$($coordinate),+];
        )?

        $(#[$attr])*
        #[derive(Debug, Clone, Copy)]
        pub struct $name {
            pair: $crate::joint::MarkerPair,
        }

        impl $name {
            /// The joint between the two markers of `pair`.
            pub fn new(pair: $crate::joint::MarkerPair) -> Self {
                $name { pair }
            }
        }

        impl $crate::joint::Constraint for $name {
            fn kind(&self) -> &'static str {
                $kind
            }
            fn markers(&self) -> &[$crate::model::handles::MarkerId] {
                &self.pair.markers
            }
            fn bodies(&self) -> &[$crate::model::handles::BodyId] {
                &self.pair.bodies
            }
            fn equations(&self) -> &[$crate::joint::Equation] {
                &EQUATIONS
            }
            $(
                fn needs_marker_axes(&self) -> bool {
                    $needs_marker_axes
                }
            )?
            fn evaluate<S: $crate::math::Real>(
                &self,
                input: &$crate::joint::ConstraintInput<S>,
                $rows: &mut $crate::joint::ConstraintRows<S>,
            ) {
                let $pair = $crate::joint::primitives::MarkerPairKin::of(input);
                $evaluate
            }
            $(
                fn coordinates(&self) -> &[$crate::joint::Coordinate] {
                    &COORDINATES
                }
                fn coordinate<S: $crate::math::Real>(
                    &self,
                    input: &$crate::joint::ConstraintInput<S>,
                    index: usize,
                ) -> $crate::joint::CoordinateRow<S> {
                    let $coordinate_pair = $crate::joint::primitives::MarkerPairKin::of(input);
                    let mut k = 0;
                    $(
                        if index == k {
                            return $value;
                        }
                        k += 1;
                    )+
                    unreachable!("{} joints have {} coordinate(s), not {index}", $kind, k)
                }
            )?
        }
    };
}

pub mod ball;
pub mod constraint;
pub mod coupler;
pub mod cylindrical;
pub mod driver;
pub mod fixed;
pub mod gear;
pub mod in_line;
pub mod in_plane;
pub mod orientation;
pub mod parallel_axes;
pub mod perpendicular;
pub mod planar;
pub mod primitives;
pub mod prismatic;
pub mod revolute;
pub mod universal;

use crate::model::handles::{BodyId, MarkerId};
pub use constraint::{
    Constraint, ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, DynConstraint,
    Equation, Jac, Need, Row2, RowBuffers, Unit,
};
pub use coupler::CouplerTerm;
pub use driver::{DrivenCoordinate, MotionProfile};
pub use gear::GearPair;
use std::sync::Arc;

/// The two markers of a two-marker joint and the bodies they are on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MarkerPair {
    /// Marker i, then marker j.
    pub markers: [MarkerId; 2],
    /// Their bodies.
    pub bodies: [BodyId; 2],
}

/// The built-in two-marker joint kinds (other constraints are added with
/// [`crate::ModelBuilder::add_constraint`], gears with
/// [`crate::ModelBuilder::gear`], couplers with [`crate::ModelBuilder::coupler`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Spherical joint (3 equations).
    Ball,
    /// Revolute joint about the markers' z axes (5 equations).
    Revolute,
    /// Prismatic joint along the markers' z axes (5 equations).
    Prismatic,
    /// Universal joint with arms z_i and z_j (4 equations).
    Universal,
    /// Cylindrical joint along and about the markers' z axes (4 equations).
    Cylindrical,
    /// Fixed joint (6 equations).
    Fixed,
    /// Planar joint: the markers' xy planes coincide (3 equations).
    Planar,
    /// Origin i on the z axis of j (2 equations).
    InLine,
    /// Origin i in the xy plane of j (1 equation).
    InPlane,
    /// Same orientation of both markers (3 equations).
    Orientation,
    /// z_i parallel to z_j (2 equations).
    ParallelAxes,
    /// z_i perpendicular to z_j (1 equation).
    Perpendicular,
}

impl JointKind {
    /// Every built-in two-marker kind.
    pub const ALL: [JointKind; 12] = [
        JointKind::Ball,
        JointKind::Revolute,
        JointKind::Prismatic,
        JointKind::Universal,
        JointKind::Cylindrical,
        JointKind::Fixed,
        JointKind::Planar,
        JointKind::InLine,
        JointKind::InPlane,
        JointKind::Orientation,
        JointKind::ParallelAxes,
        JointKind::Perpendicular,
    ];

    /// The constraint of this kind between the markers of `pair`.
    pub fn constraint(self, pair: MarkerPair) -> Arc<dyn DynConstraint> {
        match self {
            JointKind::Ball => Arc::new(ball::Ball::new(pair)),
            JointKind::Revolute => Arc::new(revolute::Revolute::new(pair)),
            JointKind::Prismatic => Arc::new(prismatic::Prismatic::new(pair)),
            JointKind::Universal => Arc::new(universal::Universal::new(pair)),
            JointKind::Cylindrical => Arc::new(cylindrical::Cylindrical::new(pair)),
            JointKind::Fixed => Arc::new(fixed::Fixed::new(pair)),
            JointKind::Planar => Arc::new(planar::Planar::new(pair)),
            JointKind::InLine => Arc::new(in_line::InLine::new(pair)),
            JointKind::InPlane => Arc::new(in_plane::InPlane::new(pair)),
            JointKind::Orientation => Arc::new(orientation::Orientation::new(pair)),
            JointKind::ParallelAxes => Arc::new(parallel_axes::ParallelAxes::new(pair)),
            JointKind::Perpendicular => Arc::new(perpendicular::Perpendicular::new(pair)),
        }
    }

    /// The number of equations.
    pub fn equation_count(self) -> usize {
        self.equations().len()
    }

    /// What each equation says.
    pub fn equations(self) -> &'static [Equation] {
        match self {
            JointKind::Ball => &ball::EQUATIONS,
            JointKind::Revolute => &revolute::EQUATIONS,
            JointKind::Prismatic => &prismatic::EQUATIONS,
            JointKind::Universal => &universal::EQUATIONS,
            JointKind::Cylindrical => &cylindrical::EQUATIONS,
            JointKind::Fixed => &fixed::EQUATIONS,
            JointKind::Planar => &planar::EQUATIONS,
            JointKind::InLine => &in_line::EQUATIONS,
            JointKind::InPlane => &in_plane::EQUATIONS,
            JointKind::Orientation => &orientation::EQUATIONS,
            JointKind::ParallelAxes => &parallel_axes::EQUATIONS,
            JointKind::Perpendicular => &perpendicular::EQUATIONS,
        }
    }
}
