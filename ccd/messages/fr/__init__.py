"""The course's messages in French, by key (see :mod:`ccd.messages`).

One module a part of the package: ``checks`` (reports, hints, case labels), ``values``
(reading what a function returned), ``scenes`` (banners, readouts, buttons, hints),
``student`` (try_it, functions_from, the replay, the offline notice), ``figures``
(titles, labels, legends), ``model`` (the errors of the chain and geometry), ``course``
(the command line, the handout and the teacher kit).
"""

from .. import merged
from . import checks, course, figures, model, scenes, student, values

MESSAGES = merged(checks, values, scenes, student, figures, model, course)
