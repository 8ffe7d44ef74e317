# %% [markdown] translates="41883337a87f"
# # 0 · Pour commencer
#
# Bienvenue dans ce cours de **cinématique inverse** *(inverse kinematics)* avec
# l'algorithme **CCD** (*Cyclic Coordinate Descent*). Dans les jeux vidéo et en animation,
# le bras d'un personnage doit attraper une poignée de porte, un pied doit se poser sur une
# marche : on sait où doit aller l'extrémité du membre, et l'on cherche les angles de ses
# articulations qui l'y amènent. C'est le problème de la cinématique inverse, et CCD est
# l'une des méthodes les plus simples et les plus utilisées pour le résoudre.
#
# Ce cours adapte une séance de TP écrite pour le moteur Unity (Steve Tonneau, IRISA). Il
# demande des mathématiques de niveau lycée (cosinus, sinus, vecteurs) et un peu de Python.
#
# ## Les notebooks
#
# | notebook | ce que vous apprenez | ce que vous écrivez | durée |
# |---|---|---|---|
# | **00 · Pour commencer** | comment les notebooks fonctionnent | rien | environ 10 min |
# | **01 · L'aiguille de la montre** | cinématique directe et inverse d'une seule barre | `clock_forward`, `clock_inverse` | environ 40 min |
# | **02 · Chaînes cinématiques en 2D** | barres, articulations, angles ; points atteignables | `forward_kinematics_2d` | environ 35 min |
# | **03 · CCD en 2D** | l'algorithme CCD, une scène interactive | `compute_angle_2d`, `ccd_step_2d` | environ 1 h 15 |
# | **04 · CCD en 3D** | une seule rotation autour d'un axe $\vec u = \vec a \wedge \vec b$ | `compute_rotation_3d`, `ccd_step_3d` | environ 1 h |
# | **05 · Au-delà de la séance** (facultatif) | à quelle vitesse et où CCD converge, les butées articulaires, deux autres méthodes | `ccd_step_2d_limited` | environ 1 h 30 |
#
# Les notebooks 00 à 04 sont la séance de TP : environ 3 h 40 en tout, dans les 3 à 4 heures de
# la séance. Les durées sont des estimations pour une première lecture ; les vôtres peuvent
# être différentes. Le notebook 05 va au-delà de la séance : il est facultatif, pour après.
#
# Les exercices sont numérotés par notebook : l'exercice 3.2 est le deuxième exercice du
# notebook 03. Certains demandent une fonction, d'autres une réponse rédigée (dans la
# cellule *Votre réponse*), d'autres encore vous font essayer une scène interactive. Quand un
# exercice reprend l'une des questions numérotées de la séance de TP, son titre l'indique,
# par exemple *(séance, question 2)*.
#
# Faites les notebooks 01 à 04 dans l'ordre : chacun s'appuie sur les idées du précédent,
# et les notebooks 04 et 05 reprennent les fonctions 2D que vous avez écrites dans le
# notebook 03.

# %% [markdown] translates="7a841cd48d21"
# ## Comment marche chaque notebook : lire, compléter, vérifier, jouer
#
# 1. **Lisez** les explications et les figures, de haut en bas. Exécutez chaque cellule
#    avec **Maj + Entrée** (ou le bouton ▶).
# 2. **Complétez** les squelettes de fonctions. Ils ressemblent à ceci :
#
#    ```python
#    def clock_forward(theta):
#        # VOTRE CODE ICI
#        raise NotImplementedError()
#    ```
#
#    Remplacez les deux lignes sous le `def` par votre code, puis **exécutez la cellule** :
#    Python ne connaît la nouvelle version de votre fonction qu'une fois sa cellule
#    exécutée.
# 3. **Vérifiez** : la cellule qui suit chaque fonction appelle `check(...)` sur elle. Elle
#    essaie votre fonction sur des exemples du cours et sur de nombreux cas aléatoires, et
#    affiche ✔ ou ✘ pour chacun ; pour un ✘, elle montre l'entrée, ce qui était attendu, ce
#    que votre fonction a renvoyé, et un indice sur l'erreur probable. Corrigez, exécutez à
#    nouveau la cellule de votre fonction, puis celle de la vérification.
# 4. **Jouez** : les scènes interactives utilisent *vos* fonctions. Les curseurs et le
#    clavier déplacent la cible, et votre code fait suivre la chaîne, image après image.
#
# La première cellule de code de chaque notebook indique dans quelle langue parlent les
# vérifications, les scènes et les figures : ici `use_language("fr")`. (L'édition anglaise
# du cours dit `use_language("en")`.)
#
# Voyons une vérification sur une fonction qui n'est pas encore écrite : elle le signale
# simplement, sans message d'erreur.

# %%
from ccd import check, use_language

use_language("fr")  # la langue des vérifications, des scènes et des figures


def clock_forward(theta):
    # VOTRE CODE ICI  (vous l'écrirez dans le notebook 01)
    raise NotImplementedError()


check(clock_forward)

# %% [markdown] translates="a7aa46b66aad"
# ## Les scènes interactives et le clavier
#
# La séance de TP dans Unity avait un script, `TargetController.cs`, qui déplaçait la
# cible (un cube) au clavier, et une méthode `Update()` appelée une fois par image. Les
# scènes interactives de ce cours font de même dans le notebook :
#
# | vous faites | ce qui se passe |
# |---|---|
# | placer le pointeur sur la scène, ou cliquer dessus | la scène écoute le clavier : un contour bleu le montre (avant cela, les flèches déplacent la sélection de JupyterLab d'une cellule à l'autre, et une étiquette sur la scène le rappelle) ; Échap, ou un clic hors de la scène, rend les touches à JupyterLab |
# | ← → | la cible se déplace le long de $\vec{Ox}$ |
# | ↑ ↓ | la cible se déplace le long de $\vec{Oy}$ |
# | V, B | la cible se déplace le long de $\vec{Oz}$ (scène 3D) |
# | faire glisser les curseurs *cible x*, *cible y*, *cible z* | la cible va à la valeur choisie |
# | faire glisser la souris (scène 3D) | fait tourner la vue autour de la chaîne |
#
# **Lecture / Pause** lance et arrête la boucle des images : à chaque image, votre pas de
# CCD est appelé une fois. **Réinitialiser** remet la chaîne droite. Les affichages donnent
# la distance $\|\overrightarrow{p_e p_t}\|$ de l'effecteur $e$ à la cible $t$ et le nombre
# d'images.
#
# Si votre fonction lève une erreur pendant la lecture d'une scène, la scène se met en pause
# et affiche l'erreur, avec la ligne de *votre* code où elle s'est produite. Corrigez la
# fonction, exécutez sa cellule et appuyez de nouveau sur **Lecture** : la scène prend
# votre nouvelle version.

# %% [markdown] translates="21b97873875f"
# ## Quand quelque chose ne va pas
#
# (Les menus sont cités ici dans l'anglais de JupyterLab, sa langue par défaut.)
#
# - **Une cellule semble bloquée** (`[*]` à côté d'elle) : *Kernel → Interrupt Kernel*.
# - **Des résultats étranges après de nombreuses modifications** : *Kernel → Restart Kernel
#   and Run All Cells…* repart d'un état propre avec votre code actuel.
# - **Enregistrez votre travail** avec *File → Save Notebook* (Ctrl + S), sous le nom du
#   notebook lui-même : les notebooks 04 et 05 lisent vos fonctions 2D dans le fichier
#   `03_ccd_2d.ipynb`.
# - **Vous voulez retrouver le notebook d'origine** : le dossier distribué par votre
#   enseignant contient une copie neuve de chaque notebook.
# - **Une vérification échoue et vous ne voyez pas pourquoi** : lisez l'indice, puis
#   essayez votre fonction à la main dans une nouvelle cellule, sur l'entrée que montre la
#   vérification.
#
# À vous de jouer : ouvrez **01 · L'aiguille de la montre**.
