#!/usr/bin/env python3
"""Medians of an A/B log of bench/ab_coupled.sh: per bed, binary and thread count the rate
(rod-steps/s per DEM sub-step), the gas + coupling share of the loop and the phases in ms per
gas step, with the number of runs and their spread.

    bench/ab_summary.py ab.log
"""
import collections
import json
import statistics
import sys


def main():
    rows = collections.defaultdict(list)
    for line in open(sys.argv[1], encoding="utf-8"):
        parts = line.split(" ", 5)
        if len(parts) < 6 or not parts[5].startswith("{"):
            continue
        _, _, bed, which, threads, text = parts
        rows[(bed, which, threads)].append(json.loads(text))
    med = statistics.median
    print("%-18s %-4s %-3s %10s %8s  %s" % ("bed", "bin", "t", "rate", "gas%",
                                            "ms/gas step: phases (median)"))
    for key in sorted(rows):
        runs = rows[key]
        rates = [d["particle_steps_per_s"] for d in runs]
        share = (med([d["gas_coupling_percent_of_loop"] for d in runs])
                 if "gas_coupling_percent_of_loop" in runs[0] else float("nan"))
        phases = ""
        if "phases" in runs[0]:
            names = [p["phase"] for p in runs[0]["phases"]]
            phases = " ".join(
                "%s=%.3f" % (n[:8], med([[p for p in d["phases"] if p["phase"] == n][0]
                                         ["ms_per_gas_step"] for d in runs]))
                for n in names)
        print("%-18s %-4s %-3s %10.3e %8.1f  %s  (n=%d, min %.3e max %.3e)" % (
            key[0], key[1], key[2], med(rates), share, phases, len(runs), min(rates), max(rates)))


if __name__ == "__main__":
    main()
