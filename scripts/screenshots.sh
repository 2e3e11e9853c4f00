#!/usr/bin/env bash
# Regenerate the README's screenshots: docs/<scene>.png for every scene, each showing the
# default layout at the last frame of a default run.
#
# Needs a Rerun 0.36.3 viewer that can take headless screenshots. It uses $RERUN_CLI when
# set, else ../shared/tools/rerun-cli when present (our team's wrapper), else `rerun` on PATH
# (pip install rerun-sdk==0.36.3; headless rendering also needs Mesa's software Vulkan,
# apt-get install mesa-vulkan-drivers).
set -euo pipefail
cd "$(dirname "$0")/.."
viewer=${RERUN_CLI:-}
if [[ -z $viewer && -x ../shared/tools/rerun-cli ]]; then viewer=../shared/tools/rerun-cli; fi
viewer=${viewer:-rerun}
cargo build --release --quiet
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scene in $(target/release/discs list | cut -d' ' -f1); do
  target/release/discs "$scene" --open-at-end --quiet --save "$work/$scene.rrd" 2>/dev/null
  "$viewer" "$work/$scene.rrd" --headless --window-size 1280x720 --screenshot-to "docs/$scene.png" >/dev/null 2>&1
  echo "docs/$scene.png"
done
# The integrator comparison, the natural view of energy drift.
target/release/discs compare orbit --open-at-end --quiet --save "$work/compare-orbit.rrd" 2>/dev/null
"$viewer" "$work/compare-orbit.rrd" --headless --window-size 1280x720 --screenshot-to docs/compare-orbit.png >/dev/null 2>&1
echo docs/compare-orbit.png
