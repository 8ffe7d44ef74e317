# %% [markdown] translates="a63d597f0dff"
# # 2 · Chaînes cinématiques en 2D
#
# *Séance de TP, §1.2 — cinématique en deux dimensions.*
#
# Notre montre n'a qu'une aiguille ; un bras a une épaule, un coude, un poignet. Nous allons
# maintenant enchaîner plusieurs barres, écrire leur cinématique directe, et voir pourquoi le
# problème inverse devient difficile.

# %%
import numpy as np

from ccd import check, use_language
from ccd.figures import figure_3, figure_4, figure_5, figure_6
from ccd.scenes import TeachPanel

use_language("fr")  # la langue des vérifications, des scènes et des figures

# %% [markdown] translates="e8fc4c5151a1"
# ## Ce qu'est une chaîne cinématique
#
# Dans ce cours, une **chaîne cinématique** est un ensemble de $n$ **barres rigides** $c_i$,
# $i = 0, 1, \dots, n - 1$, maintenues deux à deux ensemble à leurs extrémités par des
# **articulations** $q_i$ :
#
# - l'articulation $q_j$, $j = 1, \dots, n - 1$, connecte les barres $c_{j-1}$ et $c_j$ ;
# - l'articulation $q_0$ connecte la première barre à l'environnement : c'est la **racine** ;
#   elle peut tourner, mais elle reste en place ;
# - la dernière barre n'est connectée qu'à une de ses extrémités ; on appelle son extrémité
#   libre l'**effecteur** $e$.
#
# Nous notons $l_i$ la longueur de la barre $c_i$, $p_i$ la position de l'articulation $q_i$
# (un point du plan) et $p_e$ la position de l'effecteur.
#
# La grande aiguille de la montre, celle des minutes, est une chaîne composée d'une seule
# barre : sa racine est le centre de la montre, et son effecteur la pointe de l'aiguille
# (figure 3).

# %%
figure_3()

# %% [markdown] translates="1d9d0b56bf33"
# Chaque articulation $q_i$ tourne d'un angle $\theta_i$. L'angle $\theta_0$ se mesure à partir
# de $\vec{Ox}$ ; chacun des $\theta_i$ suivants est **relatif** : il se mesure à partir de la
# direction de la barre précédente, $c_{i-1}$. Quand $\theta_1 = 0$, la barre $c_1$ prolonge
# $c_0$ en ligne droite. La figure 4 montre une chaîne de quatre barres.

# %%
figure_4()

# %% [markdown] translates="9da9027f3ecb"
# ## Cinématique directe d'une chaîne
#
# La cinématique directe détermine la position de l'effecteur en fonction des angles :
#
# $$f\begin{pmatrix}\theta_0 \\ \vdots \\ \theta_{n-1}\end{pmatrix} =
# \begin{pmatrix} x_e \\ y_e \end{pmatrix}.$$
#
# Comme les angles sont relatifs, la direction de la barre $c_i$ est la **somme** des angles
# jusqu'à elle, $\varphi_i = \theta_0 + \theta_1 + \dots + \theta_i$. En partant de la racine
# $p_0 = (0\,; 0)$, chaque barre $c_i$, de longueur $l_i$, ajoute sa propre aiguille de montre :
#
# $$p_{i+1} = p_i + l_i \begin{pmatrix} \cos\varphi_i \\ \sin\varphi_i \end{pmatrix}.$$
#
# Le dernier point, $p_n$, est l'effecteur : $p_e = p_n$.
#
# ### Exercice 2.1 — `forward_kinematics_2d(lengths, thetas)`
#
# Écrivez la fonction `forward_kinematics_2d(lengths, thetas)` : à partir des $n$ longueurs
# de barres $l_i$ et des $n$ angles relatifs $\theta_i$, elle renvoie les $n + 1$ points
# $p_0, p_1, \dots, p_{n-1}, p_e$ (les articulations $q_0 \dots q_{n-1}$, puis l'effecteur $e$)
# sous la forme d'un tableau numpy de forme `(n + 1, 2)`, la racine en premier, à l'origine.
# `np.cumsum` calcule des sommes cumulées.

# %%
def forward_kinematics_2d(lengths, thetas):
    """Points q_0 ... q_{n-1}, e de la chaîne aux longueurs et angles relatifs donnés."""
    ### BEGIN SOLUTION
    directions = np.cumsum(np.asarray(thetas, dtype=float))
    steps = np.asarray(lengths, dtype=float)[:, None] * np.column_stack(
        [np.cos(directions), np.sin(directions)])
    return np.vstack([np.zeros(2), np.cumsum(steps, axis=0)])
    ### END SOLUTION


# %%
report = check(forward_kinematics_2d, show=True)
### BEGIN HIDDEN TESTS
from ccd.checks.hidden_test import hidden_test
hidden_test(report, forward_kinematics_2d)
### END HIDDEN TESTS

# %% [markdown] translates="84ef24dfbd37"
# ### Guider la chaîne à la main
#
# Pour programmer un robot « par apprentissage », on lui montre ses gestes en tournant ses
# articulations une à une. Ci-dessous, un curseur par angle d'articulation $\theta_i$ ; la
# chaîne est dessinée à partir des points que renvoie **votre** `forward_kinematics_2d`.
# Faites varier $\theta_0$ : toute la chaîne tourne. Faites varier $\theta_3$ : seule la dernière barre
# bouge. Voilà ce que veut dire « angles relatifs ».

# %%
TeachPanel(forward_kinematics_2d, lengths=[1.0, 0.8, 0.6, 0.4])

# %% [markdown] translates="d2c0a14b263d"
# ## Cinématique inverse d'une chaîne
#
# Le problème inverse cherche une combinaison d'angles qui place l'effecteur en un point
# choisi :
#
# $$f^{-1}\begin{pmatrix} x_e \\ y_e \end{pmatrix} =
# \begin{pmatrix}\theta_0 \\ \vdots \\ \theta_{n-1}\end{pmatrix}.$$
#
# Pour l'aiguille de la montre, nous avions une formule. Le problème est que, dans les cas
# complexes, $f$ n'est pas bijective, et ce de deux façons.
#
# **$f$ n'est pas surjective** : $f^{-1}$ n'est pas forcément définie partout. Un point plus
# éloigné de la racine que la somme des longueurs est hors d'atteinte. Et quand une barre est
# plus longue que toutes les autres réunies, les points trop proches de la racine sont eux
# aussi hors d'atteinte : l'**espace de travail** atteignable est alors un anneau, troué en
# son milieu. Sur la figure 5, la cible $t$ ne peut être atteinte par l'effecteur $e$.

# %%
figure_5()

# %% [markdown] translates="60c97f430b86"
# Ici, la première barre est plus longue que les deux autres réunies, et la cible $t$ est
# proche de la racine : elle est dans le trou de l'anneau. L'effecteur $e$ s'en
# approche au plus près dans la pose repliée ci-dessous.

# %%
figure_5(lengths=(1.6, 0.5, 0.4), target=(-0.45, 0.25))

# %% [markdown] translates="59f06dbebe8a"
# **$f$ n'est pas injective** : plusieurs combinaisons d'angles peuvent amener l'effecteur au
# même point. Sur la figure 6, dessinée avec **votre** `forward_kinematics_2d`, une pose
# « coude en haut » et une pose « coude en bas » de la même chaîne atteignent le même point.

# %%
figure_6(forward_kinematics_2d)

# %% [markdown] translates="c450c2ebd9d7"
# ### Exercice 2.2 — l'espace de travail (réponse écrite)
#
# Une chaîne a des barres de longueurs 3, 1 et 0,5, et sa racine à l'origine. Quelles sont la
# plus petite et la plus grande distance à la racine que son effecteur peut atteindre ? Le
# point $(1\,; 0)$ est-il atteignable ? Et le point $(3\,; 3)$ ? Expliquez comment vous avez
# trouvé vos réponses.

# %% [markdown] translates="120e3372adc4"
# **Votre réponse :**
#
# ### BEGIN SOLUTION
# La plus grande distance est celle de la chaîne tendue : 3 + 1 + 0,5 = **4,5**. La barre de
# longueur 3 est plus longue que les deux autres réunies (1 + 0,5 = 1,5) : même en les
# repliant complètement le long d'elle, l'effecteur reste à au moins 3 − 1,5 = **1,5** de la
# racine. L'espace de travail est l'anneau $1{,}5 \le \|\overrightarrow{p_0 p_e}\| \le 4{,}5$ :
# $(1\,; 0)$, à distance 1, n'est **pas atteignable** (il est dans le trou), et $(3\,; 3)$, à
# distance $3\sqrt 2 \approx 4{,}24$, **est atteignable**.
# ### END SOLUTION

# %% [markdown] translates="b78de6292a5d"
# ## Ce que nous avons vu
#
# - Une chaîne, ce sont $n$ barres $c_i$, $n$ articulations $q_0 \dots q_{n-1}$ (la racine
#   $q_0$ en premier) et un effecteur $e$.
# - La cinématique directe additionne les angles relatifs le long de la chaîne : c'est facile.
# - La cinématique inverse peut n'avoir aucune solution (hors de l'espace de travail) ou en
#   avoir plusieurs (coude en haut, coude en bas). Quand une chaîne devient complexe, écrire
#   $f^{-1}$ sous forme de formule devient difficile, voire impossible.
#
# C'est pour cela que des méthodes numériques ont été mises au point pour calculer $f^{-1}$,
# comme celle du prochain notebook : **03 · CCD en 2D**.
