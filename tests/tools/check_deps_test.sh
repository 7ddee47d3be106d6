#!/usr/bin/env bash
# tools/check-deps must fail, naming the package and a file that needed it, when a package the
# build uses is missing from tools/setup's list: a scratch copy of tools/setup without
# libgmock-dev (the package whose absence once broke a fresh machine's first build).
# Usage: check_deps_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
scratch=$(mktemp -d "${TMPDIR:-/tmp}/teleopsim-check-deps.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

sed 's/ libgmock-dev / /' "$src/tools/setup" >"$scratch/setup"
chmod +x "$scratch/setup"
if "$scratch/setup" --list | grep -qx libgmock-dev; then
  echo "FAIL: the scratch setup still lists libgmock-dev" >&2
  exit 1
fi

# the real list passes
"$src/tools/check-deps" --build "$build" --trace /dev/null
# the list without libgmock-dev fails, naming it and a gmock header a test compiled against
if "$src/tools/check-deps" --setup "$scratch/setup" --build "$build" --trace /dev/null 2>"$scratch/err"; then
  cat "$scratch/err" >&2
  echo "FAIL: check-deps passed with libgmock-dev removed from the list" >&2
  exit 1
fi
cat "$scratch/err" >&2
grep -q "package 'libgmock-dev' is used" "$scratch/err" || { echo "FAIL: libgmock-dev not named" >&2; exit 1; }
grep -q "/usr/include/gmock/" "$scratch/err" || { echo "FAIL: no gmock header named" >&2; exit 1; }
echo "check-deps names libgmock-dev when it is missing from the list"
