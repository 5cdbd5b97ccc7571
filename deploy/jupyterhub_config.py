"""JupyterHub for a course with planar3r, on one machine (plain JupyterHub, or The Littlest
JupyterHub: copy this file to /opt/tljh/config/jupyterhub_config.d/planar3r.py).

What each part is for is in the README, "A course on JupyterHub". Edit the block of constants
below; the rest follows from them. Under TLJH, its own spawner and authenticator are kept
(``sudo tljh-config set auth.type ...`` chooses the latter); elsewhere this file sets them.

    jupyterhub -f deploy/jupyterhub_config.py     # from a clone of this repository, as root

The single-user servers need deploy/jupyter_server_config.json in their environment's Jupyter
config path (``{sys.prefix}/etc/jupyter/jupyter_server_config.json``; ``postBuild`` puts it there
in an image that repo2docker builds), and ``pip install -r requirements.txt`` (planar3r, its
notebooks' and Voila's dependencies, nbgitpuller).
"""

# ruff: noqa: F821  (``c`` and ``get_config`` are given by JupyterHub's config loader)

from __future__ import annotations

import hashlib
import os
import pwd
import sys
from urllib.parse import urlencode

c = get_config()
#: Loaded by The Littlest JupyterHub's own config (which has imported its package by then).
ON_TLJH = "tljh" in sys.modules

# -- the course: edit these ------------------------------------------------------------------------
#: The repository the notebooks come from, and its branch: nbgitpuller pulls it into each home.
COURSE_REPO = "https://github.com/planar3r/planar3r"
COURSE_BRANCH = "main"
#: Where the first login lands: the collection's first notebook, in JupyterLab.
FIRST_PAGE = "lab/tree/planar3r/notebooks/01_workspaces.ipynb"
#: The hub users who run the course commands (planar3r practice hand-out/collect/return).
INSTRUCTORS = {"instructor"}
#: A server with no activity (no kernel busy, no page connected) this long is stopped: a lecture.
IDLE_TIMEOUT = 5400  # s: 90 minutes
#: Memory per student, from ``make bench``'s hub rows (README, "A course on JupyterHub": the
#: sizing table): the guarantee is a seat (the server, a notebook's kernel, a Voila app's
#: kernel: 342 MiB measured) rounded up; the limit leaves room for the whole collection open.
MEM_LIMIT = "1G"
MEM_GUARANTEE = "384M"
#: Kernels talk to their server over Unix sockets (deploy/jupyter_server_config.json): each
#: user's runtime folder (connection files and sockets) under this root, named by a short hash
#: of the user's name, so that a socket's path fits Linux's 107 bytes whatever the name's length.
RUNTIME_ROOT = os.environ.get("PLANAR3R_RUNTIME_ROOT", "/run/jupyter")
#: "lti13" (students arrive from Canvas or Moodle) or "native" (a small class: sign-up, the
#: instructor authorizes each account).
AUTHENTICATION = "lti13"

# -- a login storm: a whole class logs in at the start of a lecture --------------------------------
# Measured on 2 cores (make bench, the hub rows): 40 servers asked for at once, all ready after
# 140 s on a busy machine.
# JupyterHub's defaults (30 s for the server to answer, 60 s to start) lose servers then.
c.Spawner.http_timeout = 300  # s: from the process started to its answering HTTP
c.Spawner.start_timeout = 300  # s: from asking the spawner to its having started the process
c.JupyterHub.concurrent_spawn_limit = 200  # starts under way at once (the default is 100)

# -- each student's server -------------------------------------------------------------------------
if not ON_TLJH:
    # One machine: each server a systemd unit of its student's Unix user, its memory limited
    # (pip install jupyterhub-systemdspawner). TLJH configures its own SystemdSpawner.
    c.JupyterHub.spawner_class = "systemdspawner.SystemdSpawner"
c.Spawner.mem_limit = MEM_LIMIT  # SystemdSpawner's MemoryMax; KubeSpawner's limit
c.Spawner.mem_guarantee = MEM_GUARANTEE  # KubeSpawner's request; informative elsewhere
c.Spawner.default_url = "/git-pull?" + urlencode(
    {"repo": COURSE_REPO, "branch": COURSE_BRANCH, "targetpath": "planar3r",
     "urlpath": FIRST_PAGE})
# i.e. https://HUB/hub/user-redirect/git-pull?repo=https%3A%2F%2Fgithub.com%2Fplanar3r%2F
#      planar3r&branch=main&targetpath=planar3r&urlpath=lab%2Ftree%2Fplanar3r%2Fnotebooks%2F
#      01_workspaces.ipynb (one line) is the link to hand out: it pulls the course into
# ~/planar3r (a student's changes are kept, merged with the course's) and opens its first
# notebook.


def runtime_dir(spawner) -> str:
    """The user's Jupyter runtime folder: ``RUNTIME_ROOT/<16 hex digits>`` (29 bytes under
    /run/jupyter), so that a kernel's socket ``kernel-<uuid>-ipc-<n>`` in it (79 bytes) stays
    below Linux's 107 whatever the user's name."""
    digest = hashlib.sha256(spawner.user.name.encode()).hexdigest()[:16]
    return os.path.join(RUNTIME_ROOT, digest)


def unix_user(spawner) -> pwd.struct_passwd | None:
    """The Unix account the server runs as (SystemdSpawner's ``username_template``, TLJH's
    ``jupyter-{USERNAME}``), or None where servers have none of their own."""
    template = getattr(spawner, "username_template", "{USERNAME}")
    try:
        return pwd.getpwnam(template.replace("{USERNAME}", spawner.user.name))
    except KeyError:
        return None


def make_runtime_dir(spawner) -> None:
    """Before a server starts: its runtime folder, private to its user (mode 0700), under a
    root that only the hub can write to (so that nobody else can make it first)."""
    os.makedirs(RUNTIME_ROOT, mode=0o755, exist_ok=True)
    path = runtime_dir(spawner)
    os.makedirs(path, mode=0o700, exist_ok=True)
    account = unix_user(spawner)
    if account is not None and os.geteuid() == 0:
        os.chown(path, account.pw_uid, account.pw_gid)
    os.chmod(path, 0o700)


c.Spawner.pre_spawn_hook = make_runtime_dir
c.Spawner.environment = {"JUPYTER_RUNTIME_DIR": runtime_dir}

# -- stopping idle servers (pip install jupyterhub-idle-culler) ------------------------------------
c.JupyterHub.services = [
    {"name": "idle-culler",
     "command": [sys.executable, "-m", "jupyterhub_idle_culler", f"--timeout={IDLE_TIMEOUT}",
                 "--cull-every=300"]},
]

# -- who may do what -------------------------------------------------------------------------------
#: What the course commands need, and nothing more: list the users, start and stop their
#: servers (and read whether they run), and the servers' own API (the contents API: put a
#: notebook in, copy it back). No creating or deleting users, no tokens, no admin page.
INSTRUCTOR_SCOPES = ["list:users", "servers", "access:servers"]
c.JupyterHub.load_roles = [
    {"name": "instructor",
     "description": "Hand out, collect and return the course's notebooks (planar3r practice)",
     "scopes": INSTRUCTOR_SCOPES,
     "users": sorted(INSTRUCTORS)},
    {"name": "idle-culler",
     "description": "Stop servers idle for a lecture's length",
     "scopes": ["list:users", "read:users:activity", "read:servers", "delete:servers"],
     "services": ["idle-culler"]},
]

# -- who may log in --------------------------------------------------------------------------------
if not ON_TLJH and AUTHENTICATION == "lti13":
    # From the LMS (pip install jupyterhub-ltiauthenticator): register the hub there as an
    # LTI 1.3 tool (its login URL https://HUB/hub/lti13/oauth_login, its redirect URL
    # https://HUB/hub/lti13/oauth_callback), then copy what the LMS gives here.
    c.JupyterHub.authenticator_class = "ltiauthenticator.lti13.auth.LTI13Authenticator"
    c.LTI13Authenticator.issuer = "https://canvas.instructure.com"
    c.LTI13Authenticator.authorize_url = "https://canvas.instructure.com/api/lti/authorize_redirect"
    c.LTI13Authenticator.jwks_endpoint = "https://canvas.instructure.com/api/lti/security/jwks"
    c.LTI13Authenticator.client_id = {"the tool's client id in the LMS"}
    # the hub user's name: the student's LMS login, which a roster exported from the LMS holds
    c.LTI13Authenticator.username_key = "email"
    c.Authenticator.allow_all = True  # whoever the LMS sends (it has checked the enrolment)
elif not ON_TLJH and AUTHENTICATION == "native":
    # A small class (pip install jupyterhub-nativeauthenticator): each student signs up at
    # https://HUB/hub/signup; an instructor authorizes the account at /hub/authorize.
    c.JupyterHub.authenticator_class = "native"
    c.NativeAuthenticator.open_signup = False
    c.NativeAuthenticator.minimum_password_length = 10
    c.Authenticator.allow_all = True
c.Authenticator.admin_users = set()  # instructors need no admin rights (their role above)
