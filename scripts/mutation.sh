#!/usr/bin/env bash
# Mutation testing with mutmut: the core, the readers and the batch.
#
#   bash scripts/mutation.sh            # run (resumes: mutmut keeps its results in the stage)
#   bash scripts/mutation.sh results    # any mutmut subcommand: results, show NAME, browse
#
# mutmut names a mutant after the module path of its file and checks that the tests hit
# that name. This repository maps rotframe_pkg/, core/ and cli/ onto rotframe,
# rotframe.core and rotframe.cli (pyproject's package-dir), so the tests import
# rotframe.core.uniform from core/uniform.py and mutmut would see "core.uniform". The
# script therefore stages the package as it is installed (rotframe/, rotframe/core/,
# rotframe/cli/) with the tests, in build/mutation/, and runs mutmut there, in a venv
# that does not have rotframe installed (the stage's copy is the only one importable).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
stage=${ROTFRAME_MUTATION_STAGE:-$root/build/mutation}
venv=$stage/.venv
mkdir -p "$stage"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
    # rotframe's own requirements and its plot and test extras, as pyproject pins them,
    # without rotframe itself.
    mapfile -t requirements < <(python3 -c 'import tomllib, sys
project = tomllib.load(open(sys.argv[1], "rb"))["project"]
extras = project["optional-dependencies"]
print("\n".join(project["dependencies"] + extras["plot"] + extras["test"]))' "$root/pyproject.toml")
    "$venv/bin/pip" install -q "mutmut>=3.8,<4" "${requirements[@]}"
fi
# Tests that run the `rotframe` command get one that imports the stage's mutated copy
# (mutmut's mutants/ directory); the mutant under test reaches it through the environment.
cat > "$venv/bin/rotframe" <<SHIM
#!$venv/bin/python
import sys
sys.path.insert(0, "$stage/mutants")
from rotframe.cli.entry import main
sys.exit(main())
SHIM
chmod +x "$venv/bin/rotframe"
if [ "${1:-run}" = run ]; then
    rm -rf "$stage/rotframe" "$stage/tests"
    cp -rp "$root/rotframe_pkg" "$stage/rotframe"
    cp -rp "$root/core" "$stage/rotframe/core"
    cp -rp "$root/cli" "$stage/rotframe/cli"
    cp -rp "$root/tests" "$stage/tests"
    find "$stage/rotframe" "$stage/tests" -name __pycache__ -prune -exec rm -rf {} +
    cp "$root/scripts/mutation.toml" "$stage/pyproject.toml"
fi
cd "$stage"
exec "$venv/bin/mutmut" "$@"
