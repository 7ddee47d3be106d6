#!/usr/bin/env bash
# `cmake --install` gives a tree that runs on its own: installed into a scratch prefix, moved
# elsewhere, and run in a mount namespace where the source and build trees are hidden under
# empty tmpfs mounts, so a path compiled in or a file read from either would fail.
# Runs `--version`, `track`, `run` (one short mode), `sweep` (one cell) and `report`.
# Usage: install_test.sh SOURCE_DIR BUILD_DIR. Exit 77 (skipped) where no mount namespace can
# be made (neither root nor unprivileged user namespaces).
set -euo pipefail
src=$(cd "$1" && pwd -P)
build=$(cd "$2" && pwd -P)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/teleopsim-install.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

if [[ $(id -u) -eq 0 ]]; then
  namespace=(unshare --mount --propagation private)
else
  namespace=(unshare --user --map-root-user --mount --propagation private)
fi
if ! "${namespace[@]}" true 2>/dev/null; then
  echo "SKIP: cannot make a mount namespace to hide the source tree" >&2
  exit 77
fi

cmake --install "$build" --prefix "$scratch/prefix" >"$scratch/install.log"
mv "$scratch/prefix" "$scratch/moved"
prefix=$scratch/moved
for f in bin/teleopsim share/teleopsim/report.py share/teleopsim/assets/tracks/paper.toml \
         share/teleopsim/assets/vehicles/sedan.toml share/teleopsim/assets/gains/lookahead.toml; do
  [[ -f "$prefix/$f" ]] || { echo "FAIL: the install has no $f" >&2; exit 1; }
done

hide="mount -t tmpfs tmpfs '$src'"
case $build in "$src"/*) ;; *) hide="$hide && mount -t tmpfs tmpfs '$build'" ;; esac
out=$scratch/out
env -u TELEOPSIM_DATA_DIR "${namespace[@]}" bash -c "set -euo pipefail
  $hide
  test ! -e '$src/assets' && test ! -e '$build/bin'
  cd '$scratch'
  '$prefix/bin/teleopsim' --version
  '$prefix/bin/teleopsim' track --out '$out/track'
  '$prefix/bin/teleopsim' run --mode nodelay-lookahead --speed 26 --out '$out/run'
  '$prefix/bin/teleopsim' sweep --modes nodelay-lookahead --speeds 26 --out '$out/sweep'
  '$prefix/bin/teleopsim' report '$out/sweep'"
for f in track/centerline.csv run/summary.json run/timeseries.csv sweep/summary.csv \
         sweep/report/report.html; do
  [[ -s "$out/$f" ]] || { echo "FAIL: the installed teleopsim wrote no $f" >&2; exit 1; }
done
# the runs name the installed assets, not the source tree's
grep -q "$prefix/share/teleopsim/assets/tracks/paper.toml" "$out/run/config.resolved.toml" ||
  { echo "FAIL: the run did not use the installed track" >&2; exit 1; }
echo "the installed tree ran track, run, sweep and report with the source tree hidden"
