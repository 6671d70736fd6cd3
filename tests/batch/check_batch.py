#!/usr/bin/env python3
"""Checks a batch's output folder: results.csv, results.db and batch.html agree with the expected
counts of statuses.  check_batch.py DIR completed=N [failed=N] [bad_input=N] [timeout=N]"""
import csv, os, sqlite3, sys

out = sys.argv[1]
want = dict(a.split("=") for a in sys.argv[2:])
with open(os.path.join(out, "results.csv")) as f:
    rows = list(csv.DictReader(f))
counts = {}
for r in rows:
    counts[r["status"]] = counts.get(r["status"], 0) + 1
ok = True
for status, n in want.items():
    if counts.get(status, 0) != int(n):
        print(f"{out}: {counts.get(status, 0)} runs {status}, expected {n}")
        ok = False
for r in rows:
    if r["status"] == "completed":
        if not r["state_hash"].startswith("0x") or not os.path.exists(os.path.join(out, "runs", r["id"], "summary.json")):
            print(f"{out}: run {r['id']} completed without a state hash or summary.json")
            ok = False
db = sqlite3.connect(os.path.join(out, "results.db"))
if db.execute("PRAGMA integrity_check").fetchone()[0] != "ok":
    print(f"{out}: results.db fails the integrity check")
    ok = False
stored = dict(db.execute("SELECT run_key, status FROM runs"))
if stored != {r["id"]: r["status"] for r in rows if r["status"] != "pending"}:
    print(f"{out}: results.db {stored} differs from results.csv")
    ok = False
page = open(os.path.join(out, "batch.html")).read()
for needle in ("<table id='runs'>", "<svg", "function sortBy", f"{len(rows)} runs"):
    if needle not in page:
        print(f"{out}: batch.html lacks {needle!r}")
        ok = False
if "src='http" in page or 'src="http' in page or "<link" in page:
    print(f"{out}: batch.html is not self-contained")
    ok = False
print(f"{out}: ok: {counts}" if ok else f"{out}: FAILED")
sys.exit(0 if ok else 1)
