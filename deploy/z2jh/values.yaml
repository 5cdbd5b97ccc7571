# zero-to-jupyterhub (the jupyterhub Helm chart, 4.4.0: JupyterHub 5.5) for a course with planar3r,
# beyond one machine. What each setting is for: README, "A course on JupyterHub".
#
#   helm upgrade --install course jupyterhub/jupyterhub --version 4.4.0 \
#       --namespace course --create-namespace --values deploy/z2jh/values.yaml
#
# The same choices as deploy/jupyterhub_config.py (one machine); the keys are the chart's
# (deploy/z2jh/chart-4.4.0-keys.txt, checked by tests/deploy/test_z2jh_values.py). Replace the
# values marked EDIT.

hub:
  config:
    JupyterHub:
      # students arrive from the LMS (LTI 1.3; the hub image has jupyterhub-ltiauthenticator):
      # register the hub there as a tool, login URL https://HUB/hub/lti13/oauth_login, redirect
      # URL https://HUB/hub/lti13/oauth_callback. A small class: authenticator_class: native
      # (NativeAuthenticator, also in the hub image), as in deploy/jupyterhub_config.py.
      authenticator_class: ltiauthenticator.lti13.auth.LTI13Authenticator
    LTI13Authenticator:
      issuer: https://canvas.instructure.com  # EDIT: your LMS
      authorize_url: https://canvas.instructure.com/api/lti/authorize_redirect  # EDIT
      jwks_endpoint: https://canvas.instructure.com/api/lti/security/jwks  # EDIT
      client_id: ["EDIT: the tool's client id in the LMS"]
      username_key: email  # the hub user's name: the LMS login a roster exported from it holds
    Authenticator:
      allow_all: true  # whoever the LMS sends (it has checked the enrolment)
      admin_users: []  # instructors need no admin rights: their role below
    KubeSpawner:
      # a login storm: a whole class at the start of a lecture (one machine: 40 servers at
      # once: all ready after 140 s on 2 cores); JupyterHub's default of 30 s lost servers
      http_timeout: 300
  loadRoles:
    # what the course commands (planar3r practice hand-out/collect/return) need, and no more:
    # list the users, start and stop their servers, their servers' contents API
    instructor:
      description: Hand out, collect and return the course's notebooks (planar3r practice)
      scopes: ["list:users", "servers", "access:servers"]
      users: ["EDIT: the instructors' hub user names"]

singleuser:
  image:
    # built from this repository by repo2docker (Binder's conventions: requirements.txt, then
    # postBuild installs deploy/jupyter_server_config.json into the environment's Jupyter config
    # path):  jupyter-repo2docker --no-run --user-name jovyan --image-name IMAGE:TAG .
    name: registry.example.org/course/planar3r  # EDIT: where you pushed the image
    tag: "2026.12"  # EDIT: its tag (never "latest": every node must pull the same one)
  # from make bench's hub rows (README, the sizing table): the guarantee, what the nodes are
  # sized by, is a seat (server + a notebook's kernel + a Voila app's kernel: 342 MiB measured)
  # rounded up; the limit leaves room for every notebook of the collection open at once
  memory:
    guarantee: 384M
    limit: 1G
  cpu:
    guarantee: 0.05
    limit: 1
  startTimeout: 300
  # the course's notebooks pulled into each (persistent) home by nbgitpuller, then its first
  # notebook opened; the link to hand out is https://HUB/hub/user-redirect/ followed by this
  defaultUrl: "/git-pull?repo=https%3A%2F%2Fgithub.com%2Fplanar3r%2Fplanar3r&branch=main&targetpath=planar3r&urlpath=lab%2Ftree%2Fplanar3r%2Fnotebooks%2F01_workspaces.ipynb"
  extraEnv:
    # kernels over ipc (deploy/jupyter_server_config.json): their sockets in the pod's own
    # /tmp, short and on a local file system (a home on NFS cannot hold Unix sockets)
    JUPYTER_RUNTIME_DIR: /tmp/jupyter-runtime

# stop servers with no activity for a lecture's length
cull:
  enabled: true
  timeout: 5400
  every: 300
