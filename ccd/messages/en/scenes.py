"""Messages of ``scenes``, in English: every key starts with ``scenes.``."""

MESSAGES = {
}
