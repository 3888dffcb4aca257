#!/usr/bin/env bash
# Installs a built fclass into a temporary prefix, then configures, builds and runs the
# consumer project tests/install_consumer against it (find_package(fclass), fclass::engine),
# and runs the installed fclass-check on the installed data. Only the consumer's main.cpp
# is compiled: fclass itself is not rebuilt.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1" src="$2"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/fclass_install_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; exit 1; }
for f in lib/cmake/fclass/fclassConfig.cmake lib/cmake/fclass/fclassTargets.cmake \
         include/fclass/engine/model/model_library.h bin/fclass-check bin/fclass bin/fclass-scanner \
         share/fclass/classes.d/chair.yaml share/fclass/schemas/class.schema.json; do
  [ -e "$prefix/$f" ] || { echo "install_test: $f was not installed"; exit 1; }
done

cmake -S "$src/tests/install_consumer" -B "$tmp/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }

classes=$(ls "$src"/classes.d/*.yaml | wc -l) patterns=$(ls "$src"/design_patterns/*.yaml | wc -l)
expected="consumer: $classes classes and $patterns design-pattern sets loaded"
actual="$("$tmp/build/consumer" "$prefix/share/fclass")"
if [ "$actual" != "$expected" ]; then
  echo "install_test: consumer printed '$actual', expected '$expected'"
  exit 1
fi

actual="$("$prefix/bin/fclass-check" "$prefix/share/fclass/classes.d" "$prefix/share/fclass/design_patterns")"
expected="fclass-check: $classes classes and $patterns design-pattern sets are valid"
if [ "$actual" != "$expected" ]; then
  echo "install_test: installed fclass-check printed '$actual', expected '$expected'"
  exit 1
fi
echo "install_test: consumer built against $prefix and loaded $classes classes"
