#!/usr/bin/env bash
# Sets up a fresh Debian machine, builds fclass and runs the whole test suite.
# Usage: tools/test.sh [--sanitize]   (--sanitize: ASan + UBSan build in build-asan/)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh "$@"
dir=build
for arg in "$@"; do [ "$arg" = --sanitize ] && dir=build-asan; done
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
ctest --test-dir "$dir" --output-on-failure -j "$(nproc)"
