"""The frame loop of the live scenes: the counterpart of Unity's ``Update()``.

It runs as an asyncio task on the kernel's own event loop, so frames are pushed
from the kernel while it is idle: no browser → kernel message is needed per
frame. Without a running event loop (plain Python, tests) it does not start and
the scene is driven by its ``step()`` instead.

A scene whose picture no longer changes lets its loop *rest*: it then ticks
:data:`REST_RATE` times a second only (enough to notice a new definition of the
student's step or a view gone), until :meth:`FrameLoop.wake` brings it back to
:data:`FRAME_RATE` at once.

A scene answers an input (a key, a slider, the pointer) in the handler that receives it: it
steps and sends that frame itself, then calls :meth:`FrameLoop.answered`, which puts the
loop's next tick one period after that frame (a resting loop is back at the frame rate). So
the answer never waits for a tick, and a tick never sends a second frame right behind it
(the page paints one frame per animation frame: the two would take two).
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable

FRAME_RATE = 60.0
"""Frames per second while something moves."""
REST_RATE = 4.0
"""Ticks per second while resting."""


class FrameLoop:
    """Call `tick` about `rate` times a second (`rest_rate` while resting) on the running
    asyncio loop.

    Examples
    --------
    >>> ticks = []
    >>> loop = FrameLoop(lambda: ticks.append(1))
    >>> async def main():
    ...     loop.start()
    ...     await asyncio.sleep(0.1)
    ...     loop.rest()
    ...     resting = loop.resting
    ...     loop.stop()
    ...     return resting
    >>> asyncio.run(main()), len(ticks) > 0, loop.running
    (True, True, False)
    """

    def __init__(self, tick: Callable[[], None], rate: float = FRAME_RATE,
                 rest_rate: float = REST_RATE) -> None:
        for name, value in (("rate", rate), ("rest_rate", rest_rate)):
            if not value > 0:
                raise ValueError(f"{name} must be a positive number of ticks per second, "
                                 f"got {value!r}")
        self._tick = tick
        self._period = 1.0 / rate
        self._rest_period = 1.0 / rest_rate
        self._resting = False
        self._task: asyncio.Task | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._due = 0.0  # the event loop's time of the next tick

    @property
    def rate(self) -> float:
        """Frames per second asked for while something moves."""
        return 1.0 / self._period

    @property
    def running(self) -> bool:
        """True while the task is scheduled (resting or not)."""
        return self._task is not None and not self._task.done()

    @property
    def resting(self) -> bool:
        """True while the loop ticks at the rest rate."""
        return self._resting

    def start(self, delay: float = 0.0) -> bool:
        """Start ticking at the frame rate, the first tick `delay` seconds from now (a
        running loop is woken instead); return False when there is no running event loop."""
        if self.running:
            self.wake()
            return True
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:
            return False
        self._resting = False
        self._loop, self._due = loop, loop.time() + delay
        self._task = loop.create_task(self._run(loop))
        return True

    def answered(self) -> bool:
        """A frame was just made outside the loop, in answer to an input: tick at the frame
        rate, the next tick one period from now. Return False when there is no running
        event loop.

        Examples
        --------
        >>> ticks = []
        >>> loop = FrameLoop(lambda: ticks.append(1), rate=2)
        >>> async def main():
        ...     loop.start()
        ...     await asyncio.sleep(0.01)       # the first tick, at once
        ...     loop.answered()                 # a key's frame: the next tick 0.5 s later
        ...     await asyncio.sleep(0.1)
        ...     early = len(ticks)
        ...     await asyncio.sleep(0.5)
        ...     loop.stop()
        ...     return early, len(ticks) >= 2
        >>> asyncio.run(main())
        (1, True)
        """
        if self.running and not self._resting and self._loop is not None:
            self._due = self._loop.time() + self._period
            return True
        self.stop()
        return self.start(delay=self._period)

    def rest(self) -> None:
        """Tick at the rest rate from the next tick on."""
        self._resting = True

    def wake(self) -> None:
        """Back to the frame rate at once (a resting loop ticks now)."""
        if self._resting and self.running:
            self.stop()
            self.start()
        self._resting = False

    def stop(self) -> None:
        """Stop ticking (the current tick, if any, finishes)."""
        if self._task is not None:
            self._task.cancel()
        self._task = None

    async def _run(self, loop: asyncio.AbstractEventLoop) -> None:
        while True:
            delay = self._due - loop.time()
            if delay > 0:  # not due yet (an answered input may have put it later)
                await asyncio.sleep(delay)
                continue
            self._tick()
            if self._task is not asyncio.current_task():
                return  # the tick stopped the loop (or started a new one)
            self._due += self._rest_period if self._resting else self._period
            if self._due - loop.time() < -self._period:  # fell behind: do not catch up
                self._due = loop.time()
            await asyncio.sleep(max(self._due - loop.time(), 0.0))
