#!/usr/bin/env bash
# Optional tools for side-by-side comparisons and pictures, not needed to build or test:
# LIGGGHTS (the DEM engine of the paper's own code) with OpenMPI for the speed comparison in
# BENCHMARKS.md, and ParaView (pvpython) for offscreen screenshots of snapshots.
set -euo pipefail
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends liggghts openmpi-bin paraview
