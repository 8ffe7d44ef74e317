# %% [markdown] translates="9ffa2986b5bf"
# # 3 · CCD en 2D
#
# *Séance de TP, §2 et questions 1 à 5.*
#
# L'algorithme **CCD** (pour *Cyclic Coordinate Descent*) résout le problème de cinématique
# inverse une articulation à la fois. Simple et rapide, il est très utilisé, en particulier
# dans le domaine du jeu vidéo. (Il a ses défauts : il a tendance à plier les articulations
# proches de l'effecteur bien plus que celles proches de la racine, puisqu'elles tournent en
# premier, et la pose à laquelle il aboutit dépend de la pose de départ.) Vous allez l'écrire en deux fonctions, puis le regarder poursuivre une cible
# que vous déplacez au clavier.

# %%
import numpy as np

from ccd import Chain, check, use_language
from ccd.figures import FIGURE_9_POINTS, FIGURE_9_TARGET, figure_9
from ccd.replay import replay_figure_9, replay_step
from ccd.scenes import ChainScene2D

use_language("fr")  # la langue des vérifications, des scènes et des figures

# %% [markdown] translates="a8ff15c74a82"
# ## L'algorithme
#
# Définitions :
#
# - $p_i$ est la position d'une articulation $q_i$ ;
# - $p_e$ est la position de l'effecteur $e$ ;
# - $p_t$ est la position de la **cible** *(target)* $t$ à atteindre.
#
# On commence par choisir l'articulation $q_i = q_{n-1}$ la plus proche de l'effecteur.
#
# 1. On calcule l'angle $\alpha$ formé entre les vecteurs $\overrightarrow{q_i p_e}$ (de
#    l'articulation à l'effecteur) et $\overrightarrow{q_i p_t}$ (de l'articulation à la
#    cible).
# 2. On effectue la rotation de centre $p_i$ et d'angle $\alpha$ qui aligne
#    $\overrightarrow{q_i p_e}$ et $\overrightarrow{q_i p_t}$ : l'effecteur se retrouve dans
#    la direction de la cible. (Les barres avant $q_i$ ne bougent pas ; celles qui viennent
#    après tournent d'un seul bloc.)
# 3. Si la distance $\|\overrightarrow{p_e p_t}\|$ entre l'effecteur et la cible est
#    inférieure à un nombre $\varepsilon$, on arrête l'algorithme, car l'objectif est
#    atteint.
# 4. Sinon, si $i > 0$, on répète ces opérations avec l'articulation $q_{i-1}$ ; si $i = 0$,
#    nous sommes arrivés à la racine : on recommence alors avec $q_{n-1}$.
#
# ⚠ La séance écrit : « si $i > 1$, on répète ces opérations avec l'articulation $q_{i-1}$ ;
# sinon nous sommes arrivés à la racine ». Prise au pied de la lettre, cette règle ne ferait
# jamais tourner la racine $q_0$, et une chaîne dont la racine ne tourne jamais ne peut pas
# atteindre certaines cibles : celles vers lesquelles les autres articulations ne savent pas
# amener l'effecteur tant que la première barre reste en place. La racine $q_0$ tourne elle
# aussi : le balayage parcourt $q_{n-1}, q_{n-2}, \dots, q_1, q_0$.
#
# La figure 9 montre un exemple d'application de CCD sur une chaîne de trois barres :
# après la pose initiale, chaque vignette est une rotation, et 6 rotations (deux
# balayages) sont nécessaires pour amener l'effecteur sur la cible.

# %%
figure_9()

# %% [markdown] translates="6ebd46fbf6d7"
# Parcourez le même exemple une rotation à la fois : pour chacune, l'articulation $q_i$ qui
# tourne, les vecteurs $\overrightarrow{q_i p_e}$ et $\overrightarrow{q_i p_t}$, l'angle
# $\alpha$, et la distance $\|\overrightarrow{p_e p_t}\|$ après la rotation.

# %%
replay_figure_9()

# %% [markdown] translates="d54791b3c40e"
# ## La scène de la séance
#
# Le projet Unity de la séance comprenait une scène, `testScene.unity`, dont la hiérarchie
# contenait une chaîne de sphères, chacune enfant de la précédente, et un cube :
#
# ```text
# testScene
# ├── root              la première sphère : l'articulation q_0
# │   └── sphere        q_1, enfant de root
# │       └── sphere    q_2, enfant de q_1
# │           └── …
# │               └── effector   la dernière sphère : l'effecteur e
# └── target            le cube : la cible t
# ```
#
# Faire tourner une sphère fait tourner tous ses enfants avec elle, comme faire tourner l'articulation
# $q_i$ fait tourner les barres qui la suivent. Le script `TargetController.cs` permettait
# de contrôler la cible `target` au clavier.
#
# ### Exercice 3.1 — ce que reçoit le pas, et ce que déplace une rotation *(séance, question 1 ; réponse écrite)*
#
# Dans Unity, le script `CCD2d.cs` recevait les objets de la scène. Ici, votre pas reçoit :
#
# | paramètre | ce que c'est | ce dont vous pouvez vous servir |
# |---|---|---|
# | `chain` | la chaîne (un objet `ccd.Chain`) | `chain.n_joints` ($n$), `chain.joint(i)` ($p_i$), `chain.effector` ($p_e$), `chain.rotate_around(i, angle)` |
# | `target` | $p_t$, un tableau numpy `[x, y]` | |
# | `joint` | l'indice $i$ de l'articulation à faire tourner maintenant | |
#
# `chain.rotate_around(i, angle)` fait tourner tout ce qui suit $q_i$ ($q_{i+1}, \dots, e$)
# autour de $p_i$, de `angle` radians, dans le sens trigonométrique (le sens inverse des
# aiguilles d'une montre), comme `Transform.RotateAround` fait tourner dans Unity les enfants
# d'une articulation. Les positions sont des tableaux numpy : le vecteur
# $\overrightarrow{q_i p_e}$ est donc `chain.effector - chain.joint(i)`.
#
# La cellule ci-dessous construit une chaîne droite de trois barres de longueur 1,
# $p_0 = (0\,; 0)$, $p_1 = (1\,; 0)$, $p_2 = (2\,; 0)$, $p_e = (3\,; 0)$, et la fait tourner de
# $\pi/2$ autour de $q_1$. **Avant de l'exécuter**, notez où vous attendez chaque point
# ensuite : quels points bougent, lesquels restent en place, et pourquoi ? Puis exécutez-la,
# comparez, et expliquez toute différence.

# %%
chain = Chain.straight([1.0, 1.0, 1.0])
print("n =", chain.n_joints, " points :", chain.points.tolist())
chain.rotate_around(1, np.pi / 2)
print("après avoir fait tourner q_1 de π/2 :", (np.round(chain.points, 3) + 0.0).tolist())

# %% [markdown] translates="f04638236900"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# $p_0 = (0\,; 0)$ et $p_1 = (1\,; 0)$ restent en place : la racine, et $q_1$, le centre de la
# rotation (la barre $c_0$ vient avant $q_1$). Tout ce qui suit $q_1$ tourne d'un quart de
# tour, dans le sens trigonométrique, autour de $p_1$ : $p_2$ passe de $(2\,; 0)$ à $(1\,; 1)$,
# et $p_e$ de $(3\,; 0)$ à $(1\,; 2)$. Les barres $c_1$ et $c_2$ tournent d'un seul bloc : elles
# sont toujours alignées, désormais selon $\vec{Oy}$ ; seul l'angle $\theta_1$ a changé, de
# $\pi/2$.
# ### END SOLUTION

# %% [markdown] translates="7738ba4f5043"
# ## L'angle signé
#
# L'étape 1 de l'algorithme demande l'angle qui fait tourner le vecteur $\vec a$ vers la direction
# du vecteur $\vec b$. Cet angle doit être **signé** : positif quand la rotation se fait dans
# le sens trigonométrique, négatif quand elle se fait dans le sens horaire (celui des
# aiguilles d'une montre), et compris dans $]-\pi, \pi]$. L'angle entre les deux vecteurs,
# $\operatorname{acos}\left(\frac{\vec a \cdot \vec b}{\|\vec a\|\,\|\vec b\|}\right)$, ne
# suffit pas : il est toujours positif, et ne distingue pas un virage à gauche d'un virage à
# droite.
#
# Deux conventions : pour des vecteurs opposés, tourner de $-\pi$ ou de $\pi$ revient au
# même, et le cours renvoie $\pi$ (la vérification accepte les deux) ; quand $\vec a$ ou
# $\vec b$ est le vecteur nul (de norme inférieure à $10^{-9}$), il n'y a pas de direction :
# renvoyez 0 (pas de rotation).
#
# ### Exercice 3.2 — `compute_angle_2d(a, b)` *(séance, question 2)*
#
# Trouvez l'angle à partir des coordonnées $a_x, a_y, b_x, b_y$. Si vous êtes bloqué,
# ouvrez les indices un par un, et réessayez après chacun.
#
# <details><summary>Indice 1 : une question</summary>
#
# Un angle est déterminé par son cosinus **et** son sinus ; un seul des deux laisse deux
# angles possibles. Quels sont les deux nombres, calculés à partir de $a_x, a_y, b_x, b_y$
# avec seulement des produits et des sommes, qui valent
# $\|\vec a\|\,\|\vec b\| \cos\alpha$ et $\|\vec a\|\,\|\vec b\| \sin\alpha$ ? Testez votre
# idée sur $\vec a = (1\,; 0)$, $\vec b = (0\,; 1)$, où $\alpha = \pi/2$, et sur
# $\vec b = (0\,; -1)$, où $\alpha = -\pi/2$.
#
# </details>
#
# <details><summary>Indice 2 : l'idée</summary>
#
# Le premier est le produit scalaire $\vec a \cdot \vec b$. Le second est le déterminant des
# deux vecteurs, $\det(\vec a, \vec b)$, celui qui, au lycée, dit si deux vecteurs sont
# colinéaires : il est nul quand ils le sont, positif quand $\vec b$ est à gauche de $\vec a$
# (une rotation dans le sens trigonométrique), négatif quand il est à droite. Son signe est
# celui de $\alpha$. Les deux nombres ont le même facteur positif
# $\|\vec a\|\,\|\vec b\|$, et numpy a une fonction qui donne l'angle d'un point $(x, y)$
# quelle que soit sa distance à $O$.
#
# </details>
#
# <details><summary>Indice 3 : la formule</summary>
#
# $\vec a \cdot \vec b = a_x b_x + a_y b_y$ et $\det(\vec a, \vec b) = a_x b_y - a_y b_x$
# (le produit vectoriel en 2D, $\vec a \wedge \vec b$). `np.arctan2(y, x)` renvoie l'angle du
# point $(x, y)$, dans $[-\pi, \pi]$ : $\alpha$ = `np.arctan2(det, dot)`. Pour des vecteurs
# opposés, elle peut donner $-\pi$ : la vérification l'accepte, le cours le remplace par
# $\pi$.
#
# </details>

# %%
def compute_angle_2d(a, b):
    """Angle signé, dans ]-pi, pi], qui fait tourner a vers la direction de b."""
    ### BEGIN SOLUTION
    ax, ay = a
    bx, by = b
    if np.hypot(ax, ay) < 1e-9 or np.hypot(bx, by) < 1e-9:  # un vecteur nul : pas de direction
        return 0.0
    angle = float(np.arctan2(ax * by - ay * bx, ax * bx + ay * by))
    return angle if angle > -np.pi else np.pi  # vecteurs opposés : π, jamais -π
    ### END SOLUTION


# %%
report = check(compute_angle_2d, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, compute_angle_2d)
### END HIDDEN TESTS

# %% [markdown] translates="4cafc43aed1b"
# ## Un pas récursif, une fois par image
#
# Dans le projet Unity de la séance, la méthode `Update()` du script `CCD2d.cs` est appelée
# une fois par image *(frame)*. Elle appelle à son tour la méthode `CCDStep2D`. Le pas est
# **récursif** : après avoir fait tourner l'articulation courante (`joint` en anglais), il se
# rappelle lui-même avec le *parent* de cette articulation dans la hiérarchie, et ainsi de
# suite. Ici, c'est la scène interactive de l'exercice 3.6 qui joue le rôle de `Update()` :
# c'est la **boucle des images**. À chaque image, elle appelle une fois votre pas,
# `ccd_step_2d(chain, target, joint)`, toujours avec la même valeur de `joint`.
#
# ### Exercice 3.3 — la boucle des images *(séance, question 3 ; réponse écrite)*
#
# Avec quelle valeur de `joint` la scène doit-elle appeler votre pas, pour qu'un appel soit
# un balayage de l'algorithme ci-dessus ? Quelle articulation le pas fait-il alors tourner en
# premier, et laquelle en dernier ? Que ferait un appel avec `joint = 0` ? (La séance pose la
# même question sur sa scène Unity : quel objet doit être `gameObject`, l'objet auquel le
# script est attaché.)

# %% [markdown] translates="1a8aa02502a2"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# `joint = chain.n_joints - 1`, c'est-à-dire $n - 1$ : le pas fait d'abord tourner
# $q_{n-1}$, l'articulation la plus proche de l'effecteur (le parent de l'effecteur), puis se
# rappelle avec $q_{n-2}$, et ainsi de suite ; il fait tourner la racine $q_0$ en dernier, et
# la récursion s'arrête là, puisque la racine n'a pas de parent. Un appel, $n$ rotations : un
# balayage. Un appel avec `joint = 0` ne ferait tourner que la racine, une fois, puis
# s'arrêterait. La scène de l'exercice 3.6 appelle
# `ccd_step_2d(chain, target, chain.n_joints - 1)`. Dans la scène de la séance, `gameObject`
# est l'effecteur $e$, la dernière sphère : le script lui est attaché, et le pas part de son
# parent.
# ### END SOLUTION

# %% [markdown] translates="cdb6304e6994"
# ### Exercice 3.4 — `ccd_step_2d(chain, target, joint)` *(séance, question 4)*
#
# Écrivez le pas : autour de l'articulation $q_i$, avec $i$ = `joint`,
#
# 1. calculez avec votre `compute_angle_2d` l'angle signé $\alpha$ qui va de
#    $\overrightarrow{q_i p_e}$ à $\overrightarrow{q_i p_t}$ ;
# 2. faites tourner la chaîne de $\alpha$ autour de $p_i$ avec `chain.rotate_around` ;
# 3. si cette articulation n'est pas la racine, rappelez `ccd_step_2d` avec `joint - 1`.
#
# La fonction ne renvoie rien : elle déplace la chaîne. (Une boucle de `joint` jusqu'à 0
# convient aussi ; la vérification accepte les deux.)

# %%
def ccd_step_2d(chain, target, joint):
    """Un balayage de CCD vers target : q_joint, q_(joint-1), ... jusqu'à la racine q_0."""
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
from ccd.checks.hidden_test import hidden_test
hidden_test(report, ccd_step_2d)
### END HIDDEN TESTS

# %% [markdown] translates="fbd34f7a8448"
# Voici votre pas, rejoué rotation par rotation sur la chaîne de la figure 9 (deux
# balayages, c'est-à-dire deux images) : il doit faire les mêmes rotations que la figure.

# %%
replay_step(ccd_step_2d, Chain.from_points(FIGURE_9_POINTS), FIGURE_9_TARGET, sweeps=2)

# %% [markdown] translates="fa5aad66d9d9"
# ## La condition d'arrêt $\varepsilon$
#
# L'algorithme s'arrête quand $\|\overrightarrow{p_e p_t}\| < \varepsilon$, mais votre pas
# ne teste pas cette condition.
#
# ### Exercice 3.5 — pas de condition d'arrêt *(séance, question 4 ; réponse écrite)*
#
# Pourquoi supprimer cette condition d'arrêt n'est-il pas dangereux dans notre cas ? Pensez à
# ce que fait un appel de votre pas, et à ce qui l'appelle.

# %% [markdown] translates="149c2903956b"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# Parce que le pas ne boucle jamais en attendant d'atteindre la cible : chaque appel fait
# exactement un balayage, $n$ rotations, et la récursion s'arrête à la racine. Le « on
# recommence » de l'algorithme, c'est l'image suivante : le programme ne peut donc jamais
# rester bloqué, même quand la cible est inatteignable (une boucle qui attendrait
# $\|\overrightarrow{p_e p_t}\| < \varepsilon$ ne s'arrêterait alors jamais). Et quand la
# cible est atteinte, chaque angle $\alpha$ est (presque) nul : les rotations ne changent
# rien, si bien que continuer ne coûte que quelques opérations par image et ne peut rien
# gâcher — chaque rotation ne fait que rapprocher l'effecteur de la cible, ou le laisser où
# il est : faire tourner la chaîne autour de $p_i$ garde $e$ sur un cercle de centre $p_i$, et le point
# aligné, sur la demi-droite issue de $p_i$ en direction de $t$, est le point de ce cercle le
# plus proche de $t$. Continuer est même ce que l'on veut : quand la cible bouge, la chaîne
# la suit aussitôt.
# ### END SOLUTION

# %% [markdown] translates="d67d347479ff"
# ### Exercice 3.6 — la scène interactive *(séance, question 5)*
#
# La scène ci-dessous remplace la scène Unity : une chaîne, une cible, et une boucle qui
# appelle **votre** `ccd_step_2d` une fois par image. Placez le pointeur dessus, ou cliquez, puis déplacez la cible
# avec les flèches directionnelles, faites glisser la cible elle-même, ou les curseurs. À essayer :
#
# - une cible atteignable, puis une cible inatteignable : que fait la chaîne ?
# - une cible très proche de la racine ;
# - appuyez sur **Pause**, déplacez la cible, puis appuyez sur **Une image** pour avancer
#   d'une image à la fois (un appel de votre pas, un balayage) : combien d'images faut-il
#   à CCD ?

# %%
scene = ChainScene2D(ccd_step_2d, lengths=[1.0, 0.8, 0.6, 0.4], target=(1.2, 1.0))
scene

# %% [markdown] translates="6a701b151aea"
# ## Ce que nous avons vu
#
# - CCD fait tourner une articulation à la fois, du parent de l'effecteur jusqu'à la racine, en
#   orientant chaque fois l'effecteur vers la cible.
# - Chaque rotation est un petit problème qui a une réponse exacte : un angle signé
#   $\alpha$.
# - Un balayage par image, indéfiniment : pas besoin de condition d'arrêt, et la chaîne suit
#   une cible qui bouge.
#
# Ensuite, **04 · CCD en 3D** : le même algorithme, avec une rotation autour d'un axe par
# articulation.
