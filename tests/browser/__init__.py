"""Browser tests: the notebooks driven in Chromium, as Voila apps and in JupyterLab."""
