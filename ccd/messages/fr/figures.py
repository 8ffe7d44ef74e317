"""Messages of ``figures``, in French: every key starts with ``figures.``."""

MESSAGES = {
}
