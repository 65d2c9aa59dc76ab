#!/usr/bin/env bash
# The expander's FMUs (`expander fmu`, `expander fmu --imposed-speed`) in
# an importer nobody here wrote: FMPy from the package index validates
# them, simulates the free-running one with steps in the load torque and
# the admission pressure against `expander free --inputs` and the
# imposed-speed one at a constant speed against `expander run`, and feeds
# them bad values (scripts/checks/fmu_check.py and fmu_imposed_check.py say
# what each comparison holds to, and why).
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/venv.sh
python_env fmu fmpy
# The default members (the expander and the FMU's library among them), as
# every check builds them: one feature set, one build.
cargo build --release -q
work=$(mktemp -d)
trap 'rm -rf "${work}"' EXIT
python scripts/checks/fmu_check.py target/release/expander "${work}"
python scripts/checks/fmu_imposed_check.py target/release/expander "${work}"
