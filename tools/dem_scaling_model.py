#!/usr/bin/env python3
"""A model of the distributed DEM's parallel efficiency on a cluster, from the cuts that
`rodbed decompose --json` reports (BENCHMARKS.md, "Distributed DEM: decomposition and a model past
this machine"). Per DEM step and rank:

    t_compute = owned rods x t_rod                    (t_rod = 1 / rate, one core)
    t_comm    = messages x latency + bytes / bandwidth + 2 x latency x ceil(log2 P)
    efficiency = t_compute(mean rank) / (t_compute(busiest) + t_comm(busiest))

The busiest rank's rods, ghosts and neighbours are each the largest over the ranks (they need
not be the same rank's, so t_comm is an upper bound). The two reductions are the rebuild
decision (`any`) and the contact-speed bound (`max`), each an allreduce of one value. Ghost
rods' own work (list building, the copies the pair loop reads) and the migration at a rebuild
are not counted.

Two message protocols:
  code:      what DemSystem::step sends today: three exchanges per step (the ghosts' refresh,
             140 bytes per ghost: id, shape, position, orientation, axis, velocity, omega; the
             reverse sums of force and of torque, 24 bytes per ghost each), each exchange a size
             message then the payload: 6 messages per neighbour, 188 bytes per ghost.
  decompose: what `rodbed decompose` counts: 2 messages per neighbour, 176 bytes per ghost.

    tools/dem_scaling_model.py DECOMPOSE_OUTPUT... [--rate 5.5e6] [--latency 2e-6]
        [--bandwidth 10e9] [--protocol code|decompose] [--cut bisection|stale_cut|slabs]

Each DECOMPOSE_OUTPUT is the stdout of `rodbed decompose ... --json` (its last line is read).
Prints a Markdown table, one row per bed and rank count: of the bisection (the re-cut where the
output has a stale cut too), or of the cut --cut names."""
import argparse
import json
import math

PROTOCOLS = {
    "code": {"messages_per_neighbour": 6, "bytes_per_ghost": 140 + 24 + 24,
             "bytes_per_neighbour": 3 * 8},
    "decompose": {"messages_per_neighbour": 2, "bytes_per_ghost": 176, "bytes_per_neighbour": 0},
}


def model(cut, ranks, rate, latency, bandwidth, protocol):
    p = PROTOCOLS[protocol]
    t_rod = 1.0 / rate
    mean_rods = cut["rods_total"] / ranks
    t_mean = mean_rods * t_rod
    t_busy = cut["rods_per_rank_max"] * t_rod
    t_busy_cost = cut["imbalance"] * t_mean  # the busiest by the cost model instead of by rods
    messages = p["messages_per_neighbour"] * cut["neighbours_per_rank_max"]
    nbytes = (p["bytes_per_ghost"] * cut["ghost_rods_per_rank_max"] +
              p["bytes_per_neighbour"] * cut["neighbours_per_rank_max"])
    t_lat = messages * latency
    t_bw = nbytes / bandwidth
    t_red = 2 * latency * math.ceil(math.log2(ranks)) if ranks > 1 else 0.0
    t_comm = t_lat + t_bw + t_red
    return {
        "mean_rods": mean_rods, "t_mean": t_mean, "t_busy": t_busy, "t_lat": t_lat, "t_bw": t_bw,
        "t_red": t_red, "t_comm": t_comm, "messages": messages, "bytes": nbytes,
        "eff": t_mean / (t_busy + t_comm), "eff_cost": t_mean / (t_busy_cost + t_comm),
        "eff_no_comm": t_mean / t_busy,
        "ghosts_per_owned": cut["ghost_rods_per_rank_mean"] / mean_rods if mean_rods else math.inf,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outputs", nargs="+")
    ap.add_argument("--rate", type=float, default=5.5e6, help="rod-steps/s on one core")
    ap.add_argument("--latency", type=float, default=2e-6, help="s per message")
    ap.add_argument("--bandwidth", type=float, default=10e9, help="bytes/s per link")
    ap.add_argument("--protocol", choices=sorted(PROTOCOLS), default="code")
    ap.add_argument("--cut", choices=["bisection", "stale_cut", "slabs"], default="bisection",
                    help="which cut of the output (stale_cut needs `--cut-from`)")
    a = ap.parse_args()
    print(f"rate {a.rate:.3g} rod-steps/s per core, latency {a.latency * 1e6:g} us per message, "
          f"bandwidth {a.bandwidth / 1e9:g} GB/s, protocol `{a.protocol}`, cut `{a.cut}`\n")
    print("| bed | ranks | rods/rank mean (max) | ghosts/rank mean (max) | ghosts / owned | "
          "neighbours max | msgs (max) | kB (max) | compute mean / busiest (us) | "
          "comm: latency + bytes + reductions (us) | efficiency | by cost | no comm |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for path in a.outputs:
        with open(path) as f:
            out = json.loads(f.read().strip().splitlines()[-1])
        for count in out["counts"]:
            cut, ranks = count.get(a.cut), count["ranks"]
            if cut is None or "error" in cut:
                continue
            m = model(cut, ranks, a.rate, a.latency, a.bandwidth, a.protocol)
            print(f"| {out['case']} ({out['rods']} rods) | {ranks} | {m['mean_rods']:.0f} "
                  f"({cut['rods_per_rank_max']}) | {cut['ghost_rods_per_rank_mean']:.0f} "
                  f"({cut['ghost_rods_per_rank_max']}) | {m['ghosts_per_owned']:.2f} | "
                  f"{cut['neighbours_per_rank_max']} | {m['messages']:.0f} | "
                  f"{m['bytes'] / 1e3:.1f} | {m['t_mean'] * 1e6:.1f} / {m['t_busy'] * 1e6:.1f} | "
                  f"{m['t_lat'] * 1e6:.0f} + {m['t_bw'] * 1e6:.1f} + {m['t_red'] * 1e6:.0f} = "
                  f"{m['t_comm'] * 1e6:.1f} | **{m['eff']:.3f}** | {m['eff_cost']:.3f} | "
                  f"{m['eff_no_comm']:.3f} |")


if __name__ == "__main__":
    main()
