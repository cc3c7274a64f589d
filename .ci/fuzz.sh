#!/usr/bin/env bash
# A short fuzzing run of the C ABI (fuzz/, cargo-fuzz on the nightly
# toolchain, AddressSanitizer and debug assertions on): every target in
# fuzz/fuzz_targets for an equal share of FUZZ_SECONDS (default 60 in
# total). Any crash, sanitizer report, panic or failed check fails the run;
# the input that caused it is left in fuzz/artifacts/<target>/.
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
total="${FUZZ_SECONDS:-60}"

# Every exported C function must be called by some fuzz target: a new
# export without fuzzing fails here (names from `fn dc_*` in capi/src/ and its exports/,
# matched as whole words in fuzz/fuzz_targets and fuzz/src).
unfuzzed=$(grep -rho 'extern "C" fn dc_[a-z0-9_]*' ../capi/src/ | sed 's/.* fn //' | sort -u |
    while read -r f; do
        # A call `T::dc_x(` through `CPrecision` in a target generic over the
        # precision (run as f64 and f32) covers `dc_x` and `dc_x_f32`.
        grep -rqw "$f" fuzz_targets src || grep -rqF "T::${f%_f32}(" fuzz_targets src || echo "$f"
    done)
if [ -n "$unfuzzed" ]; then
    echo "fuzz: exported functions no fuzz target calls:" >&2
    echo "$unfuzzed" >&2
    exit 1
fi
echo "fuzz: every exported dc_* function is reached by a target"

if ! cargo +nightly --version >/dev/null 2>&1; then
    echo "fuzz: the nightly toolchain is required (cargo +nightly)" >&2
    exit 1
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
    echo "fuzz: installing cargo-fuzz"
    cargo install cargo-fuzz --locked
fi

targets=$(cargo fuzz list)
count=$(echo "$targets" | wc -w)
each=$(( total / count ))
[ "$each" -ge 1 ] || each=1
echo "fuzz: $count targets, $each s each"
cargo +nightly fuzz build
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for t in $targets; do
    echo "=== fuzz $t"
    # -rss_limit_mb: the ASan build of a no-alloc kernel stays far below it.
    rc=0
    cargo +nightly fuzz run "$t" -- -max_total_time="$each" -rss_limit_mb=4096 \
        -print_final_stats=1 >"$log" 2>&1 || rc=$?
    grep -E "stat::number_of_executed_units|^Done" "$log" || true
    if [ "$rc" -ne 0 ]; then
        tail -n 60 "$log" >&2
        echo "fuzz: $t failed (exit $rc); the input is in fuzz/artifacts/$t/" >&2
        exit 1
    fi
done
echo "fuzz: no findings"
