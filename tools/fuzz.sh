#!/usr/bin/env bash
# Builds the model-loader fuzzer (clang-14, libFuzzer + ASan + UBSan, in build-fuzz/) and
# runs it for SECONDS (default 60) on a seed corpus of every bundled class and pattern
# file plus the broken corpus. Exits non-zero when the fuzzer finds a crash, a leak, a
# timeout or undefined behaviour; the input that triggered it is left in
# <build dir>/artifacts/ (add it to tests/fuzz/regressions/ once fixed, with its expected
# diagnostics in tests/model/broken_corpus.cpp). The corpus grows in <build dir>/fuzz-corpus.
# Usage: tools/fuzz.sh [SECONDS]
# Environment: FCLASS_JOBS (build jobs, default nproc), FCLASS_FUZZ_DIR (default build-fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
dir="${FCLASS_FUZZ_DIR:-build-fuzz}"

tools/build.sh --fuzz "$dir"
fuzzer=$dir/tests/fuzz/model_loader_fuzzer

# Seeds: valid files, broken files, regressions, and one class joined to its patterns by
# NUL (the fuzzer splits inputs into files at NUL bytes).
seeds=$dir/fuzz-seeds corpus=$dir/fuzz-corpus artifacts=$dir/artifacts/
rm -rf "$seeds"
mkdir -p "$seeds" "$corpus" "$artifacts"
n=0
while IFS= read -r -d '' f; do
  cp "$f" "$seeds/seed_$n"
  n=$((n + 1))
done < <(find classes.d design_patterns tests/data/model tests/fuzz/regressions -type f \
           \( -name '*.yaml' -o -name '*.yml' -o -name 'crash-*' -o -name 'timeout-*' \
              -o -name 'leak-*' -o -name 'oom-*' \) -print0 | sort -z)
{ cat classes.d/chair.yaml; printf '\0'; cat design_patterns/placeable.yaml; printf '\0';
  cat design_patterns/support_to_ground.yaml; } > "$seeds/seed_chair_with_patterns"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
  -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus" "$seeds"
