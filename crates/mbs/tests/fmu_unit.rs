//! A model file as a co-simulation unit (`mbs fmu`): the machine the FMU's
//! library advances against `mbs run` of the same file (the slider-crank
//! turned by a torque, examples/models/slider_crank_fmu.toml), its inputs
//! against the file's own constant force, the energy balance across a step
//! in the input, and the `[fmu]` table's faults at their field paths.

use mbs::fmu::machine::ModelMachine;
use mbs::Format;

const FILE: &str = include_str!("../../../examples/models/slider_crank_fmu.toml");
const END: f64 = 0.5;
const STEPS: usize = 500;

/// The rows of `mbs run` of `text`'s first analysis, with its columns.
fn run_rows(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let file = mbs::parse(text, Format::Toml).unwrap();
    let results = mbs::run::run_all(&file, &mut |_, _, _| {}).unwrap();
    let r = &results[0];
    let n = r.columns.len();
    (
        r.columns.clone(),
        r.values.chunks(n).map(<[f64]>::to_vec).collect(),
    )
}

fn machine(text: &str, parameters: &[(String, f64)], inputs: &[f64]) -> ModelMachine {
    ModelMachine::new(text, Format::Toml, parameters, inputs).unwrap()
}

#[test]
fn one_call_to_the_end_takes_the_steps_of_mbs_run_and_ends_on_its_last_row() {
    let (_, rows) = run_rows(FILE);
    let mut m = machine(FILE, &[], &[0.2]);
    assert_eq!(m.row(), rows[0].as_slice(), "the start row");
    m.advance_to(END).unwrap();
    assert_eq!(m.row(), rows[STEPS].as_slice(), "bit for bit at the end");
}

/// The largest difference of any output from the run's, over every 1 ms
/// communication point, relative to that column's range over the run.
fn worst_over_points(m: &mut ModelMachine, columns: &[String], rows: &[Vec<f64>]) -> f64 {
    let spec = m.file().fmu.clone().unwrap();
    let index: Vec<usize> = spec
        .outputs
        .iter()
        .map(|o| columns.iter().position(|c| c == o).unwrap())
        .collect();
    let range: Vec<f64> = index
        .iter()
        .map(|&c| {
            let (lo, hi) = rows.iter().fold((f64::MAX, f64::MIN), |(lo, hi), r| {
                (lo.min(r[c]), hi.max(r[c]))
            });
            (hi - lo).max(1e-300)
        })
        .collect();
    let mut worst = 0.0f64;
    for (k, row) in rows.iter().enumerate().skip(1) {
        m.advance_to(k as f64 * END / STEPS as f64).unwrap();
        assert!((m.time() - row[0]).abs() <= 1e-15, "time at point {k}");
        for (j, &c) in index.iter().enumerate() {
            if columns[c] == "energy_balance_j" {
                continue; // constant; its drift is checked on its own
            }
            worst = worst.max((m.output(j) - row[c]).abs() / range[j]);
        }
    }
    worst
}

#[test]
fn every_communication_point_matches_mbs_run_to_the_integrator_s_accuracy() {
    // The unit restarts the integrator at each point (with the analysis's
    // first step), the run steps across them: at rtol 1e-10 the two agree
    // to 7e-9 of each output's range (measured); 1e-7 leaves
    // room for another platform's rounding and fails on any error of
    // state, inputs or time.
    let (columns, rows) = run_rows(FILE);
    let mut m = machine(FILE, &[], &[0.2]);
    let worst = worst_over_points(&mut m, &columns, &rows);
    println!("worst output difference over 500 points: {worst:.2e} of its range");
    assert!(worst <= 1e-7, "{worst:e}");
    assert!(
        m.output(1) > 20.0,
        "the torque speeds the crank up: {}",
        m.output(1)
    );
}

#[test]
fn an_input_acts_as_the_file_s_constant_force_of_that_value() {
    // The input 0.5 N m on a file that says 0.2, against the file that
    // says 0.5: the file's law and the input's load give the same run.
    let edited = FILE.replacen("torque = [0.0, 0.0, 0.2]", "torque = [0.0, 0.0, 0.5]", 1);
    assert_ne!(edited, FILE);
    let (_, rows) = run_rows(&edited);
    let mut m = machine(FILE, &[], &[0.5]);
    m.advance_to(END).unwrap();
    assert_eq!(m.row(), rows[STEPS].as_slice());
}

#[test]
fn a_parameter_acts_as_mbs_run_set_of_it() {
    let file = mbs::parse_with(FILE, Format::Toml, &["parameters.slider_mass=0.6".into()]).unwrap();
    let results = mbs::run::run_all(&file, &mut |_, _, _| {}).unwrap();
    let n = results[0].columns.len();
    let last = &results[0].values[STEPS * n..];
    let mut m = machine(FILE, &[("slider_mass".into(), 0.6)], &[0.2]);
    m.advance_to(END).unwrap();
    assert_eq!(m.row(), last);
    let mut default = machine(FILE, &[], &[0.2]);
    default.advance_to(END).unwrap();
    assert_ne!(default.row(), last, "the parameter changes the run");
}

#[test]
fn a_step_in_the_torque_keeps_the_energy_balance_and_changes_the_speed_as_its_work() {
    // kinetic + potential - applied work - driver work: constant for an
    // exact solution, whatever the torque does; the applied work is the
    // torque times the crank angle turned, each piece at its own torque.
    let mut m = machine(FILE, &[], &[0.2]);
    let balance0 = m.output(4);
    let angle0 = m.output(0);
    m.advance_to(0.25).unwrap();
    let angle1 = m.output(0);
    m.set_inputs(&[1.5]).unwrap();
    assert_eq!(m.output(0), angle1, "setting an input moves nothing");
    m.advance_to(END).unwrap();
    let angle2 = m.output(0);
    let balance = m.output(4);
    let row = m.row().to_vec();
    let (columns, _) = run_rows(FILE);
    let work = row[columns.iter().position(|c| c == "applied_work_j").unwrap()];
    let expected = 0.2 * (angle1 - angle0) + 1.5 * (angle2 - angle1);
    assert!(
        (work - expected).abs() <= 1e-9 * expected.abs(),
        "work {work} against {expected}"
    );
    assert!(
        (balance - balance0).abs() <= 1e-8 * work.abs(),
        "balance drift {}",
        balance - balance0
    );
}

#[test]
fn bad_inputs_and_backward_times_are_errors() {
    let mut m = machine(FILE, &[], &[0.2]);
    let e = m.set_inputs(&[f64::NAN]).unwrap_err().to_string();
    assert!(e.contains("drive_torque_nm") && e.contains("finite"), "{e}");
    assert_eq!(m.inputs(), &[0.2]);
    m.advance_to(0.01).unwrap();
    let e = m.advance_to(0.005).unwrap_err().to_string();
    assert!(e.contains("time only runs forward"), "{e}");
    let e = ModelMachine::new(FILE, Format::Toml, &[("slider_mass".into(), -1.0)], &[0.2])
        .unwrap_err()
        .to_string();
    assert!(e.contains("bodies[2].mass"), "{e}");
}

#[test]
fn an_integration_failure_is_an_error_naming_the_analysis() {
    let limited = FILE.replacen(
        "integrator = { method = \"dormand_prince\", rtol = 1e-10 }",
        "integrator = { method = \"dormand_prince\", rtol = 1e-10 }\nmax_steps = 20",
        1,
    );
    let mut m = machine(&limited, &[], &[0.2]);
    let e = m.advance_to(END).unwrap_err().to_string();
    assert!(e.starts_with("analyses[0] ('run')"), "{e}");
}

/// The message of checking `text` (build, analyses, [fmu]).
fn check_error(text: &str) -> String {
    let file = match mbs::parse(text, Format::Toml) {
        Ok(f) => f,
        Err(e) => return e.to_string(),
    };
    match mbs::check::check(&file) {
        Ok(_) => "no error".into(),
        Err(e) => e.to_string(),
    }
}

fn edit(from: &str, to: &str) -> String {
    assert_eq!(FILE.matches(from).count(), 1, "{from:?} must occur once");
    FILE.replacen(from, to, 1)
}

#[test]
fn the_fmu_table_s_faults_are_named_at_their_field_paths() {
    assert_eq!(check_error(FILE), "no error");
    let cases = [
        (
            edit("force = \"drive\"", "force = \"motor\""),
            "fmu.inputs[0].force: no force named \"motor\"; forces are: drive",
        ),
        (
            edit("component = \"torque_z\"", "component = \"torque_w\""),
            "fmu.inputs[0].component: unknown variant `torque_w`",
        ),
        (
            edit("    \"slide.force_world_y_n\",\n", "    \"slide.force_world_q_n\",\n"),
            "fmu.outputs[3]: no column \"slide.force_world_q_n\" in the table of analysis \"run\"",
        ),
        (
            edit("    \"energy_balance_j\",\n", "    \"slider.position_world_x_m\",\n"),
            "fmu.outputs[4]: \"slider.position_world_x_m\" is already the name of fmu.outputs[2]",
        ),
        (
            edit("name = \"drive_torque_nm\"", "name = \"slider.position_world_x_m\""),
            "fmu.outputs[2]: \"slider.position_world_x_m\" is already the name of fmu.inputs[0].name",
        ),
        (
            edit("analysis = \"run\"\n", "analysis = \"walk\"\n"),
            "fmu.analysis: no analysis named \"walk\"; analyses are: run",
        ),
        (
            edit("type = \"forward_dynamics\"", "type = \"inverse_dynamics\"")
                .replacen("integrator = { method = \"dormand_prince\", rtol = 1e-10 }\n", "", 1),
            "fmu.analysis: \"run\" is an analysis of type inverse_dynamics",
        ),
        (
            edit("outputs = [\n", "unknown = 1\noutputs = [\n"),
            "unknown field `unknown`",
        ),
    ];
    for (text, expected) in cases {
        let got = check_error(&text);
        assert!(
            got.contains(expected),
            "expected {expected:?}\n     got {got:?}"
        );
    }
}
