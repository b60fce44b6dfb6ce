#!/usr/bin/env bash
# checkPage.sh SOURCE BIN: runs docs/validation/makeFigures (fits only, NO_PLOTS) on the tables
# committed in docs/validation/data/ and compares every fitted number it prints (fits.txt:
# FIT PARAMETER VALUE ERROR) with the one docs/validation.md states. The page states them in
# tables whose rows begin with the fit's name in backticks (`collapse-study2014`) and whose
# header names the parameters: φ_c, a, b, s, s_qs, χ²/dof, p(k_inert), p(q*_qs). A cell is
# "V ± E" (|V - fitted| <= E, and E within a factor 2 of the fitted error, or no more than a unit of E's
# last digit away), "V (held)" (the fit must have held it at V), "V" (χ²/dof: the fitted value
# rounds to it, within 2 %), or "—" (not stated). Every fit makeFigures makes must have its row,
# and every row must name a fit it makes, so the page and its data cannot drift apart.
set -euo pipefail
src=$1 bin=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
PENDULAR_BIN=$bin OUT=$out NO_PLOTS=1 "$src/docs/validation/makeFigures" "$src/docs/validation/data" \
    > "$out/makeFigures.txt" 2>&1 || { cat "$out/makeFigures.txt"; echo "checkPage: makeFigures failed" >&2; exit 1; }
[ -s "$out/fits.txt" ] || { echo "checkPage: makeFigures printed no fit" >&2; exit 1; }
awk '
function num(s) { gsub(/[ *]/, "", s); gsub(/−/, "-", s); gsub(/·10⁻/, "e-", s); return s }
function digitUnit(s,   d) {   # a unit of the last digit of the number s as written
    s = num(s); sub(/[eE].*/, "", s)
    if (index(s, ".") == 0) return 1
    d = length(s) - index(s, "."); return 10 ^ -d
}
function abs(x) { return x < 0 ? -x : x }
FNR == NR { value[$1, $2] = $3; error[$1, $2] = $4; fits[$1] = 1; next }
/^\|/ {
    n = split($0, c, "|")
    if (c[2] ~ /^ *fit *$/) {                          # a header: the parameter of each column
        delete param
        for (i = 3; i < n; ++i) {
            h = c[i]; gsub(/^ +| +$/, "", h)
            param[i] = h == "φ_c" ? "phic" : h == "a" ? "a" : h == "b" ? "b" : h == "s" ? "sInertial" \
                     : h == "s_qs" ? "sQuasiStatic" : h == "χ²/dof" ? "chi2dof" \
                     : h == "p(k_inert)" ? "kInertialExponent" : h == "p(q*_qs)" ? "quasiStaticExponent" : ""
        }
        next
    }
    if (!match(c[2], /`collapse-[^`]*`/)) next
    fit = substr(c[2], RSTART + 1, RLENGTH - 2); stated[fit] = 1
    if (!(fit in fits)) { printf "page line %d: %s is not a fit makeFigures makes\n", FNR, fit; bad++; next }
    for (i = 3; i < n; ++i) {
        if (!(i in param) || param[i] == "") continue
        p = param[i]; cell = c[i]; gsub(/^ +| +$/, "", cell)
        if (cell == "—" || cell == "") continue
        if (!((fit, p) in value)) { printf "page line %d: %s has no %s\n", FNR, fit, p; bad++; continue }
        v = value[fit, p]; e = error[fit, p]; ++checked
        if (cell ~ /\(held\)/) {
            sub(/ *\(held\).*/, "", cell)
            if (e != "fixed" || abs(num(cell) - v) > digitUnit(cell)) {
                printf "page line %d: %s %s = %s held; the fit: %s (%s)\n", FNR, fit, p, cell, v, e; bad++ }
        } else if (cell ~ /±/) {
            split(cell, ve, "±"); pv = num(ve[1]) + 0; pe = num(ve[2]) + 0
            if (abs(pv - v) > pe || (e != "-" && e != "fixed" && (pe > 2 * e + digitUnit(ve[2]) || pe < e / 2 - digitUnit(ve[2])))) {
                printf "page line %d: %s %s = %s; the fit: %s ± %s\n", FNR, fit, p, cell, v, e; bad++ }
        } else if (abs(num(cell) - v) > digitUnit(cell) && abs(num(cell) - v) > 0.02 * abs(v)) {
            printf "page line %d: %s %s = %s; the fit: %s\n", FNR, fit, p, cell, v; bad++
        }
    }
}
END {
    for (f in fits) if (!(f in stated)) { printf "the page states no row for the fit %s\n", f; bad++ }
    printf "checkPage: %d numbers of %d fits compared, %d differ\n", checked, length(fits), bad
    exit bad > 0
}' "$out/fits.txt" "$src/docs/validation.md"
