"""The README's app pictures (``docs/app_NN_question.png``, ``docs/app_NN_answers.png``) are made
as ``make present`` shows them now: at its default ``SCALE``, in a 1280 x 800 window, from the
explorer as the package draws it today. ``make screenshots`` records what each picture was made
from (``docs/app_screenshots.json``, :func:`app_screenshots.made_from`); this test computes the
same from the current code -- no browser, no pixels compared -- and names what changed."""

from __future__ import annotations

import hashlib
import importlib.util
import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def tool(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


screenshots = tool("app_screenshots")
MANIFEST = json.loads(screenshots.MANIFEST.read_text())


def test_every_app_picture_of_the_readme_has_a_record_of_what_it_was_made_from():
    readme = (ROOT / "README.md").read_text()
    pictured = set(re.findall(r"docs/app_(\d\d)_(question|answers)\.png", readme))
    assert pictured, "the README shows no app picture"
    for number, state in pictured:
        assert number in MANIFEST and state in MANIFEST[number]["pictures"], \
            f"docs/app_{number}_{state}.png has no record: run make screenshots NB={number}"


@pytest.mark.parametrize("number", sorted(MANIFEST))
def test_the_app_pictures_are_made_as_make_present_shows_the_app_now(number):
    record = MANIFEST[number]
    again = f"run `make screenshots NB={number}`"
    present = tool("present")
    makefile = (ROOT / "Makefile").read_text()
    assert re.search(rf"^SCALE\s*\?=\s*{re.escape(present.DEFAULT_SCALE)}\s*$", makefile, re.M)
    assert record["scale"] == present.DEFAULT_SCALE, \
        f"made at SCALE={record['scale']}, make present's is {present.DEFAULT_SCALE}: {again}"
    assert record["window"] == list(screenshots.WINDOW) == [1280, 800]
    for picture in record["pictures"].values():
        path = ROOT / "docs" / picture["file"]
        assert hashlib.sha256(path.read_bytes()).hexdigest() == picture["sha256"], \
            f"docs/{picture['file']} is not the picture recorded: {again}"
        assert picture["size"][0] <= screenshots.WINDOW[0]
    now = screenshots.made_from(number, record["scale"])
    assert now["cell"] == record["cell"], f"the notebook's explorer cell changed: {again}"
    for state, was in record["states"].items():
        for key, value in now["states"][state].items():
            assert value == was[key], \
                f"docs/app_{number}_{state}.png is stale, its {key} changed: {again}"
