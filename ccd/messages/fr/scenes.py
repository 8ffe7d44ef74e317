"""Messages of ``scenes``, in French: every key starts with ``scenes.``."""

MESSAGES = {
    # ---------------------------------------------------------------- the banner
    "scenes.banner.at_line": "{sentence} À la ligne {number}\u202f: {line}",
    "scenes.banner.not_numbers": "{function} a renvoyé une valeur qui n'est pas faite de "
                                 "nombres\u202f: {problem}",
    "scenes.banner.unexpected": "la scène a rencontré un problème inattendu\u202f: {problem}",
    "scenes.banner.the_scene": "la scène",
    "scenes.banner.the_function": "la fonction",
    # ---------------------------------------------------------------- offline, the names
    "scenes.offline.scene": "Une scène interactive",
    "scenes.offline.chain2d": "La scène 2D interactive",
    "scenes.offline.chain3d": "La scène 3D interactive",
    "scenes.offline.watch": "La montre interactive",
    "scenes.offline.teach": "Le panneau des angles θ_i (un curseur par articulation)",
    "scenes.offline.race": "La course interactive de CCD, FABRIK et des moindres carrés amortis",
    "scenes.offline.limits": "La scène interactive avec butées articulaires",
    # ---------------------------------------------------------------- the hint lines
    "scenes.hint.chain2d": "← ↑ → ↓ déplacent la cible · Échap, ou un clic hors de la scène, "
                           "redonne les touches à JupyterLab",
    "scenes.hint.chain2d_unfocused": "placez le pointeur sur la scène, ou cliquez dessus, pour "
                                     "déplacer la cible avec ← ↑ → ↓ (d'ici là, elles font "
                                     "passer JupyterLab d'une cellule à l'autre)",
    "scenes.hint.chain3d": "← ↑ → ↓ déplacent la cible, V / B le long de Oz · faites glisser "
                           "pour faire tourner la vue · Échap, ou un clic hors de la scène, "
                           "redonne les touches à JupyterLab",
    "scenes.hint.chain3d_unfocused": "placez le pointeur sur la scène, ou cliquez dessus, pour "
                                     "déplacer la cible avec ← ↑ → ↓, V / B (d'ici là, "
                                     "JupyterLab les prend : les flèches passent d'une "
                                     "cellule à l'autre, V et B collent ou insèrent des "
                                     "cellules) · faites glisser "
                                     "pour faire tourner la vue",
    # le badge sur le canevas tant que les touches n'atteignent pas la scène
    "scenes.hint.keys_away": "les touches vont à JupyterLab, pas à la cible",
    "scenes.hint.teach": "déplacez les curseurs θ_i",
    "scenes.hint.watch": "faites varier θ avec le curseur, ou réglez la montre à une heure",
    "scenes.hint.watch_slider": "faites varier θ avec le curseur",
    "scenes.hint.race": "← ↑ → ↓ déplacent la cible\u202f: trois solveurs la poursuivent · "
                        "Échap, ou un clic hors de la scène, redonne les touches à JupyterLab",
    "scenes.hint.race_unfocused": "placez le pointeur sur la scène, ou cliquez dessus, pour "
                                  "déplacer la cible avec ← ↑ → ↓\u202f: trois solveurs la "
                                  "poursuivent (d'ici là, les flèches font passer JupyterLab "
                                  "d'une cellule à l'autre)",
    "scenes.hint.limits": "← ↑ → ↓ déplacent la cible · arcs\u202f: les butées des articulations "
                          "· Échap, ou un clic hors de la scène, redonne les touches à "
                          "JupyterLab",
    "scenes.hint.limits_unfocused": "placez le pointeur sur la scène, ou cliquez dessus, pour "
                                    "déplacer la cible avec ← ↑ → ↓ (d'ici là, elles font passer "
                                    "JupyterLab d'une cellule à l'autre) · arcs\u202f: les "
                                    "butées des articulations",
    # ---------------------------------------------------------------- the chain scenes
    # the Play button's tooltip, which names its two labels (not playing / playing) on
    # each side of " / "
    "scenes.chain.play_pause": "Lecture / Pause",
    "scenes.chain.button_play": "Lecture",
    "scenes.chain.button_pause": "Pause",
    "scenes.chain.button_step": "Une image",
    "scenes.chain.tooltip_step": "pause, puis une image\u202f: un appel de la fonction de pas",
    "scenes.chain.button_reset": "Réinitialiser",
    "scenes.chain.tooltip_reset": "chaîne droite, compteur d'images à 0",
    "scenes.chain.slider_target": "cible {axis}",
    "scenes.chain.readout_frame": "image {count}",
    "scenes.chain.broke": "{function} a cassé la chaîne\u202f: {problem}. La scène montre la "
                          "chaîne telle qu'elle était avant cette image.",
    "scenes.chain.stuck": "CCD est bloqué\u00a0: vus de chaque articulation, e et t sont dans "
                          "la même direction, donc aucune rotation ne rapproche e de t. "
                          "Déplacez la cible (touches ou curseurs) pour le relancer.",
    "scenes.chain.not_a_step": "step doit être la fonction du pas de CCD, par exemple "
                               "ccd_step_{dim}d, reçu\u202f: {got}",
    # ---------------------------------------------------------------- what broke a chain
    "scenes.verify.not_numbers": "les points de la chaîne ne sont plus des nombres",
    "scenes.verify.bars": "la chaîne n'a plus {n} barres en {dim}D",
    "scenes.verify.effector": "l'effecteur e",
    "scenes.verify.root": "la racine q_0",
    "scenes.verify.joint": "l'articulation q_{i}",
    "scenes.verify.not_finite": "{point} vaut NaN ou l'infini",
    "scenes.verify.root_moved": "la racine q_0 a bougé en {where}\u202f: elle doit rester fixe",
    "scenes.verify.directions": "les directions de ses barres ne correspondent plus à ses "
                                "points",
    "scenes.verify.bar_length": "la barre c_{i} a pour longueur {found:.3f} au lieu de "
                                "{length:.3f}\u202f: une rotation garde la longueur de chaque "
                                "barre",
    "scenes.verify.said_length": "ses longueurs de barres disent que la barre c_{i} a pour "
                                 "longueur {found:.3f} au lieu de {length:.3f}\u202f: une "
                                 "rotation garde la longueur de chaque barre",
    "scenes.verify.locked": "chain.{name} appartient à la chaîne\u202f: un pas de CCD se "
                            "contente de faire tourner des articulations, avec "
                            "chain.rotate_around",
    # ---------------------------------------------------------------- what a function returned
    "scenes.returns.refused": "{function} doit renvoyer {what}\u202f; elle a renvoyé {reason}",
    "scenes.returns.tip": "le point (x, y), un tableau de 2 nombres",
    "scenes.returns.theta": "un angle θ en radians dans [−2π, 2π[",
    "scenes.returns.points": "les {count} points q_0 … e, un tableau de forme ({count}, 2)",
    "scenes.returns.root_off": "q_0 (ligne 0) en ({x:g}, {y:g})\u202f: la racine doit être à "
                               "l'origine (0, 0)",
    "scenes.returns.bar_length": "la barre c_{i} a pour longueur {drawn:.3f}, mais "
                                 "lengths[{i}] = {length:.3f}",
    # ---------------------------------------------------------------- the teach panel
    "scenes.teach.thetas": "thetas doit contenir {n} angles finis θ_0 … θ_{last}, reçu\u202f: "
                           "{got}",
    "scenes.teach.range": "chaque θ_i doit être dans [−π, π], reçu\u202f: {got}",
    # ---------------------------------------------------------------- the watch
    "scenes.watch.reads": "la montre indique {time}",
    "scenes.watch.button_set": "Régler la montre",
    # the words of the row where a time is typed, around its two boxes (hours, minutes)
    "scenes.watch.set_to": "régler à",
    "scenes.watch.hours": "h",
    "scenes.watch.no_inverse": "donnez votre clock_inverse à WatchScene pour régler la montre "
                               "à une heure",
    "scenes.watch.asked": "{time}\u202f: l'extrémité de l'aiguille des minutes est en "
                          "({x:.3f}, {y:.3f})\u202f; clock_inverse donne θ = {theta:.3f}",
    "scenes.watch.right": "{asked}, et la montre indique {reads}.",
    "scenes.watch.wrong_minutes": "{asked}\u202f: l'aiguille des minutes n'est pas en "
                                  "({x:.3f}, {y:.3f}) mais en ({cx:.3f}, {cy:.3f}), et la "
                                  "montre indique {reads}. Vérifiez clock_inverse avec "
                                  "check(clock_inverse).",
    "scenes.watch.wrong_hour": "{asked}\u202f: l'aiguille des minutes est bien placée, mais "
                               "la montre indique {reads} et non {time}\u202f: f⁻¹ ne voit que "
                               "la position de l'aiguille des minutes, pas l'heure.",
    "scenes.watch.theta_range": "θ doit être dans [−2π, 2π[, reçu\u202f: {got}",
    "scenes.watch.time_range": "l'heure doit être entre 1 et 12 et les minutes entre 0 et "
                               "59\u202f; reçu\u202f: {hours}\u00a0h\u00a0{minutes}",
    # ---------------------------------------------------------------- the race
    "scenes.race.ccd": "CCD (le vôtre)",
    "scenes.race.dls": "moindres carrés amortis",
    "scenes.race.line": "{name}\u202f: {distance:.3f}",
    "scenes.race.line_reached": "{name}\u202f: {distance:.3f} (cible atteinte en {frames})",
    "scenes.race.frames_one": "{count} image",
    "scenes.race.frames": "{count} images",
    # ---------------------------------------------------------------- the joint limits
    "scenes.limits.outside": "{function} a laissé θ_{joint} = {theta:.3g} sortir de ses butées "
                             "[{lower:.3g}, {upper:.3g}]. La scène montre la chaîne telle "
                             "qu'elle était avant cette image.",
    "scenes.limits.bad": "lower et upper doivent contenir chacun n = {n} angles, avec -π < "
                         "lower[i] ≤ upper[i] < π (en radians)\u202f; reçu\u202f: lower {lower}, "
                         "upper {upper}",
    "scenes.limits.not_zero": "la chaîne part droite (chaque θ_i = 0)\u202f: les butées doivent "
                              "permettre 0\u202f; reçu\u202f: lower {lower}, upper {upper}",
}
