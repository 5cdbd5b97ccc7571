"""``deploy/z2jh/values.yaml``: Kubernetes cannot run here, so what can be checked is: it parses,
every key in it is one of the zero-to-jupyterhub chart's (``deploy/z2jh/chart-4.4.0-keys.txt``,
taken from the chart's values schema), and it makes the same choices as the one-machine recipe
``deploy/jupyterhub_config.py`` (the instructor's scopes, the timeouts, the memory, the
nbgitpuller link, the culling), which the hub tests prove on a real hub."""

from __future__ import annotations

import fnmatch
import urllib.parse
from pathlib import Path

import pytest
import yaml
from support.hub import HUB_CONFIG, _recipe_value, default_url

ROOT = Path(__file__).resolve().parents[2]
VALUES = ROOT / "deploy" / "z2jh" / "values.yaml"
KEYS = ROOT / "deploy" / "z2jh" / "chart-4.4.0-keys.txt"


def chart_keys() -> list[str]:
    return [line.strip() for line in KEYS.read_text().splitlines()
            if line.strip() and not line.startswith("#")]


def leaf_paths(node, prefix=()) -> list[str]:
    """Every key path of a YAML mapping down to its values (lists and scalars are leaves)."""
    if isinstance(node, dict) and node:
        return [path for key, value in node.items()
                for path in leaf_paths(value, (*prefix, str(key)))]
    return [".".join(prefix)]


def known(path: str, keys: list[str]) -> bool:
    return any(path == key or (key.endswith(".*") and path.startswith(key[:-1]))
               or ("[" in key and fnmatch.fnmatchcase(path, key + "*")) for key in keys)


@pytest.fixture(scope="module")
def values() -> dict:
    return yaml.safe_load(VALUES.read_text())


def test_the_key_list_is_the_charts(values):
    keys = chart_keys()
    assert len(keys) > 300 and "singleuser.memory.limit" in keys and "cull.timeout" in keys
    assert not known("singleuser.memory.limt", keys)  # a typo is caught
    assert not known("singleuser.defaultURL", keys)


def test_every_key_of_the_values_is_one_of_zero_to_jupyterhubs(values):
    keys = chart_keys()
    unknown = [path for path in leaf_paths(values) if not known(path, keys)]
    assert not unknown, f"not keys of the jupyterhub chart 4.4.0: {unknown}"


def test_the_values_make_the_one_machine_recipes_choices(values):
    single, hub = values["singleuser"], values["hub"]
    assert hub["loadRoles"]["instructor"]["scopes"] == _recipe_value("INSTRUCTOR_SCOPES")
    assert values["cull"]["enabled"]
    assert values["cull"]["timeout"] == _recipe_value("IDLE_TIMEOUT")
    assert single["memory"] == {"limit": _recipe_value("MEM_LIMIT"),
                                "guarantee": _recipe_value("MEM_GUARANTEE")}
    source = HUB_CONFIG.read_text()
    assert f"c.Spawner.http_timeout = {hub['config']['KubeSpawner']['http_timeout']}" in source
    assert f"c.Spawner.start_timeout = {single['startTimeout']}" in source
    assert single["defaultUrl"] == default_url(_recipe_value("COURSE_REPO"))
    query = urllib.parse.parse_qs(urllib.parse.urlsplit(single["defaultUrl"]).query)
    assert query["urlpath"] == [_recipe_value("FIRST_PAGE")]
    # kernels over ipc need a short runtime folder on a local file system, not the home
    assert not single["extraEnv"]["JUPYTER_RUNTIME_DIR"].startswith("/home")
