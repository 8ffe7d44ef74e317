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
    "figures.figures.one_bar": "L'aiguille des minutes\u202f: une chaîne d'une seule barre",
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
        "a et b doivent être non nuls et non parallèles, pour que a ∧ b ≠ 0",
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
}
