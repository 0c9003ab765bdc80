import os
import sys

# The DOP853 reference (tests/reference.py) is a helper module, not a test.
sys.path.insert(0, os.path.dirname(__file__))
os.environ.setdefault("NO_COLOR", "1")
