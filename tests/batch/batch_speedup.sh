#!/usr/bin/env bash
# The local backend's benchmark (a script, not a timed test): eight autopilot runs of the default
# task one after another (--jobs 1) and on the pool (--jobs 2, default), wall time of each batch and
# the ratio. Issue 18's target: the pool in <= 0.55x the time of the runs one after another.
#   tests/batch/batch_speedup.sh [BUILD_DIR] [JOBS]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../../build}"
jobs="${2:-2}"
out="$(mktemp -d /tmp/hudsim-speedup.XXXXXX)"
trap 'rm -rf "$out"' EXIT
t() { local s e; s=$(date +%s.%N); "$@" > /dev/null || true; e=$(date +%s.%N); python3 -c "print(f'{$e - $s:.1f}')"; }
seq_s=$(t "$build/bin/hudsim" batch "$here/eight_default.batch" --jobs 1 --out "$out/seq")
par_s=$(t "$build/bin/hudsim" batch "$here/eight_default.batch" --jobs "$jobs" --out "$out/par")
cut -d, -f1,5,6,7,9 "$out/par/results.csv" | sed 's/^/  /'
same=$(python3 - "$out/seq/results.csv" "$out/par/results.csv" <<'PY'
import csv, sys
a, b = ([r["state_hash"] for r in csv.DictReader(open(p))] for p in sys.argv[1:])
print("same state hashes" if a == b else "DIFFERENT state hashes")
PY
)
echo "8 runs: --jobs 1 ${seq_s} s, --jobs $jobs ${par_s} s, ratio $(python3 -c "print(f'{$par_s / $seq_s:.2f}')"); $same; load average $(cut -d' ' -f1-3 /proc/loadavg)"
