"""``python -m ccd lab [ARGUMENTS]``: JupyterLab as the course opens it; ``python -m ccd
server-config FILE``: the same settings in a Jupyter configuration file, for a hub.

It is ``jupyter lab [ARGUMENTS]`` with two settings more (:func:`server_settings`):

- **The kernel's status for a widget's message is not shown.** The kernel's status messages
  that answer a widget's message (``comm_msg``: a key, a slider, a beat of a live scene) no
  longer change the status that JupyterLab shows. The kernel still says busy then idle
  around each message it handles, as the Jupyter protocol asks; the setting tells
  JupyterLab, through jupyter_server's ``MappingKernelManager.untracked_message_types``
  (which JupyterLab reads from its page config), not to follow those two for widget
  messages, as it already does not for ``kernel_info_request`` or ``comm_info_request``.

  Without it, each key of a held arrow key (about 30 a second) turned the kernel's
  indicator busy, then idle: JupyterLab updated its toolbar and changed the tab's icon twice
  per key, and the page, busy with that, painted fewer of the scene's frames (the README's
  benchmark figures, ``python -m benchmarks.scene_speed`` with and without ``--plain-lab``).
  A cell that runs still shows the kernel busy.

  One consequence: jupyter_server no longer counts a widget's message, or what the kernel
  sends in answer to it, as the kernel's activity, so its kernel culler
  (``MappingKernelManager.cull_idle_timeout``, off unless configured) could stop a kernel
  whose student only drives a scene.
- **The kernel's messages reach the page at once**: the kernel's websocket is
  :class:`ccd.course.websocket.NoDelayChannels` (``ServerApp.kernel_websocket_connection_class``),
  whose TCP socket does not hold a small message back behind Nagle's algorithm. Without it,
  a key's answer, sent a few milliseconds after the kernel's busy status, now and then
  reached the page about 40 ms late (a TCP acknowledgement held back).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

from .layout import CourseError

WIDGET_MESSAGE = "comm_msg"
"""The message type of a widget's messages (Jupyter's comms)."""
CHANNELS = "ccd.course.websocket.NoDelayChannels"
"""The kernel websocket connection class of the course's server (its import name)."""


def untracked_message_types() -> list[str]:
    """jupyter_server's untracked message types, and the widgets' (:data:`WIDGET_MESSAGE`).

    Examples
    --------
    >>> types = untracked_message_types()
    >>> "kernel_info_request" in types, types[-1]
    (True, 'comm_msg')
    """
    from jupyter_server.services.kernels.kernelmanager import MappingKernelManager

    default = list(MappingKernelManager.class_traits()["untracked_message_types"].default())
    return default + ([WIDGET_MESSAGE] if WIDGET_MESSAGE not in default else [])


def server_settings() -> dict[str, dict]:
    """The settings the course adds to jupyter_server's, by configurable class.

    Examples
    --------
    >>> settings = server_settings()
    >>> settings["ServerApp"]
    {'kernel_websocket_connection_class': 'ccd.course.websocket.NoDelayChannels'}
    >>> settings["MappingKernelManager"]["untracked_message_types"][-1]
    'comm_msg'
    """
    return {"MappingKernelManager": {"untracked_message_types": untracked_message_types()},
            "ServerApp": {"kernel_websocket_connection_class": CHANNELS}}


def lab_arguments() -> list[str]:
    """The command-line options that :func:`open_lab` gives JupyterLab before the user's:
    :func:`server_settings`, a list given one item per option (traitlets appends each).

    Examples
    --------
    >>> "--MappingKernelManager.untracked_message_types=comm_msg" in lab_arguments()
    True
    >>> lab_arguments()[-1]
    '--ServerApp.kernel_websocket_connection_class=ccd.course.websocket.NoDelayChannels'
    """
    return [f"--{owner}.{name}={item}"
            for owner, traits in server_settings().items()
            for name, value in traits.items()
            for item in (value if isinstance(value, list) else [value])]


def open_lab(arguments: Sequence[str]) -> int:
    """Run JupyterLab, in this process, with :func:`lab_arguments` and then `arguments`
    (those of ``jupyter lab``); return once it has stopped (Ctrl+C)."""
    from jupyterlab.labapp import LabApp

    LabApp.launch_instance(argv=[*lab_arguments(), *arguments])
    return 0


def write_server_config(path: Path) -> Path:
    """Put the settings of :func:`open_lab` in the Jupyter server configuration file `path`
    (``jupyter_server_config.json``), keeping every other setting it holds (the file is made
    if missing), for an environment whose every server is the course's: a hub's single-user
    environment (``deploy/single_user_env.sh``: ``ENV/etc/jupyter/``). Jupyter reads only the
    servers' extensions from ``jupyter_server_config.d/``, the other settings from this file.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = Path(folder) / "jupyter_server_config.json"
    ...     _ = path.write_text('{"ServerApp": {"ip": "127.0.0.1"}}')
    ...     config = json.loads(write_server_config(path).read_text())
    >>> config["ServerApp"]["ip"], config["MappingKernelManager"]["untracked_message_types"][-1]
    ('127.0.0.1', 'comm_msg')
    >>> config["ServerApp"]["kernel_websocket_connection_class"]
    'ccd.course.websocket.NoDelayChannels'
    """
    try:
        config = json.loads(path.read_text(encoding="utf-8")) if path.exists() else {}
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise CourseError(f"{path} is not a readable JSON configuration file: {error}") from None
    settings = server_settings()
    if not isinstance(config, dict) or not all(isinstance(config.get(owner, {}), dict)
                                               for owner in settings):
        raise CourseError(f"{path} is not a Jupyter configuration file (a JSON object of "
                          "classes, each an object of settings)")
    for owner, traits in settings.items():
        config.setdefault(owner, {}).update(traits)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(config, indent=2) + "\n", encoding="utf-8")
    return path
