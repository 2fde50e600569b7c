#!/usr/bin/env bash
# The whole `make test` on fresh clones, RUNS times in a row, with HOGS busy processes
# beside it (the CI machine is shared: docs/testing.md). Prints one line per run and
# writes the logs to $OUT (default: out/suite-under-load).
#
#   bash benchmarks/suite_under_load.sh [RUNS=5] [HOGS=2]
set -uo pipefail
RUNS=${1:-5}
HOGS=${2:-2}
REPO=$(cd "$(dirname "$0")/.." && pwd)
OUT=${OUT:-$REPO/out/suite-under-load}
mkdir -p "$OUT"
hogs=()
for _ in $(seq "$HOGS"); do
  python3 -c "while True: pass" &
  hogs+=($!)
done
trap 'kill "${hogs[@]}" 2>/dev/null' EXIT
commit=$(git -C "$REPO" rev-parse --short HEAD)
echo "commit $commit, $RUNS runs, $HOGS busy processes beside each, $(nproc) cores"
for i in $(seq "$RUNS"); do
  dir=$(mktemp -d)
  git clone -q "$REPO" "$dir/fresh"
  start=$(date +%s)
  load0=$(cut -d' ' -f1 /proc/loadavg)
  (cd "$dir/fresh" && CI=true bash .ci/run) > "$OUT/run$i.log" 2>&1
  rc=$?
  end=$(date +%s)
  load1=$(cut -d' ' -f1 /proc/loadavg)
  summary=$(grep -E "^(=+ )?[0-9]+ (passed|failed)" "$OUT/run$i.log" | sed 's/=//g' | tr '\n' ';')
  echo "run $i: rc $rc, $((end - start)) s (setup included), load $load0 -> $load1: $summary" | tee -a "$OUT/summary.txt"
  rm -rf "$dir"
done
