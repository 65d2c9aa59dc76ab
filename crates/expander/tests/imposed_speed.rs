//! The machine with its shaft speed imposed, at a constant speed, delivers
//! the torque of the constant-speed revolution (`expander run`) at the
//! revolution's angles, and after a change of speed its angle goes on from
//! where it was.

use expander::imposed_speed::{ImposedInputs, ImposedSpeedMachine};
use expander::revolution::run_revolution;
use expander::ExpanderParams;
use std::f64::consts::TAU;

fn params() -> ExpanderParams {
    let mut p = ExpanderParams::default();
    p.operation.filling_deg = Some(15.0);
    p.operation.speed_rpm = 3000.0;
    p.operation.steps_per_revolution = 180;
    p
}

#[test]
fn a_constant_speed_gives_the_revolution_torque() {
    let p = params();
    let rev = run_revolution(&p, |_, _| {}).unwrap();
    let omega = p.omega_rad_s();
    let steps = p.operation.steps_per_revolution;
    let dt = TAU / steps as f64 / omega;
    let mut m = ImposedSpeedMachine::new(&p).unwrap();
    let scale = rev
        .steps
        .iter()
        .map(|r| r.brake_torque_nm.abs())
        .fold(0.0, f64::max);
    let mut worst = 0.0f64;
    for (k, r) in rev.steps.iter().enumerate() {
        m.advance_to(k as f64 * dt).unwrap();
        let o = m.outputs();
        // Delivered to the load: the opposite of the brake's torque on the shaft.
        worst = worst.max((o.shaft_torque_nm + r.brake_torque_nm).abs() / scale);
        assert!(
            (o.shaft_angle_rad - r.phi_rad).abs() < 1e-9,
            "angle at step {k}"
        );
        assert!(
            (o.shaft_speed_rad_s / omega - 1.0).abs() < 1e-12,
            "speed at step {k}"
        );
    }
    // Both assemble the same configurations to the assembly's tolerance
    // (1e-10 of the size), from different predictions.
    assert!(worst < 1e-8, "torque differs by {worst:.3e} of the largest");
    // The torque is not flat: the comparison sees the revolution's shape.
    assert!(scale > 10.0);
}

#[test]
fn after_a_speed_change_the_angle_goes_on_at_the_new_speed() {
    let p = params();
    let omega = p.omega_rad_s();
    let mut m = ImposedSpeedMachine::new(&p).unwrap();
    m.advance_to(0.01).unwrap();
    let at_change = m.outputs().shaft_angle_rad;
    assert!((at_change - omega * 0.01).abs() < 1e-9);
    m.set_inputs(ImposedInputs {
        speed_rad_s: 0.5 * omega,
        ..m.inputs()
    })
    .unwrap();
    assert!((m.outputs().shaft_angle_rad - at_change).abs() < 1e-12);
    m.advance_to(0.02).unwrap();
    let o = m.outputs();
    assert!((o.shaft_angle_rad - (at_change + 0.5 * omega * 0.01)).abs() < 1e-9);
    assert!((o.shaft_speed_rad_s / (0.5 * omega) - 1.0).abs() < 1e-12);
    // At rest the shaft holds its angle.
    m.set_inputs(ImposedInputs {
        speed_rad_s: 0.0,
        ..m.inputs()
    })
    .unwrap();
    let held = m.outputs().shaft_angle_rad;
    m.advance_to(0.03).unwrap();
    assert!((m.outputs().shaft_angle_rad - held).abs() < 1e-12);
    assert!(m.outputs().shaft_speed_rad_s.abs() < 1e-12);
    // A negative speed is refused, naming the input; the machine keeps its own.
    let e = m
        .set_inputs(ImposedInputs {
            speed_rad_s: -1.0,
            ..m.inputs()
        })
        .unwrap_err();
    assert!(e.to_string().contains("imposed_speed_rad_s"), "{e}");
    assert_eq!(m.inputs().speed_rad_s, 0.0);
}
