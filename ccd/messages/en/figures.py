"""Messages of ``figures``, in English: every key starts with ``figures.``."""

MESSAGES = {
}
