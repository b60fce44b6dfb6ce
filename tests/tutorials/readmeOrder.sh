#!/usr/bin/env bash
# The README's two commands in the README's order: ./Allrun, then ./Alltest. Running the default
# tutorial in place leaves its outputs (VTK/, checkpoint/, postProcessing/, log.*, .lock) in
# tutorials/shearFlowLiquid/denseModelC; the tests that copy tutorials must not see them (a copy
# with VTK/particles_0.vtp already there made applications.fullDisk fill its disk before the run
# and fail).
#
# What it proves, and how: a tree laid out as a fresh clone (the top-level scripts, etc/, every
# tutorial's input) whose build/ is the existing build (a link: its ./Allwmake finds everything
# built, so nothing is rebuilt). In it:
#  1. ./Allrun (the README's first command, with a shorter run as its comment shows) runs the
#     default tutorial in place and leaves its outputs there, as on a clone;
#  2. the test-relevant part of ./Alltest runs against that dirtied tree: every test that copies
#     a tutorial copies it through CaseCopy (RunApplication.hpp) or pendularCopyCase
#     (etc/pendularFunctions), and both are run on it: CaseCopy's test over every tutorial, the
#     default tutorial's own test (runTutorial.sh) and the full-disk run on it (fullDisk.sh, as
#     root); the other tests only read the source tree's tutorials through these two;
#  3. ./Allrun again works and leaves no stale output (it starts afresh, as after ./Allclean;
#     --restart continues instead); a sweep tutorial's Allrun run twice continues its sweep;
#  4. ./Allclean removes the outputs and nothing else (the tree equals a fresh copy again), and
#     build/ only with --build.
# Usage: readmeOrder.sh <source dir> <build dir>
set -euo pipefail
src=$(cd "$1" && pwd -P) build=$(cd "$2" && pwd -P)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "readmeOrder: $*" >&2; exit 1; }
. "$src/etc/pendularFunctions"
default=tutorials/shearFlowLiquid/denseModelC

# ./Allwmake (run by ./Allrun) installs missing Debian packages as root: where this build did
# without one of them (e.g. another VTK, -DVTK_DIR), ./Allrun is not run here.
eval "$(sed -n '/^packages=(/,/)$/p' "$src/Allwmake")"
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed"; then
        echo "readmeOrder: skipped: ./Allwmake would ask for the package $p, which this build did without"
        exit 77
    fi
done

# git ignores what Allclean removes (etc/caseOutputs), so a clone's tutorials hold input only.
while read -r p; do
    grep -qxF -e "/tutorials/**/$p" -e "/tutorials/**/$p/" "$src/.gitignore" ||
        fail ".gitignore does not ignore the case output $p (etc/caseOutputs)"
done < <(pendularCaseOutputs)

# A tree as a clone has it, with the existing build.
tree=$work/pendular
mkdir -p "$tree/tutorials"
cp "$src/Allrun" "$src/Alltest" "$src/Allwmake" "$src/Allclean" "$tree/"
cp -r "$src/etc" "$tree/etc"
for c in "$src"/tutorials/*/*/; do
    c=${c%/}
    mkdir -p "$tree/tutorials/$(basename "$(dirname "$c")")"
    pendularCopyCase "$c" "$tree/tutorials/${c#"$src"/tutorials/}"
done
cp -r "$tree/tutorials" "$work/fresh"
ln -s "$build" "$tree/build"

# 1. ./Allrun
short=(--set run.endStrain=0.5 --set run.averageFromStrain=0.25)
(cd "$tree" && ./Allrun "${short[@]}") > "$work/allrun.log" 2>&1 || {
    tail -20 "$work/allrun.log"; fail "1: ./Allrun failed"; }
for f in postProcessing/summary.json postProcessing/series.csv postProcessing/timeSeries.csv \
         VTK/particles.pvd VTK/particles_1.vtp checkpoint/state.h5 log.shearFlowLiquid .lock; do
    [ -e "$tree/$default/$f" ] || fail "1: ./Allrun left no $default/$f"
done
ls "$tree/$default"/postProcessing/plots/*.png > /dev/null || fail "1: no plots"
echo "readmeOrder: 1 ok (${SECONDS} s): ./Allrun left $(pendularOutputsIn "$tree/$default" | tr '\n' ' ')in $default"

# 2. The tests that copy tutorials, on the dirtied tree.
PENDULAR_TEST_TUTORIALS=$tree/tutorials "$build/tests/applicationsTests" \
    --gtest_filter='CaseCopy.*' > "$work/caseCopy.log" 2>&1 || {
    cat "$work/caseCopy.log"; fail "2: CaseCopy copies outputs of ./Allrun"; }
"$src/tests/tutorials/runTutorial.sh" "$tree" "$build/bin" shearFlowLiquid/denseModelC \
    "postProcessing/summary.json VTK/particles.pvd VTK/particles_0.vtp checkpoint/state.h5" \
    --set particles.boxLength=5 --set run.endStrain=0.05 --set run.averageFromStrain=0.02 \
    > "$work/tutorial.log" 2>&1 || { tail -20 "$work/tutorial.log"; fail "2: the tutorial test"; }
rc=0
"$src/tests/applications/fullDisk.sh" "$tree" "$build/bin" VTK > "$work/fullDisk.log" 2>&1 || rc=$?
case $rc in
    0) disk="fullDisk VTK ok" ;;
    77) disk="fullDisk skipped ($(tail -1 "$work/fullDisk.log"))" ;;
    *) cat "$work/fullDisk.log"; fail "2: fullDisk.sh on the tree after ./Allrun" ;;
esac
echo "readmeOrder: 2 ok (${SECONDS} s): CaseCopy, the tutorial test and $disk on the tree after ./Allrun"

# 3. ./Allrun again, shorter: a fresh run, no snapshot of the first one left.
(cd "$tree" && ./Allrun --set run.endStrain=0.3 --set run.averageFromStrain=0.15) \
    > "$work/again.log" 2>&1 || { tail -20 "$work/again.log"; fail "3: ./Allrun twice failed"; }
grep -q "outputs of the previous run (./Allclean): removed" "$work/again.log" ||
    fail "3: the second ./Allrun does not say that it removed the first run's outputs"
snapshots=$(cd "$tree/$default/VTK" && ls particles_*.vtp | sort | tr '\n' ' ')
listed=$(grep -o 'particles_[0-9]*\.vtp' "$tree/$default/VTK/particles.pvd" | sort | tr '\n' ' ')
[ "$snapshots" = "$listed" ] || fail "3: stale snapshots: VTK has $snapshots, particles.pvd $listed"
# --restart continues the run instead of starting afresh.
"$tree/$default/Allrun" --restart --set run.endStrain=0.5 --set run.averageFromStrain=0.15 \
    > "$work/restart.log" 2>&1 || { tail -20 "$work/restart.log"; fail "3: --restart failed"; }
grep -q "^shearFlowLiquid: restart from " "$work/restart.log" || fail "3: Allrun --restart did not continue"
# A sweep tutorial's second ./Allrun continues the sweep.
for n in 1 2; do
    JOBS=2 "$tree/tutorials/binaryCollision/hertz/Allrun" > "$work/hertz$n.log" 2>&1 || {
        tail -20 "$work/hertz$n.log"; fail "3: binaryCollision/hertz/Allrun run $n failed"; }
done
echo "readmeOrder: 3 ok (${SECONDS} s): ./Allrun twice (afresh), Allrun --restart (continues), a sweep twice"

# 4. ./Allclean: the tree is a fresh copy again; build/ stays unless --build.
(cd "$tree" && ./Allclean) > "$work/allclean.log" 2>&1 || { cat "$work/allclean.log"; fail "4"; }
grep -q "^$default: removed .*VTK.*checkpoint" "$work/allclean.log" ||
    { cat "$work/allclean.log"; fail "4: ./Allclean does not say what it removed"; }
diff -r "$work/fresh" "$tree/tutorials" || fail "4: ./Allclean left or removed something"
[ -L "$tree/build" ] || fail "4: ./Allclean removed build/ unasked"
mkdir "$work/notACase" && touch "$work/notACase/log.keep"
if pendularCleanCase "$work/notACase" 2> /dev/null || [ ! -e "$work/notACase/log.keep" ]; then
    fail "4: pendularCleanCase cleaned a directory that is not a case"
fi
(cd "$tree" && ./Allclean --build) > /dev/null && [ ! -e "$tree/build" ] && [ -d "$build/bin" ] ||
    fail "4: ./Allclean --build"
echo "readmeOrder: 4 ok (${SECONDS} s): ./Allclean: $(grep -c removed "$work/allclean.log") tutorials cleaned"
