# %% [markdown] translates="7942b81178f3"
# # 5 · Au-delà de la séance
#
# *Après la séance de TP : ce que vaut CCD, les butées articulaires et les rivaux de CCD.*
#
# **Ce notebook est facultatif.** La séance de TP s'arrête au notebook 04 ; celui-ci va
# au-delà, pour après la séance, si vous voulez aller plus loin. Rien dans les notebooks 00 à
# 04 n'en a besoin.
#
# La séance de TP s'arrête une fois que votre CCD poursuit la cible en 3D. Les moteurs de jeu
# et les cours de robotique vont plus loin : ils se demandent **à quelle vitesse** CCD
# converge, **où** il reste bloqué, comment donner aux articulations des **butées
# articulaires** *(joint limits)*, comme en ont les vrais coudes, et comment CCD se compare à
# d'autres solveurs. Dans ce notebook, c'est votre propre `ccd_step_2d` qui répond à ces
# questions, et qui affronte deux rivaux dans une scène interactive.

# %%
import numpy as np

from ccd import Chain, check, use_language
from ccd.beyond import agreement, student_sweeps
from ccd.figures_beyond import (
    convergence_figure,
    distance_map_figure,
    limits_figure,
    rivals_figure,
    shapes_figure,
    sweep_order_figure,
    two_bar_figure,
)
from ccd.scenes.limits import LimitsScene2D
from ccd.scenes.race import RaceScene2D
from ccd.solvers import two_bar_solutions
from ccd.student import functions_from

use_language("fr")  # la langue des vérifications, des scènes et des figures

# %% [markdown] translates="bafdf9634039"
# ## Votre CCD, venu du notebook 03
#
# La cellule ci-dessous reprend **vos** `compute_angle_2d` et `ccd_step_2d` dans le fichier
# `03_ccd_2d.ipynb`, tel que vous l'avez **enregistré** pour la dernière fois (enregistrez
# d'abord le notebook 03). Si les figures ci-dessous indiquent qu'une fonction n'est pas
# encore écrite (ou ne passe pas sa vérification), corrigez-la dans le notebook 03,
# enregistrez ce notebook, puis exécutez de nouveau cette cellule et les suivantes.

# %%
mine = functions_from("03_ccd_2d.ipynb", "compute_angle_2d", "ccd_step_2d")
compute_angle_2d, ccd_step_2d = mine["compute_angle_2d"], mine["ccd_step_2d"]

# %% [markdown] translates="d1f0433bd21d"
# ## À quelle vitesse CCD converge
#
# Un appel de votre pas est un **balayage** : $q_{n-1}, \dots, q_1, q_0$ tournent chacune une
# fois. La figure exécute 25 balayages de votre `ccd_step_2d` à partir de la chaîne droite du
# notebook 03, pour trois cibles, et trace la distance $\|\overrightarrow{p_e p_t}\|$ après chaque balayage. L'échelle
# des distances est **logarithmique** : descendre d'une ligne de la grille divise la distance
# par 100.

# %%
convergence_figure(ccd_step_2d)

# %% [markdown] translates="c7ce7c7de44d"
# ### Exercice 5.1 — à quelle vitesse CCD converge (réponse écrite)
#
# Que montrent les trois courbes ? Comment la distance diminue-t-elle pour la cible
# atteignable, pour celle qui est près du bord de l'espace de travail, et pour celle qui est
# hors d'atteinte ?

# %% [markdown] translates="23bc58f60456"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# - **Atteignable** : en échelle logarithmique, la courbe est presque une droite : chaque
#   balayage divise la distance par à peu près le même facteur (ici de 15 à 18, après le
#   premier balayage), jusqu'à ce que, après une douzaine de balayages, elle atteigne la
#   taille des erreurs d'arrondi de l'ordinateur et cesse de diminuer. 3 balayages suffisent
#   pour amener $e$ à moins de $\varepsilon = 0{,}01$ de $t$.
# - **Près du bord** : les premiers balayages gagnent beaucoup, puis la courbe s'aplatit :
#   pour atteindre un point près du bord, la chaîne doit être presque droite, et CCD ne la
#   redresse qu'un peu à chaque balayage (chaque articulation voit un petit angle $\alpha$).
#   Après 25 balayages, il reste 0,057 : CCD est lent près du bord de l'espace de travail.
# - **Hors d'atteinte** : la distance diminue vers
#   $\|\overrightarrow{q_0 t}\| - \sum l_i = 0{,}554$ (la ligne pointillée), la distance qui reste
#   quand la chaîne pointe droit vers $t$, et l'atteint lentement (0,557 après 25 balayages).
#   Même là, CCD n'augmente jamais la distance, et comme le pas n'attend jamais que
#   $\|\overrightarrow{p_e p_t}\| < \varepsilon$, rien ne boucle indéfiniment.
# ### END SOLUTION

# %% [markdown] translates="6d334f3b6426"
# ### L'ordre d'un balayage
#
# La séance fait tourner les articulations de l'effecteur vers la racine : $q_{n-1}$ d'abord,
# $q_0$ en dernier. Et si un balayage allait dans l'autre sens, en commençant par la racine ?
# La figure compare les deux ordres sur les trois mêmes cibles (trait plein : l'ordre de la
# séance ; tirets : la racine d'abord), calculés avec le CCD du paquet `ccd`.

# %%
sweep_order_figure()

# %% [markdown] translates="451481fe6b25"
# Depuis la chaîne droite, l'ordre « racine d'abord » fait tout son travail au premier
# balayage : $q_0$ pointe la chaîne droite vers $t$, et les articulations suivantes la
# replient à plat sur cette droite. Là, chaque articulation voit $e$ et $t$ dans la même
# direction : chaque angle $\alpha$ est nul et plus rien ne bouge. La cible atteignable reste
# pour de bon à 0,038, celle qui est près du bord à 0,061 (la chaîne droite pointée vers $t$
# est trop longue d'autant). C'est le blocage de la carte ci-dessous, sur une autre droite.
# (Le CCD du paquet compte des vecteurs presque colinéaires comme colinéaires, et ne quitte
# donc jamais ce repli ; un pas sans cette règle peut en être écarté par les erreurs
# d'arrondi, après de nombreux balayages.)
# L'ordre de la séance gagne moins au premier balayage, mais continue, et atteint la cible
# atteignable. Hors d'atteinte, l'ordre « racine d'abord » est meilleur : son premier
# balayage pointe la chaîne droit vers $t$ (0,554, le mieux possible), là où l'ordre de la
# séance en est encore à 0,557 après 25 balayages ; près du bord, l'ordre de la séance n'est
# qu'un peu meilleur après 25 balayages (0,057 contre 0,061). Aucun ordre ne gagne partout.

# %% [markdown] translates="133601ed1be0"
# ## Où CCD converge : une carte
#
# Quelles cibles CCD atteint-il, et à quelle vitesse ? Pour le voir, on exécute CCD pour
# **chaque** point d'une grille du plan (161 × 161 cibles) et on colore chaque point selon la
# distance $\|\overrightarrow{p_e p_t}\|$ qui reste après $k$ balayages, depuis la chaîne droite : sombre veut dire
# atteint. Cela fait 25 921 exécutions de CCD : le **solveur par lots** du paquet les fait
# toutes à la fois, avec numpy, vectorisé sur les cibles. Les cercles en tirets délimitent
# l'espace de travail de la figure 5. Cette chaîne a une longue première barre (1,2, puis 0,6
# et 0,3) : son espace de travail a donc un trou autour de la racine.

# %%
distance_map_figure()

# %% [markdown] translates="fd4c0bfa972c"
# Le solveur par lots doit faire ce que fait votre pas, aux erreurs d'arrondi de
# l'ordinateur près. La cellule ci-dessous exécute votre `ccd_step_2d` et le solveur par
# lots, 10 balayages chacun, sur 20 cibles aléatoires, et donne la plus grande distance
# entre les deux effecteurs : un nombre minuscule veut dire qu'ils sont d'accord.

# %%
sample = np.random.default_rng(2005).uniform(-3.0, 3.0, size=(20, 2))
found = agreement(ccd_step_2d, (1.0, 0.8, 0.6, 0.4), sample, sweeps=10)
print(found.problem or f"plus grand écart entre votre pas et le solveur par lots : "
      f"{found.largest_gap:.1e}")

# %% [markdown] translates="cb6813d90513"
# ### Exercice 5.2 — où CCD converge (réponse écrite)
#
# Sur la carte, trouvez le trou, le bord lent, et les endroits où CCD stagne. Pourquoi CCD
# stagne-t-il sur l'axe $\vec{Ox}$, derrière la racine ?

# %% [markdown] translates="36a0a98f41e8"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# - **Le trou** : autour de la racine, pour $\|\overrightarrow{q_0 t}\| < 1{,}2 - 0{,}6 - 0{,}3 = 0{,}3$, la carte reste
#   claire : aucune pose n'y parvient (figure 5) ; CCD amène l'effecteur aussi près qu'il le
#   peut.
# - **Le bord lent** : juste à l'intérieur du cercle extérieur, la couleur est plus claire
#   après 3 balayages, et toujours pas sombre partout après 30 : près du bord, la chaîne doit
#   être presque droite, ce que CCD obtient lentement (la courbe « près du bord » plus haut).
# - **Les blocages** : l'axe $\vec{Ox}$ derrière la racine reste clair. La chaîne part droite, le
#   long de $\vec{Ox}$ : pour une cible sur cette droite, tous les $\overrightarrow{q_i p_e}$ et
#   $\overrightarrow{q_i p_t}$ sont sur la même droite, donc chaque angle $\alpha$ vaut 0 ou $\pi$ ; la chaîne se replie sur la droite et y reste, une pose que CCD
#   ne quitte jamais (un point fixe). Une cible tout juste à côté de la droite, ou une chaîne
#   qui part pliée, la libère : les minces croissants de convergence lente à côté de la droite
#   sont les chaînes repliées qui mettent de nombreux balayages à se déplier.
# ### END SOLUTION

# %% [markdown] translates="91419aa1a372"
# ## Les butées articulaires
#
# Un vrai coude ne fait pas le tour complet : chaque articulation $q_i$ a des butées, et son
# angle relatif $\theta_i$ (`chain.thetas[i]`, mesuré depuis la direction de la barre
# $c_{i-1}$, ou depuis $\vec{Ox}$ pour la racine) doit rester dans
# $[\text{lower}_i\,; \text{upper}_i]$. Les moteurs de jeu donnent de telles butées à CCD. La
# règle la plus simple, celle de cet exercice, **écrête** la rotation $\alpha$ à chaque
# articulation : l'articulation tourne vers $t$ comme dans `ccd_step_2d`, mais s'arrête à
# la butée qu'elle rencontre en chemin, et $\theta_i$ reste entre ses butées. Les butées sont
# des angles en radians, $-\pi < \text{lower}_i \le \text{upper}_i < \pi$, et la chaîne part
# d'une pose qui les respecte.
#
# ### Exercice 5.3 — `ccd_step_2d_limited(chain, target, joint, lower, upper)`
#
# Écrivez le balayage de votre `ccd_step_2d` (récursif ou avec une boucle, de `joint` jusqu'à
# $q_0$), à ceci près que chaque rotation est écrêtée comme ci-dessus. `lower` et `upper`
# sont des tableaux numpy de $n$ angles. Utilisez votre `compute_angle_2d` pour $\alpha$. La
# fonction ne renvoie rien : elle déplace la chaîne.
#
# <details><summary>Indice 1 : une question</summary>
#
# Avant la rotation, l'angle de l'articulation est $\theta_i$ (`chain.thetas[joint]`). Si
# l'articulation tournait de $\alpha$, que deviendrait son angle ? Quand cet angle dépasse
# $\text{upper}_i$, où l'articulation doit-elle s'arrêter, et de combien a-t-elle alors
# tourné ?
#
# </details>
#
# <details><summary>Indice 2 : l'idée</summary>
#
# Travaillez sur l'angle de l'articulation, pas sur $\alpha$ : trouvez l'angle $\theta_i'$ où
# l'articulation s'arrête (l'angle qu'elle atteindrait, ramené entre ses butées), puis
# faites-la tourner de la différence $\theta_i' - \theta_i$, jamais de $\alpha$ lui-même.
#
# </details>
#
# <details><summary>Indice 3 : la formule</summary>
#
# $$\theta_i' = \operatorname{clip}(\theta_i + \alpha,\ \text{lower}_i,\ \text{upper}_i),
# \qquad \text{rotation appliquée} = \theta_i' - \theta_i,$$
#
# où `np.clip(x, a, b)` est $x$ ramené dans $[a\,; b]$ (`a` si $x < a$, `b` si $x > b$).
#
# </details>

# %%
def ccd_step_2d_limited(chain, target, joint, lower, upper):
    """Un balayage de CCD de q_joint jusqu'à q_0, chaque theta_i gardé dans [lower[i], upper[i]]."""
    ### BEGIN SOLUTION
    pivot = chain.joint(joint)
    alpha = compute_angle_2d(chain.effector - pivot, np.asarray(target) - pivot)
    theta = chain.thetas[joint]
    # La règle la plus simple. Une meilleure, que la vérification accepte aussi, finit au plus
    # près de la cible : theta + cut = ccd.beyond.nearest_within(theta + alpha, lower[joint],
    # upper[joint]).
    cut = float(np.clip(theta + alpha, lower[joint], upper[joint]) - theta)
    chain.rotate_around(joint, cut)
    if joint > 0:
        ccd_step_2d_limited(chain, target, joint - 1, lower, upper)
    ### END SOLUTION


# %%
report = check(ccd_step_2d_limited, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, ccd_step_2d_limited)
### END HIDDEN TESTS

# %% [markdown] translates="7af22ec6c185"
# Votre pas avec butées, sur la chaîne du notebook 03, chaque articulation limitée à ±60°
# ($\pm\pi/3$), pour une cible sous la racine et derrière elle — une cible que la chaîne atteint
# sans butées. Les secteurs orange sont les butées de chaque articulation ; la courbe en
# tirets est votre `ccd_step_2d`.

# %%
limits_figure(ccd_step_2d_limited, free_step=ccd_step_2d)

# %% [markdown] translates="39a29f5f4884"
# ### Ce qui échappe à la règle la plus simple
#
# L'articulation tourne par le chemin le plus court, de $\alpha$, et s'arrête à la première
# butée qu'elle rencontre. En tournant dans l'autre sens, elle peut finir plus près. Une barre,
# $\theta = 0$, $\alpha = −3{,}0$ (la cible presque derrière elle), des butées
# $[−0{,}1\,; 3{,}0]$ : la règle la plus simple arrête l'articulation à $−0{,}1$, à 1,99 de $t$,
# alors qu'en tournant dans l'autre sens jusqu'à la butée 3,0, elle finirait à 0,28. Une meilleure règle
# choisit, parmi les angles que permettent les butées, celui qui finit le plus près de la
# cible : la direction de $\theta_i + \alpha$ elle-même quand les butées la permettent (à un
# tour près), sinon la butée la plus proche d'elle sur le cercle. La vérification accepte les
# deux règles.

# %% [markdown] translates="643bc6fe5210"
# Et dans une scène interactive : elle appelle votre `ccd_step_2d_limited` une fois par
# image, et dessine les butées en arcs aux articulations. Déplacez la cible avec les flèches du clavier
# (placez d'abord le pointeur sur la scène, ou cliquez dessus) ou avec les curseurs ; amenez-la derrière la racine, puis
# tout près d'elle.

# %%
limits_scene = LimitsScene2D(ccd_step_2d_limited, lengths=[1.0, 0.8, 0.6, 0.4],
                             lower=[-np.pi / 3] * 4, upper=[np.pi / 3] * 4, target=(1.2, 1.0))
limits_scene

# %% [markdown] translates="96e4530bb80d"
# ### Exercice 5.4 — ce que les butées font perdre (réponse écrite)
#
# Que fait perdre l'ajout de butées ? Trouvez une cible que la chaîne pourrait atteindre
# sans butées et qu'elle n'atteint plus, et expliquez pourquoi CCD y stagne.

# %% [markdown] translates="dcef3c28a10e"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# Les butées réduisent l'espace de travail : une cible derrière la racine ou proche d'elle
# demande des pliages plus marqués que ±60° (sur la figure, la chaîne s'enroule jusqu'à ses
# butées et s'arrête à 0,92 de $t$, là où `ccd_step_2d` l'atteignait). Elles mettent
# aussi en défaut le caractère glouton de CCD : chaque articulation tourne toujours autant
# qu'elle le peut vers $t$, donc $\|\overrightarrow{p_e p_t}\|$ n'augmente jamais ; mais une fois que les
# articulations proches de l'effecteur sont en butée, elles ne peuvent plus aider, et la
# pose vers laquelle CCD dérive peut être une impasse — une pose aux articulations pliées
# dans l'autre sens atteindrait $t$, mais CCD ne passe jamais par une pose moins bonne pour
# la trouver. La courbe s'aplatit : CCD **stagne** à une distance qu'aucun nombre de
# balayages ne réduit.
# ### END SOLUTION

# %% [markdown] translates="ad2451986e6c"
# ## Les rivaux : FABRIK et les moindres carrés amortis
#
# CCD n'est pas le seul solveur. Deux autres sont courants :
#
# - **FABRIK** (*Forward And Backward Reaching Inverse Kinematics*, Aristidou et Lasenby,
#   2011) travaille sur les points, pas sur les angles : une itération pose $e$ sur $t$ et
#   revient vers la racine en plaçant chaque articulation sur la droite qui la relie à la
#   suivante, à la longueur de sa barre, puis remet $q_0$ sur la racine et refait le chemin
#   vers l'effecteur.
# - **Les moindres carrés amortis** *(damped least squares, DLS)*, une méthode fondée sur la
#   *jacobienne*, font tourner toutes les articulations à la fois, chacune d'un petit angle :
#   les petites variations $\Delta\theta$ qui rapprochent le mieux $e$ de $t$, calculées avec
#   la matrice $J$ qui décrit comment $e$ bouge quand chaque $\theta_i$ change, et un
#   amortissement $\lambda$ qui garde les pas modérés.
#
# La figure exécute votre CCD, FABRIK et les moindres carrés amortis sur les trois cibles du
# début, une itération de chacun à la fois.

# %%
rivals_figure(ccd_step_2d)

# %% [markdown] translates="898a5b88537f"
# La même cible, depuis la même chaîne droite de six barres : la pose que laisse chaque
# solveur.

# %%
shapes_figure(ccd_step_2d)

# %% [markdown] translates="bf5d72c4f6ca"
# ### La course interactive
#
# Trois chaînes, trois couleurs : **votre** CCD (bleu), FABRIK (orange) et les moindres carrés
# amortis (violet) poursuivent **la même** cible, une itération chacun par image. Les mêmes
# touches et les mêmes curseurs que dans le notebook 03 déplacent la cible ; le panneau
# indique, pour chaque solveur, la distance $\|\overrightarrow{p_e p_t}\|$ et le nombre d'images qu'il lui a fallu
# pour atteindre la cible depuis que celle-ci a bougé pour la dernière fois.

# %%
race = RaceScene2D(ccd_step_2d, lengths=[1.0, 0.8, 0.6, 0.4], target=(1.2, 1.0))
race

# %% [markdown] translates="862781403e01"
# ### Exercice 5.5 — les formes de la chaîne (réponse écrite)
#
# Que fait chaque solveur à la forme de la chaîne ?

# %% [markdown] translates="3f82a161006e"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# - **CCD** replie le bout de la chaîne : la dernière articulation tourne la première et le
#   plus, donc les pliages s'accumulent près de l'effecteur — ici ses deux dernières
#   articulations replient la chaîne presque sur elle-même (179° et 171°) — et la racine
#   tourne aussi (27° ici) : chaque rotation cherche seulement l'angle d'une articulation
#   qui rapproche le plus l'effecteur, jamais la forme qu'elle laisse.
# - **FABRIK** déplace les points, pas les angles : ici il ne fait tourner la première barre
#   que de 0,4° et met la courbure au milieu de la chaîne (de 4° à 58°), sans repli ; la pose
#   a l'air naturelle. C'est aussi, ici, celui qui arrive le plus vite à moins de
#   $\varepsilon = 0{,}01$ de $t$ (en 2 itérations, contre 3 pour CCD), et il conserve
#   exactement la longueur des barres.
# - **Les moindres carrés amortis** bougent toutes les articulations à la fois, en douceur, de
#   petits angles : pas de repli, la pose la plus régulière (des pliages de 20° à 43°, les
#   plus grands au milieu) ; mais ici il leur faut le plus d'itérations (8 : chaque pas est
#   petit, à cause de l'amortissement $\lambda$ et de la limite imposée à l'erreur) et plus de
#   calcul par pas (la jacobienne et un petit système linéaire). Ils ne sont pas les plus
#   lents partout : près du bord, là où CCD ralentit, ils finissent sous CCD et sous FABRIK
#   après 25 itérations dans la figure des rivaux (0,0018, contre 0,057 pour CCD et 0,003
#   pour FABRIK).
# ### END SOLUTION

# %% [markdown] translates="6c37313ce17d"
# ## La solution exacte : la chaîne à deux barres
#
# Pour une chaîne de **deux** barres, inutile d'itérer : le théorème d'Al-Kashi (la loi des
# cosinus) donne la réponse. Une cible à la distance $d$ de la racine est atteinte quand
# $d^2 = l_0^2 + l_1^2 + 2\,l_0 l_1 \cos\theta_1$, donc
# $\theta_1 = \pm\operatorname{acos}\left(\frac{d^2 - l_0^2 - l_1^2}{2\,l_0 l_1}\right)$ : les deux
# signes donnent les deux poses de la **figure 6**, coude en haut et coude en bas, qui
# atteignent le même point. Laquelle votre CCD trouve-t-il, depuis la chaîne droite ?

# %%
poses = two_bar_solutions([1.0, 1.0], [1.0, 1.0])
print("coude en haut :", np.round(np.degrees(poses.elbow_up), 3), "degrés")
print("coude en bas : ", np.round(np.degrees(poses.elbow_down), 3), "degrés")
run = student_sweeps(ccd_step_2d, [1.0, 1.0], [1.0, 1.0], 30)
print(run.problem or f"votre CCD : {np.round(np.degrees(Chain.from_points(run.points).thetas), 3)}"
      " degrés")
two_bar_figure(ccd_step_2d)

# %% [markdown] translates="85499c312f01"
# Depuis la chaîne droite, CCD trouve l'une des deux poses exactes (ici coude en bas,
# $\theta = (0°\,; 90°)$). Laquelle dépend de la pose de départ, et CCD peut changer de
# famille en chemin : avec $l = (1\,; 1)$, en partant de $\theta = (0°\,; 20°)$ (plié comme
# coude en bas, $\theta_1 > 0$) avec la cible $(1\,; −1)$, 30 balayages finissent à
# $\theta = (0°\,; −90°)$, c'est-à-dire coude en haut : le coude a changé de côté. Une rotation
# de CCD ne regarde que l'endroit où va l'effecteur, pas le côté du coude.
#
# ## Ce que nous avons vu
#
# - Pour une cible atteignable, CCD divise la distance par à peu près le même facteur à
#   chaque balayage ; il ralentit près du bord, et hors d'atteinte il s'approche lentement du
#   mieux qu'il puisse faire.
# - Une carte de nombreuses exécutions, calculées d'un coup, montre où il converge et où il
#   stagne.
# - L'ordre d'un balayage compte : « racine d'abord » replie la chaîne sur une droite
#   qu'elle ne quitte plus.
# - Les butées articulaires les plus simples tiennent en un `np.clip` par articulation (une
#   meilleure règle fait tourner l'articulation dans l'autre sens quand elle finit ainsi plus
#   près), et elles font
#   stagner CCD sur des cibles qu'il atteignait auparavant.
# - FABRIK et les moindres carrés amortis atteignent les mêmes cibles avec d'autres formes de
#   chaîne, et aucun des trois n'est le plus rapide partout.
