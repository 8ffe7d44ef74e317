"""Messages of ``model``, in English: every key starts with ``model.``."""

MESSAGES = {
}
