#!/usr/bin/env bash
# A model file's FMU (`mbs fmu`) in an importer nobody here wrote: FMPy
# from the package index validates the slider-crank turned by a torque
# (examples/models/slider_crank_fmu.toml), simulates it against `mbs run`
# of the same file, and feeds it bad values (scripts/checks/fmu_model.py
# says what each comparison holds to, and why).
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/venv.sh
python_env fmu fmpy
# The default members (mbs and the FMU's library among them), as every
# check builds them: one feature set, one build.
cargo build --release -q
work=$(mktemp -d)
trap 'rm -rf "${work}"' EXIT
python scripts/checks/fmu_model.py target/release/mbs examples/models/slider_crank_fmu.toml "${work}"
