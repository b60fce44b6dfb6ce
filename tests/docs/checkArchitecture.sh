#!/usr/bin/env bash
# checkArchitecture.sh SOURCE_DIR: docs/architecture.md's table "To add X, touch these files"
# against the code. For each fenced block of a "### To add" section: its "# grep:" pattern is
# run over libsrc/, applications/ and utilities/ (C++ sources and CMakeLists, libsrc/lammps left
# out) and must find exactly the files the block lists; the summary table's count must be that
# number; the "# registry:" line (FILE: TEXT) must find TEXT in FILE. Exit 0 if all agree.
set -uo pipefail
src=${1:?usage: checkArchitecture.sh SOURCE_DIR}
page=$src/docs/architecture.md
[ -f "$page" ] || { echo "no $page"; exit 1; }
cd "$src" || exit 1
failed=0
fail() { echo "checkArchitecture: $*"; failed=1; }

# The summary table's rows: "| to add | example | count |", in page order.
mapfile -t counts < <(awk -F'|' '/^\| to add \|/{t=1; next} t && /^\|---/{next}
    t && /^\|/{gsub(/ /, "", $4); print $4; next} t{exit}' "$page")
# The blocks, in page order: pattern, registry line, listed files.
blocks=$(awk '/^### To add /{s=1; next} s && /^```/{if (inb) {print "@end"; inb=0; s=0} else inb=1; next}
    inb{print}' "$page")
[ ${#counts[@]} -ge 5 ] || fail "the summary table has ${#counts[@]} rows, 5 expected"
row=0 pattern="" registry="" listed=()
while IFS= read -r line; do
    case $line in
    "# grep: "*) pattern=${line#\# grep: } ;;
    "# registry: "*) registry=${line#\# registry: } ;;
    "@end")
        found=$(grep -rlE "$pattern" libsrc applications utilities --include='*.cpp' \
                    --include='*.hpp' --include='*.h' --include=CMakeLists.txt |
                grep -v '^libsrc/lammps/' | sort)
        want=$(printf '%s\n' "${listed[@]}" | sort)
        if [ "$found" != "$want" ]; then
            fail "'$pattern': the files differ from the page (< page, > code):"
            diff <(echo "$want") <(echo "$found") | grep '^[<>]'
        fi
        n=$(echo "$found" | grep -c .)
        [ "${counts[$row]:-}" = "$n" ] ||
            fail "'$pattern': the table says ${counts[$row]:-nothing}, the code has $n files"
        file=${registry%%: *} text=${registry#*: }
        grep -qF -- "$text" "$file" 2>/dev/null || fail "'$pattern': '$text' is not in $file"
        echo "checkArchitecture: '$pattern': $n files"
        row=$((row + 1)) pattern="" registry="" listed=()
        ;;
    *) listed+=("$line") ;;
    esac
done <<< "$blocks"
[ "$row" = "${#counts[@]}" ] || fail "$row blocks for ${#counts[@]} table rows"

# The layers: the folders of the "## Layers" table in page order; a folder may include only
# folders listed before it.
mapfile -t layers < <(awk '/^## Layers/{s=1; next} s && /^## /{exit}
    s && /^\| / {n = split($0, c, "|"); t = c[3]; while (match(t, /`[a-z]+\/`/)) {
        print substr(t, RSTART + 1, RLENGTH - 3); t = substr(t, RSTART + RLENGTH) } }' "$page")
[ ${#layers[@]} -ge 10 ] || fail "the layers table names ${#layers[@]} folders"
for ((k = 0; k < ${#layers[@]}; k++)); do
    d=${layers[$k]} allowed=" ${layers[*]:0:$k} "
    for used in $(grep -rhoE '#include "[a-z]+/' "libsrc/$d" | sed 's|#include "||; s|/||' | sort -u); do
        [ "$used" = "$d" ] || [[ $allowed == *" $used "* ]] ||
            fail "libsrc/$d includes $used/, which the layers table lists after it"
    done
done
echo "checkArchitecture: ${#layers[@]} layers in order"
[ "$failed" = 0 ] && echo "checkArchitecture: the page's counts are the code's"
exit "$failed"
