#!/usr/bin/env bash
# Run as the teacher (e.g. in a terminal of the teacher's JupyterLab on the hub): turns on
# nbgrader's Formgrader and Create Assignment for this user only, then restart the server
# (File > Hub Control Panel > Stop My Server, then Start My Server).
#   deploy/teacher_tools.sh [ENV]   ENV: the single-user environment (default: the one of
#                                   the `jupyter` on the PATH)
set -euo pipefail
env=${1:-$(dirname "$(command -v jupyter)")/..}
# Formgrader's server extension, in the user's own Jupyter configuration (it comes before
# the environment's, which turns it off).
"$env/bin/python" - <<'PYTHON'
import json
from pathlib import Path

from jupyter_core.paths import jupyter_config_dir

path = Path(jupyter_config_dir()) / "jupyter_server_config.json"
config = json.loads(path.read_text()) if path.exists() else {}
config.setdefault("ServerApp", {}).setdefault("jpserver_extensions", {})[
    "nbgrader.server_extensions.formgrader"] = True
path.parent.mkdir(parents=True, exist_ok=True)
path.write_text(json.dumps(config, indent=2))
print(f"enabled nbgrader.server_extensions.formgrader in {path}")
PYTHON
"$env/bin/jupyter" labextension enable --level=user \
  @jupyter/nbgrader:formgrader @jupyter/nbgrader:create-assignment
