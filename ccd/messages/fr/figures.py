"""Messages of ``figures``, in French: every key starts with ``figures.``.

The titles, labels, legends and captions of the figures (:mod:`ccd.figures`,
:mod:`ccd.figures_beyond`), the errors of the drawing layer (:mod:`ccd.drawing`) and the
sentences of notebook 05's runs (:mod:`ccd.beyond`), in the words of the session's
captions (« Une montre indiquant 2 h 15 », « Le point t ne peut être atteint par
l'effecteur e »). The notation (θ_i, q_i, p_e, α) stays as the session writes it.
"""

MESSAGES = {
    # ------------------------------------------------------------ ccd.figures
    "figures.figures.watch_showing": "Une montre indiquant {time}",
    "figures.figures.watch_with_frame": "La même montre munie du repère (Ox, Oy)",
    "figures.figures.watch_shows": "$\\theta = -\\pi/2$\u202f: la montre indique {time}",
    "figures.figures.root_q0": "racine $q_0$",
    "figures.figures.effector": "effecteur",
    "figures.figures.one_bar": "L'aiguille des minutes, une chaîne d'une barre",
    "figures.figures.four_bars":
        r"Une chaîne de quatre barres $c_i$, articulations $q_i$, angles relatifs $\theta_i$",
    "figures.figures.reachable_workspace": "espace de travail atteignable",
    "figures.figures.can_be_reached": "La cible t peut être atteinte",
    "figures.figures.cannot_be_reached": "La cible t ne peut pas être atteinte par l'effecteur e",
    "figures.figures.reach":
        r"$|q_0 t| = {distance:.2f}$,  portée $l_0 + \dots + l_{{n-1}} = {outer:.2f}$",
    "figures.figures.reach_and_hole":
        r"$|q_0 t| = {distance:.2f}$,  portée $l_0 + \dots + l_{{n-1}} = {outer:.2f}$,  "
        "rayon du trou {inner:.2f}",
    "figures.figures.elbow_up": "coude en haut",
    "figures.figures.elbow_down": "coude en bas",
    "figures.figures.pose_named": "θ = ({degrees})\u202f: {name}",
    "figures.figures.same_effector": "Des angles différents, une même position de l'effecteur e",
    "figures.figures.different_effectors":
        "Votre forward_kinematics_2d place e à des endroits différents pour ces angles",
    "figures.figures.student_returned": "{name} a renvoyé {reason}\u202f: la figure a besoin des "
                                        "points q_0 … q_{last} puis e",
    "figures.figures.three_rotations": "Une articulation en 3D\u202f: trois rotations sont "
                                       "possibles",
    "figures.figures.parallel":
        "a et b doivent être non nuls et non colinéaires, pour que a ∧ b ≠ 0",
    "figures.figures.one_rotation":
        r"Une seule rotation d'angle $\alpha$ autour de $\vec{{u}}$ amène $\vec{{a}}$ "
        r"sur $\vec{{b}}$",
    "figures.figures.initial_pose": "pose initiale",
    "figures.figures.rotation": "rotation {k} (balayage {sweep})\u202f: $q_{{{joint}}}$, "
                                "$\\alpha = {degrees:.1f}°$",
    "figures.figures.pose_before": "pose avant la rotation",
    "figures.figures.pose_after": "pose après la rotation",
    "figures.figures.effector_before": r"$q_i p_e$ (avant la rotation)",
    "figures.figures.alpha_turns": "$\\alpha$\u202f: amène $q_i p_e$ sur $q_i p_t$",
    "figures.figures.target_t": "cible t",
    "figures.figures.ccd_caption": "CCD en 2D\u202f: 6 rotations ($q_2, q_1, q_0$, deux fois) "
                                   "amènent e jusqu'à t\u202f: $|p_e p_t| = {distance:.5f} "
                                   "{verdict} \\varepsilon = {epsilon}$",
    # ----------------------------------------------------- ccd.figures_beyond
    "figures.figures_beyond.target_reachable": "atteignable",
    "figures.figures_beyond.target_near_the_edge": "près du bord",
    "figures.figures_beyond.target_out_of_reach": "inatteignable",
    "figures.figures_beyond.solver_ccd": "CCD (votre pas)",
    "figures.figures_beyond.solver_dls": "moindres carrés amortis",
    "figures.figures_beyond.sweeps": "balayages",
    "figures.figures_beyond.iterations": "itérations",
    "figures.figures_beyond.the_start": "le départ\u202f: une chaîne droite",
    "figures.figures_beyond.your_step": "votre ccd_step_2d, un balayage par image",
    "figures.figures_beyond.effector_to_root": "effecteur → racine",
    "figures.figures_beyond.root_to_effector": "racine → effecteur",
    "figures.figures_beyond.joint_order": "l'ordre des articulations dans un balayage",
    "figures.figures_beyond.after_sweeps": "après {sweeps} balayages",
    "figures.figures_beyond.distance_left":
        r"distance restante $|p_e\,p_t|$ (échelle logarithmique)",
    "figures.figures_beyond.target_named": "cible {name}",
    "figures.figures_beyond.one_iteration": "une itération\u202f: un balayage de CCD, une passe "
                                            "de FABRIK (arrière puis avant), un pas des moindres "
                                            "carrés amortis",
    "figures.figures_beyond.bends": "{solver}\npliages\u202f: {bends}",
    "figures.figures_beyond.exact_pose": "{name}\u202f: θ = ({degrees})",
    "figures.figures_beyond.your_ccd": "votre CCD après {sweeps} balayages",
    "figures.figures_beyond.two_exact_poses": "Les deux poses exactes (loi des cosinus)",
    "figures.figures_beyond.within_limits":
        "après {sweeps} balayages, chaque θ_i reste entre ses butées",
    "figures.figures_beyond.with_limits": "avec les butées",
    "figures.figures_beyond.without_limits": "sans butées (ccd_step_2d)",
    "figures.figures_beyond.your_limited_step": "votre ccd_step_2d_limited",
    # -------------------------------------------------------------- ccd.beyond
    "figures.beyond.broken": "le pas a cassé la chaîne\u202f: {problem}",
    # ------------------------------------------------------------- ccd.drawing
    "figures.drawing.one_name_per_point": "labels doit donner un nom par point ({points}), "
                                          "reçu\u202f: {names}",
    "figures.drawing.joint_range": "l'indice de l'articulation doit être compris entre 0 et "
                                   "{last}, reçu\u202f: {joint}",
    "figures.drawing.chain_points": "les points doivent former un tableau (n + 1, {dim}) fini "
                                    "avec n ≥ 1 (q_0 … q_{{n−1}}, e), reçu\u202f: la forme "
                                    "{shape}",
    # ------------------------------------------------------------ alternative texts
    # Ce que montre chaque figure, en une phrase, pour qui ne peut pas la voir.
    "figures.alt.figure_1": "Figure 1\u202f: à gauche, une montre qui indique {time}, sa "
                            "grande aiguille pointée vers la droite\u202f; à droite, la même "
                            "montre avec le repère (Ox, Oy) tracé depuis son centre O.",
    "figures.alt.figure_2": "Figure 2\u202f: pour θ = −π/2, la montre indique {time}\u202f: "
                            "sa grande aiguille pointe vers le bas et son extrémité, "
                            "l'effecteur e, est en (0\u202f; −1).",
    "figures.alt.figure_3": "Figure 3\u202f: la grande aiguille vue comme une chaîne d'une "
                            "barre, de la racine q₀ au centre O jusqu'à l'effecteur e, à "
                            "l'angle θ de Ox.",
    "figures.alt.figure_4": "Figure 4\u202f: une chaîne de quatre barres c₀ à c₃ depuis la "
                            "racine q₀\u202f; en chaque articulation q_i, l'angle θ_i se "
                            "mesure depuis le prolongement de la barre précédente (depuis Ox "
                            "pour q₀).",
    "figures.alt.figure_5": "Figure 5\u202f: l'espace de travail atteignable d'une chaîne "
                            "autour de sa racine q₀, et la chaîne tendue vers la cible t.",
    "figures.alt.figure_5_folded": "Figure 5\u202f: l'espace de travail atteignable d'une "
                                   "chaîne autour de sa racine q₀, un anneau, et la cible t "
                                   "dans son trou\u202f: la plus longue barre pointe vers t et "
                                   "les autres se replient le long d'elle, e au plus près de t.",
    "figures.alt.figure_6": "Figure 6\u202f: les poses que donne votre forward_kinematics_2d "
                            "pour deux combinaisons d'angles, tracées sur la même chaîne.",
    "figures.alt.figure_7": "Figure 7\u202f: une articulation en 3D avec les axes Ox, Oy et "
                            "Oz\u202f: elle peut tourner autour de chacun d'eux, des angles "
                            "θ_x, θ_y et θ_z.",
    "figures.alt.figure_8": "Figure 8\u202f: les vecteurs a et b tracés depuis la même "
                            "articulation, l'axe u = a ∧ b perpendiculaire aux deux, et "
                            "l'angle α de l'unique rotation autour de u qui amène a sur b.",
    "figures.alt.figure_9": "Figure 9\u202f: CCD en 2D sur une chaîne de trois barres, case "
                            "par case\u202f: la pose initiale, puis les six rotations de deux "
                            "balayages (q₂, q₁, q₀, deux fois), chacune orientant l'effecteur e "
                            "vers la cible t de son angle α\u202f; la dernière case est la "
                            "légende.",
    "figures.alt.replay_initial": "La chaîne avant le pas, son effecteur e, la cible t et la "
                                  "distance qui les sépare\u202f: {caption}.",
    "figures.alt.replay_rotation": "La chaîne avant (en pâle) et après une rotation, qui "
                                   "tourne l'effecteur e vers la cible t\u202f: {caption}.",
    "figures.alt.convergence": "À gauche, la chaîne droite du notebook 03 et les trois cibles "
                               "({targets})\u202f; à droite, la distance |p_e p_t| après "
                               "chacun des {sweeps} balayages de votre ccd_step_2d, en échelle "
                               "logarithmique, une courbe par cible.",
    "figures.alt.sweep_order": "La distance |p_e p_t| après chacun des {sweeps} balayages de "
                               "CCD pour les trois cibles, en échelle logarithmique\u202f: en "
                               "trait plein l'ordre de la séance de TP (q_{{n−1}} d'abord), en "
                               "tirets la racine d'abord.",
    "figures.alt.distance_map": "Des cartes du plan autour d'une chaîne de barres {lengths}, "
                                "une par case ({panels})\u202f; chaque point est coloré par "
                                "la distance que "
                                "CCD laisse quand il est la cible (sombre\u202f: atteint)\u202f; "
                                "les cercles en tirets marquent les bords de l'espace de "
                                "travail atteignable.",
    "figures.alt.rivals": "Une case par cible ({targets})\u202f: la distance |p_e p_t| après "
                          "chaque itération de CCD (votre pas), de FABRIK et des moindres "
                          "carrés amortis, en échelle logarithmique.",
    "figures.alt.shapes": "Trois cases\u202f: la pose que CCD (votre pas), FABRIK et les "
                          "moindres carrés amortis laissent chacun sur une chaîne de {bars} "
                          "barres, depuis la même chaîne droite, pour la même cible t.",
    "figures.alt.two_bar": "La figure 6 résolue\u202f: les deux poses de la chaîne de deux "
                           "barres qui atteignent la cible t, coude en haut et coude en bas "
                           "(par la loi des cosinus), et la pose où arrivent {sweeps} "
                           "balayages de votre CCD.",
    "figures.alt.limits": "À gauche, la pose que laisse votre ccd_step_2d_limited, les "
                          "butées de chaque articulation tracées en secteur\u202f; à droite, "
                          "la distance |p_e p_t| après chaque balayage, en échelle "
                          "logarithmique.",
}
