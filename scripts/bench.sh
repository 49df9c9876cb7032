#!/usr/bin/env bash
# Run every benchmarks/bench_*.py (what `make bench` does): on to the end even when one fails, then exit 1 naming
# the ones that failed.  Extra arguments go to every script.
#   scripts/bench.sh            full runs: about 25 min on 2 cores (each script says its own time at its top)
#   scripts/bench.sh --smoke    every script in its smoke mode: about 1.5 min (the test suite runs the same)
# PYTHON picks the interpreter (default .venv/bin/python), BENCH_DIR the folder (default benchmarks).
set -uo pipefail
cd "$(dirname "$0")/.."
py=${PYTHON:-.venv/bin/python}
dir=${BENCH_DIR:-benchmarks}
failed=()
ran=0
for b in "$dir"/bench_*.py; do
  [[ -e "$b" ]] || continue
  echo "== $b $*"
  start=$SECONDS
  "$py" "$b" "$@"
  rc=$?
  ran=$((ran + 1))
  if [[ $rc == 0 ]]; then
    echo "== $b: ok ($((SECONDS - start)) s)"
  else
    echo "== $b: FAILED (exit $rc, $((SECONDS - start)) s)"
    failed+=("$b")
  fi
done
if [[ $ran == 0 ]]; then
  echo "bench: no $dir/bench_*.py found" >&2
  exit 1
fi
if ((${#failed[@]})); then
  echo "bench: ${#failed[@]} of $ran failed: ${failed[*]}" >&2
  exit 1
fi
echo "bench: all $ran ran"
