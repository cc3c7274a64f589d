#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Compares two LAMMPS custom dumps (id xu yu zu vx vy vz omegax omegay omegaz,
sorted by id) snapshot by snapshot. For each snapshot and each of the three
groups (positions, velocities, angular velocities) the error is
max |a - b| / max |b| over the group's components (positions: displacement
since the atom's first snapshot in b, so that the box offset does not hide an
error). Prints the largest error of each group and returns it."""
import sys


def read(path):
    snaps, cur, mode = [], None, None
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: TIMESTEP"):
                mode = "step"
                continue
            if line.startswith("ITEM: ATOMS"):
                mode = "atoms"
                cur = {}
                snaps.append(cur)
                continue
            if line.startswith("ITEM:"):
                mode = None
                continue
            if mode == "atoms":
                p = line.split()
                cur[int(p[0])] = [float(v) for v in p[1:10]]
    return snaps


def compare(a_path, b_path):
    a, b = read(a_path), read(b_path)
    if len(a) != len(b) or not a:
        raise SystemExit(f"compare: {a_path} has {len(a)} snapshots, {b_path} {len(b)}")
    x0 = {}  # first position of each atom in b (atoms may be inserted later)
    worst = [0.0, 0.0, 0.0]
    for sa, sb in zip(a, b):
        if sorted(sa) != sorted(sb):
            raise SystemExit(f"compare: atom ids differ ({len(sa)} vs {len(sb)} atoms)")
        for i in sb:
            x0.setdefault(i, sb[i])
        for g in range(3):
            num = den = 0.0
            for i in sb:
                for k in range(3 * g, 3 * g + 3):
                    va, vb = sa[i][k], sb[i][k]
                    if g == 0:
                        va -= x0[i][k]
                        vb -= x0[i][k]
                    num = max(num, abs(va - vb))
                    den = max(den, abs(vb))
            if den > 0:
                worst[g] = max(worst[g], num / den)
            elif num > 0:
                worst[g] = float("inf")
    return worst


if __name__ == "__main__":
    w = compare(sys.argv[1], sys.argv[2])
    print("x %.3e v %.3e omega %.3e" % tuple(w))
