#!/usr/bin/env bash
# Generates the synthetic corpus: 10 Kinect scans (640x480, with part labels) of every
# recipe in tools/recipes -- all classes and all non-valid variants, 220 scans -- plus
# manifest.csv and a contact sheet, and prints the elapsed time.
#
# Usage: tools/make_corpus.sh [OUT_DIR] [extra fclass synth options, e.g. --clutter 8]
# Environment: FCLASS (the fclass binary, default build/tools/fclass), SEED (default 1),
# COUNT (scans per recipe, default 10).
set -euo pipefail
cd "$(dirname "$0")/.."
fclass=${FCLASS:-build/tools/fclass}
out=${1:-corpus}
[ $# -gt 0 ] && shift
if [ ! -x "$fclass" ]; then
  echo "make_corpus: $fclass not found; build first (tools/build.sh) or set FCLASS" >&2
  exit 2
fi
start=$(date +%s.%N)
"$fclass" synth tools/recipes --out "$out" --count "${COUNT:-10}" --seed "${SEED:-1}" \
  --contact-sheet "$out/contact_sheet.png" --quiet "$@"
end=$(date +%s.%N)
scans=$(($(wc -l < "$out/manifest.csv") - 1))
awk -v s="$start" -v e="$end" -v n="$scans" -v o="$out" 'BEGIN { printf "make_corpus: %d scans in %s, elapsed %.1f s\n", n, o, e - s }'
