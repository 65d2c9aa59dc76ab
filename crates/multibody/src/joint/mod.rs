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
///     friction: [Pin, Sleeve],
///     evaluate(pair, rows) { pair.put_origins_coincide(rows, 0); ... }
/// }
/// ```
///
/// (coordinates and `needs_marker_axes` optional; `friction` lists the
/// [`FrictionContact`]s a friction element on the joint may have, its
/// default first, `[]` for none). It writes the module's `EQUATIONS`,
/// `COORDINATES` and `FRICTION_CONTACTS`, the struct over a [`MarkerPair`]
/// with `new`, and its [`Constraint`] impl, in which `pair` is the input's
/// [`primitives::MarkerPairKin`] and coordinate `k` the `k`-th expression.
macro_rules! two_marker_joint {
    (
        $(#[$attr:meta])*
        $name:ident, $kind:literal,
        equations: [$($equation:expr),+ $(,)?],
        $(coordinates($coordinate_pair:ident): [$($coordinate:expr => $value:expr),+ $(,)?],)?
        $(needs_marker_axes: $needs_marker_axes:literal,)?
        friction: [$($contact:ident),* $(,)?],
        evaluate($pair:ident, $rows:ident) $evaluate:block
    ) => {
        /// The contacts a friction element on this joint may have, its default first.
        pub const FRICTION_CONTACTS: &[$crate::friction::FrictionContact] =
            &[$($crate::friction::FrictionContact::$contact),*];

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
            fn markers(&self) -> &[$crate::ids::MarkerId] {
                &self.pair.markers
            }
            fn bodies(&self) -> &[$crate::ids::BodyId] {
                &self.pair.bodies
            }
            fn equations(&self) -> &[$crate::joint::Equation] {
                &EQUATIONS
            }
            fn friction_contacts(&self) -> &'static [$crate::friction::FrictionContact] {
                FRICTION_CONTACTS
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

/// The built-in two-marker joint kinds, each once: its [`JointKind`]
/// variant, its module (the file `joint/<module>.rs`, written with
/// `two_marker_joint!`: equations, coordinates, friction contacts, struct
/// `<Variant>`) and its doc. The module's name is the kind's `type` in
/// model files and the `ModelBuilder` method that adds it.
///
/// Everything that lists the kinds is written from this table by a macro
/// that takes `$($variant:ident $module:ident $doc:literal),+`: the module
/// declarations, [`JointKind`] and [`JointKind::ALL`], the builder's
/// methods here, the model files' joint types in the `mbs` crate. Adding a
/// kind is one new file and one line here (docs/api.md walks through it);
/// nothing else can be forgotten, since nothing else lists the kinds.
#[macro_export]
macro_rules! builtin_joint_kinds {
    ($callback:ident) => {
        $callback! {
            Ball ball "Spherical joint: origins coincide (3 equations).",
            Revolute revolute "Revolute joint about the markers' z axes (5 equations).",
            Prismatic prismatic "Prismatic joint along the markers' z axes (5 equations).",
            Universal universal "Universal joint with arms z_i and z_j (4 equations).",
            Cylindrical cylindrical "Cylindrical joint along and about the markers' z axes (4 equations).",
            Fixed fixed "Fixed joint: no relative motion (6 equations).",
            Planar planar "Planar joint: the markers' xy planes coincide (3 equations).",
            InLine in_line "In-line primitive: origin i on the z axis of j (2 equations).",
            InPlane in_plane "In-plane primitive: origin i in the xy plane of j (1 equation).",
            Orientation orientation "Orientation primitive: same orientation of both markers (3 equations).",
            ParallelAxes parallel_axes "Parallel-axes primitive: z_i parallel to z_j (2 equations).",
            Perpendicular perpendicular "Perpendicular primitive: z_i perpendicular to z_j (1 equation)."
        }
    };
}

/// The built-in kinds' modules.
macro_rules! joint_modules {
    ($($variant:ident $module:ident $doc:literal),+) => {
        $(pub mod $module;)+
    };
}
builtin_joint_kinds!(joint_modules);
pub mod constraint;
pub mod coupler;
pub mod driver;
pub mod gear;
pub mod primitives;

use crate::ids::{BodyId, MarkerId};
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

/// [`JointKind`] and its tables, from [`builtin_joint_kinds!`].
macro_rules! joint_kind_enum {
    ($($variant:ident $module:ident $doc:literal),+) => {
        /// The built-in two-marker joint kinds (other constraints are added with
        /// `ModelBuilder::add_constraint`, gears with
        /// `ModelBuilder::gear`, couplers with `ModelBuilder::coupler`).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum JointKind {
            $(
                #[doc = $doc]
                $variant,
            )+
        }

        impl JointKind {
            /// Every built-in two-marker kind.
            pub const ALL: [JointKind; [$(stringify!($variant)),+].len()] =
                [$(JointKind::$variant),+];

            /// The constraint of this kind between the markers of `pair`.
            pub fn constraint(self, pair: MarkerPair) -> Arc<dyn DynConstraint> {
                match self {
                    $(JointKind::$variant => Arc::new($module::$variant::new(pair)),)+
                }
            }

            /// What each equation says.
            pub fn equations(self) -> &'static [Equation] {
                match self {
                    $(JointKind::$variant => &$module::EQUATIONS,)+
                }
            }

            /// The kind's `type` in model files and the name of the
            /// `ModelBuilder` method that adds it (`in_line`).
            pub fn type_name(self) -> &'static str {
                match self {
                    $(JointKind::$variant => stringify!($module),)+
                }
            }

            /// The contacts a friction element on a joint of this kind may
            /// have, its default first (empty: it takes no friction).
            pub fn friction_contacts(self) -> &'static [crate::friction::FrictionContact] {
                match self {
                    $(JointKind::$variant => $module::FRICTION_CONTACTS,)+
                }
            }
        }
    };
}
builtin_joint_kinds!(joint_kind_enum);

impl JointKind {
    /// The number of equations.
    pub fn equation_count(self) -> usize {
        self.equations().len()
    }
}

/// The joint kinds each contact fits, for error messages ("pin:
/// revolute, cylindrical; ..."), from the kinds' own lists.
pub(crate) fn friction_fits_listing() -> String {
    let kinds = JointKind::ALL
        .iter()
        .map(|k| (k.type_name(), k.friction_contacts()))
        .chain([("gear", gear::FRICTION_CONTACTS)]);
    let kinds: Vec<_> = kinds.collect();
    crate::friction::FrictionContact::ALL
        .iter()
        .map(|c| {
            let fit: Vec<&str> = kinds
                .iter()
                .filter(|(_, cs)| cs.contains(c))
                .map(|(k, _)| *k)
                .collect();
            format!("{}: {}", c.name(), fit.join(", "))
        })
        .collect::<Vec<_>>()
        .join("; ")
}
