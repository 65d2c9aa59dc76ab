//! Two gears on fixed parallel bearings about world z: gear 1 on a bearing
//! through the origin, gear 2 on one through `axis_2`, meshing at a pitch
//! point given in gear 1's hub frame. The hub and axis markers are
//! unturned, at the gears' centres of mass and on the axes.
#![allow(dead_code)]

use multibody::{BodyId, GearPair, JointId, MarkerId, ModelBuilder, Rot, Vec3};

/// The markers and joints of a spur pair.
pub struct SpurPair {
    /// "axis_1", "axis_2" on the ground, "hub_1", "hub_2" on the gears.
    pub markers: [MarkerId; 4],
    pub bearing_1: JointId,
    pub bearing_2: JointId,
    pub mesh: JointId,
}

/// The bearings ("bearing_1", "bearing_2") and the mesh ("mesh") between
/// `gear_1` and `gear_2` (see the module's header).
pub fn spur_pair(
    b: &mut ModelBuilder,
    gear_1: BodyId,
    gear_2: BodyId,
    axis_2: Vec3,
    pitch_point_b: Vec3,
) -> SpurPair {
    let id = Rot::identity();
    let ca1 = b
        .add_marker("axis_1", b.ground(), Vec3::zeros(), id)
        .unwrap();
    let ca2 = b.add_marker("axis_2", b.ground(), axis_2, id).unwrap();
    let m1 = b.add_marker("hub_1", gear_1, Vec3::zeros(), id).unwrap();
    let m2 = b.add_marker("hub_2", gear_2, Vec3::zeros(), id).unwrap();
    let bearing_1 = b.revolute("bearing_1", m1, ca1).unwrap();
    let bearing_2 = b.revolute("bearing_2", m2, ca2).unwrap();
    let mesh = b
        .gear(
            "mesh",
            GearPair {
                carrier_axis_1: ca1,
                gear_1: m1,
                carrier_axis_2: ca2,
                gear_2: m2,
                pitch_point_b,
            },
        )
        .unwrap();
    SpurPair {
        markers: [ca1, ca2, m1, m2],
        bearing_1,
        bearing_2,
        mesh,
    }
}
