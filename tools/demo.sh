#!/usr/bin/env bash
# The main job on a bundled scan, from a fresh Debian machine: installs what is
# missing, builds, makes scans with fclass's own scanner and object generator (seeded,
# so always the same scans: a four-legged chair, the same design missing a leg, a
# mug), then classifies each one. Pictures and JSON go to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh >/dev/null
bin=build/tools
out=out/demo
mkdir -p "$out"

echo "== fclass-check: the bundled class and design-pattern files"
"$bin/fclass-check"

echo "== fclass synth: three scans made by the virtual Kinect (seed 7)"
"$bin/fclass" synth tools/recipes/chair_four_legs.yaml tools/recipes/chair_missing_leg.yaml \
  tools/recipes/mug_cylindrical.yaml --out "$out" --count 1 --seed 7 --quiet \
  --contact-sheet "$out/contact_sheet.png"

for scan in chair_four_legs_000 chair_missing_leg_000 mug_cylindrical_000; do
  echo
  echo "== fclass classify $out/$scan.pcd"
  "$bin/fclass" segment "$out/$scan.pcd" --png "$out/$scan.segments.png" >/dev/null
  "$bin/fclass" classify "$out/$scan.pcd" --trace "$out/$scan.trace.json"
done
echo
echo "pictures: $out/contact_sheet.png, $out/*.segments.png; search traces: $out/*.trace.json"
