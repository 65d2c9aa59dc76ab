//! Joints: one file per kind, each giving its equations over the primitives.
//!
//! Every joint connects marker i (on the moving body i) to marker j (on the
//! reference body j). Its reaction is reported as the action ON body i BY body j
//! (and the opposite on j).

pub mod ball;
pub mod cylindrical;
pub mod driver;
pub mod fixed;
pub mod gear;
pub mod primitives;
pub mod prismatic;
pub mod revolute;
pub mod universal;

use crate::model::handles::MarkerId;
pub use driver::{DrivenCoordinate, Driver, MotionProfile};
pub use gear::{GearGeometry, GearPair};
use primitives::{MarkerKin, Need, RowEval};

/// The kinds of joint.
#[derive(Debug, Clone, Copy)]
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
    /// Gear pair with a carrier (1 equation).
    Gear(GearGeometry),
}

impl JointKind {
    /// Number of scalar equations.
    pub fn equation_count(&self) -> usize {
        self.equations().len()
    }

    /// A human name of the kind.
    pub fn label(&self) -> &'static str {
        match self {
            JointKind::Ball => "ball",
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
            JointKind::Universal => "universal",
            JointKind::Cylindrical => "cylindrical",
            JointKind::Fixed => "fixed",
            JointKind::Gear(_) => "gear",
        }
    }

    /// What each equation says.
    pub fn equations(&self) -> &'static [&'static str] {
        match self {
            JointKind::Ball => &ball::EQUATIONS,
            JointKind::Revolute => &revolute::EQUATIONS,
            JointKind::Prismatic => &prismatic::EQUATIONS,
            JointKind::Universal => &universal::EQUATIONS,
            JointKind::Cylindrical => &cylindrical::EQUATIONS,
            JointKind::Fixed => &fixed::EQUATIONS,
            JointKind::Gear(_) => &gear::EQUATIONS,
        }
    }

    /// Whether a driver may prescribe this coordinate of the kind.
    pub fn drivable(&self, c: DrivenCoordinate) -> bool {
        matches!(
            (self, c),
            (JointKind::Revolute, DrivenCoordinate::Rotation)
                | (JointKind::Cylindrical, _)
                | (JointKind::Prismatic, DrivenCoordinate::Translation)
        )
    }

    /// Evaluates the equations of a two-marker joint (not the gear, which needs its carrier).
    pub(crate) fn rows(&self, mi: &MarkerKin, mj: &MarkerKin, need: Need, out: &mut [RowEval]) {
        match self {
            JointKind::Ball => ball::rows(mi, mj, need, out),
            JointKind::Revolute => revolute::rows(mi, mj, need, out),
            JointKind::Prismatic => prismatic::rows(mi, mj, need, out),
            JointKind::Universal => universal::rows(mi, mj, need, out),
            JointKind::Cylindrical => cylindrical::rows(mi, mj, need, out),
            JointKind::Fixed => fixed::rows(mi, mj, need, out),
            JointKind::Gear(_) => unreachable!("gear rows are evaluated with their carrier"),
        }
    }
}

/// A joint of the model.
#[derive(Debug, Clone)]
pub struct Joint {
    /// Unique name.
    pub name: String,
    /// Its kind (and the gear geometry).
    pub kind: JointKind,
    /// Marker on the moving body i (gear 1 for a gear pair).
    pub marker_i: MarkerId,
    /// Marker on the reference body j (gear 2 for a gear pair).
    pub marker_j: MarkerId,
}
