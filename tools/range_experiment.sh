#!/usr/bin/env bash
# Robustness to range (issue 18): the same procedural furniture seen from the same
# directions at several distances by the Kinect model (`fclass synth --distance`), each
# scan classified with every class. Prints, per recipe and distance, the scans whose
# classification is the recipe's expected class, and the total per distance.
#
# Beds are left out by default: at 1.5 m a 2 m bed does not fit in a Kinect's 57-degree
# field of view (1.6 m wide at that range).
#
# Usage: tools/range_experiment.sh [OUT_DIR]
# Environment: FCLASS (the fclass binary, default build/tools/fclass), SEED (default 1),
# COUNT (scans per recipe and distance, default 10), DISTANCES (m, default "1.5 2.5 3.5"),
# RECIPES (default: the valid chairs, stools, sofas and tables of tools/recipes).
set -euo pipefail
cd "$(dirname "$0")/.."
fclass=${FCLASS:-build/tools/fclass}
out=${1:-range_experiment}
if [ ! -x "$fclass" ]; then
  echo "range_experiment: $fclass not found; build first (tools/build.sh) or set FCLASS" >&2
  exit 2
fi
distances=${DISTANCES:-1.5 2.5 3.5}
recipes=${RECIPES:-chair_four_legs chair_three_legs chair_star_base stool sofa_blob table}
files=()
for r in $recipes; do files+=("tools/recipes/$r.yaml"); done
mkdir -p "$out"
for d in $distances; do
  rm -rf "$out/$d" && mkdir -p "$out/$d"
  "$fclass" synth "${files[@]}" --out "$out/$d" --count "${COUNT:-10}" --seed "${SEED:-1}" \
    --distance "$d" --quiet > /dev/null
  "$fclass" batch "$out/$d/manifest.csv" --jobs 2 --no-timing --out "$out/$d/result.jsonl" \
    > /dev/null 2> "$out/$d/batch.log" || { cat "$out/$d/batch.log" >&2; exit 1; }
done
python3 - "$out" $distances <<'PY'
import collections, json, sys

out, distances = sys.argv[1], sys.argv[2:]
right = collections.defaultdict(lambda: [0, 0])
recipes = []
for d in distances:
    for line in open(f"{out}/{d}/result.jsonl"):
        l = json.loads(line)
        recipe = l["file"].rsplit("/", 1)[-1].rsplit("_", 1)[0]
        if recipe not in recipes:
            recipes.append(recipe)
        right[recipe, d][0] += l["classification"] == l["expected"]
        right[recipe, d][1] += 1
print("recipe | " + " | ".join(f"{d} m" for d in distances))
print("---" + " | ---" * len(distances))
for r in recipes:
    print(r + " | " + " | ".join("%d/%d" % tuple(right[r, d]) for d in distances))
totals = []
for d in distances:
    ok = sum(right[r, d][0] for r in recipes)
    n = sum(right[r, d][1] for r in recipes)
    totals.append(f"{ok}/{n} ({100 * ok / max(n, 1):.0f} %)")
print("all | " + " | ".join(totals))
PY
