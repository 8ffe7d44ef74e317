"""Browser tests (a package, so that the harness module does not shadow jupyterlab)."""
