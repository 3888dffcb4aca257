#!/usr/bin/env bash
# The paper's clutter experiment (section 5.4, Table 2): the same chairs with 0, 1, 2, 3,
# 4, 5, 10, 15, 20, 30, 40, 50 sticks added around them (nested series: each step adds
# sticks to the previous step's scene; the view and the chair do not change), each
# classified with both search orders. Prints per step: chairs still accepted, primitive
# parts, expansions, recognizer calls and the classify stage's time (medians over the
# chairs), then linear fits of each against the number of sticks and the arbitrary /
# probabilistic work ratio at 20 sticks and more.
#
# Usage: tools/clutter_experiment.sh [OUT_DIR] [extra fclass batch options, e.g. --interleave]
# Environment: FCLASS (the fclass binary, default build/tools/fclass), SEED (default 11),
# COUNT (chairs, default 5), RECIPE (default tools/recipes/chair_four_legs.yaml),
# STEPS (default "0 1 2 3 4 5 10 15 20 30 40 50"), ONLY (classes verified, default chair;
# "all" for every class).
set -euo pipefail
cd "$(dirname "$0")/.."
fclass=${FCLASS:-build/tools/fclass}
out=${1:-clutter_experiment}
[ $# -gt 0 ] && shift
if [ ! -x "$fclass" ]; then
  echo "clutter_experiment: $fclass not found; build first (tools/build.sh) or set FCLASS" >&2
  exit 2
fi
steps=${STEPS:-0 1 2 3 4 5 10 15 20 30 40 50}
only=()
[ "${ONLY:-chair}" != all ] && only=(--only "${ONLY:-chair}")
mkdir -p "$out"
for n in $steps; do
  rm -rf "$out/$n" && mkdir -p "$out/$n"
  "$fclass" synth "${RECIPE:-tools/recipes/chair_four_legs.yaml}" --out "$out/$n" \
    --count "${COUNT:-5}" --seed "${SEED:-11}" --clutter "$n" --quiet > /dev/null
  for order in probabilistic arbitrary; do
    # one job: the classify times are not disturbed by a second worker
    "$fclass" batch "$out/$n/manifest.csv" --order "$order" "${only[@]}" --jobs 1 \
      --out "$out/$n/$order.jsonl" "$@" > /dev/null 2> "$out/$n/$order.log" ||
      { cat "$out/$n/$order.log" >&2; exit 1; }
  done
done
python3 - "$out" $steps <<'PY'
import json, statistics, sys

out, steps = sys.argv[1], [int(s) for s in sys.argv[2:]]
orders = ["probabilistic", "arbitrary"]
rows = {}
for n in steps:
    for o in orders:
        lines = [json.loads(l) for l in open(f"{out}/{n}/{o}.jsonl")]
        med = lambda f: statistics.median(f(l) for l in lines)
        rows[n, o] = {
            "chairs": sum(l["classification"] == l["expected"] for l in lines),
            "total": len(lines),
            "parts": med(lambda l: l["primitive_parts"]),
            "expansions": med(lambda l: l["search"]["expansions"]),
            "calls": med(lambda l: l["search"]["recognizer_calls"]),
            "hypotheses": med(lambda l: l["search"]["hypotheses"]),
            "ms": med(lambda l: l["timing_ms"]["classify"]),
        }

print("sticks | right (prob / arb) | parts | expansions prob / arb | recognizer calls prob / arb"
      " | hypotheses prob / arb | classify ms prob / arb")
print("--- | --- | --- | --- | --- | --- | ---")
for n in steps:
    p, a = rows[n, "probabilistic"], rows[n, "arbitrary"]
    print(f"{n} | {p['chairs']}/{p['total']} / {a['chairs']}/{a['total']} | {p['parts']:g} | "
          f"{p['expansions']:g} / {a['expansions']:g} | {p['calls']:g} / {a['calls']:g} | "
          f"{p['hypotheses']:g} / {a['hypotheses']:g} | "
          f"{p['ms']:.2f} / {a['ms']:.2f}")

def fit(key, order):
    """Least-squares line y = a + b n over the steps; b as % of the fitted value at 0."""
    xs = steps
    ys = [rows[n, order][key] for n in steps]
    mx, my = statistics.mean(xs), statistics.mean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    a = my - b * mx
    ss_res = sum((y - a - b * x) ** 2 for x, y in zip(xs, ys))
    ss_tot = sum((y - my) ** 2 for y in ys)
    r2 = 1 - ss_res / ss_tot if ss_tot > 0 else 1.0
    return a, b, r2

print()
print("linear fit y = a + b * sticks | a | b | b / a per stick | r^2")
print("--- | --- | --- | --- | ---")
for key, name in [("expansions", "expansions"), ("calls", "recognizer calls"),
                  ("hypotheses", "hypotheses"), ("ms", "classify ms")]:
    for o in orders:
        a, b, r2 = fit(key, o)
        rel = f"{100 * b / a:.1f} %" if a > 0 else "-"
        print(f"{name} ({o}) | {a:.3g} | {b:.3g} | {rel} | {r2:.2f}")

big = [n for n in steps if n >= 20]
if big:
    ratio = lambda key: statistics.mean(
        rows[n, "arbitrary"][key] / max(rows[n, "probabilistic"][key], 1e-9) for n in big)
    print()
    print(f"at 20+ sticks, arbitrary / probabilistic: expansions {ratio('expansions'):.2f}x, "
          f"recognizer calls {ratio('calls'):.2f}x, hypotheses {ratio('hypotheses'):.2f}x, "
          f"classify time {ratio('ms'):.2f}x")
PY
