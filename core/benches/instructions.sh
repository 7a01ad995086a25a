#!/bin/sh
# Instructions (and simulated branch mispredictions) per step of each strategy in the benches'
# closed loop, counted by valgrind's cachegrind: runs the `instructions` bench binary with 0 and
# with N steps after the same warm-up and divides the difference by N. Deterministic: the
# figures do not depend on the machine's load. Usage: core/benches/instructions.sh [N]
# (default N = 200000). Needs valgrind (apt-get install -y valgrind).
set -eu
N=${1:-200000}
cd "$(dirname "$0")/../.."
cargo bench -p foaic --bench instructions --no-run 2>/dev/null
BIN=$(ls -t target/release/deps/instructions-* | grep -v '\.d$' | head -1)
count() { # strategy steps -> "Ir Bcm Bim"
  valgrind --tool=cachegrind --cache-sim=no --branch-sim=yes --cachegrind-out-file=/dev/null \
    "$BIN" "$1" "$2" 2>&1 >/dev/null |
    awk '/I *refs:/ {gsub(",","",$4); ir=$4}
         /Mispredicts:/ {gsub(",","",$3); mp=$3}
         END {print ir, mp}'
}
echo "| strategy | instructions / step | branch mispredictions / step (cachegrind's simulated predictor) |"
echo "|---|---:|---:|"
for s in plant_only cic aic vic foaic_s5 foaic_s5_no_rolloff guarded_foaic_s5 fopid_s5 oustaloup_s5; do
  set -- $(count "$s" 0); ir0=$1; mp0=$2
  set -- $(count "$s" "$N"); ir1=$1; mp1=$2
  awk -v s="$s" -v a="$ir0" -v b="$ir1" -v c="$mp0" -v d="$mp1" -v n="$N" \
    'BEGIN {printf "| %s | %.1f | %.3f |\n", s, (b - a) / n, (d - c) / n}'
done
