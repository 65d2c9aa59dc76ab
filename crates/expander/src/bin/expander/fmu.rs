//! `expander fmu`: the free-running expander (or, with `--imposed-speed`,
//! the expander held at a speed given) as an FMI 3.0 co-simulation unit. The archive carries the shared library built beside this program
//! by the workspace's `cargo build --release` (`crates/fmu`), found next to
//! the executable, so that the unit and the program are of one build.

use crate::{load_params, say, FmuArgs};
use expander::error::ExpanderError;
use expander::fmu::{
    archive, instantiation_token, library_file_name, model_description, model_description_fmi2,
    platform, platform_fmi2, variables, ShaftInput, MODEL_IDENTIFIER, PARAMS_RESOURCE,
    SHAFT_INPUT_RESOURCE,
};
use expander::report::files::write_atomic;
use std::path::PathBuf;

/// The library's name as cargo builds it (`libranotor_fmu.so`).
const LIBRARY: &str = "ranotor_fmu";

pub(crate) fn fmu(args: &FmuArgs) -> Result<(), ExpanderError> {
    crate::file_path(&args.out, "expander.fmu")?;
    let params = load_params(args.params.as_deref())?;
    params.validate()?;
    let library_path = library_path()?;
    let library = std::fs::read(&library_path).map_err(|source| ExpanderError::Io {
        path: library_path.clone(),
        source,
    })?;
    let shaft = if args.imposed_speed {
        ShaftInput::ImposedSpeed
    } else {
        ShaftInput::LoadTorque
    };
    let text = params.to_toml_string()?;
    let token = instantiation_token(shaft, &text);
    let vars = variables(&params, shaft)?;
    let (description, platform) = match args.fmi_version {
        2 => (
            model_description_fmi2(&vars, &token, shaft),
            platform_fmi2()?,
        ),
        _ => (model_description(&vars, &token, shaft), platform()?),
    };
    let bytes = archive(
        &description,
        platform,
        MODEL_IDENTIFIER,
        &library,
        &[
            (PARAMS_RESOURCE, text.as_bytes()),
            (SHAFT_INPUT_RESOURCE, shaft.name().as_bytes()),
        ],
    )?;
    write_atomic(&args.out, &bytes)?;
    say(&format!(
        "{}: FMI {}.0 co-simulation, {} as input, {} variables ({} parameters)\n",
        args.out.display(),
        args.fmi_version,
        shaft.name().replace('_', " "),
        // 3.0 declares the time as a variable, 2.0 does not.
        vars.len() + usize::from(args.fmi_version == 3),
        vars.iter()
            .filter(|v| v.causality == expander::fmu::Causality::Parameter)
            .count()
    ))
}

/// The shared library next to this executable (or, for a test binary in
/// `deps/`, one folder up), with the command that builds it when absent.
fn library_path() -> Result<PathBuf, ExpanderError> {
    let exe = std::env::current_exe().map_err(|source| ExpanderError::Io {
        path: PathBuf::from("(this program)"),
        source,
    })?;
    let name = library_file_name(LIBRARY);
    let dirs = exe
        .parent()
        .into_iter()
        .flat_map(|d| [d.to_path_buf(), d.join("..")]);
    let mut tried = Vec::new();
    for dir in dirs {
        let p = dir.join(&name);
        if p.is_file() {
            return Ok(p);
        }
        tried.push(p.display().to_string());
    }
    Err(ExpanderError::Output(format!(
        "the FMU's shared library {name} is not next to this program (looked for {}): build it \
         with `cargo build --release -p ranotor-fmu` (a plain `cargo build --release` builds it too)",
        tried.join(", ")
    )))
}
