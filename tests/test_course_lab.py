"""``python -m ccd lab`` (ccd/course/lab.py): JupyterLab with the widgets' messages among
jupyter_server's untracked message types, and the course's kernel websocket. That JupyterLab
then shows no busy kernel for a key of a live scene is tested in the browser
(tests/browser/test_target_prediction.py), whose JupyterLab this command starts; that its
kernel websocket has ``TCP_NODELAY``, on a real server (tests/test_course_websocket.py)."""

from __future__ import annotations

import sys

import jupyterlab
from jupyter_server.serverapp import ServerApp
from jupyter_server.services.kernels.kernelmanager import MappingKernelManager
from traitlets.config.loader import KVArgParseConfigLoader

from ccd.course.lab import WIDGET_MESSAGE, lab_arguments, untracked_message_types
from ccd.course.websocket import NoDelayChannels


def test_the_widgets_messages_join_every_type_jupyter_server_leaves_untracked():
    default = MappingKernelManager.class_traits()["untracked_message_types"].default()
    types = untracked_message_types()
    assert set(default) <= set(types) and types.count(WIDGET_MESSAGE) == 1
    assert WIDGET_MESSAGE not in default  # else the command would change nothing


def test_the_arguments_give_the_kernel_manager_that_list():
    config = KVArgParseConfigLoader(lab_arguments(), classes=[MappingKernelManager]).load_config()
    assert MappingKernelManager(config=config).untracked_message_types == untracked_message_types()


def test_the_arguments_give_the_server_the_courses_kernel_websocket():
    config = KVArgParseConfigLoader(lab_arguments(), classes=[ServerApp]).load_config()
    trait = ServerApp.class_traits()["kernel_websocket_connection_class"]
    chosen = trait.validate(None, config.ServerApp.kernel_websocket_connection_class)
    assert chosen is NoDelayChannels


def test_python_m_ccd_lab_hands_its_arguments_to_jupyterlab(run_command):
    done = run_command([sys.executable, "-m", "ccd", "lab", "--version"], timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == jupyterlab.__version__
