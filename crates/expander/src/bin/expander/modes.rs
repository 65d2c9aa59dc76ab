//! `expander modes`: the free-running machine's speed mode about its
//! operating speed.

use crate::{load_params, progress_bar, say, ModesArgs};
use expander::error::{short_number, ExpanderError};
use expander::report::files::OutputSet;
use expander::speed_mode::speed_mode;
use std::f64::consts::TAU;

pub(crate) fn modes(args: &ModesArgs) -> Result<(), ExpanderError> {
    let mut p = load_params(args.params.as_deref())?;
    if let Some(f) = args.fill {
        p.operation.filling_deg = Some(f);
    }
    p.validate()?;
    let rpm = args.rpm.unwrap_or(p.free_running.start_speed_rpm);
    let bar = progress_bar("speed mode (angles)".to_string(), args.angles);
    let mode = speed_mode(&p, rpm * TAU / 60.0, args.angles, |done, _| {
        bar.set_position(done as u64)
    });
    bar.finish_and_clear();
    let mode = mode?;
    let mut set = OutputSet::create(&args.out)?;
    let mut text = String::from(
        "phi_deg,inertia_kgm2,kinetic_inertia_kgm2,speed_rate_per_s,angle_stiffness_per_s2\n",
    );
    for s in &mode.samples {
        for (k, v) in [
            s.phi_deg,
            s.inertia_kgm2,
            s.kinetic_inertia_kgm2,
            s.rate_per_s,
            s.angle_stiffness_per_s2,
        ]
        .iter()
        .enumerate()
        {
            if k > 0 {
                text.push(',');
            }
            text.push_str(&short_number(*v, 17));
        }
        text.push('\n');
    }
    set.write("speed_mode.csv", text.as_bytes())?;
    let json = serde_json::to_vec_pretty(&mode)
        .map_err(|e| ExpanderError::Output(format!("speed_mode.json: {e}")))?;
    set.write("speed_mode.json", &json)?;
    set.commit()?;
    say(&format!(
        "speed mode about {} rpm: eigenvalue {:.6} 1/s (closed form {:.6}), time constant {} s, x{:.4} per revolution, mean inertia {:.6} kg m^2\n",
        short_number(rpm, 6),
        mode.eigenvalue_per_s,
        mode.closed_form_per_s,
        short_number(mode.time_constant_s, 6),
        mode.decay_per_revolution,
        mode.mean_inertia_kgm2
    ))
}
