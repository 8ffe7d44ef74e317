"""Messages of ``course``, in French: every key starts with ``course.``."""

MESSAGES = {
    "course.kit.points_header": "| devoir | notebook | cellule notée | points | notée par |",
    "course.kit.by_hand": "l'enseignant (0 si laissée telle quelle)",
    "course.kit.autograde": "autograde",
    "course.not_graded.not_graded": "non noté",
    "course.not_graded.line": "NON NOTÉ\u202f: {student}, {assignment}/{notebook} (autograde a "
                              "échoué\u202f: voir son journal\u202f; un noyau qui s'est "
                              "arrêté\u202f?). Son score dans l'export n'est pas une note.",
    "course.not_graded.wrote": "écrit\u202f: {path}",
    "course.not_graded.all_graded": "chaque notebook rendu a été noté par autograde",
    "course.kit.config_doc": "Configuration nbgrader du cours {course_id} (écrite par le kit "
                             "de l'enseignant).\n\nLancez chaque commande nbgrader dans ce "
                             "dossier (voir README.md).\n",
    "course.kit.config_timeout": "# Les notebooks importent le paquet ccd\u202f: installez le "
                                 "cours là où nbgrader s'exécute.\n# Chaque cellule qui exécute "
                                 "une fonction de l'étudiant l'arrête d'elle-même au bout de\n# "
                                 "quelques secondes\u202f; voici la limite de toute cellule, le "
                                 "dernier recours.",
    "course.kit.config_markers": "# Les marqueurs du cours et ses textes à compléter (en "
                                 "français).",
}
