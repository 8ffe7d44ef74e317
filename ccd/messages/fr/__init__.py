"""The course's messages in French, as Python: no longer read, converted into
``ccd/messages/locale/fr/LC_MESSAGES/ccd.po`` (then removed)."""
