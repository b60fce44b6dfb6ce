#!/usr/bin/env bash
# How a tutorial's Allrun finds the binaries (etc/pendularFunctions), in a clean environment:
#  1. a copy of a tutorial runs after `source <tree>/etc/bashrc`, with nothing else set;
#  2. the binaries on PATH are used when PENDULAR_BIN is not set (before the tree's build/bin);
#  3. a PENDULAR_BIN without the binaries is an error that names it;
#  4. a copy with neither etc/bashrc nor pendular on PATH says to source etc/bashrc.
# Usage: findBinaries.sh <source dir> <build dir>. Skipped (77) when the build tree is not
# <source dir>/build, the one etc/bashrc of the tree points at.
set -euo pipefail
src=$(cd "$1" && pwd -P) build=$(cd "$2" && pwd -P)
if [ "$build" != "$src/build" ]; then
    echo "findBinaries: skipped: etc/bashrc uses $src/build, this build is $build"
    exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "findBinaries: $*" >&2; exit 1; }
tutorial=staticBed/chainModelA
args="--set run.endTransferTimes=20"
clean() { env -i HOME="$work" PATH=/usr/local/bin:/usr/bin:/bin bash -c "$1" > "$work/log" 2>&1; }

. "$src/etc/pendularFunctions"
pendularCopyCase "$src/tutorials/$tutorial" "$work/copy"  # its input only
clean "source '$src/etc/bashrc' && '$work/copy/Allrun' $args" || {
    cat "$work/log"; fail "1: the copied tutorial did not run after source etc/bashrc"; }
[ -s "$work/copy/postProcessing/summary.json" ] || fail "1: no summary"
echo "findBinaries: 1 ok (copy after source etc/bashrc)"

mkdir "$work/onPath"
for app in staticBed timeSeries plotSeries; do
    printf '#!/bin/sh\necho %s >> "%s"\nexec "%s" "$@"\n' "$app" "$work/used" "$build/bin/$app" \
        > "$work/onPath/$app"
    chmod +x "$work/onPath/$app"
done
rm -rf "$work/copy/postProcessing"
clean "PATH='$work/onPath':\$PATH PENDULAR_ETC='$src/etc' '$work/copy/Allrun' $args" || {
    cat "$work/log"; fail "2: the tutorial did not run with the binaries on PATH"; }
[ "$(cat "$work/used")" = "$(printf 'staticBed\ntimeSeries\nplotSeries')" ] || fail "2: PATH not used"
echo "findBinaries: 2 ok (binaries on PATH)"

mkdir "$work/empty"
if clean "PENDULAR_BIN='$work/empty' '$src/tutorials/$tutorial/Allrun' $args"; then
    fail "3: ran with an empty PENDULAR_BIN"
fi
grep -q "PENDULAR_BIN=$work/empty has no staticBed timeSeries plotSeries" "$work/log" || {
    cat "$work/log"; fail "3: the message does not name PENDULAR_BIN and the binaries"; }
echo "findBinaries: 3 ok ($(head -1 "$work/log"))"

rm -rf "$work/copy/postProcessing"
if clean "'$work/copy/Allrun' $args"; then fail "4: ran without pendular"; fi
grep -q "source <pendular>/etc/bashrc, or install pendular" "$work/log" || { cat "$work/log"; fail "4: message"; }
[ ! -e "$work/copy/postProcessing" ] || fail "4: wrote outputs"
echo "findBinaries: 4 ok ($(head -1 "$work/log"))"
