#!/usr/bin/env python3
"""The cross-check table of ./Allrun: time-averaged q*_cond, Z_c and Z_b of pendular-lammps
(runs/lammps-<point>/series.txt) against shearFlowLiquid's (runs/pendular-<point>/
postProcessing/summary.json) at each point, with the same estimator (block averaging,
docs/physics.md section 6), written to postProcessing/crossCheck.csv.

Usage: crossCheck.py AVERAGE_FROM_STRAIN POINT...   (POINT: <model>-phi<phi>)"""
import csv
import json
import math
import statistics
import sys


def block_average(samples):
    """Mean and standard error as pendular's measure::BlockAverage: the samples averaged in
    pairs repeatedly; the error is the largest sigma/sqrt(n - 1) (sigma about the overall mean)
    over the first level and those that still have >= 8 blocks."""
    mean = statistics.fmean(samples)
    if len(samples) < 2:
        return mean, 0.0
    error, level, first = 0.0, list(samples), True
    while len(level) >= 8 or first:
        n = len(level)
        var = sum((v - mean) ** 2 for v in level) / n
        error = max(error, math.sqrt(var / (n - 1)))
        first = False
        if n < 4:
            break
        level = [0.5 * (level[2 * k] + level[2 * k + 1]) for k in range(n // 2)]
    return mean, error


def box_length(data):
    for line in open(data):
        if line.strip().endswith("xlo xhi"):
            lo, hi = map(float, line.split()[:2])
            return hi - lo
    raise SystemExit(f"crossCheck: no box in {data}")


def lammps_point(point, average_from, d, ell, epsilon, shear):
    run = f"runs/lammps-{point}"
    h = box_length(f"{run}/state.data")
    # q* = q_y / (-gamma dL/dy / d_p), the imposed gradient L_p,0/(H - 2 ell) (Eq. 32).
    scale = -shear * (0.5 * math.pi * epsilon * d**3 / (h - 2.0 * ell)) / d
    rows = [list(map(float, line.split())) for line in open(f"{run}/series.txt")
            if line.strip() and not line.startswith("#")]
    used = [r for r in rows if r[1] >= average_from - 1e-12]
    if not used:
        raise SystemExit(f"crossCheck: {run}: no samples from strain {average_from}")
    out = {}
    for name, col, f in (("qcondStar", 2, 1.0 / scale), ("Zc", 3, 1.0), ("Zb", 4, 1.0)):
        out[name] = block_average([r[col] * f for r in used])
    out["balance"] = max(abs(r[5]) for r in rows)
    out["negative"] = sum(1 for r in rows if min(r[6], r[7]) < 0.0)
    return out


def main():
    average_from = float(sys.argv[1])
    points = sys.argv[2:]
    table = []
    for point in points:
        s = json.load(open(f"runs/pendular-{point}/postProcessing/summary.json"))
        inputs = s["inputs"]
        lmp = lammps_point(point, average_from, float(inputs["particles.diameter"]),
                           float(inputs["liquid.layerThickness"]) * float(inputs["particles.diameter"]),
                           float(inputs["liquid.epsilon"]), float(inputs["shear.shearRate"]))
        row = {"point": point, "model": inputs["liquid.model"],
               "phi": inputs["particles.volumeFraction"], "gammaStar": inputs["shear.gammaStar"]}
        agree = True
        for name in ("qcondStar", "Zc", "Zb"):
            p, pe = s[name], s[name + "Error"]
            m, me = lmp[name]
            combined = math.hypot(pe, me)
            z = abs(m - p) / combined if combined > 0 else (0.0 if m == p else math.inf)
            agree = agree and z <= 2.0
            row.update({f"{name}Pendular": p, f"{name}PendularError": pe, f"{name}Lammps": m,
                        f"{name}LammpsError": me, f"{name}DiffOverCombinedError": z})
        row["within2CombinedErrors"] = "yes" if agree else "no"
        row["liquidBalanceRelError"] = max(lmp["balance"], s["liquidBalanceRelError"])
        row["negativeSamples"] = lmp["negative"]  # samples with a film or bridge below 0
        table.append(row)
    with open("postProcessing/crossCheck.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(table)
    print(f"cross-check from strain {average_from} (pendular | LAMMPS, mean ± standard error; "
          "|difference| / combined error):")
    for r in table:
        print(f"{r['point']}: " + ", ".join(
            f"{n} {r[n + 'Pendular']:.4g} ± {r[n + 'PendularError']:.2g} | "
            f"{r[n + 'Lammps']:.4g} ± {r[n + 'LammpsError']:.2g} ({r[n + 'DiffOverCombinedError']:.2f})"
            for n in ("qcondStar", "Zc", "Zb")) +
            f"; within 2 errors: {r['within2CombinedErrors']}, balance {r['liquidBalanceRelError']:.2g}")
    print("results: postProcessing/crossCheck.csv")


main()
