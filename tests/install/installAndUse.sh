#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and uses the installation as a user would:
# the installed solver runs on its installed libraries; a project outside pendular finds it
# with find_package(pendular), links pendular::pendular and pendular::pendularIO and runs
# (tests/install/downstream); an installed tutorial, copied elsewhere, runs after
# `source <prefix>/share/pendular/etc/bashrc` with nothing else set.
# Usage: installAndUse.sh <source dir> <build dir>
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "installAndUse: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log" || {
    cat "$work/install.log"; fail "cmake --install failed"; }
for f in lib/cmake/pendular/pendularConfig.cmake lib/cmake/pendular/pendularConfigVersion.cmake \
         include/pendular/core/Version.hpp include/pendular/io/CaseDictionary.hpp \
         share/pendular/etc/bashrc share/pendular/etc/pendularFunctions \
         share/pendular/etc/caseOutputs share/pendular/tutorials/staticBed/chainModelA/Allrun \
         share/pendular/tutorials/staticBed/chainModelA/Allclean; do
    [ -f "$prefix/$f" ] || fail "the installation has no $f"
done
# The tutorials are installed without the outputs of runs made in the source tree (./Allrun).
. "$src/etc/pendularFunctions"
for c in "$prefix"/share/pendular/tutorials/*/*/; do
    outputs=$(pendularOutputsIn "${c%/}")
    [ -z "$outputs" ] || fail "the installed ${c#"$prefix"/} has outputs of a run: $outputs"
done
for app in binaryCollision shearFlowLiquid shearFlowHeat staticBed regimeMap timeSeries plotSeries \
           plotSweep collapseFit particlesToVTK lammpsToVTK benchmarkShear; do
    [ -x "$prefix/bin/$app" ] || fail "the installation has no bin/$app"
done
for private in "$prefix"/include/pendular/io/H5*.hpp "$prefix"/include/pendular/io/VtkErrorScope.hpp; do
    [ ! -e "$private" ] || fail "$private is private to pendularIO (HDF5, VTK) but was installed"
done

# The installed binaries load the installed libraries (install RPATH), not the build tree's.
for app in shearFlowLiquid:2 regimeMap:3 collapseFit:3; do
    libs=$(ldd "$prefix/bin/${app%:*}" | grep libpendular || true)
    echo "$libs"
    [ "$(echo "$libs" | grep -c "=> $prefix/")" = "${app#*:}" ] ||
        fail "bin/${app%:*} does not load its ${app#*:} pendular libraries from $prefix/lib"
done
# pendular-lammps, when the build has it (PENDULAR_LAMMPS with LAMMPS found): installed, on the
# installed pendular libraries (pendular, pendularIO, pendularLammps), its styles in -h.
if [ -x "$build/bin/pendular-lammps" ]; then
    [ -x "$prefix/bin/pendular-lammps" ] || fail "the installation has no bin/pendular-lammps"
    libs=$(ldd "$prefix/bin/pendular-lammps" | grep libpendular || true)
    [ "$(echo "$libs" | grep -c "=> $prefix/")" = 3 ] ||
        fail "bin/pendular-lammps does not load its 3 pendular libraries from $prefix/lib: $libs"
    (cd "$work" && "$prefix/bin/pendular-lammps" -h) > "$work/lammps-help.txt" 2>&1 ||
        fail "bin/pendular-lammps -h failed"
    grep -q "^fix pendular/liquid" "$work/lammps-help.txt" ||
        fail "bin/pendular-lammps -h does not list fix pendular/liquid"
    [ ! -e "$prefix/include/pendular/lammps" ] ||
        fail "include/pendular/lammps (LAMMPS's headers inside) was installed"
fi
"$prefix/bin/shearFlowLiquid" --version | grep -q "pendular $(sed -n 's/.*version = "\(.*\)";/\1/p' \
    "$prefix/include/pendular/core/Version.hpp")" || fail "bin/shearFlowLiquid --version"

# A downstream project (Debug: the library's -O3 and -march=native must not reach it).
cmake -S "$src/tests/install/downstream" -B "$work/downstream" -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_PREFIX_PATH="$prefix" > "$work/configure.log" 2>&1 || {
    cat "$work/configure.log"; fail "the downstream project does not configure"; }
cmake --build "$work/downstream" > "$work/build.log" 2>&1 || {
    cat "$work/build.log"; fail "the downstream project does not build"; }
flags=$work/downstream/CMakeFiles/downstream.dir/flags.make
if grep -E -- "-O3|-march=native" "$flags"; then fail "pendular's optimisation flags leak to users"; fi
grep -q -- "-isystem $prefix/include/pendular" "$flags" || fail "no include path $prefix/include/pendular"

mkdir -p "$work/case/constant"
cat > "$work/case/constant/particleProperties" <<'CASE'
[contact]
restitution = 0.8
stiffness = 1000
[particles]
effectiveMass = 1e-3
CASE
out=$("$work/downstream/downstream" "$work/case")
echo "$out"
# t_c = pi/(omega_0 sqrt(1 - zeta^2)) with omega_0 = sqrt(k_n/m_eff) = 1000/s and
# zeta = -ln e/sqrt(pi^2 + ln^2 e) (the study's Eqs. 5-7).
expected=$(awk 'BEGIN { pi = atan2(0, -1); l = log(0.8); z = -l / sqrt(pi * pi + l * l);
                        printf "%.9g", pi / (1000 * sqrt(1 - z * z)) }')
echo "$out" | grep -qx "contactTime $expected" || fail "expected contactTime $expected"
echo "$out" | grep -qx "restitution 0.8" || fail "expected restitution 0.8"
echo "$out" | grep -qx "InputError: --set: contact.restitution = 2 is out of range (allowed: 0 < value <= 1)" \
    || fail "expected the InputError of contact.restitution = 2"

# An installed tutorial copied elsewhere, in an environment that knows only etc/bashrc.
cp -r "$prefix/share/pendular/tutorials/staticBed/chainModelA" "$work/chain"
env -i HOME="$work" PATH=/usr/local/bin:/usr/bin:/bin bash -c \
    "source '$prefix/share/pendular/etc/bashrc' && [ \"\$PENDULAR_BIN\" = '$prefix/bin' ] &&
     '$work/chain/Allrun' --set run.endTransferTimes=20" > "$work/tutorial.log" 2>&1 || {
    cat "$work/tutorial.log"; fail "the copied installed tutorial did not run"; }
[ -s "$work/chain/postProcessing/summary.json" ] || fail "the copied tutorial wrote no summary"
env -i HOME="$work" PATH=/usr/local/bin:/usr/bin:/bin bash -c \
    "source '$prefix/share/pendular/etc/bashrc' && '$work/chain/Allclean'" > "$work/clean.log" 2>&1 || {
    cat "$work/clean.log"; fail "the copied installed tutorial's Allclean failed"; }
[ ! -e "$work/chain/postProcessing" ] && [ -f "$work/chain/system/controlDict" ] ||
    fail "the copied installed tutorial's Allclean did not remove its outputs only"
echo "installAndUse: installed into a temporary prefix; downstream project and tutorial ran"
