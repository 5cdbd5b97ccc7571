"""``deploy/jupyterhub_config.py`` as JupyterHub loads it, for each authentication it offers:
every setting it makes is a configurable trait of the class it names (a misspelt option would
be ignored by JupyterHub with a mere warning), and the classes it names are installed ones.
What the settings do on a real hub is tested in ``tests/hub/``."""

from __future__ import annotations

import importlib

import pytest
from support.hub import HUB_CONFIG
from traitlets.config import PyFileConfigLoader

#: The sections the recipe configures, by the class that reads each.
CLASSES = {
    "JupyterHub": "jupyterhub.app.JupyterHub",
    "Spawner": "systemdspawner.SystemdSpawner",  # the recipe's spawner, a Spawner
    "Authenticator": "jupyterhub.auth.Authenticator",
    "LTI13Authenticator": "ltiauthenticator.lti13.auth.LTI13Authenticator",
    "NativeAuthenticator": "nativeauthenticator.NativeAuthenticator",
}


def load(tmp_path, authentication: str):
    source = HUB_CONFIG.read_text()
    assert 'AUTHENTICATION = "lti13"' in source
    path = tmp_path / "jupyterhub_config.py"
    path.write_text(source.replace('AUTHENTICATION = "lti13"',
                                   f'AUTHENTICATION = "{authentication}"'))
    return PyFileConfigLoader(path.name, str(tmp_path)).load_config()


def class_of(dotted: str):
    module, _, name = dotted.rpartition(".")
    return getattr(importlib.import_module(module), name)


@pytest.mark.parametrize("authentication", ["lti13", "native"])
def test_every_setting_of_the_recipe_is_an_option_of_its_class(tmp_path, authentication):
    config = load(tmp_path, authentication)
    assert set(config) <= set(CLASSES), f"sections nobody checks: {set(config) - set(CLASSES)}"
    for section, values in config.items():
        options = class_of(CLASSES[section]).class_trait_names(config=True)
        unknown = sorted(set(values) - set(options))
        assert not unknown, f"{section} has no option {unknown}"


@pytest.mark.parametrize("authentication", ["lti13", "native"])
def test_the_recipe_names_classes_that_jupyterhub_finds(tmp_path, authentication):
    from jupyterhub.app import JupyterHub

    config = load(tmp_path, authentication)
    hub = JupyterHub(config=config)  # its spawner_class and authenticator_class are loaded
    assert hub.spawner_class.__name__ == "SystemdSpawner"
    expected = {"lti13": "LTI13Authenticator", "native": "NativeAuthenticator"}[authentication]
    assert hub.authenticator_class.__name__ == expected
    # the idle culler, as a hub service, with the role that lets it stop servers
    culler = next(s for s in config.JupyterHub.services if s["name"] == "idle-culler")
    assert culler["command"][1:3] == ["-m", "jupyterhub_idle_culler"]
    importlib.import_module("jupyterhub_idle_culler")
    roles = {role["name"]: role for role in config.JupyterHub.load_roles}
    assert "delete:servers" in roles["idle-culler"]["scopes"]
    assert roles["idle-culler"]["services"] == ["idle-culler"]
