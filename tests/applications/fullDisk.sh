#!/usr/bin/env bash
# A disk that fills up during a run (a small tmpfs, so root only; skipped with 77 otherwise):
# once the run has started writing, another process fills the file system. The run must stop
# with status 1 and one message naming the file it could not write and "No space left on
# device", whichever output hits the full disk first (series, checkpoint, VTK snapshot). HDF5
# 1.10 used to crash at exit after such a failure (SIGSEGV, status 139) and VTK printed its
# pipeline dump. (The run's own check of the free space before it starts passes: the disk
# fills only later.) No temporary file (*.tmp: checkpoint/state.h5.tmp, a snapshot's .vtp.tmp)
# may be left behind. The case is a copy of the tutorial's input only (pendularCopyCase), so
# the test does not depend on whether the tutorial has been run in the source tree.
# Usage: fullDisk.sh <source dir> <bin dir> [label...]: only the runs named (default: all).
set -uo pipefail
src=$1 bin=$2
shift 2
only=" $* "
. "$src/etc/pendularFunctions"
if [ "$(id -u)" != 0 ]; then echo "fullDisk: skipped: mounting a tmpfs needs root"; exit 77; fi
mnt=$(mktemp -d)
if ! mount -t tmpfs -o size=48m tmpfs "$mnt" 2>/dev/null; then
    rmdir "$mnt"; echo "fullDisk: skipped: cannot mount a tmpfs here"; exit 77
fi
outside=$(mktemp -d)
trap 'umount "$mnt"; rmdir "$mnt"; rm -rf "$outside"' EXIT
status=0
# run <label> <tutorial> <file whose appearance starts the filling> <solver arguments...>
# (CSV_OUTSIDE=1: series.csv is a link to a file on another file system, so that series.h5 is
# the first to meet the full disk, in the middle of the run)
run() {
    local label=$1 tutorial=$2 started=$3
    shift 3
    [ "$only" = "  " ] || [[ $only == *" $label "* ]] || return 0
    rm -rf "${mnt:?}"/*
    pendularCopyCase "$src/tutorials/$tutorial" "$mnt/case"
    if [ "${CSV_OUTSIDE:-0}" = 1 ]; then
        mkdir -p "$mnt/case/postProcessing"
        ln -s "$outside/series.csv" "$mnt/case/postProcessing/series.csv"
    fi
    "$bin/shearFlowLiquid" --case "$mnt/case" "$@" > "$mnt/log" 2>&1 &
    local pid=$! waited=0
    while [ ! -s "$mnt/case/$started" ] && [ $waited -lt 600 ] && kill -0 $pid 2>/dev/null; do
        sleep 0.05; waited=$((waited + 1))
    done
    head -c 100m /dev/zero > "$mnt/filler" 2>/dev/null  # stops at the full disk
    wait $pid
    local rc=$?
    local temporaries
    temporaries=$(cd "$mnt/case" && find . -name '*.tmp' | sort | tr '\n' ' ')
    if [ -n "$temporaries" ]; then
        echo "fullDisk: $label: temporary files left behind: $temporaries" >&2
        status=1
    fi
    if [ $rc != 1 ] || [ "$(grep -c "error" "$mnt/log")" != 1 ] ||
       ! grep -q "^shearFlowLiquid: error: .*$mnt/case/.*: No space left on device" "$mnt/log" ||
       grep -q -e $'\x1b' -e "ERR|" -e "infinite loop" -e "HDF5-DIAG" "$mnt/log"; then
        echo "fullDisk: $label: status $rc, expected 1 and one message about a full disk:" >&2
        grep -v "^strain" "$mnt/log" >&2
        status=1
    else
        echo "fullDisk: $label: $(grep error "$mnt/log")"
    fi
}
small="--set particles.boxLength=5 --set run.endStrain=4 --set run.averageFromStrain=2"
run series.csv shearFlowLiquid/dry postProcessing/series.h5 $small --set write.seriesInterval=0.002
CSV_OUTSIDE=1 run series.h5 shearFlowLiquid/dry postProcessing/series.h5 $small \
    --set write.seriesInterval=0.002 --set write.checkpointInterval=0
run checkpoint shearFlowLiquid/dry checkpoint/state.h5 $small --set write.checkpointInterval=0.05
run VTK shearFlowLiquid/denseModelC VTK/particles_0.vtp \
    --set run.endStrain=2 --set run.averageFromStrain=1 --set write.vtkInterval=0.05 \
    --set write.seriesInterval=0.5 --set write.checkpointInterval=0
exit $status
