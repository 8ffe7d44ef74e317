# %% [markdown] translates="da640c655518"
# # 3 · CCD en 2D
#
# *Séance de TP, §2 et questions 1 à 5.*
#
# L'algorithme **CCD** (pour *Cyclic Coordinate Descent*) résout le problème de cinématique
# inverse une articulation à la fois. Simple et rapide, il est très utilisé, en particulier
# dans le domaine du jeu vidéo. (Il a ses défauts : près de la cible, il peut trembler, et il
# a tendance à plier les articulations proches de l'effecteur bien plus que celles proches
# de la racine.) Vous allez l'écrire en deux fonctions, puis le regarder poursuivre une cible
# que vous déplacez au clavier.

# %%
import numpy as np

from ccd import Chain, check, use_language
from ccd.figures import FIGURE_9_POINTS, FIGURE_9_TARGET, figure_9
from ccd.replay import replay_figure_9, replay_step
from ccd.scenes import ChainScene2D

use_language("fr")  # la langue des vérifications, des scènes et des figures

# %% [markdown] translates="e031e1629b29"
# ## L'algorithme
#
# Définitions :
#
# - $p_i$ est la position d'une articulation $q_i$ ;
# - $p_e$ est la position de l'effecteur $e$ ;
# - $p_t$ est la position de la **cible** *(target)* $t$ à atteindre.
#
# On commence par choisir l'articulation $q_i = q_{n-1}$ la plus proche de l'effecteur.
#
# 1. On calcule l'angle $\alpha$ formé entre les vecteurs $\overrightarrow{q_i p_e}$ (de
#    l'articulation à l'effecteur) et $\overrightarrow{q_i p_t}$ (de l'articulation à la
#    cible).
# 2. On effectue la rotation de centre $p_i$ et d'angle $\alpha$ qui aligne
#    $\overrightarrow{q_i p_e}$ et $\overrightarrow{q_i p_t}$ : l'effecteur se retrouve dans
#    la direction de la cible. (Les barres avant $q_i$ ne bougent pas ; celles qui viennent
#    après tournent d'un seul bloc.)
# 3. Si la distance $\|\overrightarrow{p_e p_t}\|$ entre l'effecteur et la cible est
#    inférieure à un nombre $\varepsilon$, on arrête l'algorithme, car l'objectif est
#    atteint.
# 4. Sinon, si $i > 0$, on répète ces opérations avec l'articulation $q_{i-1}$ ; si $i = 0$,
#    nous sommes arrivés à la racine : on recommence alors avec $q_{n-1}$.
#
# ⚠ La séance écrit : « si $i > 1$, on répète ces opérations avec l'articulation $q_{i-1}$ ;
# sinon nous sommes arrivés à la racine ». Prise au pied de la lettre, cette règle ne ferait
# jamais tourner la racine $q_0$, et une chaîne dont la racine ne tourne jamais ne peut pas
# atteindre certaines cibles : celles vers lesquelles les autres articulations ne savent pas
# amener l'effecteur tant que la première barre reste en place. La racine $q_0$ tourne elle
# aussi : le balayage parcourt $q_{n-1}, q_{n-2}, \dots, q_1, q_0$.
#
# La figure 9 montre un exemple d'application du CCD sur une chaîne de trois barres : chaque
# vignette est une rotation, et 6 rotations (deux balayages) sont nécessaires pour amener
# l'effecteur sur la cible.

# %%
figure_9()

# %% [markdown] translates="6ebd46fbf6d7"
# Parcourez le même exemple une rotation à la fois : pour chacune, l'articulation $q_i$ qui
# tourne, les vecteurs $\overrightarrow{q_i p_e}$ et $\overrightarrow{q_i p_t}$, l'angle
# $\alpha$, et la distance $\|\overrightarrow{p_e p_t}\|$ après la rotation.

# %%
replay_figure_9()

# %% [markdown] translates="3bb5248f941c"
# ## La scène de la séance
#
# Le projet Unity de la séance comprenait une scène, `testScene.unity`, dont la hiérarchie
# contenait une chaîne de sphères, chacune enfant de la précédente, et un cube :
#
# ```text
# testScene
# ├── root              la première sphère : l'articulation q_0
# │   └── sphere        q_1, enfant de root
# │       └── sphere    q_2, enfant de q_1
# │           └── …
# │               └── effector   la dernière sphère : l'effecteur e
# └── target            le cube : la cible t
# ```
#
# Tourner une sphère fait tourner tous ses enfants avec elle, comme tourner l'articulation
# $q_i$ fait tourner les barres qui la suivent. Le script `TargetController.cs` permettait
# de contrôler la cible `target` au clavier.
#
# ### Exercice 3.1 — ce que reçoit le pas *(séance, question 1)*
#
# Sous Unity, le script `CCD2d.cs` recevait les objets de la scène. Ici, votre pas reçoit :
#
# | paramètre | ce que c'est | ce dont vous pouvez vous servir |
# |---|---|---|
# | `chain` | la chaîne (un objet `ccd.Chain`) | `chain.n_joints` ($n$), `chain.joint(i)` ($p_i$), `chain.effector` ($p_e$), `chain.rotate_around(i, angle)` |
# | `target` | $p_t$, un tableau numpy `[x, y]` | |
# | `joint` | l'indice $i$ de l'articulation à tourner maintenant | |
#
# `chain.rotate_around(i, angle)` fait tourner tout ce qui suit $q_i$ ($q_{i+1}, \dots, e$)
# autour de $p_i$, de `angle` radians, dans le sens trigonométrique (le sens inverse des
# aiguilles d'une montre), comme `Transform.RotateAround` fait tourner sous Unity les enfants
# d'une articulation. Les positions sont des tableaux numpy : le vecteur
# $\overrightarrow{q_i p_e}$ est donc `chain.effector - chain.joint(i)`. Exécutez la
# cellule ci-dessous et lisez ce qu'elle affiche : quel point a bougé, et où est-il arrivé ?

# %%
chain = Chain.straight([1.0, 1.0, 1.0])
print("n =", chain.n_joints, " p_1 =", chain.joint(1), " p_e =", chain.effector)
chain.rotate_around(1, np.pi / 2)
print("après avoir tourné q_1 de π/2 : p_e =", np.round(chain.effector, 3))

# %% [markdown] translates="5d4565ef78cc"
# ## L'angle signé
#
# L'étape 1 de l'algorithme demande l'angle qui tourne le vecteur $\vec a$ vers la direction
# du vecteur $\vec b$. Cet angle doit être **signé** : positif quand la rotation se fait dans
# le sens trigonométrique, négatif quand elle se fait dans le sens des aiguilles d'une
# montre, et compris dans $]-\pi, \pi]$. L'angle entre les deux vecteurs,
# $\operatorname{acos}\left(\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}\right)$, ne
# suffit pas : il est toujours positif, et ne distingue pas un virage à gauche d'un virage à
# droite.
#
# Deux nombres suffisent : le produit scalaire $\vec a \cdot \vec b = a_x b_x + a_y b_y$
# (il vaut $\|\vec a\|\,\|\vec b\| \cos\alpha$) et le produit vectoriel en 2D
# $\vec a \wedge \vec b = a_x b_y - a_y b_x$ (il vaut $\|\vec a\|\,\|\vec b\| \sin\alpha$). À
# partir du cosinus et du sinus, `np.arctan2(sin, cos)` donne l'angle, dans $[-\pi, \pi]$.
# Pour des vecteurs opposés, tourner de $-\pi$ ou de $\pi$ revient au même : le cours renvoie
# $\pi$ (la vérification accepte les deux). Quand $\vec a$ ou $\vec b$ est le vecteur nul
# (de norme inférieure à $10^{-9}$), il n'y a pas de direction : renvoyez 0 (pas de
# rotation).
#
# ### Exercice 3.2 — `compute_angle_2d(a, b)` *(séance, question 2)*

# %%
def compute_angle_2d(a, b):
    """Angle signé, dans ]-pi, pi], qui tourne le vecteur a vers la direction du vecteur b."""
    ### BEGIN SOLUTION
    ax, ay = a
    bx, by = b
    if np.hypot(ax, ay) < 1e-9 or np.hypot(bx, by) < 1e-9:  # un vecteur nul : pas de direction
        return 0.0
    angle = float(np.arctan2(ax * by - ay * bx, ax * bx + ay * by))
    return angle if angle > -np.pi else np.pi  # vecteurs opposés : π, jamais -π
    ### END SOLUTION


# %%
report = check(compute_angle_2d, show=True)
### BEGIN HIDDEN TESTS
assert report.passed, report.headline
### END HIDDEN TESTS

# %% [markdown] translates="074738de012d"
# ## Un pas récursif, une fois par image
#
# Sous Unity, la méthode `Update()` du script `CCD2d.cs` est appelée une fois par image
# *(frame)*. Elle appelle à son tour la méthode `CCDStep2D`. Le pas est **récursif** : après
# avoir tourné l'articulation courante (`joint` en anglais), il se rappelle lui-même avec le
# *parent* de cette articulation dans la hiérarchie, et ainsi de suite. Dans le script,
# `gameObject` est l'objet de la scène auquel le script est attaché. Ici, c'est la scène
# interactive qui joue le rôle de `Update()` : à chaque image, elle appelle
#
# ```python
# ccd_step_2d(chain, target, chain.n_joints - 1)
# ```
#
# ### Exercice 3.3 — `gameObject` *(séance, question 3 ; réponse écrite)*
#
# Regardez la hiérarchie de la scène ci-dessus, et l'algorithme. À quel objet de la scène
# faut-il attacher le script `CCD2d.cs`, autrement dit, que représente `gameObject` ?
# Pourquoi ? Qu'est-ce qui joue son rôle ici, dans l'appel ci-dessus ?

# %% [markdown] translates="c57a014197d6"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# `gameObject` est l'**effecteur** $e$, la dernière sphère de la hiérarchie : le script lui
# est attaché, le pas part de son parent $q_{n-1}$, l'articulation la plus proche de
# l'effecteur, et remonte la hiérarchie des parents jusqu'à la racine. Ici, il n'y a pas
# d'objets Unity : l'effecteur est `chain.effector`, et l'appel
# `ccd_step_2d(chain, target, chain.n_joints - 1)` commence à l'indice de son parent,
# $q_{n-1}$.
# ### END SOLUTION

# %% [markdown] translates="cdb6304e6994"
# ### Exercice 3.4 — `ccd_step_2d(chain, target, joint)` *(séance, question 4)*
#
# Écrivez le pas : autour de l'articulation $q_i$, avec $i$ = `joint`,
#
# 1. calculez avec votre `compute_angle_2d` l'angle signé $\alpha$ qui va de
#    $\overrightarrow{q_i p_e}$ à $\overrightarrow{q_i p_t}$ ;
# 2. tournez la chaîne de $\alpha$ autour de $p_i$ avec `chain.rotate_around` ;
# 3. si cette articulation n'est pas la racine, rappelez `ccd_step_2d` avec `joint - 1`.
#
# La fonction ne renvoie rien : elle déplace la chaîne. (Une boucle de `joint` jusqu'à 0
# convient aussi ; la vérification accepte les deux.)

# %%
def ccd_step_2d(chain, target, joint):
    """Un balayage de CCD vers target : tourne q_joint, q_(joint-1), ... jusqu'à la racine q_0."""
    ### BEGIN SOLUTION
    pivot = chain.joint(joint)
    alpha = compute_angle_2d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, alpha)
    if joint > 0:
        ccd_step_2d(chain, target, joint - 1)
    ### END SOLUTION


# %%
report = check(ccd_step_2d, show=True)
### BEGIN HIDDEN TESTS
assert report.passed, report.headline
### END HIDDEN TESTS

# %% [markdown] translates="fbd34f7a8448"
# Voici votre pas, rejoué rotation par rotation sur la chaîne de la figure 9 (deux
# balayages, c'est-à-dire deux images) : il doit faire les mêmes rotations que la figure.

# %%
replay_step(ccd_step_2d, Chain.from_points(FIGURE_9_POINTS), FIGURE_9_TARGET, sweeps=2)

# %% [markdown] translates="5008ffbe2349"
# ## La condition d'arrêt $\varepsilon$
#
# L'algorithme s'arrête quand $\|\overrightarrow{p_e p_t}\| < \varepsilon$, mais votre pas
# ne teste pas cette condition : il fait un seul balayage, de $q_{n-1}$ à $q_0$, et rend la
# main.
#
# ### Exercice 3.5 — pas de condition d'arrêt *(séance, question 4 ; réponse écrite)*
#
# Pourquoi supprimer cette condition d'arrêt n'est-il pas dangereux dans notre cas ?

# %% [markdown] translates="149c2903956b"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# Parce que le pas ne boucle jamais en attendant d'atteindre la cible : chaque appel fait
# exactement un balayage, $n$ rotations, et la récursion s'arrête à la racine. Le « on
# recommence » de l'algorithme, c'est l'image suivante : le programme ne peut donc jamais
# rester bloqué, même quand la cible est inatteignable (une boucle qui attendrait
# $\|\overrightarrow{p_e p_t}\| < \varepsilon$ ne s'arrêterait alors jamais). Et quand la
# cible est atteinte, chaque angle $\alpha$ est (presque) nul : les rotations ne changent
# rien, si bien que continuer ne coûte que quelques opérations par image et ne peut rien
# gâcher — chaque rotation ne fait que rapprocher l'effecteur de la cible, ou le laisser où
# il est : tourner autour de $p_i$ garde $e$ sur un cercle de centre $p_i$, et le point
# aligné, sur la demi-droite issue de $p_i$ en direction de $t$, est le point de ce cercle le
# plus proche de $t$. Continuer est même ce que l'on veut : quand la cible bouge, la chaîne
# la suit aussitôt.
# ### END SOLUTION

# %% [markdown] translates="650831edc8c9"
# ### Exercice 3.6 — la scène interactive *(séance, question 5)*
#
# La scène ci-dessous remplace la scène Unity : une chaîne, une cible, et une boucle qui
# appelle **votre** `ccd_step_2d` une fois par image. Cliquez dessus, puis déplacez la cible
# avec les flèches directionnelles, ou faites glisser les curseurs. À essayer :
#
# - une cible atteignable, puis une cible inatteignable : que fait la chaîne ?
# - une cible très proche de la racine ;
# - appuyez sur **Pause**, déplacez la cible, puis appuyez sur **Une image** pour avancer
#   d'une image à la fois (un appel de votre pas, un balayage) : combien d'images faut-il
#   à CCD ?

# %%
scene = ChainScene2D(ccd_step_2d, lengths=[1.0, 0.8, 0.6, 0.4], target=(1.2, 1.0))
scene

# %% [markdown] translates="6a701b151aea"
# ## Ce que nous avons vu
#
# - CCD tourne une articulation à la fois, du parent de l'effecteur jusqu'à la racine, en
#   orientant chaque fois l'effecteur vers la cible.
# - Chaque rotation est un petit problème qui a une réponse exacte : un angle signé
#   $\alpha$.
# - Un balayage par image, indéfiniment : pas besoin de condition d'arrêt, et la chaîne suit
#   une cible qui bouge.
#
# Ensuite, **04 · CCD en 3D** : le même algorithme, avec une rotation autour d'un axe par
# articulation.
