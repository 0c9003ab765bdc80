"""Re-test survivors of the last mutation run against test files written for them.

    build/mutation/.venv/bin/python scripts/mutants_recheck.py TESTFILE... -- MUTANT...

mutmut chooses a mutant's tests from the coverage it recorded before the run, so tests
written afterwards are not chosen for it until a new run re-records it. This script
copies the test files into the stage (build/mutation/mutants/tests/, or
$ROTFRAME_MUTATION_STAGE/mutants/tests/) and runs them with each mutant switched on
(mutmut's MUTANT_UNDER_TEST), one fresh process per mutant (ten minutes at most each, a
time-out reported as undecided, not as a kill),
after checking that they pass with no mutant switched on.
MUTANT may be a glob (``'rotframe.core.uniform.*'``); ``--survivors`` takes the
survivors of the last run that match it. Prints ``killed`` or ``SURVIVED`` per mutant
and the counts; exit status 1 if any survived.
"""

from __future__ import annotations

import fnmatch
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAGE = os.environ.get("ROTFRAME_MUTATION_STAGE", os.path.join(ROOT, "build", "mutation"))
TIMEOUT_S = int(os.environ.get("ROTFRAME_RECHECK_TIMEOUT_S", "600"))


def survivors(stage: str) -> list[str]:
    done = subprocess.run([os.path.join(stage, ".venv", "bin", "mutmut"), "results"], cwd=stage,
                          capture_output=True, text=True, errors="replace", check=True)
    return [line.split(":")[0].strip() for line in done.stdout.splitlines() if line.rstrip().endswith("survived")]


def main(argv: list[str]) -> int:
    if "--" not in argv:
        print(__doc__)
        return 2
    cut = argv.index("--")
    tests, patterns = argv[:cut], argv[cut + 1:]
    pool = None
    if "--survivors" in patterns:
        patterns.remove("--survivors")
        pool = survivors(STAGE)
    names = [n for n in pool if any(fnmatch.fnmatchcase(n, p) for p in patterns)] if pool is not None else patterns
    mutants = os.path.join(STAGE, "mutants")
    copied = []
    for test in tests:
        target = os.path.join(mutants, "tests", os.path.basename(test))
        shutil.copyfile(test, target)
        copied.append(os.path.relpath(target, mutants))
    python = os.path.join(STAGE, ".venv", "bin", "python")
    clean = subprocess.run([python, "-m", "pytest", "-q", "-p", "no:cacheprovider", *copied], cwd=mutants,
                           env={**os.environ, "MUTANT_UNDER_TEST": "", "PYTHONPATH": mutants}, capture_output=True,
                           text=True, errors="replace")
    if clean.returncode != 0:  # a test that fails without a mutant kills nothing
        print(clean.stdout[-3000:])
        print("the tests fail with no mutant switched on")
        return 2
    left, undecided = [], []
    for name in names:
        env = {**os.environ, "MUTANT_UNDER_TEST": name, "PYTHONPATH": mutants}
        try:
            done = subprocess.run([python, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *copied], cwd=mutants,
                                  env=env, capture_output=True, text=True, errors="replace", timeout=TIMEOUT_S)
            killed = done.returncode != 0
        except subprocess.TimeoutExpired:
            # Not a kill: on a loaded machine the unmutated tests can take this long too
            # (mutmut's own limit is relative to the clean run's time).
            print("TIMEOUT   " + name, flush=True)
            undecided.append(name)
            continue
        print(("killed    " if killed else "SURVIVED  ") + name, flush=True)
        if not killed:
            left.append(name)
    killed = len(names) - len(left) - len(undecided)
    print(f"{killed} killed, {len(left)} survived, {len(undecided)} timed out (undecided) of {len(names)}")
    return 1 if left or undecided else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
