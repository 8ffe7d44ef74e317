"""Course tooling: one source per notebook, student and teacher versions, the handout, the kit.

:mod:`~ccd.course.layout` (where things are in a clone), :mod:`~ccd.course.markers`
(nbgrader's markers, stubs and the points), :mod:`~ccd.course.notebooks` (a source to its
student and teacher notebooks, with nbgrader's preprocessors), :mod:`~ccd.course.build`
(``python -m ccd build``), :mod:`~ccd.course.handout` (``python -m ccd handout``),
:mod:`~ccd.course.kit` (``python -m ccd teacher-kit``, an nbgrader course directory, with
its scripts :mod:`~ccd.course.not_graded` and :mod:`~ccd.course.gradebook`),
:mod:`~ccd.course.__main__` (the command line).
"""
