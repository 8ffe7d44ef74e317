"""Held arrow keys in the page: the one key stream the benchmarks send to a canvas.

``benchmarks/scene_speed.py`` (frames per second while keys are held) and
``benchmarks/class_capacity.py`` (a student's CPU while playing) send the same events: a
keydown, auto-repeated keydowns (``repeat: true``) at a given rate, a keyup; a new arrow
key every 0.75 s, so that the target goes round and the chain keeps moving.
"""

from __future__ import annotations

HOLD_KEYS = """async function holdKeys(target, seconds, rate) {
  // Held arrow keys on `target` for `seconds`, auto-repeated at `rate` a second (a new
  // key every 0.75 s); resolves to the number of keydowns sent.
  const keys = ['ArrowRight', 'ArrowUp', 'ArrowLeft', 'ArrowDown'];
  const fire = (type, key, repeat) => target.dispatchEvent(
    new KeyboardEvent(type, { key, repeat, bubbles: true, cancelable: true }));
  const t0 = performance.now();
  let current = null, sent = 0;
  await new Promise(done => {
    const timer = setInterval(() => {
      const elapsed = performance.now() - t0;
      const key = keys[Math.floor(elapsed / 750) % 4];
      if (key !== current) {
        if (current) fire('keyup', current, false);
        current = key; fire('keydown', key, false);
      } else fire('keydown', key, true);
      sent += 1;
      if (elapsed > seconds * 1000) { fire('keyup', current, false); clearInterval(timer); done(); }
    }, 1000 / rate);
  });
  return sent;
}"""
"""A JavaScript function declaration, ``holdKeys(target, seconds, rate)``."""


def page_function(body: str) -> str:
    """A function for Playwright's ``page.evaluate(function, [target, seconds, rate])``
    whose `body` may call ``holdKeys``.

    Examples
    --------
    >>> source = page_function("return holdKeys(target, seconds, rate);")
    >>> source.startswith("async ([target, seconds, rate]) => {")
    True
    >>> "async function holdKeys(target, seconds, rate)" in source
    True
    """
    return "async ([target, seconds, rate]) => {\n" + HOLD_KEYS + "\n" + body + "\n}"
