#!/usr/bin/env bash
# The speed/accuracy report: runs the report's benchmark of the perf crate
# (`paths`: Rust, C ABI single call and batch, hand-written C floors,
# truncated sphere, Voronoi cell), the host loop, the instruction counts
# under callgrind (valgrind), the LAMMPS peers (`lmp`, the Debian package
# lammps, and LAMMPS 22 Jul 2025 from its venv) and the voro++ comparison,
# then writes docs/PERFORMANCE.md and docs/performance.svg.
#
# Usage: perf/report.sh            (about 10 minutes on 2 cores)
# Environment: DC_PERF_MEASURE (criterion measurement time in s, default 3),
# DC_PERF_WARMUP (default 1), DC_LAMMPS_STEPS (default 400),
# DC_LAMMPS_VENV (the venv of `pip install "lammps[mpi]==2025.7.22.4.0"`,
# default adapters/lammps/build/venv), DC_REQUIRE_PEERS: 1 makes a missing peer
# (valgrind, `lmp`, the LAMMPS 2025 venv, voro++) an error before anything
# runs, and a failing peer run an error, instead of a skipped part.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
# The peers, checked before anything is built (perf/peers.sh: `have_*`,
# `require`, `lmp2025`); exits here under DC_REQUIRE_PEERS=1 if one is missing.
. perf/peers.sh
check_peers
# A peer run that fails: an error under DC_REQUIRE_PEERS=1, else a note.
peer_failed() {
    if [ "$require" = 1 ]; then
        echo "error: $1 failed (DC_REQUIRE_PEERS=1)" >&2
        exit 1
    fi
    echo "# $1 failed" >&2
}
start=$(date +%s)
work=$root/target/perf-report
rm -rf "$work"
mkdir -p "$work"
export CRITERION_HOME=$work/criterion
measure=${DC_PERF_MEASURE:-3}
warmup=${DC_PERF_WARMUP:-1}
log() { printf '\n=== %s\n' "$*" >&2; }

{
    echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
    echo "cores: $(nproc)"
    echo "load_start: $(cut -d' ' -f1 /proc/loadavg)"
    echo "rustc: $(rustc --version)"
    echo "cc: $(cc --version | head -1)"
    echo "criterion: warm-up ${warmup} s, measurement ${measure} s"
} > "$work/env.txt"

log "build"
cargo build --release -p demcontact-perf --bins
cargo bench -p demcontact-perf --bench paths --no-run

# LAMMPS, then the kernel's host loop on the same packing right after it
# (the same statistic: total time per contact per step), so that both see
# about the same load. Run once before and once after the benchmarks.
peer_round() {
    local steps=${DC_LAMMPS_STEPS:-400}
    local out
    if have_lmp; then
        out=$(perf/lammps/run.sh "$steps") || peer_failed "LAMMPS (lmp)"
        printf '%s\n' "$out" | sed "/^$/d; s/^/round $1 /" >> "$work/lammps.txt"
    fi
    if have_lmp2025; then
        out=$(DC_LAMMPS_LMP=$lmp2025 DC_LAMMPS_LABEL=lammps2025 perf/lammps/run.sh "$steps") ||
            peer_failed "LAMMPS 2025 ($lmp2025)"
        printf '%s\n' "$out" | sed "/^$/d; s/^/round $1 /" >> "$work/lammps.txt"
    fi
    for law in linear_coulomb hertz_mindlin_rolling; do
        for path in kernel_batch c_floor; do
            target/release/perf-host "$law" "$path" "$steps" | sed "s/^/round $1 /" >> "$work/lammps.txt"
        done
    done
}

log "LAMMPS peer and host loop (before the benchmarks)"
: > "$work/lammps.txt"
peer_round 1
cat "$work/lammps.txt" >&2

log "benchmarks (criterion)"
cargo bench -p demcontact-perf --bench paths -- \
    --warm-up-time "$warmup" --measurement-time "$measure" --noplot

log "LAMMPS peer and host loop (after the benchmarks)"
peer_round 2
cat "$work/lammps.txt" >&2

log "interleaved A/B ratios"
for law in hertz linear_coulomb hertz_mindlin hertz_mindlin_rolling thornton_ning_mindlin; do
    for prec in f64 f32; do
        target/release/perf-ab "$law" "$prec" c_floor c_batch 3000
        target/release/perf-ab "$law" "$prec" rust_inlined c_call 3000
        target/release/perf-ab "$law" "$prec" rust_inlined rust_checked 2000
        target/release/perf-ab "$law" "$prec" rust_checked c_call 2000
    done
done > "$work/ab.txt"
cat "$work/ab.txt" >&2

log "voro++ comparison"
if have_voro; then
    cargo build --release -p demcontact-capi
    c++ -std=c++17 -O2 -Iinclude ffi-tests/voro/compare.cpp target/release/libdemcontact.a \
        -lvoro++ -lpthread -ldl -lm -o "$work/voro_compare"
    "$work/voro_compare" > "$work/voro.txt" || peer_failed "voro++ comparison"
    cat "$work/voro.txt" >&2
else
    echo "# voro++ (or its comparison program) not available: skipped" >&2
fi

log "instruction counts (callgrind)"
if have_valgrind; then
    laws="hertz linear_coulomb hertz_mindlin hertz_mindlin_rolling thornton_ning_mindlin"
    for law in $laws; do
        for path in rust_inlined c_call c_batch c_floor c_floor_checked; do
            for prec in f64 f32; do
                out=$(valgrind --tool=callgrind --toggle-collect=perf_measured_region \
                    --callgrind-out-file=/dev/null target/release/perf-icount "$law" "$path" "$prec" 20 2>&1)
                ir=$(echo "$out" | awk '/Collected :/ {print $NF}')
                n=$(echo "$out" | awk '/^contacts / {print $2}')
                echo "icount $law $path $prec $(awk -v i="$ir" -v n="$n" 'BEGIN {printf "%.1f", i / (20 * n)}')"
            done
        done
    done > "$work/icount.txt"
    for path in kernel_batch c_floor; do
        out=$(valgrind --tool=callgrind --toggle-collect=perf_measured_region \
            --callgrind-out-file=/dev/null target/release/perf-icount host_loop "$path" f64 2 2>&1)
        ir=$(echo "$out" | awk '/Collected :/ {print $NF}')
        n=$(echo "$out" | awk '/^contacts / {print $2}')
        echo "icount host_loop $path f64 $(awk -v i="$ir" -v n="$n" 'BEGIN {printf "%.1f", i / (2 * n)}')"
    done >> "$work/icount.txt"
else
    echo "# valgrind not found: no instruction counts" >&2
    : > "$work/icount.txt"
fi

{
    echo "load_end: $(cut -d' ' -f1 /proc/loadavg)"
    echo "duration: $(( ($(date +%s) - start) / 60 )) min $(( ($(date +%s) - start) % 60 )) s"
} >> "$work/env.txt"

log "report"
args=(--criterion "$CRITERION_HOME" --out-md docs/PERFORMANCE.md --out-svg docs/performance.svg
      --icount "$work/icount.txt" --ab "$work/ab.txt" --lammps "$work/lammps.txt" --env "$work/env.txt")
[ -s "$work/voro.txt" ] && args+=(--voro "$work/voro.txt")
target/release/perf-report "${args[@]}"
