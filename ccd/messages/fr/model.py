"""Messages of ``model``, in French: every key starts with ``model.``.

The errors of the chain model (:mod:`ccd.geometry`, :mod:`ccd.chain`) and of the solvers'
inputs (:mod:`ccd.solvers`) that a student can meet. A name of the code (``lengths``,
``thetas``, ``rotate_around``) stays as the code writes it; the code between backquotes
holds a word a French sentence would not.
"""

MESSAGES = {
    # ------------------------------------------------------------ ccd.geometry
    # how an error calls a value (as_vector, as_angle: the `name` the caller gives)
    "model.geometry.name_vector": "le vecteur",
    "model.geometry.name_target": "la cible",
    "model.geometry.name_center": "le centre",
    "model.geometry.name_origin": "l'origine",
    "model.geometry.name_root": "la racine",
    "model.geometry.name_direction": "la direction",
    "model.geometry.name_effector": "l'effecteur",
    "model.geometry.name_start": "le point de départ",
    "model.geometry.name_end": "le point d'arrivée",
    "model.geometry.name_axis": "l'axe",
    "model.geometry.name_angle": "l'angle",
    "model.geometry.vector": "{name} doit être un vecteur {coords} de {dim} nombres finis, "
                             "reçu\u202f: {value}",
    "model.geometry.vector_shape": "{name} doit être un vecteur {coords} de {dim} nombres finis, "
                                   "reçu\u202f: {value} (de forme {shape})",
    "model.geometry.vector_largest": "{name} doit être un vecteur {coords} de {dim} nombres "
                                     "finis d'au plus {largest} en valeur absolue, reçu\u202f: "
                                     "{value}",
    "model.geometry.complex": "{message} (les nombres complexes ont une partie imaginaire)",
    "model.geometry.angle": "{name} doit être un nombre fini de radians, reçu\u202f: {value}",
    "model.geometry.angle_complex": "{name} doit être un nombre fini de radians, reçu\u202f: "
                                    "{value} (les nombres complexes ont une partie imaginaire)",
    "model.geometry.angle_nan": "{name} doit être un nombre fini de radians, reçu\u202f: "
                                "nan\u202f; l'angle a été calculé à partir d'un NaN, par exemple "
                                "l'arccos d'une valeur au-delà de ±1 (écrêtez-la avec np.clip), "
                                "ou 0/0 pour un vecteur nul",
    "model.geometry.zero_axis": "l'axe doit être un vecteur non nul de 3 nombres, reçu\u202f: "
                                "{axis}\u202f; a ∧ b est nul quand a et b sont colinéaires ou "
                                "que l'un des deux est nul",
    # --------------------------------------------------------------- ccd.chain
    "model.chain.zero_bar": "la barre c_{bar} est de longueur nulle\u202f: les points {bar} et "
                            "{next} sont confondus ({point})\u202f; chaque barre doit avoir une "
                            "longueur strictement positive",
    "model.chain.dim": "dim doit valoir 2 ou 3, reçu\u202f: {dim}",
    "model.chain.zero_direction": "la direction doit être un vecteur non nul",
    "model.chain.thetas_2d_only":
        "les angles relatifs θ_i ne sont définis que pour une chaîne en 2D",
    "model.chain.axis_in_2d": "une chaîne en 2D ne tourne qu'autour de Oz\u202f: appelez "
                              "rotate_around(i, angle) sans axe (reçu\u202f: axis={axis})",
    "model.chain.axis_needed": "une chaîne en 3D a besoin d'un axe\u202f: appelez "
                               "rotate_around(i, angle, axis)",
    "model.chain.joint_not_integer": "l'indice d'une articulation doit être un entier de 0 à "
                                     "{last}, reçu\u202f: {index}",
    "model.chain.joint_out_of_range": "indice d'articulation {index} hors limites\u202f: cette "
                                      "chaîne a les articulations q_0 … q_{last}",
    "model.chain.joint_is_effector": "indice d'articulation {index} hors limites\u202f: cette "
                                     "chaîne a les articulations q_0 … q_{last} — l'effecteur "
                                     "est `chain.effector`, ce n'est pas une articulation",
    "model.chain.joint_past_root": "indice d'articulation {index} hors limites\u202f: cette "
                                   "chaîne a les articulations q_0 … q_{last} — la récursion "
                                   "serait-elle allée au-delà de la racine q_0\u202f?",
    "model.chain.points_type": "les points doivent former un tableau (n + 1, 2) ou (n + 1, 3), "
                               "reçu\u202f: {value}",
    "model.chain.points_shape": "les points doivent former un tableau (n + 1, 2) ou (n + 1, 3) "
                                "avec n ≥ 1 (les articulations q_0 … q_{{n−1}} puis l'effecteur "
                                "e), reçu\u202f: la forme {shape}",
    "model.chain.points_finite": "les points doivent être finis\u202f: il y a un NaN ou un "
                                 "infini",
    "model.chain.points_largest":
        "les coordonnées des points doivent être d'au plus {largest} en valeur absolue",
    "model.chain.lengths_type": "lengths doit être une suite de nombres positifs, reçu\u202f: "
                                "{value}",
    "model.chain.lengths_shape": "lengths doit être une suite 1-D non vide, reçu\u202f: la forme "
                                 "{shape}",
    "model.chain.lengths_positive": "chaque longueur de barre doit être un nombre fini "
                                    "strictement positif, reçu\u202f: {lengths}",
    "model.chain.thetas_type": "thetas doit être une suite d'angles en radians, un par barre "
                               "({n}), reçu\u202f: {value}",
    "model.chain.thetas_shape": "thetas doit contenir un angle par barre ({n}), reçu\u202f: la "
                                "forme {shape}",
    "model.chain.thetas_finite": "chaque angle θ_i doit être un nombre fini de radians, "
                                 "reçu\u202f: {thetas}",
    # ------------------------------------------------------------- ccd.solvers
    "model.solvers.what_positive": "nombres positifs",
    "model.solvers.what_angles": "angles θ_i en radians",
    "model.solvers.what_coordinates": "coordonnées",
    "model.solvers.what_vectors": "vecteurs de {dim} nombres",
    "model.solvers.not_array": "{name} doit être un tableau de {what}, reçu\u202f: {value}",
    "model.solvers.complex": "{name} doit être un tableau de {what}\u202f: les nombres "
                             "complexes, qui ont une partie imaginaire, sont refusés",
    "model.solvers.not_finite": "{name} doit être fini\u202f: il contient un NaN ou un infini",
    "model.solvers.largest":
        "les valeurs de {name} doivent être d'au plus {largest} en valeur absolue",
    "model.solvers.start_thetas": "thetas doit être une pose de {n} angles, de forme ({n},), ou "
                                  "une pose par cible, de forme ({m}, {n}), reçu\u202f: la forme "
                                  "{shape}",
    "model.solvers.points": "les points doivent former un tableau ({rows}, 2) ou ({rows}, 3), un "
                            "point de plus que de barres ({n}), reçu\u202f: la forme {shape}",
    "model.solvers.targets": "targets doit être un tableau (m, {dim}), une cible par ligne avec "
                             "m ≥ 1, reçu\u202f: la forme {shape}",
    "model.solvers.count": "{name} doit être un entier ≥ {minimum}, reçu\u202f: {value}",
    "model.solvers.positive": "{name} doit être un nombre fini strictement positif, reçu\u202f: "
                              "{value}",
    "model.solvers.stall": "stall doit être un nombre fini ≥ 0, reçu\u202f: {value}",
    "model.solvers.order": "order doit être l'une des valeurs {orders}, reçu\u202f: {value}",
    "model.solvers.out_of_reach": "la cible {target} est inatteignable\u202f: sa distance à la "
                                  "racine vaut {distance:.6g}, mais une chaîne de deux barres de "
                                  "longueurs {lengths} n'atteint que l'anneau {inner:.6g} ≤ "
                                  "|p_t| ≤ {outer:.6g} (son espace de travail)",
    "model.solvers.two_bars": "la solution analytique est celle d'une chaîne de deux barres, "
                              "reçu\u202f: {count} longueurs",
    "model.solvers.grid_axis": "{name} doit être un tableau 1-D non vide de coordonnées finies, "
                               "reçu\u202f: la forme {shape}",
    "model.solvers.dls_2d": "les moindres carrés amortis travaillent ici sur des chaînes en 2D "
                            "(angles relatifs θ_i), reçu\u202f: une chaîne en 3D",
    "model.solvers.fabrik_2d": "fabrik_step déplace des chaînes en 2D (par leurs angles "
                               "θ_i)\u202f; en 3D, `fabrik_iteration(points, lengths, target)` "
                               "déplace les points",
    # ------------------------------------------------------------ ccd.watch
    # « 2 h 15 » : une espace insécable de part et d'autre de « h »
    "model.watch.time": "{hours}\u00a0h\u00a0{minutes:02d}",
}
