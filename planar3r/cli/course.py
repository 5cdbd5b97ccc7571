"""``planar3r practice hand-out | collect | return | export``: a class on a JupyterHub, through
its REST API, and its grades for the LMS."""

from __future__ import annotations

COURSE_COMMANDS: dict = {}
