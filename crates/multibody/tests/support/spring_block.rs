//! A block of 1 kg on a prismatic joint along world z, held by a
//! spring-damper of stiffness `omega^2` and damping `2 zeta omega` [per kg]
//! to a ground point `reach` below its rest height: `u'' = -omega^2 u -
//! 2 zeta omega u'` for its height u above the rest, exactly linear (the
//! spring stays along the joint) while |u| < reach.
#![allow(dead_code)]

use multibody::{Body, BodyId, ForceElement, ModelBuilder, Rot, Vec3};

/// The builder (other elements may be added) and the block, released at
/// rest `amplitude` above the rest height `rest` [m].
pub fn spring_block(
    omega: f64,
    zeta: f64,
    rest: f64,
    amplitude: f64,
    reach: f64,
) -> (ModelBuilder, BodyId) {
    let m = 1.0;
    let mut b = ModelBuilder::named("spring block");
    let block = b
        .add_body(
            Body::new("block", m, [0.01, 0.01, 0.01])
                .at(Vec3::new(0.0, 0.0, rest + amplitude), Rot::identity()),
        )
        .unwrap();
    let on_block = b
        .add_marker("on_block", block, Vec3::zeros(), Rot::identity())
        .unwrap();
    let rail = b
        .add_marker("rail", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let anchor = b
        .add_marker(
            "anchor",
            b.ground(),
            Vec3::new(0.0, 0.0, -reach),
            Rot::identity(),
        )
        .unwrap();
    b.prismatic("slide", on_block, rail).unwrap();
    b.add_force(
        "spring",
        ForceElement::SpringDamper {
            marker_i: on_block,
            marker_j: anchor,
            stiffness: m * omega * omega,
            damping: 2.0 * zeta * m * omega,
            free_length: reach + rest,
        },
    )
    .unwrap();
    (b, block)
}
