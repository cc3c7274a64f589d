#!/usr/bin/env bash
# Runs LAMMPS `pair_style granular` on the same laws as the kernel's batch
# benchmarks and prints, per law, LAMMPS's Pair time per contact per step.
#
# What the figure includes: LAMMPS's whole pair loop for granular, i.e. the
# traversal of the half neighbour list, the contact-history lookup
# (fix NEIGH_HISTORY), the contact law, and the scatter of forces and torques
# to both atoms. It excludes neighbour-list builds (Neigh), communication and
# time integration, which LAMMPS times separately.
#
# Usage: perf/lammps/run.sh [steps] > lammps.txt
# Output lines: `<label> <name> <ns per contact per step> <contacts> <steps>`.
# Environment: DC_LAMMPS_LMP, the LAMMPS executable (default `lmp`, the
# Debian package lammps; perf/report.sh also passes the LAMMPS 2025 venv's
# `bin/lmp`), DC_LAMMPS_LABEL, the first word of each line (default
# `lammps`). Without the executable it prints nothing and exits 0, or fails
# (exit 1) under DC_REQUIRE_PEERS=1.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
steps=${1:-400}
lmp=${DC_LAMMPS_LMP:-lmp}
label=${DC_LAMMPS_LABEL:-lammps}
if ! command -v "$lmp" >/dev/null; then
    if [ "${DC_REQUIRE_PEERS:-0}" = 1 ]; then
        echo "error: LAMMPS executable '$lmp' not found (DC_REQUIRE_PEERS=1)" >&2
        exit 1
    fi
    echo "# $lmp not found: LAMMPS figures skipped" >&2
    exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run_law() {
    local name=$1 law=$2
    (cd "$work" && "$lmp" -in "$here/in.granular" -var law "$law" -var steps "$steps" \
        -log "log.$name" -screen none)
    # Pair time (s) of the timed run: the last "Pair |" line; contacts from
    # the thermo output (contact/atom counts each contact twice).
    local pair contacts
    pair=$(grep -E '^Pair +\|' "$work/log.$name" | tail -1 | awk '{print $3}')
    contacts=$(awk '/^ +'"$steps"' +[0-9]+ *$/ {print $2 / 2}' "$work/log.$name" | tail -1)
    awk -v p="$pair" -v c="$contacts" -v s="$steps" -v n="$name" -v l="$label" \
        'BEGIN { printf "%s %s %.3f %d %d\n", l, n, p * 1e9 / (c * s), c, s }'
}
# Linear spring-dashpot + Coulomb spring (k_n = 1e4 N/m, k_t = 5e3 N/m, mu = 0.5).
run_law linear_coulomb "hooke 1e4 0.5 tangential linear_history 5e3 0.5 0.5"
# Hertz (E = 1 GPa, nu = 0.3) + Mindlin (mu = 0.5) + rolling (spring-dashpot-slider).
run_law hertz_mindlin_rolling "hertz/material 1e9 0.5 0.3 tangential mindlin NULL 1.0 0.5 rolling sds 1e3 50 0.1"
