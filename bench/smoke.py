#!/usr/bin/env python3
"""One iteration of every benchmark, not timed: each must run, every counter it reports must be
finite, and each error counter X must be within the X_limit the benchmark states for its method
(bench_curves.hpp: report_step_error). Usage: smoke.py BENCH_BINARY [FILTER]"""
import json
import math
import subprocess
import sys


def main() -> int:
    binary = sys.argv[1]
    command = [binary, "--benchmark_min_time=0", "--benchmark_format=json"]
    if len(sys.argv) > 2:
        command.append("--benchmark_filter=" + sys.argv[2])
    run = subprocess.run(command, capture_output=True, text=True, check=False)
    if run.returncode != 0:
        print(f"bench-smoke: {binary} exited {run.returncode}: {run.stderr.strip()}")
        return 1
    report = json.loads(run.stdout)
    failures, checked = [], 0
    for bench in report["benchmarks"]:
        if bench.get("run_type") == "aggregate":
            continue  # the complexity fits (BigO, RMS) are not counters of a run
        name = bench["name"]
        if bench.get("error_occurred"):
            failures.append(f"{name}: {bench.get('error_message')}")
            continue
        counters = {k: v for k, v in bench.items() if isinstance(v, (int, float)) and not isinstance(v, bool)}
        for key, value in counters.items():
            if not math.isfinite(value):
                failures.append(f"{name}: {key} = {value}")
        for key, limit in counters.items():
            if key.endswith("_limit"):
                value = counters.get(key[: -len("_limit")])
                checked += 1
                if value is None or not value <= limit:
                    failures.append(f"{name}: {key[:-6]} = {value} exceeds its stated limit {limit}")
    runs = sum(1 for b in report["benchmarks"] if b.get("run_type") != "aggregate")
    for failure in failures:
        print("bench-smoke: " + failure)
    print(f"bench-smoke: {runs} benchmark runs, {checked} error counters within their limits, "
          f"{len(failures)} failures")
    return 1 if failures or runs == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
