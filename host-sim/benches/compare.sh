#!/bin/sh
# Times the whole `foaic-sim compare` command (all built-in scenarios x strategies, simulation,
# summary CSV/Markdown and every figure) on the release binary with hyperfine: both plants on
# one thread (RAYON_NUM_THREADS=1) and on all cores, then each plant alone on all cores.
# Usage: host-sim/benches/compare.sh [RUNS] (default 5). Needs hyperfine
# (apt-get install -y hyperfine). Prints hyperfine's Markdown table (mean ± σ, min, max).
set -eu
RUNS=${1:-5}
cd "$(dirname "$0")/../.."
cargo build -p foaic-sim --release --quiet
BIN=$PWD/target/release/foaic-sim
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
hyperfine --warmup 1 --runs "$RUNS" --export-markdown "$OUT/compare.md" --style basic \
  -n "compare, both plants, 1 thread" "RAYON_NUM_THREADS=1 $BIN compare --out-dir $OUT/a" \
  -n "compare, both plants, all cores ($(nproc))" "$BIN compare --out-dir $OUT/b" \
  -n "compare, ideal plant, all cores" "$BIN compare --plant ideal --out-dir $OUT/c" \
  -n "compare, two-link arm, all cores" "$BIN compare --plant two-link --out-dir $OUT/d" \
  >&2
cat "$OUT/compare.md"
