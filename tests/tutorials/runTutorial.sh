#!/usr/bin/env bash
# Runs a tutorial's Allrun in a reduced form on a fresh copy and checks that its outputs exist.
# Usage: runTutorial.sh <source dir> <bin dir> <tutorial> "<outputs>" [Allrun arguments...]
# <outputs> is a space-separated list of paths (globs allowed) relative to the case.
# TUTORIAL_CHECKS: physics figures the README states, checked after the run, separated by '|':
#   json FILE KEY EXPECTED RELTOL     a top-level number of a summary.json, |v - E| <= RELTOL |E|
#   jsonBelow FILE KEY BOUND          the same number, |v| <= BOUND (a balance error)
#   csv FILE ROW COLUMN EXPECTED RELTOL
#   csvBelow FILE ROW COLUMN BOUND    a CSV cell: ROW is COLUMN=VALUE (the first row whose COLUMN
#                                     equals VALUE) or max (the largest value of the column)
# FILE is relative to the case.
set -euo pipefail
src=$1 bin=$2 tutorial=$3 outputs=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/etc/pendularFunctions"
pendularCopyCase "$src/tutorials/$tutorial" "$work/case"  # its input only, whether it has run or not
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

check() {  # one TUTORIAL_CHECKS entry
    local kind=$1 file=$work/case/$2 value
    case $kind in
        json|jsonBelow)
            value=$(sed -n "s/^  \"$3\": \([^,]*\),\{0,1\}\$/\1/p" "$file" | head -1)
            shift 3 ;;
        csv|csvBelow)
            value=$(awk -F, -v sel="$3" -v col="$4" '
                NR == 1 { for (i = 1; i <= NF; ++i) idx[$i] = i; split(sel, s, "=")
                          if (!(col in idx) || (sel != "max" && !(s[1] in idx))) exit 1; next }
                sel == "max" { v = $idx[col] + 0; if (!n++ || v > best) best = v; next }
                $idx[s[1]] == s[2] { print $idx[col]; exit }
                END { if (sel == "max" && n) print best }' "$file")
            shift 4 ;;
        *) echo "runTutorial: unknown check kind '$kind'" >&2; return 1 ;;
    esac
    if [ -z "$value" ]; then
        echo "runTutorial: $tutorial: no value for the check '$c'" >&2; return 1
    fi
    local ok
    case $kind in
        *Below) ok=$(awk -v v="$value" -v b="$1" 'BEGIN { if (v < 0) v = -v; print (v <= b) }')
                what="|$value| <= $1" ;;
        *) ok=$(awk -v v="$value" -v e="$1" -v t="$2" \
                    'BEGIN { d = v - e; if (d < 0) d = -d; a = e < 0 ? -e : e; print (d <= t * a) }')
           what="$value = $1 within $2 (relative)" ;;
    esac
    if [ "$ok" = 1 ]; then
        echo "runTutorial: $tutorial: $what, as its README says"
    else
        echo "runTutorial: $tutorial: the check '$c' fails: not $what" >&2
        return 1
    fi
}
if [ $status = 0 ] && [ -n "${TUTORIAL_CHECKS:-}" ]; then
    IFS='|' read -ra checks <<< "$TUTORIAL_CHECKS"
    for c in "${checks[@]}"; do
        # shellcheck disable=SC2086
        check $c || status=1
    done
fi
exit $status
