#!/usr/bin/env bash
# The peers of the speed/accuracy report (perf/report.sh sources this file):
# valgrind (instruction counts), `lmp` (Debian package lammps), LAMMPS
# 22 Jul 2025 from the venv of `pip install "lammps[mpi]==2025.7.22.4.0"`
# (DC_LAMMPS_VENV, default adapters/lammps/build/venv) and the voro++ headers
# (voro++-dev).
#
# Run on its own (`perf/peers.sh`, from anywhere), it lists the missing
# peers; with DC_REQUIRE_PEERS=1 a missing peer is an error (exit 1),
# otherwise a note (exit 0, its part of the report is skipped).
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
require=${DC_REQUIRE_PEERS:-0}
venv=${DC_LAMMPS_VENV:-$root/adapters/lammps/build/venv}
lmp2025=$venv/bin/lmp

have_valgrind() { command -v valgrind >/dev/null; }
have_lmp() { command -v lmp >/dev/null; }
have_lmp2025() {
    local v
    [ -x "$lmp2025" ] && v=$("$lmp2025" -h 2>/dev/null) && [[ $v == *"22 Jul 2025"* ]]
}
have_voro() {
    [ -f "$root/ffi-tests/voro/compare.cpp" ] &&
        echo '#include <voro++/voro++.hh>' | c++ -x c++ -fsyntax-only - 2>/dev/null
}

# Lists the missing peers on stderr and sets `peers_missing` to their
# number; under DC_REQUIRE_PEERS=1 exits 1 if there is one.
check_peers() {
    local missing=() m
    have_valgrind || missing+=("valgrind (instruction counts)")
    have_lmp || missing+=("lmp, the Debian package lammps (LAMMPS peer)")
    have_lmp2025 || missing+=("LAMMPS 22 Jul 2025 at $lmp2025 (DC_LAMMPS_VENV)")
    have_voro || missing+=("voro++ headers, voro++-dev (voro++ comparison)")
    for m in "${missing[@]}"; do
        if [ "$require" = 1 ]; then
            echo "error: missing peer: $m" >&2
        else
            echo "# missing peer, its part skipped: $m" >&2
        fi
    done
    peers_missing=${#missing[@]}
    if [ "$require" = 1 ] && [ "$peers_missing" -gt 0 ]; then
        echo "error: DC_REQUIRE_PEERS=1 and ${#missing[@]} peer(s) missing" >&2
        exit 1
    fi
    return 0
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    set -euo pipefail
    check_peers
    if [ "$peers_missing" = 0 ]; then
        echo "peers: all present" >&2
    fi
fi
