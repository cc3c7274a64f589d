#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
#
# Tests of the LAMMPS plugin: builds it (build.sh, creating the venv if
# absent), then compares pair_style demcontact with pair_style granular in
# the same LAMMPS, serially and with `mpiexec -n 2`, and checks a restart
# continuation (tests/run_tests.py). Exits non-zero on any failure; a
# missing engine is a failure, never a skip.
#
#   adapters/lammps/test.sh [VENV]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="${1:-$here/build/venv}"
"$here/build.sh" "$venv"
venv="$(cd "$venv" && pwd)"
work="$here/build/test"
rm -rf "$work"
mkdir -p "$work"
# the same plugin built as if for another LAMMPS release: must refuse to load
DCP_OUT="$work/otherplugin.so" DCP_CXXFLAGS='-DDCP_LAMMPS_GIT="stable_2Aug2023_update3" -DDCP_LAMMPS_NUMVER=20230802' \
  "$here/build.sh" "$venv" > /dev/null
python3 "$here/tests/run_tests.py" "$venv" "$here/build/demcontactplugin.so" "$work"
