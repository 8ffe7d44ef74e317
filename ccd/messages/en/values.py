"""Messages of ``values``, in English: every key starts with ``values.``."""

MESSAGES = {
}
