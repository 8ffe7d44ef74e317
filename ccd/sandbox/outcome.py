"""What one guarded call gives back (:class:`Outcome`), and the time several calls share
(:class:`Budget`)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

from .wording import StudentError


@dataclass
class Budget:
    """Seconds several guarded calls may take in all (e.g. every case of one check).

    Examples
    --------
    >>> budget = Budget(2.0)
    >>> 0 < budget.left() <= 2.0, budget.spent
    (True, False)
    """

    seconds: float
    started: float = field(default_factory=time.monotonic)

    def left(self) -> float:
        """Seconds still available (0 when spent)."""
        return max(0.0, self.seconds - (time.monotonic() - self.started))

    @property
    def spent(self) -> bool:
        """True when no time is left."""
        return self.left() <= 0.0


@dataclass(frozen=True)
class Outcome:
    """The result of :func:`~ccd.sandbox.call_student`: a `value`, or an `error`.

    `printed` is what the call printed (bounded), `warnings` the messages of the
    warnings it raised, `seconds` how long it took.
    """

    value: Any = None
    error: StudentError | None = None
    printed: str = ""
    warnings: tuple[str, ...] = ()
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        """True when the call returned a value."""
        return self.error is None
