#!/usr/bin/env bash
# Runs a tutorial's Allrun in a reduced form on a fresh copy and checks that its outputs exist.
# Usage: runTutorial.sh <source dir> <bin dir> <tutorial> "<outputs>" [Allrun arguments...]
# <outputs> is a space-separated list of paths (globs allowed) relative to the case.
set -euo pipefail
src=$1 bin=$2 tutorial=$3 outputs=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$src/tutorials/$tutorial" "$work/case"
rm -rf "$work/case/postProcessing" "$work/case/VTK" "$work/case/checkpoint" "$work/case/runs" "$work/case/points"
export PENDULAR_BIN=$bin PENDULAR_ETC=$src/etc  # as etc/bashrc does
"$work/case/Allrun" "$@"
status=0
for o in $outputs; do
    # shellcheck disable=SC2086
    if ! ls $work/case/$o >/dev/null 2>&1 || [ ! -s "$(ls -d $work/case/$o | head -1)" ]; then
        echo "runTutorial: $tutorial did not produce $o" >&2
        status=1
    fi
done
[ $status = 0 ] && echo "runTutorial: $tutorial produced: $outputs"
exit $status
