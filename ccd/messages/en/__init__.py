"""The course's messages in English: one module a section of :data:`ccd.messages.SECTIONS`."""
