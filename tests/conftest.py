"""Test configuration: one deterministic, moderate hypothesis profile for the whole suite; the
machine's pace (every deadline is stretched by it, see ``pace.py``); and a run that leaves no
process behind, however it ends (``reaper.py``)."""

from __future__ import annotations

import atexit
import signal

from hypothesis import HealthCheck, settings
from support import pace, reaper

settings.register_profile(
    "planar3r",
    max_examples=60,
    deadline=None,
    derandomize=True,  # the same examples on every run and machine: failures are reproducible
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("planar3r")

#: This session's id: every server, kernel and browser started from now on carries it.
RUN = reaper.new_run()


def _stop_what_is_left() -> None:
    left = reaper.reap(RUN)
    if left:
        print(f"\nstopped what the run left running ({len(left)} processes): "
              + "; ".join(f"{pid} {command[:80]}" for pid, command in left.items()))


atexit.register(_stop_what_is_left)


def _interrupt(signum, frame):
    """SIGTERM or SIGHUP as Ctrl-C: pytest stops, running the fixtures' finalizers (the servers
    and the browser stop); a second one stops at once, after stopping what is left."""
    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, _at_once)
    raise KeyboardInterrupt(f"stopped by signal {signal.Signals(signum).name}")


def _at_once(signum, frame):
    _stop_what_is_left()
    raise SystemExit(128 + signum)


for _signal in (signal.SIGTERM, signal.SIGHUP):
    signal.signal(_signal, _interrupt)
# A command started in the background by a script (``cmd &``, as .ci/run does) inherits SIGINT
# ignored, and Python then leaves it so: Ctrl-C (a SIGINT sent to the run) would do nothing.
if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


def pytest_report_header(config):
    return [f"pace: {pace.describe()}; every deadline is stretched by this factor",
            f"run id: {RUN} (PLANAR3R_RUN_IDS; python tests/support/reaper.py {RUN} stops what "
            "is left)"]


def pytest_unconfigure(config):
    _stop_what_is_left()
