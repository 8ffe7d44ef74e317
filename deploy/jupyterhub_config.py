"""JupyterHub's configuration for a class on one machine, as The Littlest JupyterHub runs
one: each user is a Unix user with a home, whose server the hub starts as that user.

Run: ``jupyterhub -f deploy/jupyterhub_config.py`` (as root, with configurable-http-proxy on
the PATH). The course's hub test (tests/test_hub.py) runs this file, and sets on top of it
only what a test needs: its ports on 127.0.0.1, its users, and an authenticator it can
drive (a real hub keeps JupyterHub's default, PAM: the users' own Unix passwords, or an
OAuth authenticator for the university's logins).
"""

import os

c = get_config()  # noqa: F821 - JupyterHub defines it

ENV = os.environ.get("CCD_COURSE_ENV", "/opt/ccd-course/env")
"""The single-user environment (deploy/single_user_env.sh)."""

c.JupyterHub.spawner_class = "jupyterhub.spawner.LocalProcessSpawner"
c.Spawner.cmd = [f"{ENV}/bin/jupyterhub-singleuser"]
c.Spawner.default_url = "/lab"
c.Spawner.environment = {"PATH": f"{ENV}/bin:/usr/local/bin:/usr/bin:/bin"}
# A user's server that nobody uses is stopped by JupyterHub's idle culler where one runs
# (pip install jupyterhub-idle-culler; see deploy/README.md).
c.JupyterHub.admin_access = False
