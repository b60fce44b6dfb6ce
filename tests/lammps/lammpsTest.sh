#!/usr/bin/env bash
# pendular-lammps end to end (docs/lammps.md): the closed forms of the frozen chain (Eqs. 45,
# 47, with staticBed's tolerances), a wet-dry collision against binaryCollision, conservation
# of liquid in a sheared bed on 1-3 ranks, rank independence, restart, bad input; the same for
# heat (fix pendular/heat): the heat chain's closed form, conservation of energy on 1-3 ranks,
# restart, heat and liquid fixes on the same atoms.
# Usage: lammpsTest.sh <bin dir> <case> [ranks]
#   case: chain-A-5, chain-C-20, ... | conservation-C | conservation-B2 | ranks-C |
#         collision-B2 | collision-C | bridgeForce-willett | forceCollision-willett |
#         outputEvery-C | restart-C | badInput | heatChain-10 | heatConservation | heatWithLiquid | heatRestart
set -euo pipefail
bin=$1 case=$2 np=${3:-1}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "lammpsTest $case (np $np): $*" >&2; exit 1; }
cd "$work"

run() {  # run <input> [-var name value ...]: pendular-lammps on np ranks, output in log.out
    local input=$1
    shift
    if [ "$np" = 1 ]; then
        "$bin/pendular-lammps" -in "$here/cases/$input" -log none -nocite "$@" > log.out 2>&1
    else
        mpirun --allow-run-as-root --oversubscribe -np "$np" "$bin/pendular-lammps" \
            -in "$here/cases/$input" -log none -nocite "$@" > log.out 2>&1
    fi
}

# The columns of the thermo lines of the last run (between "Step" and "Loop time").
thermoRows() { awk '/^ *Step /{on=1; next} /^Loop time/{on=0} on && $1 ~ /^[0-9]+$/' log.out; }

phi=$(awk 'BEGIN { printf "%.17g", 1 - sqrt(3) / 2 }')  # phi_mobile of equal spheres (Eq. 22)

case $case in
chain-*)
    IFS=- read -r _ model n <<< "$case"
    run chain.in -var N "$n" -var model "$model" -var steps 50000 || {
        cat log.out; fail "pendular-lammps failed"; }
    line=$(grep '^RESULT' log.out) || { cat log.out; fail "no RESULT line"; }
    echo "$line"
    read -r _ _ q _ zc _ zb _ balance _ minFilm _ minBridge <<< "$line"
    # Eq. 45 (A): q* = 1 - 1/N; Eq. 47 (C, c_f = 1): q* = (1 - 1/N) phi/2. Within 1 %, as
    # tests/applications/StaticBedTest.cpp checks staticBed's chain.
    if [ "$model" = A ]; then expected=$(awk -v n="$n" 'BEGIN { printf "%.17g", 1 - 1 / n }')
    else expected=$(awk -v n="$n" -v p="$phi" 'BEGIN { printf "%.17g", (1 - 1 / n) * p / 2 }'); fi
    awk -v q="$q" -v e="$expected" 'BEGIN { d = q - e; if (d < 0) d = -d; exit !(d <= 0.01 * e) }' ||
        fail "q* = $q, expected $expected within 1 %"
    # Contacts: the N - 1 neighbour pairs, Z_c = 2 (N - 1)/N; bridges (C) the same pairs.
    zexp=$(awk -v n="$n" 'BEGIN { printf "%.17g", 2 * (n - 1) / n }')
    awk -v z="$zc" -v e="$zexp" 'BEGIN { d = z - e; if (d < 0) d = -d; exit !(d <= 1e-12) }' ||
        fail "Z_c = $zc, expected $zexp"
    if [ "$model" = C ]; then zbexp=$zexp; else zbexp=0; fi
    awk -v z="$zb" -v e="$zbexp" 'BEGIN { d = z - e; if (d < 0) d = -d; exit !(d <= 1e-12) }' ||
        fail "Z_b = $zb, expected $zbexp"
    awk -v b="$balance" 'BEGIN { exit !(b < 1e-12) }' || fail "balance error $balance"
    awk -v f="$minFilm" -v b="$minBridge" 'BEGIN { exit !(f >= 0 && b >= 0) }' ||
        fail "a negative volume: film $minFilm, bridge $minBridge"
    ;;
conservation-*)
    model=${case#conservation-}
    if [ "$model" = C ]; then keys="model C epsilon 1e-3 Gamma 0.1 shearRate 250"
    else keys="model $model epsilon 1e-3"; fi
    run shear.in -var keys "$keys" -var res "wetRegion wet dryRegion dry" -var steps 2000 \
        -var tag shear || { cat log.out; fail "pendular-lammps failed"; }
    thermoRows > rows
    [ "$(wc -l < rows)" -ge 100 ] || { cat log.out; fail "no thermo rows"; }
    # Columns: step films bridges injected removed balance Z_b minFilm minBridge straddling.
    awk '{ if ($6 > b) b = $6; if ($8 < f) f = $8; if ($9 < v) v = $9; if ($7 > z) z = $7;
           if ($4 > inj) inj = $4; if ($5 > rem) rem = $5; if ($10 > x) x = $10 }
         END { printf "max balance error %.3e, max Z_b %g, min film %g, min bridge %g, " \
               "injected %g, removed %g, bridges across ranks up to %d\n", b, z, f, v, inj,
               rem, x }' rows
    awk '$6 > 1e-12 { print; bad = 1 } END { exit bad }' rows ||
        fail "balance error above 1e-12 relative"
    awk '$8 < 0 || $9 < 0 { print; bad = 1 } END { exit bad }' rows || fail "a negative volume"
    # Not a trivial case: liquid was injected and removed by the reservoirs, and (B2, C)
    # bridges existed.
    awk '{ if ($4 > inj) inj = $4; if ($5 > rem) rem = $5; if ($7 > z) z = $7 }
         END { exit !(inj > 0 && rem > 0 && z > 0.5) }' rows ||
        fail "nothing happened (no injection, removal or bridges)"
    # compute pendular/bridges lists every bridge once (lower ID first): its volumes add up
    # to the bridge liquid of compute pendular/liquid.
    total=$(sed -n 's/^BRIDGES //p' log.out)
    awk '/^ITEM: TIMESTEP/ { n++ } n == 2' shear.bridges | sed -n '/ITEM: ENTRIES/,$p' | awk -v total="$total" '
        NR > 1 { n++; if ($1 >= $2 || seen[$1 " " $2]++) bad = 1; sum += $3 }
        END { d = sum - total; if (d < 0) d = -d
              printf "compute pendular/bridges: %d bridges, %.10e m3 (compute pendular/liquid " \
                     "%.10e)\n", n, sum, total
              exit !(n > 0 && !bad && d <= 1e-12 * total) }' ||
        fail "compute pendular/bridges does not list every bridge once"
    # On several ranks bridges straddle rank boundaries (on one rank there are none).
    awk -v np="$np" '{ if ($10 > x) x = $10 } END { exit !(np == 1 ? x == 0 : x > 0) }' rows ||
        fail "bridges across ranks: expected none on 1 rank, some on $np"
    ;;
ranks-*)
    # The same bed on 1 and on np ranks: the runs differ only in the order forces are summed,
    # so every film must agree to round-off, 1e-12 of L_p,0 (atoms matched by their initial
    # positions, which are the same bits on any number of ranks; their IDs are not).
    model=${case#ranks-}
    keys="model $model epsilon 1e-3 Gamma 0.1 shearRate 250"
    ranks=$np
    for np in 1 "$ranks"; do
        run shear.in -var keys "$keys" -var res "wetRegion wet dryRegion dry" -var steps 2000 \
            -var tag np$np || { cat log.out; fail "pendular-lammps failed"; }
        # initial position -> film, film plus half its bridges
        join <(sed -n '/ITEM: ATOMS/,$p' np$np.start | awk 'NR > 1 { print $1, $2 "," $3 "," $4 }' | sort) \
             <(sed -n '/ITEM: ATOMS/,$p' np$np.before | awk 'NR > 1 { print $1, $2, $3 }' | sort) |
            awk '{ print $2, $3, $4 }' | sort > films$np
    done
    np=$ranks
    [ "$(wc -l < films1)" = 125 ] && [ "$(wc -l < "films$np")" = 125 ] || fail "atoms missing"
    lp0=$(awk 'BEGIN { printf "%.17g", atan2(0, -1) / 2 * 1e-3 * 1e-9 }')
    join films1 "films$np" | awk -v lp0="$lp0" -v np="$np" '
        { for (c = 2; c <= 3; c++) { d = $c - $(c + 2); if (d < 0) d = -d; if (d > m) m = d } }
        END { printf "1 and %d ranks after 2000 steps: films differ by at most %.3e L_p,0\n",
              np, m / lp0; exit !(NR == 125 && m <= 1e-12 * lp0) }' ||
        fail "films on $np ranks differ from 1 rank by more than 1e-12 L_p,0"
    ;;
collision-*)
    # binaryCollision and pendular-lammps on the same head-on wet-dry collision: the same
    # contact law and time step (k_n, eta_n, dt from binaryCollision's summary.json), so the
    # bridge volume history (the study's Fig. 6) and the liquid moved must agree at every step
    # to round-off, 1e-12 L_p,0.
    model=${case#collision-}
    cp -r "$here/../../tutorials/binaryCollision/modelsB2vsC/"{system,constant} .
    "$bin/binaryCollision" --case . --set collision.film1=0 --set liquid.model="$model" \
        > binaryCollision.log 2>&1 || { cat binaryCollision.log; fail "binaryCollision failed"; }
    value() { sed -n "s/.*\"$1\": \([^,}]*\).*/\1/p" postProcessing/summary.json | head -1; }
    if [ "$model" = C ]; then keys="model C epsilon 1e-3 referenceTime $(value referenceTime)"
    else keys="model $model epsilon 1e-3"; fi
    run collision.in -var kn "$(value kn)" -var etan "$(value etan)" -var dt "$(value dt)" \
        -var steps "$(value steps)" -var keys "$keys" || { cat log.out; fail "pendular-lammps failed"; }
    thermoRows > lammps.rows
    awk -F, 'NR > 1 { print NR - 1, $7, $9 }' postProcessing/series.csv > pendular.rows
    awk 'NR == FNR { vb[$1] = $2; dry[$1] = $3; next }
         ($1 in vb) { n++; d = vb[$1] - $2; if (d < 0) d = -d; if (d > m) m = d
                      e = dry[$1] - $3; if (e < 0) e = -e; if (e > m) m = e
                      if (vb[$1] > 0) last = $1; if ($2 > 0) lastP = $1; if ($2 > top) top = $2 }
         END { printf "%d steps: V_b and the dry film agree within %.3e L_p,0 (largest V_b " \
               "%.6f L_p,0, last bridged step %d, binaryCollision %d)\n", n, m, top, last, lastP
               exit !(n > 100 && m <= 1e-12 && top > 0 && last == lastP) }' lammps.rows pendular.rows ||
        fail "the collision differs from binaryCollision's"
    ;;
bridgeForce-*)
    # Bridge forces (cohesion::BridgeForce on the fix's bridges) on the wet-dry collision, the
    # spheres on one rank or on two (the bridge then joins atoms of two ranks, each rank adds
    # the force to its own atom): equal and opposite, so the momentum stays what it was to
    # 1e-12 relative at every step, while the bridge exists and after it ruptured.
    # pitois: willett and pitois together (the viscous law's predicted velocities need the ghost
    # atom's half kick on 2 ranks).
    law=${case#bridgeForce-}
    laws="bridgeForce $law"
    [ "$law" = pitois ] && laws="bridgeForce willett viscousForce pitois"
    run collision.in -var kn 382.44779337466775 -var etan 6.707864858475793e-4 \
        -var dt 1.285026936634335e-6 -var steps 234 \
        -var keys "model C epsilon 1e-3 referenceTime 5.14e-5 $laws surfaceTension 0.02" ||
        { cat log.out; fail "pendular-lammps failed"; }
    thermoRows | awk 'NR == 1 { p0 = $4 } { d = $4 - p0; if (d < 0) d = -d; if (d > m) m = d
                                             if ($2 > 0) bridged++ }
        END { printf "momentum drift %.3e relative over %d steps, %d of them bridged\n",
              m / p0, NR, bridged; exit !(NR > 200 && bridged > 50 && m <= 1e-12 * p0) }' ||
        fail "bridge forces changed the momentum (or no bridge formed)"
    # compute pressure includes the bridge forces: its virial (pair and fixes) is sum x_i.f_i/(3V)
    # of the atoms' total forces at every step (a box that is not periodic, forces summing to
    # zero), to round-off; and differs from the pair's alone on the steps bridged out of contact.
    thermoRows | awk '{ d = $7 - $9; if (d < 0) d = -d; if (d > m) m = d
                        a = $9 < 0 ? -$9 : $9; if (a > top) top = a
                        if ($5 < 0 && $2 > 0 && $7 != 0 && $8 == 0) apart++ }
        END { printf "virial pressure = sum x.f/(3V) within %.3e Pa (largest %.3e Pa); %d steps " \
                     "with a bridge force only\n", m, top, apart
              exit !(top > 0 && m <= 1e-12 * top && apart > 20) }' ||
        fail "compute pressure does not include the bridge forces"
    ;;
forceCollision-*)
    # The wet-dry collision with a capillary law, against binaryCollision on the same contact law,
    # time step and t_ref, with the law off ("none") and on. Both apply the same bridge force to
    # the same state (V_b, separation; checked by instrumenting both, docs/lammps.md), but their
    # contact dashpots differ: pendular's takes end-of-step predicted velocities (docs/physics.md
    # §13, decision 3), LAMMPS's gran/hooke the half-step ones, which moves the overlap by ~1e-7 m
    # over a contact. Without the law that leaves the parting velocities dv_0 apart. With it the
    # zero crossing of the overlap may fall one step later in one code, which then applies one
    # more step of the unclipped dashpot's pull (-eta_n v_n at delta -> 0, decision 2): at most
    # eta_n v dt/m_eff more. So: V_b agrees at every step both are bridged (1e-12 L_p,0); the
    # last contact steps differ by at most one; |dv| <= dv_0 + eta_n v dt/m_eff; and if they
    # differ, with the impulse of binaryCollision's extra contact step removed, |dv| <= dv_0.
    # pitois: willett and pitois together; the fix gives the viscous law pendular's predicted
    # velocities (decision 3), without which |dv| was 3.0e-3, twice the bound.
    law=${case#forceCollision-}
    laws="bridgeForce $law"
    [ "$law" = pitois ] && laws="bridgeForce willett viscousForce pitois"
    cp -r "$here/../../tutorials/binaryCollision/modelsB2vsC/"{system,constant} .
    value() { sed -n "s/.*\"$1\": \([^,}]*\).*/\1/p" "$2" | head -1; }
    for f in none "$law"; do
        if [ "$f" = none ]; then keys="bridgeForce none"; else keys=$laws; fi
        set -- $keys
        sets=(--set "liquid.$1=$2")
        [ $# -gt 2 ] && sets+=(--set "liquid.$3=$4")
        "$bin/binaryCollision" --case . --set collision.film1=0 --set liquid.model=C "${sets[@]}" \
            --set liquid.surfaceTension=0.02 > binaryCollision.log 2>&1 ||
            { cat binaryCollision.log; fail "binaryCollision failed"; }
        cp postProcessing/summary.json "summary.$f"
        # step overlap force vn bridge/L_p,0
        awk -F, 'NR > 1 { print NR - 1, $3, $4, $5, $7 }' postProcessing/series.csv > "pendular.$f"
        s=summary.$f
        run collision.in -var kn "$(value kn "$s")" -var etan "$(value etan "$s")" \
            -var dt "$(value dt "$s")" -var steps "$(value steps "$s")" -var keys \
            "model C epsilon 1e-3 referenceTime $(value referenceTime "$s") $keys surfaceTension 0.02" ||
            { cat log.out; fail "pendular-lammps failed"; }
        thermoRows | awk '{ print $1, $5, $6, $2 }' > "lammps.$f"  # step overlap vn bridge/L_p,0
    done
    s=summary.$law
    awk -v etan="$(value etan "$s")" -v dt="$(value dt "$s")" -v law="$law" '
        FILENAME ~ /^pendular/ { k = (FILENAME ~ /none$/) ? "d" : "w"; P[k, $1] = $5; Po[k, $1] = $2
                                 Pf[k, $1] = $3; Pv[k] = $4; if ($2 > 0) Pc[k] = $1; next }
        { k = (FILENAME ~ /none$/) ? "d" : "w"; L[k, $1] = $4; Lv[k] = $3; if ($2 > 0) Lc[k] = $1
          if (k == "w" && $4 > 0 && P[k, $1] > 0) { n++; e = $4 - P[k, $1]; if (e < 0) e = -e
                                                   if (e > m) m = e } }
        END {
            meff = 1000 * atan2(0, -1) / 12 * 1e-9      # rho pi d^3 / 12
            dv0 = Lv["d"] - Pv["d"]; if (dv0 < 0) dv0 = -dv0
            dv = Lv["w"] - Pv["w"]; adv = dv < 0 ? -dv : dv
            bound = dv0 + etan * Pv["w"] * dt / meff
            corr = Pv["w"]; for (t = Lc["w"] + 1; t <= Pc["w"]; t++) corr -= Pf["w", t] * dt / meff
            dc = Lv["w"] - corr; if (dc < 0) dc = -dc
            printf "%s: V_b agrees within %.3e L_p,0 over %d bridged steps; last contact step " \
                   "%d (LAMMPS) %d (binaryCollision); parting v_n %.6f and %.6f (%.3e apart; " \
                   "without the law %.6f and %.6f, dv_0 = %.3e; bound %.3e); without the extra " \
                   "contact step %.3e\n", law, m, n, Lc["w"], Pc["w"], Lv["w"], Pv["w"], adv,
                   Lv["d"], Pv["d"], dv0, bound, dc
            dcs = Pc["w"] - Lc["w"]; if (dcs < 0) dcs = -dcs
            exit !(n > 50 && m <= 1e-12 && Lc["d"] == Pc["d"] && dcs <= 1 && adv <= bound &&
                   (dcs == 0 || dc <= dv0) && Lv["d"] - Lv["w"] > 10 * dv0)
        }' pendular.none pendular."$law" lammps.none lammps."$law" ||
        fail "the collision with $law differs from binaryCollision's beyond the dashpots' difference"
    ;;
outputEvery-*)
    # outputEvery N fills the per-atom outputs only every N steps (peratom_freq): a dump every 5
    # steps of the sheared bed with outputEvery 5 is byte for byte the dump of outputEvery 1
    # (every snapshot, so the outputs were filled at each of those steps), and a dump every 3
    # steps is refused by LAMMPS.
    model=${case#outputEvery-}
    keys="model $model epsilon 1e-3 Gamma 0.1 shearRate 250"
    res="wetRegion wet dryRegion dry"
    for every in 1 5; do
        run shear.in -var keys "$keys" -var res "$res outputEvery $every" -var steps 200 \
            -var atoms 5 -var final no -var tag every$every ||
            { cat log.out; fail "pendular-lammps failed with outputEvery $every"; }
    done
    snapshots=$(grep -c 'ITEM: TIMESTEP' every5.atoms)
    [ "$snapshots" = 41 ] || fail "$snapshots snapshots, expected 41"
    cmp every1.atoms every5.atoms || fail "the outputs of outputEvery 5 differ from outputEvery 1"
    echo "outputEvery 5: $snapshots snapshots identical to outputEvery 1"
    if run shear.in -var keys "$keys" -var res "$res outputEvery 5" -var steps 20 -var atoms 3 \
        -var final no -var tag every3; then fail "a dump every 3 steps of outputEvery 5 ran"; fi
    grep -q 'Dump custom and fix not computed at compatible times' log.out ||
        { cat log.out; fail "a dump every 3 steps of outputEvery 5: not LAMMPS's refusal"; }
    ;;
restart-*)
    model=${case#restart-}
    keys="model $model epsilon 1e-3 Gamma 0.1 shearRate 250"
    run shear.in -var keys "$keys" -var res "dryBridges yes" -var steps 500 -var tag shear || {
        cat log.out; fail "pendular-lammps failed"; }
    run restart.in -var keys "$keys" -var res "dryBridges yes" -var tag shear || {
        cat log.out; fail "pendular-lammps failed on the restart"; }
    # Columns id film film+half-bridges bridges (x y z follow; write_restart maps them into
    # the periodic box, which may change their last bits).
    sed -n '/ITEM: ATOMS/,$p' shear.before | cut -d' ' -f1-4 > before
    sed -n '/ITEM: ATOMS/,$p' shear.after | cut -d' ' -f1-4 > after
    [ "$(wc -l < before)" = 126 ] || fail "the dump has $(wc -l < before) lines, not 126"
    awk 'NR > 1 && $4 > 0 { n++ } END { exit !(n > 0) }' before || fail "no bridges to restore"
    diff before after > /dev/null || { diff before after | head; fail "restart changed atoms"; }
    echo "every film and bridge restored ($(awk 'NR > 1 { n += $4 } END { print n / 2 }' before) bridges)"
    ;;
heatChain-*)
    n=${case#heatChain-}
    run heatChain.in -var N "$n" -var steps 25000 || { cat log.out; fail "pendular-lammps failed"; }
    line=$(grep '^RESULT' log.out) || { cat log.out; fail "no RESULT line"; }
    echo "$line"
    read -r _ _ q _ zc _ balance _ minT _ maxT <<< "$line"
    # Steady state of the chain, ends held at theta = 1 and 0 (tests/applications/
    # StaticBedTest.cpp, HeatChainReachesLinearProfileAndConductanceFlux): q* = C delta s^2
    # (N - 1)/(N d^3) with delta = d - s, within 1 %, as staticBed's test checks.
    expected=$(awk -v n="$n" 'BEGIN { d = 1e-3; s = d * (1 - 1e-6)
                                      printf "%.17g", 1.5 * (d - s) * s * s * (n - 1) / (n * d ^ 3) }')
    awk -v q="$q" -v e="$expected" 'BEGIN { d = q - e; if (d < 0) d = -d; exit !(d <= 0.01 * e) }' ||
        fail "q* = $q, expected $expected within 1 %"
    zexp=$(awk -v n="$n" 'BEGIN { printf "%.17g", 2 * (n - 1) / n }')
    awk -v z="$zc" -v e="$zexp" 'BEGIN { d = z - e; if (d < 0) d = -d; exit !(d <= 1e-12) }' ||
        fail "Z_c = $zc, expected $zexp"
    awk -v b="$balance" 'BEGIN { exit !(b < 1e-12) }' || fail "balance error $balance"
    awk -v a="$minT" -v b="$maxT" 'BEGIN { exit !(a >= 0 && b <= 1) }' ||
        fail "theta left [0, 1]: $minT .. $maxT"
    # A linear profile: theta_k = 1 - (k - 1)/(N - 1) within 1 % of the end-to-end difference.
    sed -n '/ITEM: ATOMS/,$p' chain.theta | awk -v n="$n" '
        NR > 1 { e = 1 - ($1 - 1) / (n - 1); d = $3 - e; if (d < 0) d = -d; if (d > m) m = d }
        END { printf "linear profile within %.3e\n", m; exit !(NR == n + 1 && m <= 0.01) }' ||
        fail "the profile is not linear"
    # compute pendular/heat region: the inner N-2 atoms and the N-2 contacts whose midpoints lie
    # in the region. In the steady state every contact carries the same Q, so the region's
    # q_y = (N-2) Q s/((N-2) d^3) is N/(N-1) times the whole chain's (N-1) Q s/(N d^3); Z_c =
    # 2 (N-2)/(N-2) = 2 (the chain's 2 (N-1)/N); the mean theta of the inner atoms is 1/2 by
    # the profile's symmetry; the extremes stay the whole group's (the reservoirs' 0 and 1).
    # 1e-5: the longest chain (20) is 1.4e-7 from its steady state after these steps; without
    # the region the ratio would be 1 and Z_c 2 (N-1)/N.
    region=$(grep '^REGION' log.out) || { cat log.out; fail "no REGION line"; }
    echo "$region"
    read -r _ _ qr _ qa _ zr _ mr _ lo _ hi <<< "$region"
    awk -v qr="$qr" -v qa="$qa" -v zr="$zr" -v mr="$mr" -v lo="$lo" -v hi="$hi" -v n="$n" '
        function abs(v) { return v < 0 ? -v : v }
        BEGIN { ratio = qr / qa; e = n / (n - 1)
                printf "region: q_y/q_y(all) = %.12g (expected %.12g), Z_c = %.17g, mean theta %.12g\n",
                       ratio, e, zr, mr
                exit !(abs(ratio - e) <= 1e-5 * e && abs(zr - 2) <= 1e-12 && abs(mr - 0.5) <= 1e-5 &&
                       lo == 0 && hi == 1) }' ||
        fail "compute pendular/heat region does not average over the region's atoms and pairs"
    ;;
heatConservation)
    # Energy: sum m c_p theta T_ref plus the removed minus the injected heat stays the initial
    # energy to 1e-12 relative at every row, with heat injected and removed by the reservoirs
    # and (on several ranks) contacts between atoms of two ranks; theta stays in [0, 1].
    run heatShear.in -var steps 2000 -var tag shear || { cat log.out; fail "pendular-lammps failed"; }
    thermoRows > rows
    [ "$(wc -l < rows)" -ge 100 ] || { cat log.out; fail "no thermo rows"; }
    # Columns: step energy injected removed balance Z_c minTheta maxTheta acrossRanks.
    awk '{ if ($5 > b) b = $5; if ($9 > x) x = $9 } END { printf "max balance error %.3e, " \
         "injected %g J, removed %g J, contacts across ranks up to %d\n", b, $3, $4, x }' rows
    awk '$5 > 1e-12 { print; bad = 1 } END { exit bad }' rows ||
        fail "balance error above 1e-12 relative"
    awk '$7 < 0 || $8 > 1 { print; bad = 1 } END { exit bad }' rows || fail "theta left [0, 1]"
    awk 'END { exit !($3 > 0 && $4 > 0) }' rows || fail "no heat injected or removed"
    awk -v np="$np" '{ if ($9 > x) x = $9 } END { exit !(np == 1 ? x == 0 : x > 0) }' rows ||
        fail "contacts across ranks: expected none on 1 rank, some on $np"
    ;;
heatWithLiquid)
    # A heat fix and a liquid fix on the same atoms (no bridge forces, so the atoms move alike):
    # every theta is what the heat fix alone gives, and both books balance to 1e-12.
    run heatShear.in -var steps 1000 -var tag alone || { cat log.out; fail "pendular-lammps failed"; }
    run heatShear.in -var steps 1000 -var tag both -var liquid yes ||
        { cat log.out; fail "pendular-lammps failed with both fixes"; }
    thermoRows | awk '$5 > 1e-12 || $10 > 1e-12 { print; bad = 1 } END { exit bad }' ||
        fail "a balance error above 1e-12 with both fixes"
    grep '^LIQUID' log.out | awk '{ exit !($3 > 0) }' || fail "the liquid fix formed no bridges"
    cmp <(sed -n '/ITEM: ATOMS/,$p' alone.before | cut -d' ' -f1-2) \
        <(sed -n '/ITEM: ATOMS/,$p' both.before | cut -d' ' -f1-2) ||
        fail "the liquid fix changed the temperatures"
    echo "125 temperatures identical with and without the liquid fix"
    ;;
heatRestart)
    run heatShear.in -var steps 500 -var tag shear || { cat log.out; fail "pendular-lammps failed"; }
    run heatRestart.in -var tag shear || { cat log.out; fail "pendular-lammps failed on the restart"; }
    # Columns id theta (the contacts of column 3 are recomputed from the positions, which the
    # restart file holds mapped into the box and its ghosts with the box deformed at the step).
    sed -n '/ITEM: ATOMS/,$p' shear.before | cut -d' ' -f1-2 > before
    sed -n '/ITEM: ATOMS/,$p' shear.after | cut -d' ' -f1-2 > after
    [ "$(wc -l < before)" = 126 ] || fail "the dump has $(wc -l < before) lines, not 126"
    awk 'NR > 1 && $2 > 0 && $2 < 1 { n++ } END { exit !(n > 10) }' before ||
        fail "too few temperatures strictly between 0 and 1 to test"
    diff before after > /dev/null || { diff before after | head; fail "restart changed theta"; }
    echo "every theta restored"
    ;;
badInput)
    # name | -var settings | what the message must contain
    status=0
    while IFS='|' read -r name vars expected; do
        [ -n "$name" ] || continue
        eval "set -- $vars"
        if run bad.in "$@"; then
            echo "$name: accepted"; status=1; continue
        fi
        if grep -q '^RAN' log.out; then echo "$name: ran before failing"; status=1; continue; fi
        if ! grep -q -- "$expected" log.out; then
            echo "$name: message without '$expected':"; grep ERROR log.out || tail -3 log.out
            status=1; continue
        fi
        echo "$name: $(grep -m1 ERROR log.out)"
    done <<'CASES'
range|-var fixargs "model C epsilon 0.2 referenceTime 1e-3"|ERROR: fix pendular/liquid: epsilon 0.2 is out of range (allowed: 0 < value <= 0.1)
negative|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 fillingRate -1"|fillingRate -1 is out of range (allowed: 0 < value)
notNumber|-var fixargs "model C epsilon 1e-3 referenceTime soon"|referenceTime soon is not a finite number
noModel|-var fixargs "epsilon 1e-3 referenceTime 1e-3"|missing required keyword model
noEpsilon|-var fixargs "model C referenceTime 1e-3"|missing required keyword epsilon
noTime|-var fixargs "model C epsilon 1e-3"|missing required keyword referenceTime
unknownModel|-var fixargs "model D epsilon 1e-3 referenceTime 1e-3"|model D is not valid (allowed: none, A, B1, B2, C)
unknownKeyword|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 colour red"|unknown keyword colour
twice|-var fixargs "model C epsilon 1e-3 epsilon 2e-3 referenceTime 1e-3"|keyword epsilon given twice
noValue|-var fixargs "model C epsilon 1e-3 referenceTime"|expected keyword value pairs
gammaWithoutShear|-var fixargs "model C epsilon 1e-3 Gamma 0.1"|keyword Gamma needs keyword shearRate
rulesForA|-var fixargs "model A epsilon 1e-3 referenceTime 1e-3 rules study2014"|keyword rules is used only by the bridge models B2 and C
unusedKeyword|-var fixargs "model A epsilon 1e-3 referenceTime 1e-3 fillingRate 2"|keyword fillingRate is not used by model A
badRule|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 bridgeLifetime forever"|bridgeLifetime forever is not valid (allowed: lian, filmContact)
badRegion|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 wetRegion nowhere"|wetRegion nowhere: region nowhere does not exist
badBool|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 dryBridges maybe"|dryBridges maybe is not valid (allowed: yes, no)
atomic|-var atomstyle atomic|atom_style has no per-atom radius
units|-var units cgs|units cgs is not supported (allowed: si)
newtonOn|-var newton on|requires newton_pair off
notGranular|-var pair "zero 1e-3"|requires a granular pair style
forceWithoutBridges|-var fixargs "model A epsilon 1e-3 referenceTime 1e-3 bridgeForce willett surfaceTension 0.02"|bridgeForce willett needs a liquid model with bridges
unknownLaw|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 bridgeForce glue"|bridgeForce glue is not valid (allowed: none, willett, rabinovich)
noSurfaceTension|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 bridgeForce willett"|bridgeForce willett needs the liquid's surface tension
outputEveryZero|-var fixargs "model A epsilon 1e-3 outputEvery 0"|fix pendular/liquid: outputEvery 0 is out of range (allowed: 1 <= value)
heatOutputEvery|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1 outputEvery 2.5"|fix pendular/heat: outputEvery 2.5 is not an integer
computeWithoutFix|-var computefix nofix|compute pendular/liquid: fix ID nofix does not exist
heatRange|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity -1"|ERROR: fix pendular/heat: conductivity -1 is out of range (allowed: 0 < value)
heatCapacity|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1 heatCapacity 0"|heatCapacity 0 is out of range (allowed: 0 < value)
heatNotNumber|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1 temperature warm"|temperature warm is not a finite number
heatNoConductivity|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductanceConstant 2"|missing required keyword conductivity
heatPeWithoutShear|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "Pe 1e-3"|keyword Pe needs keyword shearRate
heatShearWithoutPe|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1 shearRate 250"|keyword shearRate is used only with keyword Pe
heatUnknownKeyword|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1 epsilon 1e-3"|unknown keyword epsilon
heatUnknownModel|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "model radiation conductivity 1"|model radiation is not valid (allowed: none, conduction)
heatModelNone|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "model none"|model none moves no heat
heatBadRegion|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1 coldRegion nowhere"|coldRegion nowhere: region nowhere does not exist
heatNoVariable|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1 temperature v_none"|temperature variable none does not exist
heatAtomic|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1" -var atomstyle atomic|fix pendular/heat: atom_style has no per-atom radius
heatUnits|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1" -var units cgs|fix pendular/heat: units cgs is not supported (allowed: si)
heatNewtonOn|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1" -var newton on|fix pendular/heat: requires newton_pair off
heatNotGranular|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1" -var pair "zero 1e-3"|fix pendular/heat: requires a granular pair style
heatComputeOnLiquid|-var computestyle pendular/heat|compute pendular/heat: fix liq is of style pendular/liquid, not pendular/heat
heatComputeWithoutFix|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1" -var computefix nofix|compute pendular/heat: fix ID nofix does not exist
computeNoRegion|-var computefix "liq region nowhere volume 1e-9"|compute pendular/liquid: region nowhere does not exist
computeRegionNoVolume|-var computefix "liq region box"|compute pendular/liquid: region box needs the keyword volume
heatComputeNoRegion|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1" -var computefix "liq region nowhere volume 1e-9"|compute pendular/heat: region nowhere does not exist
heatComputeRegionNoVolume|-var fixstyle pendular/heat -var computestyle pendular/heat -var fixargs "conductivity 1" -var computefix "liq region box"|compute pendular/heat: region box needs the keyword volume
viscousUnresolved|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 viscousForce pitois viscosity 1"|viscosity 1 is not resolved by timestep 1e-06: the Pitois force (viscousForce pitois) is a dashpot 6 pi mu_l R\*^2/s, largest at s = viscousMinSeparation r_eff = 0.001 r_eff, and one step changes the relative velocity of two atoms of diameter 0.001 m by 9 mu_l dt/(c_min rho d^2) = 9 (allowed: <= 0.1
viscousDerived|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 viscousForce pitois surfaceTension 0.02"|surfaceTension 0.02 derives viscosity = .* Pa s by Eq. 21 (with referenceTime), which is not resolved by timestep 1e-06
capillaryUnresolved|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 bridgeForce willett surfaceTension 40"|surfaceTension 40 pulls atoms deeper into contact than the contact resolves: the pair style's spring (gran/hooke, kn = 1000 N/m) balances a bridge's force F_cap = 2 pi sigma_l r_eff at the overlap F_cap/(k_n d) = pi sigma_l/k_n = 0.126 d (allowed: <= 0.1 d: surfaceTension <= 31.8 N/m at this kn, or kn >= 1257 N/m)
capillaryDerived|-var fixargs "model C epsilon 1e-3 referenceTime 1e-3 bridgeForce willett viscosity 100"|viscosity 100 derives surfaceTension = 50 N/m by Eq. 21 (with referenceTime), which pulls atoms deeper into contact than the contact resolves
CASES
    [ "$status" = 0 ] || fail "some bad inputs were not refused as they should be"
    ;;
*) fail "unknown case $case" ;;
esac
echo "lammpsTest $case (np $np): passed"
