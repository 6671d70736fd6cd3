#!/usr/bin/env python3
"""Checks a run report folder (hudsim run --report DIR): summary.json has the keys the issue asks for,
its figures are consistent (the sand balance closes, the step-time statistics are ordered), the plots
are PNG files with content, and report.html embeds them. Exit 0 when all hold, 1 otherwise."""
import json
import os
import sys

KEYS = ["outcome", "breakdown", "score", "passed", "sand_delivered_kg", "sand_spilled_kg", "sand_in_bucket_kg",
        "sand_in_field_kg", "sand_initial_kg", "cycles", "sim_time_s", "wall_time_s", "real_time_factor",
        "fuel_used_pct", "max_roll_deg", "tasks_completed", "state_hash", "step_time_us"]
PLOTS = ["bucket_mass.png", "bucket_height_tilt.png", "path.png", "step_time.png"]


def main(folder):
    problems = []
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
        s = json.load(f)
    problems += [f"summary.json has no key '{k}'" for k in KEYS if k not in s]
    if s.get("outcome") not in ("success", "breakdown", "time_limit", "goal_missed"):
        problems.append(f"outcome is {s.get('outcome')!r}")
    st = s.get("step_time_us", {})
    for k in ("min", "median", "p99", "max", "overruns"):
        if k not in st:
            problems.append(f"step_time_us has no '{k}'")
    if all(k in st for k in ("min", "median", "p99", "max")) and not st["min"] <= st["median"] <= st["p99"] <= st["max"]:
        problems.append(f"step times out of order: {st}")
    sand = [s.get(k) for k in ("sand_delivered_kg", "sand_spilled_kg", "sand_in_bucket_kg", "sand_in_field_kg",
                               "sand_in_flight_kg")]
    if all(isinstance(v, (int, float)) for v in sand) and isinstance(s.get("sand_initial_kg"), (int, float)):
        # In the field's quanta (grams): the balance closes exactly (summed in whole grams).
        if sum(round(v * 1000) for v in sand) != round(s["sand_initial_kg"] * 1000):
            problems.append(f"sand balance: {sand} sums to {sum(sand)}, initial {s['sand_initial_kg']}")
    if s.get("sim_time_s", 0) <= 0:
        problems.append("sim_time_s is not positive")
    html = open(os.path.join(folder, "report.html"), encoding="utf-8").read()
    for p in PLOTS:
        path = os.path.join(folder, p)
        data = open(path, "rb").read() if os.path.exists(path) else b""
        if not data.startswith(b"\x89PNG") or len(data) < 5000:
            problems.append(f"{p} is missing or nearly empty ({len(data)} bytes)")
    if html.count("data:image/png;base64,") < len(PLOTS):
        problems.append("report.html does not embed every plot")
    for p in problems:
        print(f"{folder}: {p}")
    print(f"{folder}: {'ok' if not problems else 'FAILED'}: outcome {s.get('outcome')}, score {s.get('score')}, "
          f"{s.get('sim_time_s')} s simulated at {s.get('real_time_factor')}x real time")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "hudsim-report"))
