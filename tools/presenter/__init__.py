"""The classroom presenter behind ``make present`` (``tools/present.py`` is its command line),
one module per job, none of them tied to planar3r:

- :mod:`.addresses`: where the server listens, the addresses printed for the room, the token.
- :mod:`.pool`: the kernel manager of the pool of preheated kernels (a few notebook runs at a
  time, culling, the ``present: ready`` line), on Jupyter Server's public kernel-manager API.
- :mod:`.identity`: the identity provider that gives every page Tornado's XSRF cookie, so that
  Voila's shutdown beacon passes the XSRF check, which stays on.
- :mod:`.launch`: Voila's command line and the child process that runs Voila.
- :mod:`.supervise`: the child process watched from outside: its log passed on, the banner once
  the server answers, signals passed on; kernels asked about over Jupyter Server's REST API.
- :mod:`.compression`: the room's gzip transform, each static file compressed once.
- :mod:`.voila_internals`: the one use of Voila's internals (the application's transforms),
  with the versions it was written for (checked by ``tests/presenting/test_internals.py``).
"""
