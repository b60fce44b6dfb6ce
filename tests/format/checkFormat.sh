#!/usr/bin/env bash
# The C++ sources follow the tree's .clang-format. Usage: checkFormat.sh <source dir>
# Skipped (status 77) without clang-format, or with a clang-format of another major version than
# the one the tree is formatted with (versions differ in details, so their verdicts would too).
# To format a file: clang-format -i FILE (clang-format 14, Debian 12's).
set -uo pipefail
src=$1
formattedWith=14
exe=$(command -v clang-format-$formattedWith || command -v clang-format) || {
    echo "checkFormat: clang-format is not installed; skipped"; exit 77; }
major=$("$exe" --version | sed -n 's/.*version \([0-9]*\).*/\1/p')
if [ "$major" != "$formattedWith" ]; then
    echo "checkFormat: $exe is version $major, the tree is formatted with $formattedWith; skipped"
    exit 77
fi
cd "$src"
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
else
    mapfile -t files < <(find libsrc applications utilities tests -name '*.cpp' -o -name '*.hpp')
fi
bad=()
for f in "${files[@]}"; do
    "$exe" --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
    echo "checkFormat: ${#bad[@]} of ${#files[@]} files differ from .clang-format (fix: $exe -i FILE):"
    printf '  %s\n' "${bad[@]}"
    exit 1
fi
echo "checkFormat: all ${#files[@]} C++ files follow .clang-format"
