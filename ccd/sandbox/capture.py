"""Output capture: what the student's code prints, kept per call and bounded.

``sys.stdout`` and ``sys.stderr`` are replaced, while a guarded call runs, by a stream
that sends the writes of the worker threads to their call's buffer and lets every other
thread print as usual.
"""

from __future__ import annotations

import io
import sys
import threading

PRINTED_LIMIT = 2000
"""Characters kept of what one call printed."""


class ThreadOutput(io.TextIOBase):
    """Writes of the registered threads go to their buffer; other threads' go on as usual."""

    def __init__(self, underlying) -> None:
        self.underlying = underlying
        self.buffers: dict[int, io.StringIO] = {}

    def write(self, text) -> int:
        buffer = self.buffers.get(threading.get_ident())
        if buffer is None:
            return self.underlying.write(text)
        if buffer.tell() <= PRINTED_LIMIT:
            buffer.write(str(text)[: PRINTED_LIMIT + 1])
        return len(text)

    def flush(self) -> None:
        if threading.get_ident() not in self.buffers:
            self.underlying.flush()

    def close(self) -> None:
        """Nothing: the real stream stays open, and is not flushed.

        A wrapper is dropped after each call, and Python closes what it drops; closing
        flushes. In a Jupyter kernel, a flush from the worker's thread waits for the
        kernel's output thread, once per stream: in a playing scene that was 0.5 ms of each
        frame's call and 1.2 ms of a key's, at the median.
        """

    def __getattr__(self, name):  # encoding, isatty, fileno… of the real stream
        return getattr(self.underlying, name)


_output_lock = threading.Lock()


class captured:
    """Capture what the current thread prints on stdout and stderr into `buffer`.

    Examples
    --------
    >>> buffer = io.StringIO()
    >>> with captured(buffer):
    ...     print("hidden")
    >>> buffer.getvalue()
    'hidden\\n'
    """

    def __init__(self, buffer: io.StringIO) -> None:
        self.buffer = buffer

    def __enter__(self):
        with _output_lock:
            for name in ("stdout", "stderr"):
                stream = getattr(sys, name)
                if not isinstance(stream, ThreadOutput):
                    stream = ThreadOutput(stream)
                    setattr(sys, name, stream)
                stream.buffers[threading.get_ident()] = self.buffer
        return self

    def __exit__(self, *exc) -> None:
        with _output_lock:
            for name in ("stdout", "stderr"):
                stream = getattr(sys, name)
                if isinstance(stream, ThreadOutput):
                    stream.buffers.pop(threading.get_ident(), None)
                    if not stream.buffers:
                        setattr(sys, name, stream.underlying)
