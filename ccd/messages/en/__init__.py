"""The course's messages in English, as Python: no longer read, converted into
``ccd/messages/locale/ccd.pot`` (then removed)."""
