"""Messages of ``course``, in English: every key starts with ``course.``."""

MESSAGES = {
    "course.kit.points_header": "| assignment | notebook | graded cell | points | graded by |",
    "course.kit.by_hand": "hand (0 when untouched)",
    "course.kit.autograde": "autograde",
    "course.not_graded.not_graded": "not graded",
    "course.not_graded.line": "NOT GRADED: {student}, {assignment}/{notebook} (autograde "
                              "failed: see its log; a kernel that died?). Its score in the "
                              "export is not a grade.",
    "course.not_graded.wrote": "wrote {path}",
    "course.not_graded.all_graded": "every submitted notebook was autograded",
    "course.kit.config_doc": "nbgrader's configuration of the course {course_id} (made by the "
                             "teacher kit).\n\nRun every nbgrader command in this folder (see "
                             "README.md).\n",
    "course.kit.config_timeout": "# The notebooks import the ccd package: install the course "
                                 "where nbgrader runs.\n# Each cell that runs a student's "
                                 "function stops it after a few seconds by itself; this\n# is "
                                 "the limit of any cell, the backstop.",
    "course.kit.config_markers": "# The course's markers and stubs (nbgrader's defaults, "
                                 "written out).",
}
