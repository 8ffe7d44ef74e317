"""The frame loop of the live scenes: the counterpart of Unity's ``Update()``.

It runs as an asyncio task on the kernel's own event loop, so frames are pushed
from the kernel while it is idle: no browser → kernel message is needed per
frame. Without a running event loop (plain Python, tests) it does not start and
the scene is driven by ``step_once()`` instead.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable

FRAME_RATE = 60.0


class FrameLoop:
    """Call `tick` about `rate` times a second on the running asyncio loop.

    Examples
    --------
    >>> ticks = []
    >>> loop = FrameLoop(lambda: ticks.append(1))
    >>> async def main():
    ...     loop.start()
    ...     await asyncio.sleep(0.1)
    ...     loop.stop()
    >>> asyncio.run(main())
    >>> len(ticks) > 0
    True
    """

    def __init__(self, tick: Callable[[], None], rate: float = FRAME_RATE) -> None:
        if not rate > 0:
            raise ValueError(f"rate must be a positive number of frames per second, got {rate!r}")
        self._tick = tick
        self._period = 1.0 / rate
        self._task: asyncio.Task | None = None

    @property
    def rate(self) -> float:
        """Frames per second asked for."""
        return 1.0 / self._period

    @property
    def running(self) -> bool:
        """True while the task is scheduled."""
        return self._task is not None and not self._task.done()

    def start(self) -> bool:
        """Start ticking; return False when there is no running event loop."""
        if self.running:
            return True
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:
            return False
        self._task = loop.create_task(self._run(loop))
        return True

    def stop(self) -> None:
        """Stop ticking (the current tick, if any, finishes)."""
        if self._task is not None:
            self._task.cancel()
        self._task = None

    async def _run(self, loop: asyncio.AbstractEventLoop) -> None:
        due = loop.time()
        while True:
            self._tick()
            due += self._period
            delay = due - loop.time()
            if delay < -self._period:  # fell behind: do not try to catch up
                due, delay = loop.time(), 0.0
            await asyncio.sleep(max(delay, 0.0))
