//! A joint's outputs read together (`Solution::joint_outputs`, what a
//! revolution records: the reaction in the world frame, the relative motion
//! and the second marker's axis, from the kinematics the step's solve
//! evaluated) are the numbers of the three read one by one from the state
//! (`joint_reaction`, `relative_motion`, `State::marker_kin`), to the bit,
//! at every step and for every joint of the expander: its revolutes,
//! cylinders, spherical joints, the gear pair.

use multibody::analysis::{inverse_dynamics_over_time, InverseOverTimeOptions, UniformTimes};
use multibody::output::Frame;
use multibody::{State, Vec3, Workspace};
use std::f64::consts::TAU;

fn same(what: &str, a: &Vec3, b: &Vec3) {
    let bits = |v: &Vec3| [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()];
    assert_eq!(bits(a), bits(b), "{what}: {a:?} against {b:?}");
}

#[test]
fn joint_outputs_equal_each_output_read_alone_to_the_bit() {
    let mut p = expander::ExpanderParams::default();
    p.operation.filling_deg = Some(45.0);
    let omega = p.omega_rad_s();
    let ex = expander::build_expander(&p, expander::ShaftDrive::ConstantSpeed { omega }).unwrap();
    let m = &ex.model;
    let mut state = State::initial(m);
    let mut ws = Workspace::new(m).unwrap();
    let steps = 120;
    let times = UniformTimes {
        start: 0.0,
        step: TAU / omega / steps as f64,
        count: steps,
    };
    let mut compared = 0;
    inverse_dynamics_over_time(
        m,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions::default(),
        &times,
        |s| {
            let sol = s.solution();
            for id in m.joint_ids() {
                let name = &m.joint(id)?.name;
                let at = |what: &str| format!("step {}, joint {name}: {what}", s.index());
                let o = sol.joint_outputs(id)?;
                let r = sol.joint_reaction(id, Frame::World)?;
                let rel = sol.relative_motion(id)?;
                let axis = sol.state().marker_kin(m, m.joint(id)?.markers()[1])?.z_w();
                same(&at("force on i"), &o.reaction.force_on_i, &r.force_on_i);
                same(&at("torque on i"), &o.reaction.torque_on_i, &r.torque_on_i);
                same(&at("force on j"), &o.reaction.force_on_j, &r.force_on_j);
                same(&at("torque on j"), &o.reaction.torque_on_j, &r.torque_on_j);
                same(&at("point i"), &o.reaction.point_i_w, &r.point_i_w);
                same(&at("point j"), &o.reaction.point_j_w, &r.point_j_w);
                assert_eq!(o.reaction.unique, r.unique, "{}", at("uniqueness"));
                same(&at("slip velocity"), &o.motion.velocity_w, &rel.velocity_w);
                same(
                    &at("relative angular velocity"),
                    &o.motion.angular_velocity_w,
                    &rel.angular_velocity_w,
                );
                assert_eq!(
                    o.motion.axial_speed.to_bits(),
                    rel.axial_speed.to_bits(),
                    "{}",
                    at("axial speed")
                );
                assert_eq!(
                    o.motion.axial_rate.to_bits(),
                    rel.axial_rate.to_bits(),
                    "{}",
                    at("axial rate")
                );
                same(&at("axis"), &o.axis_j_w, &axis);
                compared += 1;
            }
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(compared, steps * m.joints().len());
}
