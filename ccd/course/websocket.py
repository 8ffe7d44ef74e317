"""The kernel's websocket as the course's JupyterLab serves it: each message sent at once.

jupyter_server relays what the kernel says to the page on a websocket (tornado's), whose
TCP socket keeps Nagle's algorithm on: tornado turns it off only when asked
(``WebSocketHandler.set_nodelay``), and jupyter_server never asks. With it on, a small
message written while the one before it is still unacknowledged waits for that
acknowledgement, which the browser's side may hold back, on Linux for up to 40 ms (delayed
acknowledgements). A key of a live scene is such a case: the kernel says busy, then, a few
milliseconds later, sends the frame that answers the key. :class:`NoDelayChannels` is
jupyter_server's own connection with ``TCP_NODELAY`` set on the websocket when it opens;
:mod:`ccd.course.lab` makes it the server's ``ServerApp.kernel_websocket_connection_class``.

This module is imported by the Jupyter server only (it imports jupyter_server).
"""

from __future__ import annotations

import asyncio

from jupyter_server.services.kernels.connection.channels import ZMQChannelsWebsocketConnection


class NoDelayChannels(ZMQChannelsWebsocketConnection):
    """jupyter_server's kernel websocket connection, its TCP socket without Nagle's delay."""

    def connect(self) -> asyncio.Future[None] | None:
        """Set ``TCP_NODELAY`` on the websocket just opened, then connect as jupyter_server does."""
        self.websocket_handler.set_nodelay(True)
        return super().connect()
