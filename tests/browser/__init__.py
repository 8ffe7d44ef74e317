"""Browser tests: JupyterLab in headless Chromium (package so the harness does not shadow jupyterlab)."""
