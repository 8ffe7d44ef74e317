"""Messages of ``scenes``, in French: every key starts with ``scenes.``."""

MESSAGES = {
}
