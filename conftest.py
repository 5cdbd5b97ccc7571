"""Root pytest configuration: notebooks executed by nbval know they run under a test."""

import os

os.environ["PLANAR3R_UNDER_TEST"] = "1"
os.environ.setdefault("MPLBACKEND", "Agg")
