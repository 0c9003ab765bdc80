"""Start-up cost of a unit: a one-liner with ``--height 100ft`` against the same
one-liner with ``--height 30.48`` (the same case in SI).

    python benchmarks/bench_units.py            # 25 alternating pairs (BENCH_RUNS to change)

Target: the unit call's median is within 1.5x of the unit-free call's median.
Runs are fresh processes, alternating (unit, SI, unit, SI, …) so a busy machine
slows both alike. Run it with the Python of a NON-editable install
(``pip install .``): an editable install's import finder adds ~30 ms to every
call and hides what is measured. Also prints, for information, a unit that is
not in units_table.txt and so is read by pint itself (``0.1kft``).
Exit status 1 if the target is missed.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

RUNS = int(os.environ.get("BENCH_RUNS", "25"))
LIMIT = 1.5
BASE = ["fall", "--lat", "45", "--json"]


def _command() -> list:
    script = os.path.join(os.path.dirname(sys.executable), "rotframe")
    if os.path.exists(script):
        return [script]  # the console script users run
    return [sys.executable, "-c", "from rotframe.cli.entry import main; main()"]


def _wall(cmd, cwd) -> float:
    start = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=cwd, check=False)
    return time.perf_counter() - start


def _alternating(candidate, baseline, cwd, runs=RUNS):
    _wall(candidate, cwd), _wall(baseline, cwd)  # warm the file cache
    c_times, b_times = [], []
    for _ in range(runs):
        c_times.append(_wall(candidate, cwd))
        b_times.append(_wall(baseline, cwd))
    return statistics.median(c_times), statistics.median(b_times)


def _height(cmd, height, cwd) -> float:
    done = subprocess.run(cmd + ["--height", height] + BASE[1:], capture_output=True, text=True, cwd=cwd,
                          check=True)
    return json.loads(done.stdout)["height_m"]


def main() -> int:
    import rotframe

    location = os.path.dirname(os.path.abspath(rotframe.__file__))
    if "site-packages" not in location and "dist-packages" not in location:
        print(f"warning: rotframe is imported from {location}, not an installed copy; for start-up "
              "numbers use a non-editable install (pip install .)")
    cmd = _command()
    with tempfile.TemporaryDirectory() as cwd:  # no source tree on sys.path
        assert _height(cmd + BASE[:1], "100ft", cwd) == _height(cmd + BASE[:1], "30.48", cwd) == 30.48
        unit = cmd + ["fall", "--height", "100ft"] + BASE[1:]
        plain = cmd + ["fall", "--height", "30.48"] + BASE[1:]
        with_unit, without = _alternating(unit, plain, cwd)
        ratio = with_unit / without
        ok = ratio <= LIMIT
        print(f"{'PASS' if ok else 'FAIL'}  --height 100ft vs --height 30.48: {with_unit * 1e3:.0f} ms vs "
              f"{without * 1e3:.0f} ms, ratio {ratio:.2f} (target <= {LIMIT}; medians of {RUNS} alternating runs)")
        pint_unit = cmd + ["fall", "--height", "0.1kft"] + BASE[1:]
        slow, base = _alternating(pint_unit, plain, cwd, runs=max(5, RUNS // 5))
        print(f"info  --height 0.1kft (read by pint itself): {slow * 1e3:.0f} ms vs {base * 1e3:.0f} ms, "
              f"ratio {slow / base:.2f}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
