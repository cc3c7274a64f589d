#!/usr/bin/env bash
# Property tests at CI strength: every property of capi/tests/properties/ over
# 100000 random cases in each precision (PROPTEST_CASES overrides; the plain
# `cargo test` runs 256). Release build: about 3 min on 2 cores (160 s of
# tests, of which the Voronoi and history-walk properties add about 60 s).
#
# The random cases are drawn from a seed taken from the commit being tested
# (PROPTEST_RNG_SEED overrides): every commit explores other cases, and a
# run on one commit is reproducible, here and anywhere. A failure prints
# the seed; its minimal case is saved in capi/tests/proptest-regressions/.
set -euo pipefail
cd "$(dirname "$0")/.."
export PROPTEST_CASES="${PROPTEST_CASES:-100000}"
if [ -z "${PROPTEST_RNG_SEED:-}" ]; then
    commit=$(git rev-parse HEAD 2>/dev/null || echo 0)
    PROPTEST_RNG_SEED=$(printf '%d' "0x${commit:0:15}")
    export PROPTEST_RNG_SEED
fi
echo "property tests, PROPTEST_CASES=$PROPTEST_CASES, PROPTEST_RNG_SEED=$PROPTEST_RNG_SEED"
cargo test --release -p demcontact-ffi --test properties
