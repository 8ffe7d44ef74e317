# %% [markdown] translates="ea93ba1f840d"
# # 4 · CCD en 3D
#
# *Séance de TP, §1.3, §2 et questions 6 et 7.*
#
# En 2D, toutes les articulations tournent autour du même axe, $\vec{Oz}$. En 3D, une
# articulation peut tourner autour de n'importe quel axe. On pourrait croire à trois fois plus
# de travail ; une seule bonne idée — une seule rotation autour d'un axe bien choisi — permet
# de s'en tenir à une rotation par articulation, comme en 2D. Le pas de CCD change à peine ; calculer
# cette rotation, cas particuliers compris, est la fonction la plus difficile du cours.

# %%
import numpy as np

from ccd import Chain, check, try_it, use_language
from ccd.figures import figure_7, figure_8
from ccd.scenes import ChainScene3D
from ccd.student import functions_from

use_language("fr")  # la langue des vérifications, des scènes et des figures

# %% [markdown] translates="23446900cf59"
# ## Trois rotations, ou une seule
#
# En 2D, nous ne considérions que des rotations autour de l'axe
# $\vec{Oz} = \vec{Ox} \wedge \vec{Oy}$. En 3D, il nous faut également considérer des
# rotations autour des axes $\vec{Ox}$ et $\vec{Oy}$ (figure 7) : en théorie, trois angles par
# articulation, trois fois plus d'inconnues.

# %%
figure_7()

# %% [markdown] translates="8c435b8b06a5"
# Une autre manière de voir les choses : toute combinaison de ces trois rotations se ramène
# à **une seule** rotation, d'un certain angle, autour d'un axe $\vec u$ à définir. (La séance
# appelle cet angle $\theta$ ; nous l'appelons $\alpha$, car c'est l'angle $\alpha$ de la
# première étape de l'algorithme CCD, désormais en 3D.) Et pour CCD, nous savons quelle
# rotation nous voulons : celle qui aligne le vecteur $\vec a = \overrightarrow{q_i p_e}$ sur
# la direction de $\vec b = \overrightarrow{q_i p_t}$. L'axe se calcule
# grâce au produit vectoriel,
#
# $$\vec u = \vec a \wedge \vec b,$$
#
# perpendiculaire à la fois à $\vec a$ et à $\vec b$, et l'angle est l'angle (non signé) formé
# entre eux,
#
# $$\alpha = \operatorname{acos}\left(\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}\right)
# \in [0, \pi].$$
#
# Cette fois, pas de signe à surveiller : c'est le sens de $\vec u$ qui le porte (règle de la
# main droite : faire tourner $\vec a$ de $\alpha$ autour de $\vec u$ l'aligne sur $\vec b$ ; le
# faire tourner autour de $-\vec u$ l'écarterait de $\vec b$). La figure 8 l'illustre.

# %%
figure_8()

# %% [markdown] translates="ee0a08b1e9e8"
# ### Là où la formule casse
#
# Un code qui se contente de recopier ces deux formules casse sur trois sortes d'entrées, et
# la vérification essaie les trois :
#
# - des vecteurs **presque colinéaires** : avec les arrondis, le quotient
#   $\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}$ peut valoir `1.0000000000000002`,
#   et `np.arccos` de ce nombre donne NaN ;
# - des vecteurs **colinéaires**, de même sens ou de sens contraires : $\vec a \wedge \vec b$
#   est nul, et $\vec u$ n'a pas de direction ; avec les arrondis, il est souvent non pas nul
#   mais tout petit, orienté n'importe comment : pour $\vec a = (-2{,}8\,; -1{,}88\,; 1{,}05)$
#   et $\vec b = -2{,}4\,\vec a$, `np.cross(a, b)` a une longueur d'environ
#   $2 \cdot 10^{-15}$ ;
# - un **vecteur nul** (la cible ou l'effecteur sur l'articulation) : aucune direction.
#
# Quelle que soit l'entrée, la fonction doit renvoyer un axe de longueur 1 (`rotate_around`
# refuse un axe nul) et un angle dans $[0, \pi]$. Cherchez chaque cas vous-même ; si vous
# êtes bloqué, ouvrez les indices un par un.
#
# <details><summary>Indice 1 : une question</summary>
#
# En 2D, `compute_angle_2d` trouvait $\alpha$ à partir de deux nombres, sans quotient et
# sans acos. Quels deux nombres jouent ce rôle en 3D, maintenant que $\vec a \wedge \vec b$
# est un vecteur ? Et quand $\vec a \wedge \vec b$ est (presque) nul : quelle est la bonne
# réponse si $\vec a$ et $\vec b$ sont de même sens ? S'ils sont de sens contraires, autour
# de combien d'axes un demi-tour amène-t-il $\vec a$ sur $\vec b$ ? À partir de quelle
# petitesse faut-il traiter $\vec a \wedge \vec b$ comme nul, si la réponse ne doit pas
# dépendre de la longueur des barres ?
#
# </details>
#
# <details><summary>Indice 2 : l'idée</summary>
#
# $\|\vec a \wedge \vec b\| = \|\vec a\|\,\|\vec b\| \sin\alpha$ et
# $\vec a \cdot \vec b = \|\vec a\|\,\|\vec b\| \cos\alpha$ : la même fonction de numpy
# qu'en 2D donne $\alpha$ à partir d'eux, sans rien qui puisse dépasser 1 par arrondi (ou
# gardez acos, mais ramenez d'abord le quotient dans $[-1, 1]$). Même sens : $\alpha = 0$,
# et n'importe quel axe unitaire convient. Sens contraires : $\alpha = \pi$, et *tout* axe
# perpendiculaire à $\vec a$ convient : construisez-en un par un produit vectoriel de
# $\vec a$ avec un vecteur qui ne lui est pas colinéaire. Un vecteur nul : rien à aligner,
# $\alpha = 0$ et n'importe quel axe unitaire. Ne testez jamais `== 0` : comparez
# $\|\vec a \wedge \vec b\|$ à une petite fraction de $\|\vec a\|\,\|\vec b\|$.
#
# </details>
#
# <details><summary>Indice 3 : la formule</summary>
#
# - l'angle : `np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))`, dans $[0, \pi]$
#   (ou `np.arccos` du quotient passé par `np.clip(..., -1, 1)`) ;
# - un vecteur nul, $\|\vec a\| < 10^{-9}$ ou $\|\vec b\| < 10^{-9}$ : renvoyez l'axe
#   $\vec{Oz} = (0\,; 0\,; 1)$ et l'angle 0 ;
# - colinéaires, $\|\vec a \wedge \vec b\| \le 10^{-9}\, \|\vec a\|\,\|\vec b\|$ : prenez
#   $\vec a \wedge \vec{Ox}$, ou $\vec a \wedge \vec{Oy}$ si $\vec a$ est dirigé selon
#   $\vec{Ox}$, divisé par sa longueur ; l'angle ci-dessus vaut alors 0 ou $\pi$ de lui-même.
#
# </details>
#
# ### Exercice 4.1 — `compute_rotation_3d(a, b)` *(séance, question 6)*
#
# Renvoyez le couple `(axis, angle)` : un vecteur unitaire `axis` (tableau numpy de 3 nombres)
# et un angle `angle` dans $[0, \pi]$, tels que faire tourner $\vec a$ de `angle` autour de
# `axis` l'aligne sur $\vec b$.

# %%
def compute_rotation_3d(a, b):
    """Axe unitaire et angle dans [0, pi] de la rotation qui amène a dans la direction de b."""
    ### BEGIN SOLUTION
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    norm_a, norm_b = np.linalg.norm(a), np.linalg.norm(b)
    if norm_a < 1e-9 or norm_b < 1e-9:  # un vecteur nul : rien à aligner
        return np.array([0.0, 0.0, 1.0]), 0.0
    axis = np.cross(a, b)
    sine, cosine = np.linalg.norm(axis), np.dot(a, b)  # |a||b| sin α et |a||b| cos α
    if sine <= 1e-9 * norm_a * norm_b:  # colinéaires : a ∧ b est (presque) nul
        shortest = np.eye(3)[np.argmin(np.abs(a))]  # l'axe où a a sa plus petite composante
        axis = np.cross(a, shortest)  # perpendiculaire à a
    return axis / np.linalg.norm(axis), float(np.arctan2(sine, cosine))
    ### END SOLUTION


# %%
report = check(compute_rotation_3d, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, compute_rotation_3d)
### END HIDDEN TESTS

# %% [markdown] translates="89a902f95390"
# ## Le pas en 3D
#
# La scène 3D de l'exercice 4.4 est la boucle des images, comme en 2D : à chaque image, elle
# appelle une fois `ccd_step_3d(chain, target, chain.n_joints - 1)`, sur une chaîne dont les
# points ont trois coordonnées. (Dans le projet Unity de la séance, c'est le moment où l'on
# désactive `CCD2d.cs` et où l'on attache `CCD3d.cs` au même objet de la scène qu'avant.)
#
# ### Exercice 4.2 — la première rotation d'un balayage *(séance, question 6 ; réponse écrite)*
#
# Une chaîne droite de trois barres de longueur 1 est posée le long de $\vec{Ox}$ :
# $p_0 = (0\,; 0\,; 0)$, $p_1 = (1\,; 0\,; 0)$, $p_2 = (2\,; 0\,; 0)$, $p_e = (3\,; 0\,; 0)$, et la cible est
# $p_t = (2\,; 0\,; 1)$. Quelle articulation un appel du pas 3D fait-il tourner en premier ?
# Autour de quel axe $\vec u = \vec a \wedge \vec b$, de quel angle $\alpha$, et où est
# $p_e$ après cette rotation ? Que font ensuite les autres rotations du balayage ? (Vous
# pouvez calculer avec `np.cross` dans une cellule de code à vous, ou lancer votre pas sur
# cette chaîne une fois écrit.)

# %% [markdown] translates="a3efac433316"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# D'abord $q_2$, le parent de l'effecteur (`joint` $= n - 1 = 2$). Là,
# $\vec a = p_e - p_2 = (1\,; 0\,; 0)$ et $\vec b = p_t - p_2 = (0\,; 0\,; 1)$ :
# $\vec u = \vec a \wedge \vec b = (0\,; -1\,; 0)$, c'est-à-dire $-\vec{Oy}$, et
# $\alpha = \pi/2$ ($\vec a \cdot \vec b = 0$). Un quart de tour autour de $-\vec{Oy}$ passant
# par $p_2$ (règle de la main droite) amène $p_e$ en $p_2 + (0\,; 0\,; 1) = (2\,; 0\,; 1)$ :
# l'effecteur est sur la cible dès la première rotation. Ensuite, $q_1$ voit
# $\vec a = \vec b = (1\,; 0\,; 1)$ et $q_0$ voit $\vec a = \vec b = (2\,; 0\,; 1)$ : $\alpha = 0$,
# elles ne tournent pas. Le balayage se termine avec la chaîne pliée en $q_2$, sa dernière
# barre dressée à la verticale.
# ### END SOLUTION

# %% [markdown] translates="6a7de03aaec8"
# ### Exercice 4.3 — `ccd_step_3d(chain, target, joint)` *(séance, question 6)*
#
# Le pas est celui de la 2D, à un changement près : la rotation autour de $q_i$ est donnée
# par votre `compute_rotation_3d`, et `chain.rotate_around(i, angle, axis)` prend l'axe en
# troisième argument (elle fait tourner selon la règle de la main droite, autour de l'axe qui
# passe par $p_i$).

# %%
def ccd_step_3d(chain, target, joint):
    """Un balayage de CCD en 3D, de q_joint jusqu'à la racine q_0, vers la cible target."""
    ### BEGIN SOLUTION
    pivot = chain.joint(joint)
    axis, angle = compute_rotation_3d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, angle, axis)
    if joint > 0:
        ccd_step_3d(chain, target, joint - 1)
    ### END SOLUTION


# %%
report = check(ccd_step_3d, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, ccd_step_3d)
### END HIDDEN TESTS

# %% [markdown] translates="c892dd9fd006"
# ## « Encore plus facile en 3D » ?
#
# La question 6 de la séance se termine sur une plaisanterie : « sous Unity il est encore
# plus facile de travailler en 3d qu'en 2d ». Dans Unity, c'est vrai : `Vector3.Cross`,
# `Vector3.Angle` et `Quaternion.AngleAxis` donnent l'axe, l'angle et la rotation, et
# `Quaternion.FromToRotation` donne même d'un coup toute la rotation d'un vecteur vers un
# autre. Avec numpy, vous les avez écrits vous-même, et `compute_rotation_3d` est la fonction
# la plus difficile du cours.
#
# Ce qui est vrai, c'est que le pas 3D n'a jamais besoin d'un angle signé. Sur une chaîne
# plane (partout $z = 0$) avec une cible dans le même plan, $\vec a \wedge \vec b$ est
# dirigé selon $+\vec{Oz}$ quand on passe de $\vec a$ à $\vec b$ dans le sens
# trigonométrique, et selon $-\vec{Oz}$ dans le sens horaire : le sens de l'axe joue le rôle
# du signe de l'angle 2D. La cellule ci-dessous prend **vos** `compute_angle_2d` et
# `ccd_step_2d` dans le fichier `03_ccd_2d.ipynb` (tel que vous l'avez **enregistré** la
# dernière fois : enregistrez d'abord le notebook 03), exécute un balayage de chacun sur la
# même chaîne plane, affiche les points obtenus et compare. Si elle indique que
# `ccd_step_2d` ou `compute_angle_2d` n'est pas encore écrite, écrivez-la dans le
# notebook 03, enregistrez ce notebook et exécutez de nouveau cette cellule.

# %%
def compare_2d_and_3d(step_2d, step_3d, points, target, joint):
    """Points après un balayage 2D et un balayage 3D, depuis `joint`, sur la même chaîne plane."""
    flat = Chain.from_points(points)
    space = Chain.from_points([[x, y, 0.0] for x, y in points])
    step_2d(flat, np.array(target, dtype=float), joint)
    step_3d(space, np.array([*target, 0.0]), joint)
    print("Pas 2D :", (np.round(flat.points, 3) + 0.0).tolist())
    print("Pas 3D :", (np.round(space.points, 3) + 0.0).tolist())
    return bool(np.allclose(space.points[:, :2], flat.points, atol=1e-9)
                and np.allclose(space.points[:, 2], 0, atol=1e-9))


mine = functions_from("03_ccd_2d.ipynb", "compute_angle_2d", "ccd_step_2d")
straight = [[0.0, 0.0], [1.0, 0.0], [1.8, 0.0], [2.4, 0.0]]
try_it(compare_2d_and_3d, mine["ccd_step_2d"], ccd_step_3d, straight, (0.4, 1.5), 2)

# %% [markdown] translates="74d1c73198d4"
# Vous devriez lire `True` : la même pose.
#
# Mais pas pour des vecteurs de sens contraires. Sur la chaîne $(0\,; 0)$, $(1\,; 0)$, $(1\,; 1)$,
# $(2\,; 1)$, un balayage depuis $q_1$ vers la cible $p_t = (0\,; -1)$ commence par des vecteurs
# de sens contraires : $\overrightarrow{q_1 p_e} = (1\,; 1)$ et
# $\overrightarrow{q_1 p_t} = (-1\,; -1)$. Le pas 2D fait tourner la chaîne de $\pi$ autour de
# $\vec{Oz}$ ; le pas 3D la fait tourner de $\pi$ autour de l'axe choisi par **votre** `compute_rotation_3d`, et tout
# axe perpendiculaire à $\vec a$ est une bonne réponse.

# %%
bent = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [2.0, 1.0]]
try_it(compare_2d_and_3d, mine["ccd_step_2d"], ccd_step_3d, bent, (0.0, -1.0), 1)

# %% [markdown] translates="bbb3f692d482"
# Les deux pas amènent l'effecteur sur la cible, en $(0\,; -1)$. Si votre axe est
# $\pm\vec{Oz}$, les deux poses sont les mêmes et vous lisez `True`. Avec tout autre axe
# perpendiculaire à $\vec a$ (la solution du cours choisit $\vec a \wedge \vec{Oz}$,
# c'est-à-dire $(1\,; -1\,; 0)/\sqrt 2$, dans le plan), le demi-tour retourne les barres qui
# suivent $q_1$, en passant par l'espace, pour les ramener dans le plan : $q_2$ arrive en
# $(0\,; 0)$ au lieu de $(1\,; -1)$, son symétrique par rapport à la droite qui va de $q_1$ à la
# cible, et vous lisez `False`. Les deux poses atteignent la cible : le pas 3D fait tourner
# la chaîne comme le pas 2D, sauf là où le pas 2D la fait tourner de $\pi$.

# %% [markdown] translates="49e2ffd4dfc2"
# ### Exercice 4.4 — la scène 3D interactive *(séance, question 7)*
#
# La scène appelle **votre** `ccd_step_3d` une fois par image. Faites glisser la cible avec la souris
# pour la déplacer dans son plan horizontal ; faites glisser ailleurs pour faire tourner la vue. Placez le pointeur sur la scène, ou cliquez dessus, puis déplacez la cible : les flèches directionnelles
# la déplacent dans le plan horizontal $(\vec{Ox}, \vec{Oy})$, les touches **V** et **B** le
# long de l'axe $\vec{Oz}$, comme le faisait `TargetController.cs` dans Unity ; les curseurs
# « cible x », « cible y » et « cible z » font de même. Vérifiez que votre CCD fonctionne en
# 3D : placez la cible au-dessus de la chaîne, en dessous, derrière la racine.

# %%
scene = ChainScene3D(ccd_step_3d, lengths=[1.0, 0.8, 0.6, 0.4], target=(1.0, 0.8, 0.6))
scene

# %% [markdown] translates="aed44c486981"
# ## Ce que nous avons vu
#
# - En 3D, les trois rotations d'une articulation peuvent être remplacées par une seule
#   rotation autour de l'axe $\vec u = \vec a \wedge \vec b$, d'angle $\alpha$, l'angle formé
#   entre $\vec a$ et $\vec b$.
# - Les vecteurs colinéaires, les vecteurs nuls et les arrondis demandent du soin : c'est là que le code 3D casse.
# - Le pas de CCD lui-même ne change pas : un balayage par image, du parent de l'effecteur
#   jusqu'à la racine.
#
# Vous avez écrit un solveur de cinématique inverse complet, du type de ceux qu'utilisent
# de nombreux jeux vidéo.
