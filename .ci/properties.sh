#!/usr/bin/env bash
# Property tests at CI strength: every property of capi/tests/properties/ over
# 100000 random cases in each precision (PROPTEST_CASES overrides; the plain
# `cargo test` runs 256). Release build: about 3 min on 2 cores (160 s of
# tests, of which the Voronoi and history-walk properties add about 60 s).
set -euo pipefail
cd "$(dirname "$0")/.."
export PROPTEST_CASES="${PROPTEST_CASES:-100000}"
echo "property tests, PROPTEST_CASES=$PROPTEST_CASES"
cargo test --release -p demcontact-ffi --test properties
