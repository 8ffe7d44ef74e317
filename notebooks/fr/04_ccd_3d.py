# %% [markdown] translates="e8f7be47607c"
# # 4 · CCD en 3D
#
# *Séance de TP, §1.3, §2 et questions 6 et 7.*
#
# En 2D, toutes les articulations tournent autour du même axe, $\vec{Oz}$. En 3D, une
# articulation peut tourner autour de n'importe quel axe. Cela ressemble à trois fois plus de
# travail ; avec une seule bonne idée — une seule rotation autour d'un axe bien choisi —,
# c'est même plus simple qu'en 2D.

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
# rotations autour des axes $\vec{Ox}$ et $\vec{Oy}$ (figure 7) : en théorie, trois angles par
# articulation, trois fois plus d'inconnues.

# %%
figure_7()

# %% [markdown] translates="fd72fbf02de0"
# Une autre manière de voir les choses : toute combinaison de ces trois rotations se ramène
# à **une seule** rotation, d'un certain angle, autour d'un axe $\vec u$ à définir. (La séance
# appelle cet angle $\theta$ ; nous l'appelons $\alpha$, car c'est l'angle $\alpha$ de la
# première étape de l'algorithme CCD, désormais en 3D.) Et pour CCD, nous savons quelle
# rotation nous voulons : celle qui aligne le vecteur $\vec a = \overrightarrow{q_i p_e}$ sur
# la direction de $\vec b = \overrightarrow{q_i p_t}$. Comme dans le cas 2D, l'axe se calcule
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
# Cette fois, pas de signe à surveiller : c'est le sens de $\vec u$ qui le porte (règle de la
# main droite : tourner de $\alpha$ autour de $\vec u$ aligne $\vec a$ sur $\vec b$ ; tourner
# autour de $-\vec u$ l'écarterait de $\vec b$). La figure 8 l'illustre.

# %%
figure_8()

# %% [markdown] translates="ecde0476d448"
# ### Calculer l'angle sans piège
#
# Avec les arrondis, $\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}$ peut valoir
# 1.0000000000000002 pour des vecteurs presque colinéaires, et `np.arccos` de ce nombre donne
# NaN. Comme en 2D, deux nombres donnent l'angle sans ce piège : $\|\vec a \wedge \vec b\| =
# \|\vec a\|\,\|\vec b\| \sin\alpha$ et $\vec a \cdot \vec b = \|\vec a\|\,\|\vec b\|
# \cos\alpha$, si bien que `np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))` vaut
# $\alpha$, dans $[0, \pi]$. (`np.arccos` du quotient convient aussi, si vous le ramenez
# d'abord dans $[-1, 1]$ avec `np.clip`.)
#
# ### Quand $\vec a \wedge \vec b$ est (presque) nul
#
# Le produit vectoriel est nul quand $\vec a$ et $\vec b$ sont **colinéaires**, et $\vec u$
# n'a alors pas de direction. Avec les arrondis, il est souvent non nul, mais tout petit : pour
# $\vec a = (-2.8, -1.88, 1.05)$ et $\vec b = -2.4\,\vec a$, `np.cross(a, b)` est un vecteur
# de longueur environ $2 \cdot 10^{-15}$, orienté n'importe comment. Ne testez donc pas `== 0` :
# considérez $\vec a$ et $\vec b$ comme colinéaires quand
# $\|\vec a \wedge \vec b\| \le 10^{-9}\, \|\vec a\|\,\|\vec b\|$. Trois cas :
#
# - $\vec a$ et $\vec b$ sont de **même sens** ($\vec a \cdot \vec b > 0$) : $\alpha = 0$,
#   rien à tourner (n'importe quel axe unitaire convient) ;
# - $\vec a$ et $\vec b$ sont de **sens contraires** ($\vec a \cdot \vec b < 0$) :
#   $\alpha = \pi$, et *n'importe quel* axe unitaire perpendiculaire à $\vec a$ convient —
#   choisissez-en un, par exemple $\vec a \wedge \vec{Ox}$, ou $\vec a \wedge \vec{Oy}$ si
#   $\vec a$ est dirigé selon $\vec{Ox}$, divisé par sa longueur ;
# - $\vec a$ ou $\vec b$ est le **vecteur nul** (de norme inférieure à $10^{-9}$ : la cible ou
#   l'effecteur est sur l'articulation) : pas de direction, $\alpha = 0$ et n'importe quel axe
#   unitaire, par exemple $\vec{Oz} = (0, 0, 1)$ (l'axe doit tout de même être de longueur 1 :
#   `rotate_around` refuse un axe nul).
#
# ### Exercice 4.1 — `compute_rotation_3d(a, b)` *(séance, question 6)*
#
# Renvoyez le couple `(axis, angle)` : un vecteur unitaire `axis` (tableau numpy de 3 nombres)
# et un angle `angle` dans $[0, \pi]$, tels que tourner $\vec a$ de `angle` autour de `axis`
# l'aligne sur $\vec b$.

# %%
def compute_rotation_3d(a, b):
    """Axe unitaire et angle dans [0, pi] de la rotation qui amène a dans la direction de b."""
    ### BEGIN SOLUTION
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    norm_a, norm_b = np.linalg.norm(a), np.linalg.norm(b)
    if norm_a < 1e-9 or norm_b < 1e-9:  # un vecteur nul : rien à aligner
        return np.array([0.0, 0.0, 1.0]), 0.0
    axis = np.cross(a, b)
    sine, cosine = np.linalg.norm(axis), np.dot(a, b)  # |a||b| sin α et |a||b| cos α
    if sine <= 1e-9 * norm_a * norm_b:  # colinéaires : a ∧ b est (presque) nul
        shortest = np.eye(3)[np.argmin(np.abs(a))]  # l'axe où a a sa plus petite composante
        axis = np.cross(a, shortest)  # perpendiculaire à a
    return axis / np.linalg.norm(axis), float(np.arctan2(sine, cosine))
    ### END SOLUTION


# %%
report = check(compute_rotation_3d, show=True)
### BEGIN HIDDEN TESTS
assert report.passed, report.headline
### END HIDDEN TESTS

# %% [markdown] translates="bdf5d04794ed"
# ## Le pas en 3D
#
# Dans Unity, la séance désactive maintenant le script `CCD2d.cs` (depuis l'**Inspector**) et
# ajoute le script `CCD3d.cs` « au bon objet de la scène » : la même scène, dont la hiérarchie
# n'a pas changé.
#
# ### Exercice 4.2 — où placer le script 3D *(séance, question 6 ; réponse écrite)*
#
# À quel objet de la scène faut-il ajouter `CCD3d.cs`, et pourquoi ? Dans ce notebook,
# qu'est-ce qui joue le rôle de la désactivation de `CCD2d.cs` et de l'ajout de `CCD3d.cs` ?

# %% [markdown] translates="40a5ea8b096a"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# À l'**effecteur**, la dernière sphère de la hiérarchie, comme `CCD2d.cs` : le pas 3D part,
# comme le pas 2D, du parent de `gameObject`, l'articulation $q_{n-1}$ la plus proche de
# l'effecteur, et remonte les parents jusqu'à la racine $q_0$. Attaché à une autre sphère, le
# script laisserait immobiles les articulations qui la suivent, et l'effecteur ne serait pas
# le point dirigé vers la cible. Ici, nous donnons notre `ccd_step_3d` à la scène
# `ChainScene3D` au lieu de donner notre `ccd_step_2d` à `ChainScene2D` ; la scène l'appelle
# avec `joint = chain.n_joints - 1`, l'indice du parent de l'effecteur.
# ### END SOLUTION

# %% [markdown] translates="6a7de03aaec8"
# ### Exercice 4.3 — `ccd_step_3d(chain, target, joint)` *(séance, question 6)*
#
# Le pas est celui de la 2D, à un changement près : la rotation autour de $q_i$ est donnée
# par votre `compute_rotation_3d`, et `chain.rotate_around(i, angle, axis)` prend l'axe en
# troisième argument (elle tourne selon la règle de la main droite, autour de l'axe qui passe
# par $p_i$).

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
assert report.passed, report.headline
### END HIDDEN TESTS

# %% [markdown] translates="b67d02bff2b8"
# ## En 3D, c'est encore plus facile qu'en 2D
#
# La question 6 de la séance se termine sur une remarque : « sous Unity il est encore plus
# facile de travailler en 3d qu'en 2d ». Vérifions-le concrètement. Prenons une chaîne plane
# (partout $z = 0$) et une cible dans le même plan : le pas 3D, qui ne calcule jamais d'angle
# signé, devrait tourner la chaîne exactement comme le pas 2D. La cellule ci-dessous prend
# **vos** `compute_angle_2d` et `ccd_step_2d` dans le fichier `03_ccd_2d.ipynb` (tel que vous
# l'avez **enregistré** la dernière fois : enregistrez d'abord le notebook 03), exécute un pas
# de chacun et compare. Si elle indique que `ccd_step_2d` ou `compute_angle_2d` n'est pas
# encore écrite, écrivez-la dans le notebook 03, enregistrez ce notebook et exécutez de
# nouveau cette cellule.

# %%
def compare_2d_and_3d(step_2d, step_3d, lengths=(1.0, 0.8, 0.6), target=(0.4, 1.5)):
    """Points après un pas 2D et après un pas 3D sur la même chaîne plane."""
    flat = Chain.straight(lengths)
    space = Chain.straight(lengths, dim=3)
    step_2d(flat, np.array(target), flat.n_joints - 1)
    step_3d(space, np.array([*target, 0.0]), space.n_joints - 1)
    print("Pas 2D, effecteur :", np.round(flat.effector, 6))
    print("Pas 3D, effecteur :", np.round(space.effector, 6))
    return bool(np.allclose(space.points[:, :2], flat.points, atol=1e-9)
                and np.allclose(space.points[:, 2], 0, atol=1e-9))


mine = functions_from("03_ccd_2d.ipynb", "compute_angle_2d", "ccd_step_2d")
try_it(compare_2d_and_3d, mine["ccd_step_2d"], ccd_step_3d)

# %% [markdown] translates="ec218ee3f331"
# Vous devriez lire `True` : la même chaîne. Dans le plan $z = 0$, $\vec a \wedge \vec b$ est
# dirigé selon $+\vec{Oz}$ quand on passe de $\vec a$ à $\vec b$ dans le sens
# trigonométrique, et selon $-\vec{Oz}$ dans le sens horaire : le sens de l'axe joue le rôle
# du signe de l'angle 2D. La version 3D n'a besoin d'aucun signe.

# %% [markdown] translates="4400cc193db3"
# ### Exercice 4.4 — la scène 3D interactive *(séance, question 7)*
#
# La scène appelle **votre** `ccd_step_3d` une fois par image. Faites glisser la souris pour
# faire tourner la vue. Cliquez sur la scène, puis déplacez la cible : les flèches directionnelles
# la déplacent dans le plan horizontal $(\vec{Ox}, \vec{Oy})$, les touches **V** et **B** le
# long de l'axe $\vec{Oz}$, comme le faisait `TargetController.cs` dans Unity ; les curseurs
# « cible x », « cible y » et « cible z » font de même. Vérifiez que votre CCD fonctionne en
# 3D : placez la cible au-dessus de la chaîne, en dessous, derrière la racine.

# %%
scene = ChainScene3D(ccd_step_3d, lengths=[1.0, 0.8, 0.6, 0.4], target=(1.0, 0.8, 0.6))
scene

# %% [markdown] translates="aed44c486981"
# ## Ce que nous avons vu
#
# - En 3D, les trois rotations d'une articulation peuvent être remplacées par une seule
#   rotation autour de l'axe $\vec u = \vec a \wedge \vec b$, d'angle $\alpha$, l'angle formé
#   entre $\vec a$ et $\vec b$.
# - Les vecteurs de même sens ou de sens contraires, les vecteurs nuls et les arrondis
#   demandent du soin : c'est là que le code 3D casse.
# - Le pas de CCD lui-même ne change pas : un balayage par image, du parent de l'effecteur
#   jusqu'à la racine.
#
# Vous avez écrit un solveur de cinématique inverse complet, du type de ceux qu'utilisent
# de nombreux jeux vidéo.
