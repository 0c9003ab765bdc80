import os
import sys

# The DOP853 reference (tests/reference.py) is a helper module, not a test.
sys.path.insert(0, os.path.dirname(__file__))
os.environ.setdefault("NO_COLOR", "1")

# One Hypothesis profile for the whole suite, so every run tries the same inputs: derandomized
# (the examples come from each test's own source, not from the clock), no example database (a
# failure found once on this machine must not change the next run: keep it as an @example
# instead), and nothing that depends on how loaded the machine is (no deadline, no too_slow).
from hypothesis import HealthCheck, settings  # noqa: E402

settings.register_profile(
    "rotframe", derandomize=True, database=None, deadline=None, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("rotframe")

import pytest  # noqa: E402


@pytest.fixture(autouse=True)
def _cold_reader_caches():
    """Under mutation testing only (mutmut sets MUTANT_UNDER_TEST, in its forked workers after
    this file is read): the unit reader's table, Decimal context and the names and kinds' units
    it resolved are built on first use and kept, so in workers warmed by the unmutated run a
    mutant in the code that builds them would never run. Dropped before each test, they are
    rebuilt by the code under test (pint's registry is kept: it is pint's)."""
    if not os.environ.get("MUTANT_UNDER_TEST"):
        yield
        return
    import rotframe.parsing as parsing

    parsing._table = parsing._table_prefixes = parsing._table_names = None
    parsing._CONTEXT = None
    parsing._resolved.clear()
    parsing._kinds.clear()
    yield
