"""Messages of ``student``, in French: every key starts with ``student.``."""

MESSAGES = {
    # ---------------------------------------------------------------- what went wrong
    # ---------------------------------------------------------------- functions_from
    "student.functions_from.not_found": "{notebook} est introuvable à côté de ce notebook\u202f: "
                                        "enregistrez-le dans ce dossier, puis exécutez de "
                                        "nouveau cette cellule.",
    "student.functions_from.unreadable": "{notebook} n'a pas pu être lu ({problem})",
    "student.functions_from.not_written": "{function} n'est pas encore écrite dans "
                                          "{notebook}\u202f: écrivez-la là-bas, enregistrez ce "
                                          "notebook, puis exécutez de nouveau cette cellule.",
    "student.functions_from.cell": "{notebook}, cellule {number}",
    "student.functions_from.cell_failed": "{cell} n'a pas pu s'exécuter\u202f: {problem}",
    # ---------------------------------------------------------------- the replay
    "student.replay.slider": "rotation n°",
    "student.replay.previous": "◀ précédente",
    "student.replay.next": "suivante ▶",
    "student.replay.initial": "pose initiale ({count} rotations à rejouer)",
    "student.replay.rotation": "rotation {k} sur {count}\u202f: q{joint}, α = {angle:.1f}°",
    "student.replay.no_rotation": "{function} n'a fait aucune rotation\u202f: il faut appeler "
                                  "chain.rotate_around(joint, angle).",
    "student.replay.the_step": "le pas",
    "student.replay.k_range": "k doit aller de 0 à {count}, reçu\u202f: {k}",
    "student.replay.sweeps": "sweeps doit être un entier positif, reçu\u202f: {got}",
    "student.replay.no_start": "donnez les points de départ `start` quand il n'y a aucune "
                               "rotation",
    # ---------------------------------------------------------------- offline
    # {menu} is JupyterLab's own menu path (its English words)
    "student.offline.notice": "{name}\u202f: exécutez le notebook ({menu}) pour l'essayer.",
    "student.offline.replay": "Les rotations, rejouées une par une",
    "student.offline.widget": "Un widget interactif",
}
