#!/usr/bin/env bash
# Allwmake on a Debian 12 with python3-paraview installed and libvtk9-dev missing (faked with a
# dpkg-query on PATH): instead of apt's resolver error it explains the conflict and the three
# ways out, and installs nothing; with -DVTK_DIR=... Debian's VTK is not asked for.
# Usage: paraviewConflict.sh <source dir>
set -euo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "paraviewConflict: $*" >&2; exit 1; }
mkdir "$work/fake" "$work/tree"
cp "$src/Allwmake" "$work/tree/"  # a copy: nothing may reach the real build tree
cat > "$work/fake/dpkg-query" <<'FAKE'
#!/bin/sh
# Everything is installed except libvtk9-dev (python3-paraview is installed).
for last; do :; done
[ "$last" = libvtk9-dev ] && exit 1
echo "install ok installed"
FAKE
printf '#!/bin/sh\necho "apt-get must not run" >&2\nexit 99\n' > "$work/fake/apt-get"
printf '#!/bin/sh\necho "cmake must not run" >&2\nexit 98\n' > "$work/fake/cmake"
chmod +x "$work/fake/"*

if PATH="$work/fake:$PATH" "$work/tree/Allwmake" > "$work/log" 2>&1; then
    cat "$work/log"; fail "Allwmake went on despite the conflict"
fi
cat "$work/log"
grep -q "conflicts with python3-paraview" "$work/log" || fail "no explanation"
grep -q "sudo apt-get remove python3-paraview" "$work/log" || fail "no removal advice"
grep -q "container or chroot" "$work/log" || fail "no container advice"
grep -q -- "-DVTK_DIR=" "$work/log" || fail "no VTK_DIR advice"
if grep -q "must not run" "$work/log"; then fail "apt-get or cmake ran"; fi

# With another VTK, libvtk9-dev is not needed and Allwmake goes on to cmake (the fake one).
PATH="$work/fake:$PATH" "$work/tree/Allwmake" -DVTK_DIR=/opt/vtk/lib/cmake/vtk-9.3 \
    > "$work/log2" 2>&1 || true
grep -q "cmake must not run" "$work/log2" || { cat "$work/log2"; fail "-DVTK_DIR: did not reach cmake"; }
if grep -q -e "python3-paraview" -e "apt-get must not run" "$work/log2"; then
    cat "$work/log2"; fail "-DVTK_DIR: still asked for libvtk9-dev"
fi
echo "paraviewConflict: explained, nothing installed; -DVTK_DIR skips libvtk9-dev"
