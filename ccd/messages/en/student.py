"""Messages of ``student``, in English: every key starts with ``student.``."""

MESSAGES = {
}
