"""Messages of ``checks``, in French: every key starts with ``checks.``.

The same keys as :mod:`ccd.messages.en.checks`, and its one rule for code: a message writes
code between backquotes only where a number or a sign of code would read as prose (the HTML
report sets it as code, the plain text drops the backquotes); a key ending in ``_one`` is
the singular form.
"""

MESSAGES = {
    # ------------------------------------------------------------ check(f) itself
    "checks.call.quoted": "check attend la fonction elle-même, sans guillemets\u202f: "
                          "check({name}), et non check({quoted}).",
    "checks.call.not_callable": "check attend l'une de vos fonctions, par exemple "
                                "check(clock_inverse), mais a reçu un objet {kind}, qu'on ne peut "
                                "pas appeler.",
    "checks.call.unknown": "Il n'existe pas de vérification pour une fonction nommée {name!r}. "
                           "Les fonctions qui peuvent être vérifiées sont\u202f: {names}. Gardez "
                           "le nom donné dans l'exercice.",
    "checks.call.internal_error": "La vérification de {function} a elle-même échoué ({error}, "
                                  "dans {where}). C'est un bogue du cours, pas de votre "
                                  "code\u202f: merci de le signaler à votre enseignant.",
    "checks.call.where": "{file}, ligne {line}",

    # ------------------------------------------------------------ the report
    "checks.headline.passed": "{function} a réussi les {total} vérifications.",
    "checks.headline.failed": "{function} a échoué à {failed} vérifications sur {total}.",
    "checks.headline.failed_one": "{function} a échoué à {failed} vérification sur {total}.",
    "checks.headline.not_implemented": "{function} n'est pas encore écrite\u202f: écrivez la "
                                       "fonction dans sa cellule, exécutez cette cellule, puis "
                                       "relancez cette vérification.",
    "checks.render.most_likely": "Le plus probable\u202f:",
    "checks.render.expected": "attendu\u202f:",
    "checks.render.got": "obtenu\u202f:",
    "checks.render.at_line": "à la ligne {number}\u202f:",
    "checks.render.inside": "dans {function}, à la ligne {number}\u202f:",
    "checks.render.hint": "indice\u202f: {text}",
    "checks.render.others_passed": "{count} autres cas réussis.",
    "checks.render.others_passed_one": "{count} autre cas réussi.",
    "checks.render.more_failures": "… et {count} autres cas en échec, chacun avec l'une des "
                                   "erreurs montrées ci-dessus.",
    "checks.render.more_failures_one": "… et {count} autre cas en échec, avec l'une des "
                                       "erreurs montrées ci-dessus.",
    "checks.render.more_failures_fold": "{count} autres cas en échec, chacun avec l'une des "
                                        "erreurs ci-dessus (cliquez pour les voir)",
    "checks.render.more_failures_fold_one": "{count} autre cas en échec, avec l'une des "
                                            "erreurs ci-dessus (cliquez pour le voir)",
    "checks.render.column_input": "entrée",
    "checks.render.column_expected": "attendu",
    "checks.render.column_got": "obtenu",
    "checks.render.column_mistake": "erreur probable",
    "checks.render.same_as_main": "Même erreur que «\u202fLe plus probable\u202f» en haut.",
    "checks.render.passing": "{count} cas réussis (cliquez pour les voir)",
    "checks.render.passing_one": "{count} cas réussi (cliquez pour le voir)",
    "checks.render.all_passing": "{count} cas, tous réussis (cliquez pour les voir)",
    "checks.render.all_passing_one": "{count} cas, réussi (cliquez pour le voir)",
    "checks.case.random": "aléatoire",

    # ------------------------------------------------------------ running the cases
    "checks.framework.raised": "une erreur\u202f: {exception}",
    "checks.framework.stopped_got": "aucun résultat\u202f: elle a été arrêtée, au-delà de son "
                                    "temps limite",
    "checks.framework.unreadable_got": "une valeur que la vérification n'a pas pu lire à temps",
    "checks.framework.unreadable": "Ce que votre fonction a renvoyé n'a pas pu être lu.",
    "checks.framework.judge_failed": "l'examen du résultat a échoué\u202f: {exception}",
    "checks.framework.stopped": "La vérification s'est arrêtée après {ran} cas sur {total}, car "
                                "votre fonction a tourné trop longtemps.",
    "checks.framework.printed": "Votre fonction a affiché du texte {count} fois (masqué pendant "
                                "la vérification), la première fois\u202f: {first!r}.",

    # ------------------------------------------------------------ exceptions (by code)
    "checks.errors.past_root": "La récursion est allée au-delà de la racine\u202f: après avoir "
                               "fait tourner q_0 (l'articulation 0), arrêtez-vous — il n'y a pas "
                               "d'articulation -1.",
    "checks.errors.endless_recursion": "La récursion ne s'arrête jamais\u202f: l'appel pour "
                                       "l'articulation 0 ne doit pas rappeler la fonction.",
    "checks.errors.too_slow": "Votre fonction a dépassé son temps limite et a été arrêtée\u202f: "
                              "y a-t-il une boucle qui ne se termine jamais\u202f?",
    "checks.errors.nan_angle": "Votre pas a donné un angle NaN (pas un nombre) à "
                               "chain.rotate_around\u202f: vérifiez d'abord la fonction d'angle, "
                               "sur des vecteurs nuls et colinéaires.",
    "checks.errors.zero_axis": "Votre pas a donné un axe nul à chain.rotate_around\u202f: a ∧ b "
                               "est nul quand les vecteurs sont colinéaires, et la fonction de "
                               "rotation doit quand même renvoyer un axe unitaire dans ce cas.",
    "checks.errors.zero_division": "Division par zéro\u202f: testez si le vecteur est nul (ou si "
                                   "x = 0) avant de diviser.",
    "checks.errors.exit": "Votre fonction a appelé sys.exit() (ou levé SystemExit) : une fonction "
                          "rend son résultat à qui l'a appelée, elle ne termine jamais le "
                          "programme.",
    "checks.errors.interrupted": "Votre fonction a levé elle-même KeyboardInterrupt\u202f: "
                                 "supprimez ce raise.",
    "checks.errors.acos_domain": "math.acos a reçu un nombre hors de [-1, 1] : un cosinus de "
                                 "`1.0000000000000002` dû à l'arrondi ? Ramenez-le dans [-1, 1] "
                                 "avant d'en prendre l'acos.",
    "checks.errors.raised": "Votre fonction a levé {exception}{where}.",

    # ------------------------------------------------------------ shared judging
    "checks.judging.returned_none": "Votre fonction a renvoyé {nothing}.",
    "checks.judging.wrong_type": "Renvoyez {wanted}\u202f; votre fonction a renvoyé {got}.",
    "checks.judging.not_finite": "Votre résultat contient NaN (pas un nombre) ou l'infini\u202f: "
                                 "cherchez une division par zéro, ou l'acos d'un nombre hors de "
                                 "[-1, 1].",

    # ------------------------------------------------------------ clock_forward
    "checks.clock.note_2h15": "2\u00a0h\u00a015\u202f: l'aiguille des minutes le long de Ox "
                              "(figure 1)",
    "checks.clock.note_2h30": "2\u00a0h\u00a030 (figure 2)",
    "checks.clock.note_2h00": "2\u00a0h\u00a000\u202f: l'aiguille pointe vers le haut",
    "checks.clock.note_half_turn_back": "{time}\u202f: l'aiguille a reculé d'un demi-tour",
    "checks.clock.note_domain_start": "θ = -2π, le début du domaine [-2π, 2π[",
    "checks.clock.forward_expected": "{point}, le point du cercle trigonométrique à l'angle θ "
                                     "depuis Ox",
    "checks.clock.forward_wanted": "un tableau de forme (2,)\u202f: (x, y)",
    "checks.clock.forward.cos_sin_swapped": "x et y sont inversés\u202f: le bout de l'aiguille est "
                                            "(cos θ, sin θ), x = cos θ en premier.",
    "checks.clock.forward.clockwise": "Votre aiguille tourne dans le sens horaire\u202f: pour θ > "
                                      "0, elle doit tourner dans le sens trigonométrique "
                                      "(y = +sin θ).",
    "checks.clock.forward.degrees": "Degrés et radians sont mélangés\u202f: θ est en radians, et "
                                    "np.cos / np.sin prennent des radians — aucune conversion "
                                    "n'est nécessaire.",
    "checks.clock.forward.wrong_point": "Ce n'est pas le point du cercle trigonométrique à "
                                        "l'angle θ depuis Ox.",

    # ------------------------------------------------------------ clock_inverse
    "checks.clock.note_set_2h30": "régler la montre à 2\u00a0h\u00a030 (figure 2)",
    "checks.clock.note_y_zero": "{time}, y = 0\u202f: sgn(0) = 1",
    "checks.clock.note_half_way": "à mi-chemin entre 2\u00a0h\u00a015 et 2\u00a0h\u00a030",
    "checks.clock.inverse_expected": "l'angle θ de ]-π, π] tel que (cos θ, sin θ) = {point}",
    "checks.clock.inverse_wanted": "un seul nombre, l'angle θ",
    "checks.clock.inverse_got": "θ = {angle}, qui pointe vers {point}",
    "checks.clock.inverse.sign_reversed": "Votre angle a le mauvais signe\u202f: il fait tourner "
                                          "l'aiguille dans l'autre sens (le sens horaire au lieu "
                                          "du sens trigonométrique).",
    "checks.clock.inverse.half_circle": "Pour y < 0, votre angle est positif\u202f: acos(x) seul "
                                        "ne donne que des angles dans [0, π], la moitié haute du "
                                        "cercle. Multipliez-le par sgn(y).",
    "checks.clock.inverse.degrees": "Votre angle est en degrés\u202f: le cours utilise des radians "
                                    "(np.arccos donne des radians).",
    "checks.clock.inverse.atan_quadrant": "Votre angle est décalé de π quand x < 0\u202f: atan(y / "
                                          "x) ne distingue pas (x, y) de (-x, -y). La f⁻¹ du cours "
                                          "utilise acos(x) et le signe de y.",
    "checks.clock.inverse.arcsin_left_half": "Votre angle est juste pour x > 0 mais faux pour "
                                             "x < 0, la moitié gauche du cercle\u202f: il y pointe "
                                             "vers (-x, y), le symétrique par rapport à Oy. "
                                             "arcsin(y) ne donne que des angles dans "
                                             "[-π/2, π/2], la moitié droite du cercle. La f⁻¹ du "
                                             "cours utilise acos(x) et le signe de y.",
    "checks.clock.inverse.out_of_range": "Votre angle pointe au bon endroit mais sort de "
                                         "]-π, π]\u202f: le contrat demande l'angle de ]-π, π] "
                                         "(π en fait partie, -π non).",
    "checks.clock.inverse.sgn_zero": "Pour y = 0, la convention de la séance de TP est "
                                     "sgn(0) = 1 (np.sign(0) vaut 0)\u202f: clock_inverse(-1, 0) "
                                     "doit valoir π, et non -π, et clock_inverse(1, 0) doit "
                                     "valoir 0.",
    "checks.clock.inverse.wrong_angle": "L'aiguille à cet angle ne pointe pas vers (x, y).",

    # ------------------------------------------------------------ forward_kinematics_2d
    "checks.kinematics.note_clock_hand": "l'aiguille de la montre à 2\u00a0h\u00a030\u202f: "
                                         "une chaîne d'une seule barre",
    "checks.kinematics.note_straight": "une chaîne droite le long de Ox",
    "checks.kinematics.note_four_bars": "une chaîne de quatre barres",
    "checks.kinematics.note_folded": "repliée sur elle-même\u202f: e revient sur q_0",
    "checks.kinematics.note_two_lengths": "deux barres de longueurs différentes",
    "checks.kinematics.expected": "{count} points q_0, …, e\u202f: {points}",
    "checks.kinematics.wanted": "un tableau de forme ({rows}, 2)",
    "checks.kinematics.value_and_array": "{value}\u202f: {array}",
    "checks.kinematics.fk.missing_root": "Vous avez renvoyé n points, mais une chaîne de n "
                                         "barres a n + 1 points\u202f: d'abord la racine q_0 = "
                                         "(0, 0), puis q_1 … q_{{n−1}}, puis l'effecteur e.",
    "checks.kinematics.fk.effector_only": "Vous n'avez renvoyé que l'effecteur e\u202f: renvoyez "
                                          "les n + 1 points q_0, …, e, un par ligne.",
    "checks.kinematics.fk.transposed": "Votre tableau est transposé\u202f: une ligne par point, "
                                       "c'est-à-dire la forme (n + 1, 2).",
    "checks.kinematics.fk.root_not_origin": "Le premier point doit être la racine q_0, à "
                                            "l'origine (0, 0).",
    "checks.kinematics.fk.not_accumulated": "La direction de chaque barre a été prise depuis Ox "
                                            "seul\u202f: θ_i est relatif à la barre précédente "
                                            "c_{{i−1}}, donc la barre c_i pointe à θ_0 + θ_1 + … "
                                            "+ θ_i.",
    "checks.kinematics.fk.lengths_ignored": "Toutes les barres ont la longueur 1 dans vos "
                                            "points\u202f: utilisez les longueurs.",
    "checks.kinematics.fk.cos_sin_swapped": "x et y sont inversés\u202f: une barre d'angle φ "
                                            "avance de (cos φ, sin φ).",
    "checks.kinematics.fk.clockwise": "Votre chaîne tourne dans le sens horaire\u202f: un θ "
                                      "positif la fait tourner dans le sens trigonométrique.",
    "checks.kinematics.fk.degrees": "Degrés et radians sont mélangés\u202f: les θ_i sont en "
                                    "radians, comme np.cos les attend.",
    "checks.kinematics.wrong_shape": "Renvoyez un tableau de forme (n + 1, 2) = ({rows}, "
                                     "2)\u202f: une ligne (x, y) par point q_0, …, e\u202f; le "
                                     "vôtre a la forme {shape}.",
    "checks.kinematics.the_effector": "l'effecteur e",
    "checks.kinematics.wrong_point": "Le premier point faux est {name}\u202f: attendu "
                                     "{expected}, le vôtre est {yours}.",

    # ------------------------------------------------------------ compute_angle_2d
    "checks.angles.note_quarter_ccw": "un quart de tour dans le sens trigonométrique\u202f: π/2",
    "checks.angles.note_quarter_cw": "un quart de tour dans le sens horaire\u202f: un angle "
                                     "négatif",
    "checks.angles.note_b_unit": "b de longueur 1",
    "checks.angles.note_length_5": "a et b de longueur 5",
    "checks.angles.note_same": "même direction\u202f: 0",
    "checks.angles.note_opposite_pi": "opposés\u202f: π",
    "checks.angles.note_opposite": "opposés",
    "checks.angles.note_below_pi": "juste au-dessus de -π\u202f: b juste sous l'axe des x "
                                   "négatifs",
    "checks.angles.note_a_zero": "a est nul\u202f: 0",
    "checks.angles.note_b_zero": "b est nul\u202f: 0",
    "checks.angles.note_both_zero": "les deux sont nuls\u202f: 0",
    "checks.angles.note_parallel_rounding": "colinéaires\u202f: l'arrondi peut donner un cosinus "
                                            "supérieur à 1",
    "checks.angles.expected_zero": "0 (a ou b est le vecteur nul)",
    "checks.angles.expected": "un angle de ]-π, π] qui fait tourner a vers la direction de b, "
                              "{direction}",
    "checks.angles.wanted": "un seul nombre, l'angle",
    "checks.angles.got": "{angle}, qui fait tourner a vers la direction {direction}",
    "checks.angles.angle.unsigned": "Votre angle n'est jamais négatif\u202f: l'acos du produit "
                                    "scalaire donne la valeur absolue de l'angle mais pas son "
                                    "signe. Le signe dit dans quel sens tourner\u202f: a ∧ b = "
                                    "a_x b_y − a_y b_x > 0 signifie le sens trigonométrique.",
    "checks.angles.angle.sign_reversed": "Votre angle a le mauvais signe\u202f: il amène b sur a "
                                         "au lieu d'amener a sur b.",
    "checks.angles.angle.degrees": "Votre angle est en degrés\u202f: le cours utilise des "
                                   "radians.",
    "checks.angles.angle.out_of_range": "Votre angle fait tourner a dans le bon sens mais sort "
                                        "de ]-π, π]\u202f: ajoutez ou retranchez 2π (par "
                                        "exemple, 3π/2 est la même rotation que -π/2).",
    "checks.angles.angle.zero_vector": "Quand a ou b est le vecteur nul, il n'y a pas de "
                                       "direction vers laquelle tourner\u202f: renvoyez 0.",
    "checks.angles.angle.nan_zero_vector": "Votre angle vaut NaN pour un vecteur nul (0 / "
                                           "0)\u202f: testez d'abord si a ou b est nul, et "
                                           "renvoyez alors 0.",
    "checks.angles.angle.rounding_past_one": "Votre angle vaut NaN pour des vecteurs (presque) "
                                             "colinéaires : a · b / (|a| |b|) a donné "
                                             "`1.0000000000000002` à cause de l'arrondi, et l'acos "
                                             "d'un nombre > 1 vaut NaN. Ramenez d'abord le cosinus "
                                             "dans [-1, 1].",
    "checks.angles.angle.not_normalised": "acos attend le cosinus a · b / (|a| |b|)\u202f: "
                                          "divisez le produit scalaire par les longueurs de a et "
                                          "de b (ici, elles ne valent pas 1).",
    "checks.angles.angle.sign_of_zero": "Pour des vecteurs opposés, a ∧ b = 0, et np.sign(0) vaut "
                                        "0 : votre angle est donc devenu 0. C'est de nouveau le "
                                        "sgn du notebook 01, où sgn(0) = 1, et ainsi les vecteurs "
                                        "opposés obtiennent π.",
    "checks.angles.angle.wrong_angle": "Faire tourner a de votre angle ne donne pas la "
                                       "direction de b.",

    # ------------------------------------------------------------ compute_rotation_3d
    "checks.angles.note_3d_quarter": "un quart de tour de Ox vers Oy\u202f: u = a ∧ b = Oz",
    "checks.angles.note_a_length_2": "a de longueur 2",
    "checks.angles.note_parallel": "colinéaires, de même sens\u202f: 0",
    "checks.angles.note_3d_opposite": "opposés\u202f: π autour d'un axe ⟂ a",
    "checks.angles.note_opposite_oz": "opposés, selon Oz",
    "checks.angles.note_nearly_opposite": "presque opposés",
    "checks.angles.note_3d_a_zero": "a est nul\u202f: angle 0",
    "checks.angles.note_3d_b_zero": "b est nul",
    "checks.angles.note_3d_both_zero": "les deux sont nuls",
    "checks.angles.note_3d_rounding": "colinéaires\u202f: l'arrondi peut dépasser ±1",
    "checks.angles.rotation_expected_zero": "angle 0 (a ou b est le vecteur nul), avec n'importe "
                                            "quel axe unitaire",
    "checks.angles.rotation_expected_parallel": "angle 0 (a et b pointent déjà dans la même "
                                                "direction), avec n'importe quel axe unitaire",
    "checks.angles.rotation_expected_opposite": "angle π autour d'un axe unitaire perpendiculaire "
                                                "à a",
    "checks.angles.rotation_expected": "un axe unitaire u et un angle dans [0, π] qui font "
                                       "tourner a vers la direction de b, {direction}",
    "checks.angles.rotation_got": "axe {axis} (longueur {length}), angle {angle}",
    "checks.angles.rotation_got_turned": "axe {axis} (longueur {length}), angle {angle}, qui "
                                         "fait tourner a vers la direction {direction}",
    "checks.angles.rotation_not_finite": "Votre axe ou votre angle vaut NaN (pas un "
                                         "nombre)\u202f: cherchez une division par zéro, ou "
                                         "l'acos d'un nombre hors de [-1, 1].",
    "checks.angles.rotation.wrong_return": "Renvoyez deux valeurs, l'axe puis l'angle, l'axe étant "
                                           "un tableau de forme (3,).",
    "checks.angles.rotation.swapped_return": "Vous avez renvoyé l'angle en premier : le contrat "
                                             "demande l'axe, puis l'angle.",
    "checks.angles.rotation.axis_not_unit": "Votre axe n'est pas de longueur 1\u202f: divisez a "
                                            "∧ b par sa longueur.",
    "checks.angles.rotation.axis_zero": "Votre axe est le vecteur nul (a ∧ b = 0 quand a et b "
                                        "sont colinéaires ou que l'un est nul)\u202f: renvoyez "
                                        "quand même un axe unitaire, n'importe lequel convient "
                                        "quand l'angle vaut 0.",
    "checks.angles.rotation.axis_reversed": "Votre rotation éloigne a de b\u202f: l'axe doit "
                                            "être u = a ∧ b (règle de la main droite), et non b "
                                            "∧ a.",
    "checks.angles.rotation.angle_out_of_range": "Votre angle sort de [0, π]\u202f: s'il est "
                                                 "négatif, inversez plutôt l'axe (c'est la même "
                                                 "rotation).",
    "checks.angles.rotation.degrees": "Votre angle est en degrés\u202f: le cours utilise des "
                                      "radians.",
    "checks.angles.rotation.nan_parallel": "NaN pour des vecteurs colinéaires\u202f: a ∧ b y est "
                                           "nul, et diviser par sa longueur donne 0 / 0. De même "
                                           "sens\u202f: renvoyez l'angle 0 avec n'importe quel "
                                           "axe unitaire. De sens contraires\u202f: l'angle π "
                                           "autour de n'importe quel axe unitaire "
                                           "perpendiculaire à a.",
    "checks.angles.rotation.rounding_past_one": "NaN pour des vecteurs (presque) colinéaires : a · "
                                                "b / (|a| |b|) a donné `1.0000000000000002` (ou "
                                                "moins de -1) à cause de l'arrondi, et son acos "
                                                "vaut NaN. Ramenez d'abord le cosinus dans [-1, "
                                                "1].",
    "checks.angles.rotation.nan_zero_vector": "NaN quand a ou b est le vecteur nul\u202f: "
                                              "testez-le d'abord et renvoyez l'angle 0 (avec "
                                              "n'importe quel axe unitaire).",
    "checks.angles.rotation.zero_vector": "Quand a ou b est le vecteur nul, il n'y a rien à "
                                          "aligner\u202f: l'angle doit valoir 0.",
    "checks.angles.rotation.opposite_axis": "Pour des vecteurs opposés, l'angle π est juste, mais "
                                            "votre axe n'est pas perpendiculaire à a. Ici, a ∧ b "
                                            "ne vaut pas exactement 0 mais une erreur d'arrondi "
                                            "(comme `2e-15`), qui n'a pas de direction fiable : a "
                                            "∧ b compte comme nul quand il est minuscule devant "
                                            "‖a‖ ‖b‖, et alors n'importe quel axe unitaire "
                                            "perpendiculaire à a convient.",
    "checks.angles.rotation.not_aligned": "Faire tourner a autour de votre axe, de votre "
                                          "angle, ne donne pas la direction de b.",

    # ------------------------------------------------------------ ccd_step_2d, ccd_step_3d
    "checks.steps.note_straight_above": "une chaîne droite de 3 barres, la cible au-dessus",
    "checks.steps.note_bent_four": "une chaîne pliée de quatre barres",
    "checks.steps.note_joint_one": "avec joint=1, seules q_1 et q_0 tournent",
    "checks.steps.note_clock_hand": "une barre, l'aiguille de la montre\u202f: la régler à "
                                    "2\u00a0h\u00a030",
    "checks.steps.note_target_on_q1": "la cible sur l'articulation q_1",
    "checks.steps.note_target_on_root": "la cible sur la racine q_0",
    "checks.steps.note_effector_on_q1": "l'effecteur sur l'articulation q_1 (une chaîne repliée)",
    "checks.steps.note_joint_one_folded": "avec joint=1 et l'effecteur sur q_1",
    "checks.steps.note_out_of_reach_stretch": "une cible inatteignable\u202f: la chaîne s'étire "
                                              "vers elle",
    "checks.steps.note_out_of_reach_behind": "une cible inatteignable, derrière la racine",
    "checks.steps.note_reached": "la cible déjà atteinte",
    "checks.steps.note_folded_on_itself": "une chaîne repliée sur elle-même",
    "checks.steps.note_planar": "une chaîne plane, comme en 2D",
    "checks.steps.note_straight_3d": "une chaîne droite, la cible au-dessus",
    "checks.steps.note_along_oz": "la cible déplacée le long de Oz (touches V et B)",
    "checks.steps.note_on_line": "inatteignable, dans le prolongement de la chaîne\u202f: rien à "
                                 "faire tourner",
    "checks.steps.note_behind_opposite": "inatteignable, derrière la racine\u202f: vecteurs "
                                         "opposés",
    "checks.steps.note_joint_one_folded_3d": "avec joint=1 et l'effecteur sur q_1 (une chaîne "
                                             "repliée)",
    "checks.steps.note_out_of_reach": "une cible inatteignable",
    "checks.steps.expected": "{order} tournées une fois chacune, dans cet ordre\u202f; chaque "
                             "rotation autour de q_i fait pointer q_i p_e vers q_i p_t",
    "checks.sweep_order.nothing": "rien",
    "checks.sweep_order.more": ", … et {count} autres",
    "checks.sweep_order.nothing_turned": "Votre pas n'a fait tourner aucune articulation\u202f: "
                                         "appelez chain.rotate_around pour chaque articulation, "
                                         "de q_{joint} jusqu'à q_0.",
    "checks.sweep_order.joint_ignored": "Votre pas a fait tourner q_{first}, mais joint={joint} : "
                                        "commencez à l'articulation qui vous est donnée (ce n'est "
                                        "pas toujours n − 1).",
    "checks.sweep_order.same_joint_twice": "Une articulation a tourné plus d'une fois "
                                           "({mine})\u202f: en un pas, chacune de {wanted} "
                                           "tourne exactement une fois.",
    "checks.sweep_order.from_root": "Votre pas part de la racine et remonte ({mine})\u202f: CCD "
                                    "commence à l'articulation voisine de l'effecteur et descend "
                                    "jusqu'à la racine ({wanted}).",
    "checks.sweep_order.wrong_order": "Votre pas a fait tourner {mine}\u202f; il doit faire "
                                      "tourner {wanted}, dans cet ordre, chacune une fois (une "
                                      "articulation qui n'a pas besoin de tourner peut être "
                                      "omise).",
    "checks.sweep_order.stopped_early": "Votre pas s'est arrêté avant q_0 parce que l'effecteur "
                                        "était proche de la cible\u202f: ici, un pas fait "
                                        "toujours tourner toutes les articulations jusqu'à q_0 "
                                        "(aucun test sur ε n'est nécessaire\u202f: voir la "
                                        "condition d'arrêt ε dans le notebook 03).",
    "checks.sweep_order.root_skipped": "La racine q_0 n'a jamais tourné : le test de la séance de "
                                       "TP s'arrête une articulation trop tôt. Le cours fait aussi "
                                       "tourner q_0 : le balayage descend jusqu'à la racine, "
                                       "l'articulation 0 comprise.",
    "checks.sweep_order.missing_joints": "Votre pas n'a fait tourner que {mine}\u202f; il doit "
                                         "continuer jusqu'à q_0.",
    "checks.sweep_order.no_recursion": "Seule q_{joint} a tourné : après elle, le pas doit "
                                       "continuer avec l'articulation qui la précède, et ainsi "
                                       "de suite jusqu'à q_0.",
    "checks.steps.stale_effector": "Vos angles ont été calculés avec la position de l'effecteur "
                                   "d'avant le pas, mais chaque rotation déplace e. Relisez "
                                   "chain.effector (et chain.joint(i)) juste avant chaque "
                                   "rotation, et non une seule fois avant la boucle.",
    "checks.steps.check_first": "(Vérifiez d'abord {function}\u202f: check({function}).)",
    "checks.steps.wrong_sign": "Faire tourner q_{i} a éloigné l'effecteur de la cible\u202f: la "
                               "rotation va dans le mauvais sens (elle amène q_{i} p_t sur q_{i} "
                               "p_e au lieu d'amener q_{i} p_e sur q_{i} p_t). {check_first}",
    "checks.steps.degrees": "L'angle donné à chain.rotate_around semble être en degrés\u202f; "
                            "elle attend des radians.",
    "checks.steps.vector_reversed": "Après la rotation de q_{i}, q_{i} p_e pointe exactement à "
                                    "l'opposé de la cible\u202f: l'un de vos vecteurs est "
                                    "inversé (q_{i} p_e = p_e − p_{i}, q_{i} p_t = p_t − p_{i}).",
    "checks.steps.vectors_from_origin": "Votre angle pour q_{i} a été calculé entre les "
                                        "positions p_e et p_t (des flèches partant de "
                                        "l'origine), et non entre les vecteurs q_{i} p_e et "
                                        "q_{i} p_t (des flèches partant de l'articulation).",
    "checks.steps.distance_increased": "Faire tourner q_{i} a éloigné l'effecteur de la "
                                       "cible\u202f: |p_e p_t| ne doit jamais augmenter.",
    "checks.steps.not_aligned": "Après la rotation de q_{i}, q_{i} p_e ne pointe pas vers "
                                "q_{i} p_t (voyez ce qu'a fait votre pas). {check_first}",
    "checks.steps.none_turned": "aucune articulation n'a tourné\u202f; |p_e p_t| est resté "
                                "{distance}",
    "checks.steps.turned": "a fait tourner {turns}{more}\u202f; |p_e p_t|\u202f: {trail}",
    "checks.steps.turned_misaligned": "{described}\u202f; après la rotation de q_{i}, q_{i} p_e "
                                      "pointe vers {effector} mais q_{i} p_t pointe vers "
                                      "{target}",
    "checks.steps.more_turns": ", … ({count} rotations en tout)",
    "checks.steps.turn": "q_{joint} de {angle}",
    "checks.steps.turn_about": "q_{joint} de {angle} autour de {axis}",

    # ------------------------------------------------------------ what a step did to its chain
    "checks.evidence.moved_outside": "La chaîne a bougé sans chain.rotate_around (ou une partie "
                                     "de la chaîne a été modifiée directement)\u202f: ne la "
                                     "déplacez qu'avec chain.rotate_around.",
    "checks.evidence.target_changed": "Votre pas a écrit dans le tableau de la cible t : "
                                      "laissez-le tel quel. Une soustraction sur place (-=) "
                                      "modifie la cible elle-même ; une soustraction qui crée un "
                                      "nouveau tableau la laisse intacte.",

    # ------------------------------------------------------------ ccd_step_2d_limited
    "checks.limits.note_straight": "une chaîne droite de 3 barres, chaque articulation dans "
                                   "±π/4",
    "checks.limits.note_wide": "des butées si larges qu'elles ne réduisent aucune "
                               "rotation\u202f: le pas de ccd_step_2d",
    "checks.limits.note_behind": "une cible derrière la racine\u202f: les butées empêchent la "
                                 "chaîne de se replier",
    "checks.limits.note_locked": "q_1 bloquée (lower[1] = upper[1] = 0)",
    "checks.limits.note_one_side": "des butées d'un seul côté\u202f: la chaîne ne se plie que "
                                   "vers la gauche",
    "checks.limits.note_joint_one": "avec joint=1, seules q_1 et q_0 tournent",
    "checks.limits.note_root_limit": "la racine q_0 dans ±0,3\u202f: elle s'arrête à sa butée",
    "checks.limits.note_target_on_q1": "la cible sur l'articulation q_1",
    "checks.limits.note_reached": "la cible déjà atteinte",
    "checks.limits.limits_ignored": "q_{i} a tourné de tout l'angle α, au-delà de ses butées : les "
                                    "butées bornent l'angle θ_{i} de l'articulation après la "
                                    "rotation, donc la rotation doit s'arrêter là où θ_{i} atteint "
                                    "lower[{i}] ou upper[{i}].",
    "checks.limits.limits_on_alpha": "Vos butées s'appliquent à la rotation α elle-même ; elles "
                                     "bornent l'angle θ_{i} de l'articulation après la rotation : "
                                     "ramenez θ_{i} + α entre ses butées, puis faites tourner "
                                     "l'articulation de la différence avec θ_{i}.",
    "checks.limits.absolute_direction": "Vos butées ont été appliquées à la direction de la "
                                        "barre c_{i} mesurée depuis Ox (θ_0 + … + θ_{i})\u202f; "
                                        "elles bornent l'angle relatif θ_{i} = "
                                        "chain.thetas[{i}], mesuré depuis la barre c_{i_1}.",
    "checks.limits.wrong_index": "En q_{i}, vous avez utilisé les butées ou l'angle d'une autre "
                                 "articulation\u202f: utilisez chain.thetas[i], lower[i] et "
                                 "upper[i] avec le même i que l'articulation tournée.",
    "checks.limits.degrees": "Angles et butées sont en radians (chain.thetas, lower, upper et "
                             "chain.rotate_around) : aucune conversion en degrés n'est nécessaire.",
    "checks.limits.wrong_turn": "q_{i} n'a pas tourné jusqu'à l'angle que permettent les butées : "
                                "clip(θ_{i} + α, lower[{i}], upper[{i}]), ou l'angle permis le "
                                "plus proche de la cible, où α fait tourner q_{i} p_e vers q_{i} "
                                "p_t et θ_{i} = chain.thetas[{i}] avant la rotation (voyez ce qu'a "
                                "fait votre pas).",
    "checks.limits.limits_changed": "Votre pas a écrit dans lower ou upper\u202f: laissez les "
                                    "butées telles quelles.",
    "checks.limits.none_turned": "aucune articulation n'a tourné",
    "checks.limits.turned": "a fait tourner {turns}{more}\u202f; |p_e p_t|\u202f: {before} → "
                            "{after}",
    "checks.limits.turn": "q_{joint} de {angle} (θ_{joint} vaut alors {theta})",
    "checks.limits.expected": "{order} tournées une fois chacune, dans cet ordre ; chaque q_i "
                              "jusqu'à clip(θ_i + α, lower[i], upper[i]) ou l'angle permis le plus "
                              "proche de la cible, où α fait tourner q_i p_e vers q_i p_t",

    # ------------------------------------------------------------ a step and its helper
    "checks.dependencies.not_defined": "n'est pas définie (sa cellule contient une erreur, ou n'a "
                                       "pas été exécutée)",
    "checks.dependencies.not_written": "n'est pas encore écrite",
    "checks.dependencies.fails": "échoue à sa propre vérification (check({helper}) dit pourquoi)",
    "checks.dependencies.fix_first": "Corrigez d'abord {helper}\u202f: elle {why}",
    "checks.dependencies.right_step": "Votre fonction {step} est juste\u202f: avec la fonction "
                                      "{helper} du cours à la place de la vôtre, elle réussit "
                                      "tous les cas. {fix_first}\u202f; d'ici là, votre chaîne "
                                      "n'atteindra pas la cible.",
    "checks.dependencies.check_again": "{fix_first}, puis vérifiez de nouveau {step}.",

    # ------------------------------------------------------------ the guarded call (ccd.sandbox)
    "checks.sandbox.not_implemented": "{function} n'est pas encore écrite\u202f: écrivez-la dans "
                                      "sa cellule, exécutez la cellule, puis réessayez.",
    "checks.sandbox.too_slow": "{function} a dépassé son temps limite et a été arrêtée (une "
                               "boucle sans fin\u202f?){where}",
    "checks.sandbox.raised": "{function} a levé {exception}{where}",
    "checks.sandbox.at_line": "à la ligne {number}",
    "checks.sandbox.at_line_text": "à la ligne {number}\u202f: {line}",
    "checks.sandbox.time_limit": "elle a dépassé son temps limite",
    "checks.sandbox.then_in": "(elle exécutait alors {function}, {where})",
    "checks.sandbox.raised_in": "(levée dans {function}, {where})",
    "checks.sandbox.message_not_shown": "<message non affiché>",
    "checks.sandbox.more_characters": "{count} caractères de plus",
    "checks.sandbox.your_function": "votre fonction",
}
