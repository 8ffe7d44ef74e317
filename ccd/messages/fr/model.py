"""Messages of ``model``, in French: every key starts with ``model.``."""

MESSAGES = {
}
