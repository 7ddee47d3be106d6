#!/usr/bin/env bash
# tools/check-layers passes on the repository and fails, naming file, line and layers, on a
# scratch tree where render/ includes physics/ and physics/ includes control/.
# Usage: check_layers_test.sh SOURCE_DIR
set -euo pipefail
src=$1
scratch=$(mktemp -d "${TMPDIR:-/tmp}/teleopsim-layers.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

"$src/tools/check-layers" "$src"
mkdir -p "$scratch/render" "$scratch/physics" "$scratch/control" "$scratch/app/sim"
printf '#pragma once\n#include "render/scene.h"\n#include "physics/track.h"\n' >"$scratch/render/bad.h"
printf '#include "control/nmpc.h"\n' >"$scratch/physics/bad.cpp"
printf '#include "physics/track.h"\n' >"$scratch/control/good.cpp"
printf '#include "app/io/run_output.h"\n' >"$scratch/app/sim/bad.cpp"
if "$src/tools/check-layers" "$scratch" 2>"$scratch/err"; then
  cat "$scratch/err" >&2
  echo "FAIL: check-layers passed a tree that breaks the layering" >&2
  exit 1
fi
cat "$scratch/err" >&2
for expected in "render/bad.h:3: render includes physics/track.h" \
                "physics/bad.cpp:1: physics includes control/nmpc.h" \
                "app/sim/bad.cpp:1: app/sim includes app/io/run_output.h"; do
  grep -qF "$expected" "$scratch/err" || { echo "FAIL: not reported: $expected" >&2; exit 1; }
done
[[ $(grep -c 'a layer above it' "$scratch/err") -eq 3 ]] || { echo "FAIL: a legal include was reported" >&2; exit 1; }
echo "check-layers reports exactly the three includes against the layering"
