"""Messages of ``course``, in French: every key starts with ``course.``."""

MESSAGES = {
}
