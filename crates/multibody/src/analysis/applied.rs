//! The applied forces' one evaluation, generic over the scalar: `f64` in
//! inverse and forward dynamics, dual numbers in sensitivities and in the
//! implicit tangent. Every force is a law ([`crate::force::DynForceLaw`])
//! acting at its sites: its markers' origins, then its bodies' centres of
//! mass. The caller makes the sites' frames in its own kinematics (plain,
//! seeded by parameters, or along tangent directions) and says where each
//! wrench goes.

use crate::force::{Force, ForceAt, ForceInput, LawScalar};
use crate::kinematics::{BodyKin, MarkerKin};
use crate::math::{Real, Vec3, V3};
use crate::model::{Model, MAX_CONSTRAINT_MARKERS};
use crate::state::State;

/// The frame of a body site: at the centre of mass, with the body's axes.
#[inline(always)]
pub(crate) fn body_site<S: Real>(body: BodyKin<S>) -> MarkerKin<S> {
    MarkerKin {
        body,
        arm_w: V3::zeros(),
        point_w: body.position_w,
        rot_wm: body.rot_wb,
    }
}

/// The number of sites of a force: its markers and its bodies.
#[inline(always)]
pub(crate) fn site_count(force: &Force) -> usize {
    force.law.markers().len() + force.law.bodies().len()
}

/// The moving body (its index) of each site of `force`, in order.
pub(crate) fn site_bodies<'a>(
    model: &'a Model,
    force: &'a Force,
) -> impl Iterator<Item = Option<usize>> + 'a {
    let markers = force
        .law
        .markers()
        .iter()
        .map(|id| model.markers[id.index()].body.moving());
    markers.chain(force.law.bodies().iter().map(|b| b.moving()))
}

/// Evaluates `force` in the scalar `S` on its sites' frames `frames`
/// (markers, then bodies as [`body_site`]), at `time`, with its parameters'
/// values `params`, and hands each wrench on a moving body to
/// `apply(body, site frame, force_w, torque_w)`: the world force and the
/// world torque about the body's centre of mass.
#[inline]
pub(crate) fn evaluate_force<S: LawScalar>(
    model: &Model,
    state: &State,
    force: &Force,
    frames: &[MarkerKin<S>],
    time: S,
    params: &[S],
    mut apply: impl FnMut(usize, &MarkerKin<S>, V3<S>, V3<S>),
) {
    let law = &*force.law;
    let markers = law.markers().len();
    let sites = site_count(force);
    let mut out = [ForceAt::<S>::default(); MAX_CONSTRAINT_MARKERS];
    let input = ForceInput {
        markers: &frames[..sites],
        time,
        params,
    };
    S::evaluate_law(law, &input, state, &mut out[..sites]);
    for (s, (body, (frame, w))) in site_bodies(model, force)
        .zip(frames.iter().zip(&out))
        .enumerate()
    {
        let Some(k) = body else { continue };
        // A body site has no arm: its torque is about the centre of mass.
        let torque_w = if s < markers {
            w.torque_w + frame.arm_w.cross(&w.force_w)
        } else {
            w.torque_w
        };
        apply(k, frame, w.force_w, torque_w);
    }
}

/// Accumulates the applied generalised forces into `q` (6 per body: world force
/// at the centre of mass, body-frame torque) including gravity and the
/// gyroscopic term -w x J w. `kin` must be the bodies' kinematics at `state`.
pub(crate) fn generalized_forces(
    model: &Model,
    state: &State,
    kin: &[BodyKin<f64>],
    q: &mut [f64],
) {
    let g = model.gravity_w();
    let apply = |q: &mut [f64], k: usize, f: Vec3, torque_w: Vec3| {
        let tb = kin[k].rot_wb.transpose() * torque_w;
        for a in 0..3 {
            q[6 * k + a] += f[a];
            q[6 * k + 3 + a] += tb[a];
        }
    };
    for (k, b) in model.bodies().iter().enumerate() {
        let w = state.angular_velocity_b[k];
        let gyro = -w.cross(&(b.inertia_b * w));
        let f = b.mass * g;
        q[6 * k..6 * k + 6].copy_from_slice(&[f.x, f.y, f.z, gyro.x, gyro.y, gyro.z]);
    }
    let mut frames = [MarkerKin {
        body: BodyKin::GROUND,
        arm_w: Vec3::zeros(),
        point_w: Vec3::zeros(),
        rot_wm: crate::math::Mat3::identity(),
    }; MAX_CONSTRAINT_MARKERS];
    let body = |k: Option<usize>| k.map_or(BodyKin::GROUND, |k| kin[k]);
    for force in model.forces() {
        let markers = force.law.markers();
        for (slot, id) in frames.iter_mut().zip(markers) {
            let m = &model.markers[id.index()];
            *slot = MarkerKin::new(body(m.body.moving()), &m.position_b, &m.rot_bm_matrix);
        }
        for (slot, b) in frames[markers.len()..].iter_mut().zip(force.law.bodies()) {
            *slot = body_site(body(b.moving()));
        }
        evaluate_force(
            model,
            state,
            force,
            &frames,
            state.time,
            &model.force_params[force.params.clone()],
            |k, _, f, torque_w| apply(q, k, f, torque_w),
        );
    }
}
