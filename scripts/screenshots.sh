#!/usr/bin/env bash
# Regenerate the README's and the guide's screenshots: docs/<scene>.png for every scene, each
# showing the default layout at the last frame of a default run, then a comparison, a dt
# sweep, a scene file, a settled pile, the gas's thermodynamics and the lecture's chapters.
#
# SIZE=1920x1080 OUT=/tmp/shots scripts/screenshots.sh shoots the same at another window
# size into another directory, to check that no legend or label covers another there too.
#
# Needs a Rerun 0.36.3 viewer that can take headless screenshots. It uses $RERUN_SHOT when set,
# else ../shared/tools/rerun-shot when present: it waits 20 s for the viewer's notification
# toasts to fade and then asks the running viewer for the screenshot, so the plots are not
# covered. Without it, it falls back to $RERUN_CLI, ../shared/tools/rerun-cli or `rerun` on
# PATH with --screenshot-to, which shoots at once, toasts and all (pip install
# rerun-sdk==0.36.3; headless rendering also needs Mesa's software Vulkan,
# apt-get install mesa-vulkan-drivers).
set -euo pipefail
cd "$(dirname "$0")/.."
shot=${RERUN_SHOT:-}
if [[ -z $shot && -x ../shared/tools/rerun-shot ]]; then shot=../shared/tools/rerun-shot; fi
viewer=${RERUN_CLI:-}
if [[ -z $viewer && -x ../shared/tools/rerun-cli ]]; then viewer=../shared/tools/rerun-cli; fi
viewer=${viewer:-rerun}
size=${SIZE:-1400x800}
out=${OUT:-docs}
mkdir -p "$out"
# shoot FILE.rrd OUT.png
shoot() {
  if [[ -n $shot ]]; then
    "$shot" "$1" "$2" "$size" 20 >/dev/null 2>&1
  else
    "$viewer" "$1" --headless --window-size "$size" --screenshot-to "$2" >/dev/null 2>&1
  fi
}
cargo build --release --quiet
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scene in $(target/release/discs list | cut -d' ' -f1); do
  target/release/discs "$scene" --open-at-end --quiet --save "$work/$scene.rrd" 2>/dev/null
  shoot "$work/$scene.rrd" "$out/$scene.png"
  echo "$out/$scene.png"
done
# The integrator comparison, the natural view of energy drift.
target/release/discs compare orbit --open-at-end --quiet --save "$work/compare-orbit.rrd" 2>/dev/null
shoot "$work/compare-orbit.rrd" "$out/compare-orbit.png"
echo "$out/compare-orbit.png"
# A scene file with labelled discs.
target/release/discs run scenes/billiard-break.toml --open-at-end --quiet --save "$work/billiard-break.rrd" 2>/dev/null
shoot "$work/billiard-break.rrd" "$out/billiard-break.png"
echo "$out/billiard-break.png"
# A settled inelastic pile, its sleeping discs dimmed.
target/release/discs collisions --restitution 0.5 --n 2000 --open-at-end --quiet --save "$work/pile-asleep.rrd" 2>/dev/null
shoot "$work/pile-asleep.rrd" "$out/pile-asleep.png"
echo "$out/pile-asleep.png"
# Equal discs at 30% cover: the thermodynamics tab, Z from the virial and the walls.
target/release/discs gas --n 10000 --radius-ratio 1 --area-fraction 0.3 --open-at-end --quiet --save "$work/gas-thermo.rrd" 2>/dev/null
shoot "$work/gas-thermo.rrd" "$out/gas-thermo.png"
echo "$out/gas-thermo.png"
# A dt sweep: the work-precision charts below the boxes.
target/release/discs compare orbit --dt 0.002,0.001,0.0005 --open-at-end --quiet --save "$work/compare-sweep.rrd" 2>/dev/null
shoot "$work/compare-sweep.rrd" "$out/compare-sweep.png"
echo "$out/compare-sweep.png"
# The lecture, a chapter at a time.
for chapter in 1 2 3 4; do
  target/release/discs lecture --chapter "$chapter" --save "$work/lecture-$chapter.rrd" >/dev/null
  shoot "$work/lecture-$chapter.rrd" "$out/lecture-$chapter.png"
  echo "$out/lecture-$chapter.png"
done
# A dilute elastic gas under gravity: its heights on the barometric law.
target/release/discs collisions --n 1000 --radius-ratio 1 --area-fraction 0.005 --speed 10 --duration 30 --open-at-end --quiet --save "$work/granular.rrd" 2>/dev/null
shoot "$work/granular.rrd" "$out/granular.png"
echo "$out/granular.png"
