"""Messages of ``values``, in French: every key starts with ``values.``."""

MESSAGES = {
}
