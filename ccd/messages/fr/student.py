"""Messages of ``student``, in French: every key starts with ``student.``."""

MESSAGES = {
}
