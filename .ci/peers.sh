#!/usr/bin/env bash
# The peer programs that tests and scripts build with or compare against,
# and the switch that makes them required.
#
# Peers (each probed by using it, not only by finding a file):
#   voro++    a C++ program using <voro++/voro++.hh> builds with ${CXX:-c++}
#             and -lvoro++ and computes the volume of a cube cell
#             (Debian: voro++ voro++-dev);
#   valgrind  runs /bin/true under --tool=none (Debian: valgrind);
#   lmp       LAMMPS runs a one-line input from stdin (Debian: lammps);
#   gfortran  ${FC:-gfortran} builds and runs an empty Fortran program;
#   cmake     cmake --version.
#
# The switch: DC_REQUIRE_PEERS=1 (set by .ci/run). With it a missing peer
# is an error; without it the part that needs the peer is skipped, with a
# "SKIPPED:" line on stderr.
#
# Sourced (`. .ci/peers.sh`), it defines `peer NAME`: returns 0 when NAME
# works. When it does not, under the switch it prints
# "FAILED: required peer NAME ..." and exits the calling script with status
# 1; otherwise it prints "SKIPPED: NAME ..." and returns 1, so that the
# caller writes `if peer valgrind; then ...; fi`.
#
# Run (`bash .ci/peers.sh [NAME...]`), it checks the named peers (default:
# all) and exits 1 on the first missing one under the switch, 0 otherwise.
# Tested by ffi-tests/tests/peers.rs (a peer taken off PATH fails under the
# switch, and only then).

# How to install each peer (Debian/Ubuntu), for the messages.
peer_install() {
    case "$1" in
    voro++) echo "apt-get install voro++ voro++-dev" ;;
    valgrind) echo "apt-get install valgrind" ;;
    lmp) echo "apt-get install lammps" ;;
    gfortran) echo "apt-get install gfortran" ;;
    cmake) echo "apt-get install cmake" ;;
    esac
}

# `peer_probe NAME`: 0 when NAME works, 1 when it does not, 2 for a name
# that is not a peer.
peer_probe() {
    local dir rc=1
    case "$1" in
    voro++)
        dir=$(mktemp -d "${TMPDIR:-/tmp}/dc-peer.XXXXXX") || return 1
        printf '%s\n' '#include <voro++/voro++.hh>' \
            'int main() { voro::voronoicell c; c.init(-1, 1, -1, 1, -1, 1);' \
            '  return c.volume() > 7.9 && c.volume() < 8.1 ? 0 : 1; }' >"$dir/probe.cpp"
        "${CXX:-c++}" "$dir/probe.cpp" -o "$dir/probe" -lvoro++ >/dev/null 2>&1 &&
            "$dir/probe" && rc=0
        rm -rf "$dir"
        return $rc
        ;;
    valgrind) valgrind -q --tool=none /bin/true >/dev/null 2>&1 ;;
    lmp) printf 'print dc_peer_ok\n' | lmp -log none 2>/dev/null | grep -q '^dc_peer_ok$' ;;
    gfortran)
        dir=$(mktemp -d "${TMPDIR:-/tmp}/dc-peer.XXXXXX") || return 1
        printf 'program probe\nend program probe\n' >"$dir/probe.f90"
        "${FC:-gfortran}" "$dir/probe.f90" -o "$dir/probe" >/dev/null 2>&1 && "$dir/probe" && rc=0
        rm -rf "$dir"
        return $rc
        ;;
    cmake) cmake --version >/dev/null 2>&1 ;;
    *) return 2 ;;
    esac
}

# `peer NAME`: see the head of this file.
peer() {
    local rc=0
    peer_probe "$1" || rc=$?
    if [ "$rc" -eq 0 ]; then
        return 0
    fi
    if [ "$rc" -eq 2 ]; then
        echo "FAILED: '$1' is not a peer (voro++, valgrind, lmp, gfortran, cmake)" >&2
        exit 1
    fi
    if [ "${DC_REQUIRE_PEERS:-}" = 1 ]; then
        echo "FAILED: required peer $1 is missing or does not work ($(peer_install "$1"));" \
            "DC_REQUIRE_PEERS=1 makes every peer required" >&2
        exit 1
    fi
    echo "SKIPPED: $1 is missing or does not work ($(peer_install "$1")); what needs it is skipped" >&2
    return 1
}

# Run as a script: check the named peers.
if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    set -euo pipefail
    [ $# -gt 0 ] || set -- voro++ valgrind lmp gfortran cmake
    for name in "$@"; do
        if peer "$name"; then
            echo "peer $name: ok"
        fi
    done
fi
