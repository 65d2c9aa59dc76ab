//! The output callback of `simulate` returns a `Result`: it reads reactions
//! with `?`, a library error inside it stops the run and is returned, and a
//! value of the caller's own stops the run at the output that returned it.

use multibody::analysis::{simulate, ForwardOptions, Integrator};
use multibody::output::Frame;
use multibody::{MultibodyError, Rot, State, Vec3, Workspace};

mod support;

const M: f64 = 2.0;
const L: f64 = 0.8;
const J: f64 = 0.05;
const G: f64 = 9.81;

fn options() -> ForwardOptions {
    ForwardOptions {
        integrator: Integrator::Rk4 { step: 1e-3 },
        ..Default::default()
    }
}

/// The pin's force on the bob, read with `?` inside the callback, closes
/// Newton's law of the bob at every output: m a = m g + F.
#[test]
fn a_reaction_is_read_with_a_question_mark_inside_the_run() {
    let (model, _, pin) = support::pendulum(1.0, (M, L, J, G), |b| b);
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let times: Vec<f64> = (0..=10).map(|k| 0.05 * k as f64).collect();
    let mut outputs = 0;
    simulate(&model, &mut state, &mut ws, &options(), &times, |sol, _| {
        let f = sol.joint_reaction(pin, Frame::World)?.force_on_i;
        let a = sol.state().acceleration_w[0];
        let residual = M * a - M * Vec3::new(0.0, 0.0, -G) - f;
        assert!(
            residual.norm() <= 1e-9 * M * G,
            "t = {}: {residual:?}",
            sol.time()
        );
        outputs += 1;
        Ok(())
    })
    .unwrap();
    assert_eq!(outputs, times.len());
}

#[derive(Debug, PartialEq)]
struct Enough(usize);

impl std::fmt::Display for Enough {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "enough after {} outputs", self.0)
    }
}

impl std::error::Error for Enough {}

/// Returning a value of one's own stops the run at that output: no output
/// after it, the state left there, the value returned.
#[test]
fn a_value_of_the_callers_own_stops_the_run_where_it_was_returned() {
    let (model, _, _) = support::pendulum(1.0, (M, L, J, G), |b| b);
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let times: Vec<f64> = (0..=10).map(|k| 0.05 * k as f64).collect();
    let mut outputs = 0;
    let err = simulate(&model, &mut state, &mut ws, &options(), &times, |_, _| {
        outputs += 1;
        if outputs == 3 {
            return Err(MultibodyError::Stopped(Box::new(Enough(outputs))));
        }
        Ok(())
    })
    .unwrap_err();
    assert_eq!(outputs, 3);
    assert!((state.time - times[2]).abs() < 1e-12, "{}", state.time);
    match err {
        MultibodyError::Stopped(value) => {
            assert_eq!(*value.downcast::<Enough>().unwrap(), Enough(3));
        }
        other => panic!("expected Stopped, got {other:?}"),
    }
}

/// A library error inside the callback (a joint of another model) stops the
/// run at the first output and is returned as it is.
#[test]
fn a_library_error_inside_the_callback_is_the_runs_error() {
    let (model, _, _) = support::pendulum(1.0, (M, L, J, G), |b| b);
    let (other, _, other_pin) = support::pendulum(0.5, (M, L, J, G), |b| {
        b.at(Vec3::new(0.0, 0.0, -L), Rot::identity())
    });
    drop(other);
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let mut outputs = 0;
    let err = simulate(
        &model,
        &mut state,
        &mut ws,
        &options(),
        &[0.0, 0.1, 0.2],
        |sol, _| {
            outputs += 1;
            sol.joint_reaction(other_pin, Frame::World)?;
            Ok(())
        },
    )
    .unwrap_err();
    assert_eq!(outputs, 1);
    assert!(
        matches!(err, MultibodyError::ForeignObject { .. }),
        "{err:?}"
    );
}
