"""Messages of ``checks``, in English: every key starts with ``checks.``."""

MESSAGES = {
    "checks.case.random": "random",
}
