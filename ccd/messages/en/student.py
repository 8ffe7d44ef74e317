"""Messages of ``student``, in English: every key starts with ``student.``."""

MESSAGES = {
    # ---------------------------------------------------------------- what went wrong
    # ---------------------------------------------------------------- functions_from
    "student.functions_from.not_found": "{notebook} was not found next to this notebook: save "
                                        "that notebook in this folder, then run the cells "
                                        "again from the one that reads {notebook}.",
    "student.functions_from.unreadable": "{notebook} could not be read ({problem})",
    "student.functions_from.not_written": "{function} is not written in {notebook} yet: write "
                                          "it there, save that notebook, then run the cells "
                                          "again from the one that reads {notebook}.",
    "student.functions_from.cell": "{notebook}, cell {number}",
    "student.functions_from.cell_failed": "{cell} could not run: {problem}",
    "student.functions_from.fails_check": "{function} from {notebook} fails its check: fix it "
                                          "there first (check({function}) says what is "
                                          "wrong), save that notebook, then run the cells "
                                          "again from the one that reads {notebook}.",
    # ---------------------------------------------------------------- the replay
    "student.replay.slider": "rotation",
    "student.replay.previous": "◀ previous",
    "student.replay.next": "next ▶",
    "student.replay.initial": "initial pose ({count} rotations to replay)",
    "student.replay.rotation": "rotation {k} of {count}: q{joint}, α = {angle:.1f}°",
    "student.replay.no_rotation": "{function} made no rotation: it should call "
                                  "chain.rotate_around(joint, angle).",
    "student.replay.the_step": "the step",
    "student.replay.k_range": "k must be from 0 to {count}, got {k}",
    "student.replay.sweeps": "sweeps must be a positive integer, got {got}",
    "student.replay.no_start": "give the initial points `start` when there is no rotation",
    # ---------------------------------------------------------------- offline
    # {menu} is JupyterLab's own menu path (its English words)
    "student.offline.notice": "{name}: run the notebook ({menu}) to play with it.",
    "student.offline.replay": "A replay of the rotations, one by one",
    "student.offline.widget": "A live widget",
}
