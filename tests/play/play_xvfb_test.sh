#!/bin/sh
# `hudsim play` under a virtual X server (Xvfb, started here by xvfb-run) with SDL's dummy audio
# driver: the same input script played twice exits as `hudsim run` does (0 or 1), writes its report
# (checked by tools/check_summary.py), the two attempts end in the same physics state, and each is a
# row of the trainee's results database.
#   play_xvfb_test.sh HUDSIM SCRIPT CHECK_SUMMARY OUT_DIR
set -u
hudsim=$1 script=$2 check=$3 out=$4
rm -rf "$out" && mkdir -p "$out"
export SDL_AUDIODRIVER=dummy
for run in a b; do
  xvfb-run -a -s "-screen 0 1280x720x24" "$hudsim" play --input-script "$script" --report "$out/$run" \
    --frame-size 640x360 --trainee tester --results "$out/results.db" > "$out/$run.txt" 2>&1
  echo $? > "$out/$run.rc"
  cat "$out/$run.txt"
done
for run in a b; do
  rc=$(cat "$out/$run.rc")
  case $rc in 0|1) ;; *) echo "FAIL: run $run exited $rc"; exit 1 ;; esac
  python3 "$check" "$out/$run" || exit 1
done
python3 - "$out/a/summary.json" "$out/b/summary.json" <<'PY' || exit 1
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
print("state hashes", a["state_hash"], b["state_hash"], "sim time", a["sim_time_s"], b["sim_time_s"])
sys.exit(0 if a["state_hash"] == b["state_hash"] and a["sim_time_s"] == b["sim_time_s"] and abs(a["sim_time_s"] - 4.0) < 2e-3 else 1)
PY
python3 - "$out/results.db" "$out/a/summary.json" <<'PY' || exit 1
import json, sqlite3, sys
rows = sqlite3.connect(sys.argv[1]).execute(
    "SELECT trainee, outcome, state_hash, report FROM runs ORDER BY id").fetchall()
a = json.load(open(sys.argv[2]))
print("results rows", rows)
ok = len(rows) == 2 and all(r[0] == "tester" and r[2] == a["state_hash"] and r[1] == a["outcome"] for r in rows)
sys.exit(0 if ok else 1)
PY
echo "play under Xvfb: OK"
