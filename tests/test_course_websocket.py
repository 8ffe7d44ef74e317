"""ccd/course/websocket.py: the kernel's websocket of the course's JupyterLab has
``TCP_NODELAY`` set; ``jupyter lab``'s has not (the control that shows the test can fail).

A real server is started (``python -m ccd lab``, and ``jupyter lab``, by the browser tests'
harness), a kernel opened and its websocket connected; the server's own end of that TCP
connection is then read in the server process (Linux: a copy of its descriptor, through
``pidfd_getfd``)."""

from __future__ import annotations

import asyncio
import contextlib
import ctypes
import json
import os
import socket
import urllib.request
from pathlib import Path

import pytest

from tests.browser import jupyterlab as lab

pytestmark = pytest.mark.slow

PIDFD_GETFD = 438
"""Linux's system call number of ``pidfd_getfd`` (the same on x86-64 and arm64)."""


def start_kernel(server: lab.LabServer) -> str:
    """A new kernel of the server (``POST /api/kernels``): its id."""
    request = urllib.request.Request(f"{server.base_url}/api/kernels", data=b"{}",
                                     method="POST",
                                     headers={"Authorization": f"token {server.token}"})
    with urllib.request.urlopen(request, timeout=60) as answer:
        return json.load(answer)["id"]


def socket_inode(pid: int, local_port: int, remote_port: int) -> str:
    """The inode of the IPv4 TCP socket from `local_port` to `remote_port` (/proc/PID/net/tcp)."""
    for line in Path(f"/proc/{pid}/net/tcp").read_text().splitlines()[1:]:
        fields = line.split()
        local, remote = (int(address.split(":")[1], 16) for address in fields[1:3])
        if (local, remote) == (local_port, remote_port):
            return fields[9]
    raise AssertionError(f"no TCP socket from port {local_port} to {remote_port}")


def descriptor(pid: int, inode: str) -> int:
    """The descriptor number, in process `pid`, of the socket `inode`."""
    for entry in Path(f"/proc/{pid}/fd").iterdir():
        try:
            if os.readlink(entry) == f"socket:[{inode}]":
                return int(entry.name)
        except OSError:  # closed since it was listed
            continue
    raise AssertionError(f"process {pid} holds no socket {inode}")


def nodelay_of(pid: int, fd: int) -> bool:
    """Whether the socket `fd` of process `pid` has ``TCP_NODELAY`` set."""
    pidfd = os.pidfd_open(pid)
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        copy = libc.syscall(PIDFD_GETFD, pidfd, fd, 0)
        if copy < 0:
            raise OSError(ctypes.get_errno(), "pidfd_getfd")
    finally:
        os.close(pidfd)
    with socket.socket(fileno=copy) as sock:  # closes the copy only
        return bool(sock.getsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY))


async def websocket_nodelay(server: lab.LabServer, kernel: str) -> bool:
    """Connect to the kernel's websocket; whether the server's end has ``TCP_NODELAY``."""
    from tornado.websocket import websocket_connect

    url = f"ws://127.0.0.1:{server.port}/api/kernels/{kernel}/channels?token={server.token}"
    connection = await websocket_connect(url)
    try:
        await asyncio.wait_for(connection.read_message(), 60)  # connected to the kernel
        client_port = connection.protocol.stream.socket.getsockname()[1]
        pid = server.process.pid
        return nodelay_of(pid, descriptor(pid, socket_inode(pid, server.port, client_port)))
    finally:
        connection.close()
        with contextlib.suppress(asyncio.TimeoutError):  # until closed (None): its socket too
            while await asyncio.wait_for(connection.read_message(), 10) is not None:
                pass


@pytest.mark.skipif(not hasattr(os, "pidfd_open"), reason="reads the socket through Linux's pidfd")
@pytest.mark.parametrize("plain", [False, True], ids=["python -m ccd lab", "jupyter lab"])
def test_the_courses_kernel_websocket_sends_without_nagles_delay(tmp_path, plain):
    root = tmp_path / "root"
    root.mkdir()
    server = lab.start_lab(root, tmp_path / "state", plain=plain)
    try:
        nodelay = asyncio.run(websocket_nodelay(server, start_kernel(server)))
    finally:
        lab.stop_lab(server)
    assert nodelay is not plain
