"""Test configuration: one deterministic, moderate hypothesis profile for the whole suite."""

from hypothesis import HealthCheck, settings

settings.register_profile(
    "planar3r",
    max_examples=60,
    deadline=None,
    derandomize=True,  # the same examples on every run and machine: failures are reproducible
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("planar3r")
