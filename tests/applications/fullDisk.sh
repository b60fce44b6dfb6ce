#!/usr/bin/env bash
# A disk that fills up during a run (a small tmpfs, so root only; skipped with 77 otherwise):
# the run stops with status 1 and one message naming the file and "No space left on device",
# whichever output hits the full disk (series.h5, the checkpoint, a VTK snapshot). HDF5 1.10
# used to crash at exit after such a failure (SIGSEGV, status 139).
# Usage: fullDisk.sh <source dir> <bin dir>
set -uo pipefail
src=$1 bin=$2
if [ "$(id -u)" != 0 ]; then echo "fullDisk: skipped: mounting a tmpfs needs root"; exit 77; fi
mnt=$(mktemp -d)
if ! mount -t tmpfs -o size=2m tmpfs "$mnt" 2>/dev/null; then
    rmdir "$mnt"; echo "fullDisk: skipped: cannot mount a tmpfs here"; exit 77
fi
trap 'umount "$mnt"; rmdir "$mnt"' EXIT
status=0
# run <label> <free bytes> <tutorial> <expected file in the message> <solver arguments...>
run() {
    local label=$1 free=$2 tutorial=$3 expected=$4
    shift 4
    rm -rf "${mnt:?}"/*
    cp -r "$src/tutorials/$tutorial" "$mnt/case"
    local avail
    avail=$(df -B1 --output=avail "$mnt" | tail -1)
    head -c $((avail - free)) /dev/zero > "$mnt/filler" 2>/dev/null
    "$bin/shearFlowLiquid" --case "$mnt/case" "$@" > "$mnt/log" 2>&1
    local rc=$?
    local errors
    errors=$(grep -c "error" "$mnt/log")
    if [ $rc != 1 ] || [ "$errors" != 1 ] ||
       ! grep -q "^shearFlowLiquid: error: .*$expected.*: No space left on device" "$mnt/log" ||
       grep -q -e $'\x1b' -e "ERR|" -e "infinite loop" "$mnt/log"; then
        echo "fullDisk: $label: status $rc, expected 1 and one message about $expected:" >&2
        grep -v "^strain" "$mnt/log" >&2
        status=1
    else
        echo "fullDisk: $label: $(grep error "$mnt/log")"
    fi
}
small="--set particles.boxLength=5 --set run.endStrain=1 --set run.averageFromStrain=0.5"
run series.h5 60000 shearFlowLiquid/dry series.h5 $small --set write.seriesInterval=0.001
run checkpoint 250000 shearFlowLiquid/dry checkpoint/state.h5.tmp $small \
    --set write.checkpointInterval=0.2
run VTK 1000000 shearFlowLiquid/denseModelC "VTK/particles_[0-9]*.vtp.tmp" \
    --set run.endStrain=1 --set run.averageFromStrain=0.5 --set write.vtkInterval=0.05
exit $status
