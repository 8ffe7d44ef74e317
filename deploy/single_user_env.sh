#!/usr/bin/env bash
# Make the single-user environment of a hub that teaches the course, the one every user's
# server runs: deploy/single_user_env.sh ENV COURSE
#   ENV     the new environment's folder, e.g. /opt/ccd-course/env
#   COURSE  the course's package: a clone of its repository (or a pip requirement for it)
# The environment is made from the system's Python, which every user can execute, and left
# readable by all. nbgrader's Formgrader and Create Assignment are turned off in it: the
# students do not see them; deploy/teacher_tools.sh turns them on for the teacher alone.
set -euo pipefail
env=$1
course=$2
here=$(cd "$(dirname "$0")" && pwd)
python=${CCD_SYSTEM_PYTHON:-/usr/bin/python3}

"$python" -m venv "$env"
"$env/bin/python" -m pip install -q -r "$here/requirements.txt" "$course"
# The course's settings (what `python -m ccd lab` gives JupyterLab on a student's machine):
# JupyterLab does not show the kernel busy for each message of a widget, and the kernel's
# websocket sends each message at once (ccd/course/lab.py).
"$env/bin/python" -m ccd server-config "$env/etc/jupyter/jupyter_server_config.json"
"$env/bin/jupyter" server extension disable --sys-prefix nbgrader.server_extensions.formgrader
"$env/bin/jupyter" labextension disable --level=sys_prefix \
  @jupyter/nbgrader:formgrader @jupyter/nbgrader:create-assignment
# JupyterLab (4.1 and later) locks what it disables: unlocked, a user's own setting (the
# teacher's, deploy/teacher_tools.sh) can turn them on again.
"$env/bin/jupyter" labextension unlock --level=sys_prefix \
  @jupyter/nbgrader:formgrader @jupyter/nbgrader:create-assignment
chmod -R a+rX "$env"
