//! What one inverse-dynamics step of the expander costs, in operations (not
//! time): one numeric factorisation, and with the predictor's history full,
//! two solves (velocities, accelerations) and two evaluations (position
//! level, gamma) in nearly every step, the prediction itself meeting the
//! assembly tolerance. A weaker predictor shows here as chord corrections.

#[path = "../benches/support/expander_case.rs"]
mod expander_case;

use multibody::analysis::{inverse_dynamics_step, AssemblyOptions};
use multibody::kkt::KktStrategy;

#[test]
fn expander_step_is_one_factorisation_and_two_solves() {
    let (ex, mut state, mut ws, dt) = expander_case::assembled(KktStrategy::default());
    let m = &ex.model;
    let opts = AssemblyOptions::default();
    // Five steps fill the history; then two revolutions.
    for k in 1..=5 {
        inverse_dynamics_step(m, &mut state, &mut ws, k as f64 * dt, &opts).unwrap();
    }
    let before = ws.stats();
    let steps = 720;
    let mut corrected = 0;
    for k in 6..6 + steps {
        let sol = inverse_dynamics_step(m, &mut state, &mut ws, k as f64 * dt, &opts).unwrap();
        let report = sol.assembly().unwrap();
        corrected += usize::from(report.iterations > 0);
        assert!(
            report.iterations <= 1,
            "step {k}: {} corrections",
            report.iterations
        );
    }
    let after = ws.stats();
    assert_eq!(after.factorizations - before.factorizations, steps);
    // Each correction adds one solve and one evaluation.
    assert_eq!(after.solves - before.solves, 2 * steps + corrected);
    assert_eq!(
        after.evaluations - before.evaluations,
        2 * steps + corrected
    );
    assert!(
        corrected * 20 <= steps,
        "{corrected} of {steps} steps needed a correction"
    );
}
