# %% [markdown] translates="fcccebb9ca2a"
# # 1 · L'aiguille de la montre
#
# *Séance de TP, §1.1 — Exemple introductif : réglage de l'heure.*
#
# Avant les chaînes de plusieurs barres, une seule barre : la grande aiguille (l'aiguille
# des minutes) d'une montre. Elle suffit pour rencontrer les deux problèmes du cours.
#
# - **Cinématique directe** *(forward kinematics)* : à partir d'un angle $\theta$, où se
#   trouve l'extrémité de l'aiguille ?
# - **Cinématique inverse** *(inverse kinematics)* : l'extrémité doit être en un point
#   donné ; quelle valeur doit prendre l'angle $\theta$ pour l'y amener ?
#
# Vous allez écrire `clock_forward` et `clock_inverse`, les vérifier, puis piloter avec
# elles une montre interactive.

# %%
import numpy as np

from ccd import check, try_it, use_language
from ccd.figures import figure_1, figure_2
from ccd.scenes import WatchScene

use_language("fr")  # la langue des vérifications, des scènes et des figures

# %% [markdown] translates="81af91ae0bcb"
# ## La montre et son repère
#
# La figure 1 montre une montre indiquant 2 h 15 (à gauche), puis la même montre munie d'un
# repère cartésien $(\vec{Ox}, \vec{Oy})$ dont l'origine $O$ est le centre de la montre (à
# droite). L'unité de longueur est celle de la grande aiguille : la longueur de l'aiguille
# vaut 1.
#
# Nous appelons l'extrémité libre de l'aiguille **effecteur** *(effector)*. Quand
# l'aiguille tourne, l'effecteur se déplace le long du cercle trigonométrique associé au
# repère : ce déplacement est une rotation d'un angle $\theta$ autour d'un troisième axe,
# $\vec{Oz} = \vec{Ox} \wedge \vec{Oy}$, qui prend son origine en $O$ et sort de l'écran.

# %%
figure_1()

# %% [markdown] translates="86da14435bb7"
# ## Cinématique directe
#
# L'angle $\theta$ se mesure à partir de $\vec{Ox}$, dans le sens inverse des aiguilles
# d'une montre, en **radians**. L'effecteur est en
#
# $$f(\theta) = \begin{pmatrix} \cos\theta \\ \sin\theta \end{pmatrix},
# \qquad \theta \in [-2\pi, 2\pi[.$$
#
# Pour $\theta = 0$, l'aiguille pointe le long de $\vec{Ox}$, vers le 3 du cadran : la
# montre indique 2 h 15. En tournant dans l'autre sens, $\theta = -\pi/2$ place l'effecteur
# en $(0\,; -1)$ : la montre indique maintenant 2 h 30 (figure 2).

# %%
figure_2()

# %% [markdown] translates="4a311e003959"
# ### Exercice 1.1 — `clock_forward(theta)`
#
# Écrivez `clock_forward(theta)` : elle renvoie la position de l'effecteur, $f(\theta)$,
# sous la forme d'un tableau numpy de deux nombres `[x, y]`. `np.cos`, `np.sin` et
# `np.array` suffisent.

# %%
def clock_forward(theta):
    """Position (x, y) du bout d'une grande aiguille de longueur 1 à l'angle theta (radians)."""
    ### BEGIN SOLUTION
    return np.array([np.cos(theta), np.sin(theta)])
    ### END SOLUTION


# %%
report = check(clock_forward, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, clock_forward)
### END HIDDEN TESTS

# %% [markdown] translates="84d9482fc9a1"
# ### La montre interactive
#
# La montre ci-dessous dessine sa grande aiguille avec **votre** `clock_forward` : déplacez
# le curseur $\theta$ et lisez l'heure. Essayez $\theta = 0$ et
# $\theta = -\pi/2 \approx -1{,}571$ ; puis parcourez tout l'intervalle de $-2\pi$ à $2\pi$
# en regardant la petite aiguille.

# %%
WatchScene(clock_forward)

# %% [markdown] translates="ef340951188e"
# ## Cinématique inverse
#
# Considérons maintenant le problème inverse : on souhaite régler l'heure à 2 h 30,
# c'est-à-dire que l'extrémité de la grande aiguille ait pour coordonnées $(0\,; -1)$. Quelle
# valeur doit prendre l'angle $\theta$ pour atteindre cet objectif ?
#
# La séance définit
#
# $$f^{-1}(x, y) = \operatorname{acos}(x) \cdot \operatorname{sgn}(y),
# \qquad \operatorname{sgn}(y) = \begin{cases} -1 & \text{si } y < 0 \\ 1 &
# \text{sinon.} \end{cases}$$
#
# Pourquoi cela marche-t-il ? $\operatorname{acos}(x)$ donne un angle de $[0, \pi]$ : la
# moitié supérieure du cercle, où $y \ge 0$. Un point de la moitié inférieure ($y < 0$) a
# le même $x$ que son symétrique par rapport à $\vec{Ox}$, à l'angle opposé : la
# multiplication par $\operatorname{sgn}(y) = -1$ le donne. Remarquez la convention
# $\operatorname{sgn}(0) = 1$ : le point $(-1\,; 0)$ reçoit $\theta = \pi$, et non $-\pi$. Ainsi $f^{-1}$ répond dans $]-\pi, \pi]$ : $\pi$ en fait
# partie, $-\pi$ non, et chaque point du cercle reçoit exactement un angle.
# (`np.sign` n'est donc pas $\operatorname{sgn}$ : `np.sign(0)` vaut 0.)
#
# ⚠ Cette formule ne vaut **que pour les points du cercle trigonométrique** (les seuls que
# l'aiguille peut atteindre). Pour un autre point, $\operatorname{acos}(x)$ ne tient pas
# compte de sa distance à $O$ : $(0{,}5\,; 0{,}1)$ et $(0{,}5\,; 0{,}8)$ recevraient le même angle — et
# $\operatorname{acos}(x)$ n'est même pas défini quand $|x| > 1$.
#
# ### Exercice 1.2 — `clock_inverse(x, y)`
#
# Écrivez `clock_inverse(x, y)` : elle renvoie $f^{-1}(x, y)$, l'angle de $]-\pi, \pi]$,
# pour un point $(x, y)$ du cercle trigonométrique (donc $\pi$ en $(-1\,; 0)$, et non $-\pi$). `np.arccos` calcule acos.

# %%
def clock_inverse(x, y):
    """L'angle theta, dans ]-pi, pi], qui place l'extrémité de la grande aiguille en (x, y)."""
    ### BEGIN SOLUTION
    sign = -1.0 if y < 0 else 1.0
    return float(np.arccos(np.clip(x, -1.0, 1.0)) * sign)
    ### END SOLUTION


# %%
report = check(clock_inverse, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, clock_inverse)
### END HIDDEN TESTS

# %% [markdown] translates="0907751f56be"
# ## Régler l'heure
#
# Avec votre `clock_inverse`, régler l'heure à 2 h 30 tient en un appel : l'effecteur doit
# aller en $(0\,; -1)$.

# %%
try_it(clock_inverse, 0.0, -1.0)

# %% [markdown] translates="2740327a0494"
# Vous devriez lire −1,5708…, c'est-à-dire $-\pi/2$ : l'angle de la figure 2.
#
# Dans la montre ci-dessous, choisissez une heure et appuyez sur **Régler la montre** : la
# montre calcule où doit se trouver l'extrémité de la grande aiguille pour cette heure,
# demande l'angle à **votre** `clock_inverse`, et place l'aiguille à cet angle $\theta$.

# %%
WatchScene(clock_forward, clock_inverse)

# %% [markdown] translates="2cd798c4a3cd"
# ## Une position, deux angles
#
# La séance fait varier $\theta$ dans $[-2\pi, 2\pi[$, deux tours complets, alors que
# $f^{-1}$ répond dans $]-\pi, \pi]$, un seul tour. Sur deux tours, chaque position de
# l'effecteur est atteinte par **deux** angles, $\theta$ et $\theta + 2\pi$ (ou
# $\theta - 2\pi$) : $f$ n'est pas injective, et une réciproque doit *choisir* l'un des deux.
# $f^{-1}$ choisit celui de $]-\pi, \pi]$.
#
# Sur la montre, le choix se voit : la grande aiguille est au même endroit, mais pas la
# petite. Essayez sur la montre interactive ci-dessus.
#
# ### Exercice 1.3 — une position, deux angles (réponse écrite)
#
# Quels sont les deux angles de $[-2\pi, 2\pi[$ qui placent l'effecteur en $(0\,; -1)$ ?
# Quelle heure la montre indique-t-elle pour chacun ? Lequel $f^{-1}$ renvoie-t-elle ?
# Écrivez votre réponse dans la cellule ci-dessous (double-cliquez dessus pour la
# modifier).

# %% [markdown] translates="77fa8a4bcffe"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# $\theta = -\pi/2$ et $\theta = -\pi/2 + 2\pi = 3\pi/2$ placent tous deux l'effecteur en
# $(0\,; -1)$ : cos et sin ne changent pas quand on ajoute $2\pi$ à l'angle. Comme
# $\theta = 0$ indique 2 h 15 et qu'un quart de tour dans le sens des aiguilles d'une montre
# ($-\pi/2$) vaut 15 minutes, $\theta = -\pi/2$ indique **2 h 30**, et $\theta = 3\pi/2$
# (trois quarts de tour dans le sens inverse, 45 minutes en arrière) indique **1 h 30**.
# $f^{-1}(0, -1) = \operatorname{acos}(0) \cdot \operatorname{sgn}(-1) = -\pi/2$ : elle
# renvoie l'angle de $]-\pi, \pi]$, celui de 2 h 30. La position de la grande aiguille seule
# ne permet pas de distinguer les deux heures ; c'est pourquoi la cinématique inverse peut
# avoir plusieurs solutions.
# ### END SOLUTION

# %% [markdown] translates="b1f49a1470c1"
# ## Ce que nous avons vu
#
# - La cinématique directe va de l'angle à la position :
#   $f(\theta) = (\cos\theta, \sin\theta)$.
# - La cinématique inverse va de la position à l'angle ; ici une formule existe,
#   $f^{-1}(x, y) = \operatorname{acos}(x) \cdot \operatorname{sgn}(y)$, valable sur le
#   cercle trigonométrique.
# - Plusieurs angles peuvent donner la même position : une réciproque doit choisir.
#
# Avec plusieurs barres, il n'existe en général pas de formule aussi simple.
# **02 · Chaînes cinématiques en 2D** montre pourquoi, et **03** résout le problème pas à
# pas avec CCD.
