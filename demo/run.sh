#!/bin/sh
# The die-compaction demo of Persson2015 (sections 4-5), end to end:
#   1. builds libdemcontact.a (cargo build --release -p demcontact-capi);
#   2. compiles the C host demo/die_compaction.c against include/demcontact.h;
#   3. runs the four cases of Table 1 and the mass-scaling check of MCC (P),
#      two at a time, with one progress line;
#   4. draws the figures (cargo run --release --example die_compaction_figures).
# CSVs go to docs/die_compaction/, figures to docs/.
#
# Usage: demo/run.sh            all four cases and the scaling check (about 2 min
#                               of wall time on 2 free cores, 4 min of CPU)
#        demo/run.sh mcc-p ...  only the named cases, then the figures
set -eu
cd "$(dirname "$0")/.."
root=$(pwd)
cargo build --quiet --release -p demcontact-capi
mkdir -p target/demo docs/die_compaction
cc -O2 -std=c99 -Wall -Wextra -Werror -pedantic -Iinclude demo/die_compaction.c \
    target/release/libdemcontact.a -lpthread -ldl -lm -o target/demo/die_compaction

# Jobs: a case name, or <case>_mass1e6 for the mass-scaling check (masses
# scaled by 1e6 instead of 1e7: three times the steps, so it starts first).
if [ $# -eq 0 ]; then
    set -- mcc-p_mass1e6 mcc-p mcc-np lac-p lac-np
fi

start() { # $1: job name; runs in the background, progress in target/demo/$1.log
    case "$1" in
    *_mass1e6) opts="--case ${1%_mass1e6} --mass-scale 1e6" ;;
    *) opts="--case $1" ;;
    esac
    # shellcheck disable=SC2086
    target/demo/die_compaction $opts --csv "docs/die_compaction/$1.csv" \
        >"target/demo/$1.out" 2>"target/demo/$1.log" &
    echo $! >"target/demo/$1.pid"
}

status() { # the last progress line of each running job, on one terminal line
    line=""
    for j in $running; do
        last=$(tr '\r' '\n' <"target/demo/$j.log" | grep -v '^$' | tail -n 1 | sed 's/  */ /g' | cut -c1-70)
        line="$line $last |"
    done
    printf '\r%-160.160s' "$line" >&2
}

pending="$*"
running=""
failed=0
t0=$(date +%s)
while [ -n "$pending" ] || [ -n "$running" ]; do
    # Two jobs at a time (2 cores).
    while [ -n "$pending" ] && [ "$(echo $running | wc -w)" -lt 2 ]; do
        job=${pending%% *}
        [ "$job" = "$pending" ] && pending="" || pending=${pending#* }
        start "$job"
        running="$running $job"
    done
    status
    still=""
    for j in $running; do
        if kill -0 "$(cat "target/demo/$j.pid")" 2>/dev/null; then
            still="$still $j"
        else
            wait "$(cat "target/demo/$j.pid")" || { failed=1; echo "\n$j failed:" >&2; tail -n 5 "target/demo/$j.log" >&2; }
            printf '\r%-160s\r' "" >&2
            echo "$j: $(head -n 1 "target/demo/$j.out" | tr ' ' '\n' | grep -E '^(settled_height_mm|voidage|final_height_mm|final_pressure_mpa|compress_steps|cpu_s)=' | tr '\n' ' ')"
        fi
    done
    running=$still
    sleep 1
done
echo "all runs: $(( $(date +%s) - t0 )) s"
[ "$failed" -eq 0 ] || exit 1
cd "$root" && cargo run --quiet --release --example die_compaction_figures
