#!/usr/bin/env bash
# The table of docs/performance.md "Speed where the user waits", as the user
# meets it: the release `expander` command's wall time for each task, its
# files written into a scratch directory (removed at the end), one run each.
# The criterion benches (cargo bench --bench speed_*) time the same work
# through the library, repeatedly; this is the command line's view of it.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -p expander --bin expander
exe=target/release/expander
scratch=$(mktemp -d)
trap 'rm -rf "${scratch}"' EXIT
# An arithmetic expression, to two decimals.
calc() {
    awk "BEGIN { printf \"%.2f\", $1 }"
}
# Wall time [s] of one command, its output kept in ${scratch}/last.txt.
run() {
    local start end
    start=$(date +%s.%N)
    if ! "${exe}" "$@" >"${scratch}/last.txt" 2>&1; then
        echo "error: expander $* failed:" >&2
        cat "${scratch}/last.txt" >&2
        exit 1
    fi
    end=$(date +%s.%N)
    calc "${end} - ${start}"
}
counterweight=(optimize --rpm 6000 --no-steam --counterweights 1
    --minimize shaft_bearing_moment_peak_nm
    --vary 'bodies.counterweights[0].mass_kg=0:2'
    --vary 'bodies.counterweights[0].angle_deg=-90:90')
sweep900=(sweep --vary operation.speed_rpm=1000:6000:100 --vary operation.filling_deg=10:90:9)
sweep33=(sweep --vary operation.speed_rpm=1000:6000:11 --vary operation.filling_deg=15,45,90)
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
t2=$(run "${sweep900[@]}" --threads 2 --out "${scratch}/s2")
t1=$(run "${sweep900[@]}" --threads 1 --out "${scratch}/s1")
echo "sweep, 900 revolutions: ${t2} s on 2 threads ($(calc "900 / ${t2}") revolutions/s), ${t1} s on one ($(calc "${t1} / ${t2}")x)"
te=$(run "${counterweight[@]}" --out "${scratch}/oe")
le=$(tail -n 1 "${scratch}/last.txt")
td=$(run "${counterweight[@]}" --gradient differences --out "${scratch}/od")
ld=$(tail -n 1 "${scratch}/last.txt")
echo "optimize, exact gradients: ${te} s (${le})"
echo "optimize, differences: ${td} s (${ld})"
tp=$(run paper --out "${scratch}/paper")
ts=$(run "${sweep33[@]}" --out "${scratch}/s33")
tn=$(run sensitivity --rpm 6000 --out "${scratch}/sens")
to=$(run "${counterweight[@]}" --out "${scratch}/o")
echo "design study: paper ${tp} s + 33-case sweep ${ts} s + sensitivity ${tn} s + optimize ${to} s = $(calc "${tp} + ${ts} + ${tn} + ${to}") s"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
