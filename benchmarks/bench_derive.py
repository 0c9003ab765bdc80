"""`rotframe derive`: each system, as a user runs it, within 2 s (SymPy's import included).

    python benchmarks/bench_derive.py              # every system, 5 rounds
    python benchmarks/bench_derive.py fall launch  # some of them
    BENCH_RUNS=9 python benchmarks/bench_derive.py

Each run is a fresh process (``python -c 'from rotframe.cli.entry import main; main()'
derive SYSTEM``, output to /dev/null), so imports, SymPy's caches and the
derivation all count. The systems take turns (fall, launch, …, fall, launch, …)
so a busy moment of the machine slows them alike; each line is the median of
its runs, with the fastest and slowest. Exit status 1 if any median exceeds the limit.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time

LIMIT_S = 2.0
RUNS = int(os.environ.get("BENCH_RUNS", "5"))
SYSTEMS = ("rotating", "meridian", "parabola", "fall", "launch")
COMMAND = [sys.executable, "-c", "from rotframe.cli.entry import main; main()", "derive"]


def once(system: str, extra=()) -> float:
    env = {**os.environ, "NO_COLOR": "1"}
    start = time.perf_counter()
    done = subprocess.run(COMMAND + [system, *extra], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"derive {system} failed ({done.returncode}): {done.stderr.decode(errors='replace')}")
    return elapsed


def main(argv: list[str]) -> int:
    systems = [s for s in SYSTEMS if not argv or s in argv]
    cases = [(s, ()) for s in systems]
    # numbers put in, the heaviest form of fall and launch
    if not argv or "fall" in argv:
        cases.append(("fall", ("--lat", "48°51'24\"N", "--g", "9.8", "--height", "100ft", "--json")))
    if not argv or "launch" in argv:
        cases.append(("launch", ("--lat", "45", "--speed", "100", "--angle", "45", "--latex")))
    for system, extra in cases:  # warm the file cache
        once(system, extra)
    times: dict[tuple, list[float]] = {case: [] for case in cases}
    for _ in range(RUNS):
        for case in cases:
            times[case].append(once(*case))
    failed = False
    for (system, extra), values in times.items():
        median = statistics.median(values)
        ok = median <= LIMIT_S
        failed |= not ok
        name = " ".join(["derive", system, *extra])
        print(f"{'PASS' if ok else 'FAIL'}  {name:<78} median {median:5.2f} s  (min {min(values):.2f}, "
              f"max {max(values):.2f}, {len(values)} runs; limit {LIMIT_S:g} s)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
