"""Messages of ``checks``, in French: every key starts with ``checks.``."""

MESSAGES = {
    "checks.case.random": "aléatoire",
}
