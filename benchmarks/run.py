"""rotframe's speed and memory targets, measured as ratios against baselines.

    python benchmarks/run.py            # all targets
    python benchmarks/run.py startup    # only the ones whose name contains 'startup'
    python benchmarks/run.py --readme csv table   # and write their rows into README.md's table

Each target prints its measured ratio, the limit and PASS/FAIL. Start-up times
are the fastest of alternating runs (candidate, baseline, candidate, …) of fresh
processes, so a busy machine slows both alike and disturbs the fastest run
least; medians are printed beside them. Exit status 1 if any target fails.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
PYTHON = sys.executable
ROTFRAME = [PYTHON, "-c", "from rotframe.cli.entry import main; main()"]
MINIMAL = [PYTHON, os.path.join(HERE, "minimal_app.py")]
RUNS = int(os.environ.get("BENCH_RUNS", "25"))
CSV_RUNS = int(os.environ.get("BENCH_CSV_RUNS", "2"))  # alternating runs of the long targets

results = []
rows = {}  # README label → (measured, limit) of the targets run, for --readme

# The README's performance table: each target's row label (its first cell).
README_ROWS = {
    "startup: fall table vs minimal Typer+Rich table":
        "`fall` table start-up vs a minimal Typer app printing a one-row Rich table",
    "startup: fall --json vs minimal Typer line": "`fall --json` start-up vs a minimal Typer app printing one line",
    "startup: foucault --json vs minimal Typer line":
        "`foucault --json` start-up (no nonlinear integration) vs the same",
    "completion: TAB vs minimal app's TAB": "TAB completion vs the minimal app's",
    "airline: fall, a 5 cm lead ball vs vacuum": "air one-liner: `fall` with a 5 cm lead ball vs the same in vacuum (`--json`)",
    "airline: launch, a G7 rifle shot vs vacuum": "air one-liner: `launch` a G7 rifle shot vs the same in vacuum",
    "airline: launch --distance, a G7 rifle zeroed vs vacuum":
        "air one-liner: `launch --distance 1000` a G7 rifle (elevation solved) vs the same in vacuum",
    "csv: 1000000 cases to a file vs numpy.savetxt %.17g":
        "10⁶-case `--csv` sweep to a file (start-up included) vs `numpy.savetxt` of the same shape, `%.17g`",
    "table: 1e5-case sweep as a table vs --csv": "a 10⁵-case sweep as a table vs the same as `--csv`",
    "table memory: 1e5 cases, peak MiB": "the 10⁵-case table's peak memory",
    "batch: 1e6-row --input CSV vs the 1e6-case sweep": "10⁶-row `--input` CSV to `--csv` vs the equivalent 10⁶-case sweep",
}


def report(name, ratio, limit, better="lower", detail=""):
    ok = ratio <= limit if better == "lower" else ratio >= limit
    sign = "≤" if better == "lower" else "≥"
    results.append(ok)
    print(f"{'PASS' if ok else 'FAIL'}  {name:<44} ratio {ratio:8.3g}  (target {sign} {limit:g})  {detail}")
    if name in README_ROWS:
        unit = " MiB" if "MiB" in name else "×"
        measured = (f"{ratio:.3g} MiB" if unit == " MiB" else f"{ratio:.2f}× ({detail})") + ("" if ok else ": FAIL")
        rows[README_ROWS[name]] = (measured, f"{sign} {limit:g}{unit}")


def write_readme(path=os.path.join(HERE, os.pardir, "README.md")):
    """Put the measured rows into the README's performance table (rows not run are kept)."""
    with open(path, encoding="utf-8") as fh:
        lines = fh.read().split("\n")
    start = lines.index("| target | measured | limit |")
    end = start + 2
    while end < len(lines) and lines[end].startswith("|"):
        end += 1
    table = lines[start + 2:end]
    labels = [line.split(" | ")[0][2:] for line in table]
    for label, (measured, limit) in rows.items():
        row = f"| {label} | {measured} | {limit} |"
        if label in labels:
            table[labels.index(label)] = row
        else:
            table.append(row)
            labels.append(label)
    lines[start + 2:end] = table
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines))


def wall(cmd, env=None) -> float:
    start = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, check=False)
    return time.perf_counter() - start


def alternating(candidate, baseline, env_c=None, env_b=None, runs=RUNS):
    """(candidate, baseline) start-up times: the fastest of ``runs`` alternating fresh
    processes each. On a shared machine other work only ever adds time, so the
    fastest run is the one least disturbed (as timeit advises); the medians are
    printed too."""
    wall(candidate, env_c), wall(baseline, env_b)  # warm the file cache
    c_times, b_times = [], []
    for _ in range(runs):
        c_times.append(wall(candidate, env_c))
        b_times.append(wall(baseline, env_b))
    print(f"      medians {statistics.median(c_times) * 1e3:.0f} ms vs {statistics.median(b_times) * 1e3:.0f} ms "
          f"(ratio {statistics.median(c_times) / statistics.median(b_times):.2f})")
    return min(c_times), min(b_times)


def bench_startup():
    env = {**os.environ, "NO_COLOR": "1"}
    c, b = alternating(ROTFRAME + ["fall", "--height", "100", "--lat", "45"], MINIMAL + ["table"], env, env)
    report("startup: fall table vs minimal Typer+Rich table", c / b, 1.10, detail=f"{c*1e3:.0f} ms vs {b*1e3:.0f} ms")
    c, b = alternating(ROTFRAME + ["fall", "--height", "100", "--lat", "45", "--json"], MINIMAL + ["line"], env, env)
    report("startup: fall --json vs minimal Typer line", c / b, 1.10, detail=f"{c*1e3:.0f} ms vs {b*1e3:.0f} ms")
    c, b = alternating(ROTFRAME + ["foucault", "--length", "67", "--lat", "48.85", "--json"], MINIMAL + ["line"], env,
                       env)
    report("startup: foucault --json vs minimal Typer line", c / b, 1.25, detail=f"{c*1e3:.0f} ms vs {b*1e3:.0f} ms")


def bench_airline():
    """issue 19: a one-liner with air at most 1.5x the same one-liner in vacuum."""
    env = {**os.environ, "NO_COLOR": "1"}
    rifle = ["--drag", "G7", "--bc", "0.243"]
    for label, vacuum, extra in (
            ("fall, a 5 cm lead ball", ["fall", "--height", "100", "--lat", "45", "--json"],
             ["--diameter", "0.05", "--material", "lead"]),
            ("launch, a G7 rifle shot", ["launch", "--speed", "800", "--angle", "1", "--lat", "45", "--json"], rifle),
            ("launch --distance, a G7 rifle zeroed", ["launch", "--speed", "800", "--distance", "1000", "--lat", "45",
                                                      "--json"], rifle)):
        c, b = alternating(ROTFRAME + vacuum + extra, ROTFRAME + vacuum, env, env, runs=max(RUNS // 2, 5))
        report(f"airline: {label} vs vacuum", c / b, 1.5, detail=f"{c*1e3:.0f} ms vs {b*1e3:.0f} ms")


def bench_completion():
    env_c = {**os.environ, "_ROTFRAME_COMPLETE": "complete_bash", "COMP_WORDS": "rotframe f", "COMP_CWORD": "1"}
    env_b = {**os.environ, "_MINIMAL_APP.PY_COMPLETE": "complete_bash", "COMP_WORDS": "minimal_app.py t",
             "COMP_CWORD": "1"}
    # Typer names the variable after the program: _MINIMAL_APPPY_COMPLETE for minimal_app.py.
    env_b["_MINIMAL_APPPY_COMPLETE"] = "complete_bash"
    c, b = alternating(ROTFRAME, MINIMAL, env_c, env_b)
    report("completion: TAB vs minimal app's TAB", c / b, 1.25, detail=f"{c*1e3:.0f} ms vs {b*1e3:.0f} ms")


def _launch_batch(n, seed=1):
    import numpy as np

    rng = np.random.default_rng(seed)
    speed = rng.uniform(1, 2000, n)
    elev, az, lat = np.radians(rng.uniform(1, 90, n)), np.radians(rng.uniform(0, 360, n)), rng.uniform(-90, 90, n)
    v0 = (-speed * np.cos(elev) * np.cos(az), speed * np.cos(elev) * np.sin(az), speed * np.sin(elev))
    return v0, lat


def _first_order_numpy(v0, lat, g=9.80665, w=7.292115e-5):
    """The first-order landing displacement, as one would write it in NumPy."""
    import numpy as np

    s, c = np.sin(np.radians(lat)), np.cos(np.radians(lat))
    vs, ve, vu = v0
    t0 = 2 * vu / g
    wt2 = w * t0 * t0
    return wt2 * (s * ve + c * vs * ve / vu), wt2 * (c * (ve * ve / vu - vu / 3) - s * vs)


def best_of(fn, repeat=5):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def bench_solver():
    import numpy as np
    from scipy.integrate import solve_ivp

    from rotframe.core import uniform

    n = 1_000_000
    v0, lat = _launch_batch(n)
    zeros = (0.0, 0.0, 0.0)
    t_exact = best_of(lambda: uniform.landing(zeros, v0, lat))
    t_first = best_of(lambda: _first_order_numpy(v0, lat))
    report("solver: exact on 1e6 cases vs NumPy first order", t_exact / t_first, 5.0,
           detail=f"{t_exact*1e3:.0f} ms vs {t_first*1e3:.0f} ms")

    # What a user would otherwise write: solve_ivp per case with a landing event.
    count = 20
    w, g = 7.292115e-5, 9.80665

    def one(i):
        la = np.radians(lat[i])
        om = np.array([-w * np.cos(la), 0, w * np.sin(la)])

        def rhs(t, y):
            r, v = y[:3], y[3:]
            return np.concatenate([v, -g * np.array([0, 0, 1.0]) - 2 * np.cross(om, v) - np.cross(om, np.cross(om, r))])

        def ground(t, y):
            return y[2] if t > 0 else 1.0

        ground.terminal, ground.direction = True, -1
        t_end = 3 * v0[2][i] / g
        solve_ivp(rhs, (0, t_end), [0, 0, 0, v0[0][i], v0[1][i], v0[2][i]], method="DOP853", rtol=1e-10,
                  events=ground)

    start = time.perf_counter()
    for i in range(count):
        one(i)
    per_case_ivp = (time.perf_counter() - start) / count
    per_case_exact = t_exact / n
    report("solver: per case vs solve_ivp one by one", per_case_ivp / per_case_exact, 1000, better="higher",
           detail=f"{per_case_exact*1e9:.0f} ns vs {per_case_ivp*1e6:.0f} µs")


def bench_csv():
    import numpy as np

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "sweep.csv")
        # 1000 heights × 1000 latitudes = 10⁶ cases.
        cmd = ROTFRAME + ["fall", "--height", "1:1000:1", "--lat", "-89.91:89.91:0.18", "--csv"]
        start = time.perf_counter()
        with open(out, "w") as fh:
            subprocess.run(cmd, check=True, stdout=fh)
        t_cli = time.perf_counter() - start
        with open(out) as fh:
            header = fh.readline().strip().split(",")
            rows = sum(1 for _ in fh)
        numeric = [k for k in header if k != "warnings"]
        data = np.random.default_rng(0).uniform(size=(rows, len(numeric)))
        target = os.path.join(tmp, "savetxt.csv")
        # savetxt's own per-row formatting with 17 significant digits (enough to round-trip),
        # of the same shape; rotframe's process (start-up and computing included) writes the
        # shortest round-trip text. Alternating, the fastest of each.
        t_clis, t_savetxts = [t_cli], []
        for n in range(CSV_RUNS):
            start = time.perf_counter()
            np.savetxt(target, data, fmt="%.17g", delimiter=",", header=",".join(numeric), comments="")
            t_savetxts.append(time.perf_counter() - start)
            if n + 1 < CSV_RUNS:
                start = time.perf_counter()
                with open(out, "w") as fh:
                    subprocess.run(cmd, check=True, stdout=fh)
                t_clis.append(time.perf_counter() - start)
        t_cli, t_savetxt = min(t_clis), min(t_savetxts)
        report(f"csv: {rows} cases to a file vs numpy.savetxt %.17g", t_cli / t_savetxt, 1.0,
               detail=f"{t_cli:.2f} s vs {t_savetxt:.2f} s")
        # Memory: peak RSS for 1, 2.5e5 and 1e6 cases. Linear (or better) growth
        # means the extra memory for 4× the cases is at most ~4× (the fixed cost of
        # NumPy makes it a little less).
        base = _peak_rss_mib(ROTFRAME + ["fall", "--height", "1", "--lat", "45", "--csv"])
        small = _peak_rss_mib(ROTFRAME + ["fall", "--height", "1:500:1", "--lat", "-89.64:89.64:0.36", "--csv"])
        large = _peak_rss_mib(cmd)
        growth = (large - base) / max(small - base, 1e-9)
        report("csv memory: 1e6 cases, peak MiB", large, 1024, detail=f"{large:.0f} MiB")
        report("csv memory: growth 2.5e5 → 1e6 cases (linear: ≤ 4.5)", growth, 4.5,
               detail=f"{base:.0f} / {small:.0f} / {large:.0f} MiB")


def bench_table():
    """A sweep of 10⁵ cases as a table for people within 3× the same as --csv (drawn by Rich
    alone it took ~50×, 195 s: its cost per cell; now each cell is spelled once, as the table
    is drawn, and rows that fit go out as text), memory under 400 MiB."""
    table = ROTFRAME + ["fall", "--height", "1:100000:1", "--lat", "45"]
    csv = table + ["--csv"]
    env = {**os.environ, "COLUMNS": "160", "NO_COLOR": "1"}
    times = {"table": [], "csv": []}
    for _ in range(CSV_RUNS):  # alternating
        for name, cmd in (("table", table), ("csv", csv)):
            times[name].append(wall(cmd, env))
    t, c = min(times["table"]), min(times["csv"])
    report("table: 1e5-case sweep as a table vs --csv", t / c, 3.0, detail=f"{t:.1f} s vs {c:.2f} s")
    peak = _peak_rss_mib(table)
    report("table memory: 1e5 cases, peak MiB", peak, 400, detail=f"{peak:.0f} MiB")


def _peak_rss_mib(cmd) -> float:
    """Peak resident memory of ``cmd``, read by a fresh interpreter whose only child it is."""
    probe = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, check=True);"
             "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    done = subprocess.run([PYTHON, "-c", probe, *cmd], capture_output=True, text=True, check=True)
    return int(done.stdout) / 1024


def _rows_file(path, n):
    """A CSV of n drops (heights 1…1000 m, latitudes −89.91…89.91°), like the sweep below."""
    with open(path, "w") as fh:
        fh.write("height,lat\n")
        for i in range(n):
            fh.write(f"{1 + i % 1000},{-89.91 + 0.18 * (i // 1000 % 1000):.2f}\n")


def bench_batch():
    """--input streams: 10⁶ rows to --csv within 3× the equivalent 10⁶-case sweep, and memory
    flat in the number of rows (peak for 10⁷ rows extrapolated from 2.5·10⁵ and 10⁶: < 300 MB)."""
    with tempfile.TemporaryDirectory() as tmp:
        rows = os.path.join(tmp, "rows.csv")
        _rows_file(rows, 1_000_000)
        batch = ROTFRAME + ["fall", "--input", rows, "--csv"]
        sweep = ROTFRAME + ["fall", "--height", "1:1000:1", "--lat", "-89.91:89.91:0.18", "--csv"]
        times = {"batch": [], "sweep": []}
        for _ in range(2):  # alternating
            for name, cmd in (("batch", batch), ("sweep", sweep)):
                start = time.perf_counter()
                with open(os.devnull, "w") as sink:
                    subprocess.run(cmd, check=True, stdout=sink)
                times[name].append(time.perf_counter() - start)
        b, w = min(times["batch"]), min(times["sweep"])
        report("batch: 1e6-row --input CSV vs the 1e6-case sweep", b / w, 3.0, detail=f"{b:.1f} s vs {w:.1f} s")
        small = os.path.join(tmp, "small.csv")
        _rows_file(small, 250_000)
        m_small = _peak_rss_mib(ROTFRAME + ["fall", "--input", small, "--csv"])
        m_large = _peak_rss_mib(batch)
        per_million = (m_large - m_small) / 0.75
        extrapolated = m_large + 9 * per_million
        report("batch memory: 1e7 rows, extrapolated peak MiB", extrapolated, 300,
               detail=f"{m_small:.0f} MiB at 2.5e5 rows, {m_large:.0f} MiB at 1e6 → {extrapolated:.0f} MiB at 1e7")


def bench_script(name: str):
    """A target with its own script in benchmarks/ (it prints its PASS/FAIL lines)."""
    done = subprocess.run([PYTHON, os.path.join(HERE, f"bench_{name}.py")], text=True, capture_output=True)
    sys.stdout.write(done.stdout)
    results.append(done.returncode == 0)


def bench_api():
    """The Python API on a 10⁶-case sweep within 3× the core call, memory within 2× its arrays
    (benchmarks/bench_api.py)."""
    bench_script("api")


def bench_units():
    """A one-liner with a unit within 1.5× of the same one without (benchmarks/bench_units.py)."""
    bench_script("units")


def bench_sphere():
    """The spherical-Earth solver on 10⁶ cases within 10× the uniform one (benchmarks/bench_sphere.py)."""
    bench_script("sphere")


def bench_pendulum():
    """The nonlinear Panthéon pendulum over one sidereal day under 5 s (benchmarks/bench_pendulum.py)."""
    bench_script("pendulum")


def bench_air():
    """10⁴ G7 shots through the air in one call, per shot against py-ballisticcalc's SciPy engine
    in the same run; target 1/50 (benchmarks/bench_air.py)."""
    bench_script("air")


def bench_derive():
    """Every `rotframe derive` system under 2 s, SymPy's import included (benchmarks/bench_derive.py)."""
    bench_script("derive")


BENCHES = {"startup": bench_startup, "airline": bench_airline, "completion": bench_completion, "units": bench_units, "solver": bench_solver,
           "sphere": bench_sphere, "csv": bench_csv, "batch": bench_batch, "derive": bench_derive,
           "pendulum": bench_pendulum, "table": bench_table, "api": bench_api, "air": bench_air}

if __name__ == "__main__":
    import importlib.util

    if "site-packages" not in (importlib.util.find_spec("rotframe").origin or ""):
        print("note: rotframe is an editable install; its import hook adds start-up time "
              "(pip install . for the numbers a user sees)")
    readme = "--readme" in sys.argv
    wanted = [a for a in sys.argv[1:] if a != "--readme"] or list(BENCHES)
    for name, bench in BENCHES.items():
        if any(w in name for w in wanted):
            bench()
    print(f"{sum(results)} passed, {len(results) - sum(results)} failed")
    if readme:  # python benchmarks/run.py --readme [names]: the README's table from this run
        write_readme()
    sys.exit(0 if all(results) else 1)
