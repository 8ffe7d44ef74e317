"""The course's messages in French: one module a section of :data:`ccd.messages.SECTIONS`."""
