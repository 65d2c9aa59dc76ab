#!/usr/bin/env bash
# The 3-D animations: every .glb the Rust tests wrote (target/tmp/animation/)
# and the acceptance runs write passes the Khronos glTF validator with 0
# errors and 0 warnings; the pages open offline in headless Chromium and
# show the tracked marker (the slider-crank's crank pin, the expander's
# piston 1 in a revolution and in a free run) where the run's table puts
# it; the viewer bundle inlined in the pages is the build of its lock file. Installs the npm packages of its
# lock files, and Debian's chromium when run as root. About a minute warm.
# Usage: scripts/checks/animation.sh [SCREENSHOT_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
here=scripts/checks/animation
viewer=crates/animation/viewer
missing() { echo "animation check: needs $1" >&2; exit 1; }

command -v node >/dev/null && command -v npm >/dev/null || missing "node and npm (Debian: apt-get install nodejs npm)"
if [ ! -x /usr/bin/chromium ]; then
    if [ "$(id -u)" = 0 ]; then
        echo "animation check: installing Debian's chromium"
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null \
            || missing "Debian's chromium (apt-get install chromium failed)"
    else
        missing "Debian's chromium at /usr/bin/chromium (apt-get install chromium, as root)"
    fi
fi
(cd "$here" && npm ci --no-audit --no-fund --silent) || missing "the npm packages of $here/package-lock.json"
(cd "$viewer" && npm ci --no-audit --no-fund --silent) || missing "the npm packages of $viewer/package-lock.json"

# The committed bundle is what its lock file builds.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$viewer" && npx --no-install esbuild src/viewer.js --bundle --minify --format=iife --target=es2020 \
    --legal-comments=none --log-level=warning --outfile="$work/viewer.js")
cmp -s "$work/viewer.js" "$viewer/dist/viewer.js" \
    || { echo "animation check: $viewer/dist/viewer.js is not the build of its sources and lock file (run npm ci && npm run build there)" >&2; exit 1; }

# The default members, as every check builds them: one feature set, one build.
cargo build --release -q
out=target/animation-check
rm -rf "$out"
target/release/mbs run examples/models/slider_crank.toml --animate --animate-forces pivot --out "$out/sc" >/dev/null
target/release/expander run --rpm 2000 --fill 45 --animate --out "$out/anim" >/dev/null
target/release/expander free --fill 45 --revolutions 2 --animate --out "$out/free" >/dev/null
[ -d target/tmp/animation ] || echo "animation check: no .glb of the Rust tests (run cargo test first); checking the acceptance runs' only"
node "$here/check.mjs" validate "$out" target/tmp/animation
shots=${1:-}
node "$here/check.mjs" page "$out/sc/animation.html" "$out/sc/turn.csv" slider-crank $shots
node "$here/check.mjs" page "$out/anim/animation.html" "$out/anim/n2000_fill45.csv" expander $shots
node "$here/check.mjs" page "$out/free/animation.html" "$out/free/free_fill45.csv" expander-free $shots
echo "animation check: passed"
