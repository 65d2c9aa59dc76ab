#!/usr/bin/env bash
# The expander beside Exudyn 1.13.6 (examples/exudyn_side_by_side.py): makes
# the virtual environment target/venvs/exudyn (Exudyn and numpy from the
# package index), builds the expander command and our half of the
# comparison, and runs it; arguments go to the script (--rpm, --steps,
# --repeats, --rounds, --solver). A measurement, not a check: without
# Exudyn it is skipped with a message.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/lib/venv.sh
if ! python_env exudyn "exudyn==1.13.6" numpy; then
    echo "skipped: Exudyn 1.13.6 does not install here (python3 with venv and pip, and the package index, are needed)" >&2
    exit 0
fi
cargo build --release -p expander --bin expander
cargo build --release --example side_by_side
exec python examples/exudyn_side_by_side.py "$@"
