"""Messages of ``course``, in English: every key starts with ``course.``."""

MESSAGES = {
}
