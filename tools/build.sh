#!/usr/bin/env bash
# Configures and builds fclass. Usage: tools/build.sh [--sanitize] [--fuzz] [BUILD_DIR]
# Default build directory: build/ (build-asan/ with --sanitize, build-fuzz/ with --fuzz).
# --fuzz configures with clang-14 and builds only the libFuzzer targets (see tools/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize=OFF fuzz=OFF dir=""
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=ON ;;
    --fuzz) fuzz=ON ;;
    -*) echo "build.sh: unknown option $arg" >&2; exit 2 ;;
    *) dir="$arg" ;;
  esac
done
if [ -z "$dir" ]; then
  dir=build
  [ "$sanitize" = ON ] && dir=build-asan
  [ "$fuzz" = ON ] && dir=build-fuzz
fi

extra=() targets=()
if [ "$fuzz" = ON ]; then
  extra+=(-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DFCLASS_BUILD_TESTS=OFF
          -DFCLASS_BUILD_BENCHMARKS=OFF)
  targets+=(--target model_loader_fuzzer)
fi
build_type=Release
# Sanitized code runs optimized (-O2 -g): the real-data suites segment ~120 scans.
[ "$sanitize" = ON ] && build_type=RelWithDebInfo
[ "$fuzz" = ON ] && build_type=RelWithDebInfo
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=$build_type -DFCLASS_SANITIZE=$sanitize \
  -DFCLASS_FUZZ=$fuzz "${extra[@]}" >/dev/null
cmake --build "$dir" -j "${FCLASS_JOBS:-$(nproc)}" "${targets[@]}"
