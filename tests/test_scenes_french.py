"""The live scenes in French: every word they show, made after ``use_language("fr")``.

Buttons, tooltips, sliders, readouts, the hint lines sent to the browser, the banners and
the offline notice: French, with no English word left (``english_left``). The English
edition is the other tests' (unchanged).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import ccd.scenes
from ccd.chain import Chain
from ccd.messages import say, speaking
from ccd.offline import RUN_ALL_MENU, notice_html
from ccd.scenes import (
    ChainScene2D,
    ChainScene3D,
    LimitsScene2D,
    RaceScene2D,
    TeachPanel,
    WatchScene,
)
from ccd.scenes.base import scene_texts
from ccd.scenes.chain_controls import play_labels
from ccd.scenes.race import _frames
from ccd.scenes.returns import as_points, as_theta, as_tip
from ccd.scenes.stuck import STUCK_FRAMES
from ccd.scenes.verify import LockedChain, chain_problem
from ccd.scenes.watch import set_row_words
from ccd.solvers.ccd import ccd_step_2d
from ccd.values import read_array, read_number

SCENE_JS = Path(ccd.scenes.__file__).parent / "static" / "scene.js"


def ccd_step_3d(chain, target, joint):
    chain.rotate_around(joint, 0.01, (0.0, 0.0, 1.0))


def ccd_step_2d_limited(chain, target, joint, lower, upper):
    chain.rotate_around(joint, 0.01)  # within the limits (±π/3 by default)


def unwritten(chain, target, joint, *limits):
    raise NotImplementedError


def raises(chain, target, joint, *limits):
    return 1 / 0


def loops(chain, target, joint, *limits):
    while True:
        pass


def breaks_the_root(chain, target, joint, *limits):
    chain._points[0] = np.nan  # casse la chaîne


def turns_too_far(chain, target, joint, lower, upper):
    chain.rotate_around(joint, 1.0)


def clock_forward(theta):
    return np.array([np.cos(theta), np.sin(theta)])


def clock_inverse(x, y):
    return math.acos(x) * (-1 if y < 0 else 1)


def fk(lengths, thetas):
    angles = np.cumsum(thetas)
    bars = np.c_[np.cos(angles), np.sin(angles)] * np.asarray(lengths)[:, None]
    return np.vstack([[0.0, 0.0], np.cumsum(bars, axis=0)])


def widgets_of(box) -> list:
    """Every widget inside `box`, depth first."""
    found = []
    for child in getattr(box, "children", ()):
        found.append(child)
        found.extend(widgets_of(child))
    return found


def labels(scene) -> dict[str, str]:
    """The description of each button, slider and box of the scene, by its description."""
    return {w.description: getattr(w, "tooltip", None) or "" for w in widgets_of(scene)
            if getattr(w, "description", "")}


def words_shown(scene) -> list[str]:
    """Every text of the scene: labels, tooltips, hint lines, readouts, banner, race rows."""
    frame = scene.canvas.frame
    texts = [text for pair in labels(scene).items() for text in pair if text]
    texts += list(scene.canvas.config["texts"].values()) + list(frame.get("lines", []))
    texts += [racer["text"] for racer in frame.get("racers", [])]
    return texts + [frame.get("error", ""), repr(scene).replace(RUN_ALL_MENU, "")]


CHAIN_SCENES = [
    (lambda: ChainScene2D(ccd_step_2d, play=False), "chain2d", "xy"),
    (lambda: ChainScene3D(ccd_step_3d, play=False), "chain3d", "xyz"),
    (lambda: RaceScene2D(ccd_step_2d, play=False), "race", "xy"),
    (lambda: LimitsScene2D(ccd_step_2d_limited, play=False), "limits", "xy"),
]


# ------------------------------------------------------------------ buttons, sliders, hints
@pytest.mark.parametrize("make, kind, axes", CHAIN_SCENES, ids=[c[1] for c in CHAIN_SCENES])
def test_a_chain_scene_made_in_french_has_french_buttons_sliders_and_hints(
        make, kind, axes, french, english_left):
    scene = make()
    scene.step()
    shown = labels(scene)
    assert shown["Lecture"] == "Lecture / Pause"
    assert shown["Une image"] == "pause, puis une image\u202f: un appel de la fonction de pas"
    assert shown["Réinitialiser"] == "chaîne droite, compteur d'images à 0"
    assert [s.description for s in scene.sliders] == [f"cible {axis}" for axis in axes]
    texts = scene.canvas.config["texts"]
    assert texts == scene_texts(kind) and "la cible" in texts["hint"]
    assert "unfocused" in texts and "away" in texts  # every chain scene is driven by keys
    assert "image 1" in scene.canvas.frame["lines"]
    assert [(text, english_left(text)) for text in words_shown(scene) if english_left(text)] == []


def test_the_play_button_reads_lecture_then_pause(french):
    scene = ChainScene2D(ccd_step_2d, play=False)
    assert play_labels() == ("Lecture", "Pause")
    labels_of = lambda: set(labels(scene))  # noqa: E731
    assert "Lecture" in labels_of() and "Pause" not in labels_of()
    scene.play()
    assert "Pause" in labels_of() and "Lecture" not in labels_of()
    scene.pause()
    assert "Lecture" in labels_of()


@pytest.mark.parametrize("kind, says", [
    ("chain2d", "placez le pointeur sur la scène, ou cliquez dessus, pour déplacer la cible"),
    ("chain3d", "V / B le long de Oz"),
    ("teach", "déplacez les curseurs θ_i"),
    ("watch", "réglez la montre à une heure"),
    ("race", "trois solveurs la poursuivent"),
    ("limits", "arcs\u202f: les butées des articulations"),
])
def test_every_hint_line_is_french(kind, says, french, english_left):
    texts = scene_texts(kind)
    assert says in " ".join(texts.values())
    assert [english_left(text) for text in texts.values()] == [[]] * len(texts)


def test_a_scene_made_in_english_keeps_its_english_hints():
    scene = ChainScene2D(ccd_step_2d, play=False)
    assert scene.canvas.config["texts"]["hint"].startswith("← ↑ → ↓ move the target")
    with speaking("fr"):
        french = ChainScene2D(ccd_step_2d, play=False)
    assert french.canvas.config["texts"]["hint"].startswith("← ↑ → ↓ déplacent la cible")


def literals(source: str) -> list[str]:
    """The string literals of a JavaScript source, its comments set aside."""
    code = re.sub(r"//[^\n]*", "", source)
    return [a or b or c for a, b, c in re.findall(r'"([^"\n]*)"|`([^`]*)`|\'([^\'\n]*)\'', code)]


def sentence(text: str) -> bool:
    """Whether `text` reads as words: three words or more, spaces between them."""
    return sum(bool(re.fullmatch(r"[A-Za-zÀ-ÿ']+", token)) for token in text.split()) >= 3


def test_scene_js_holds_no_sentence():
    sentences = [text for text in literals(SCENE_JS.read_text(encoding="utf-8"))
                 if sentence(text)]
    assert sentences == []
    assert "hint:" not in SCENE_JS.read_text(encoding="utf-8")


def test_the_literal_finder_finds_a_sentence():
    assert literals('const a = "move the target"; // not "this one"') == ["move the target"]
    assert sentence("move the target") and not sentence('"DejaVu Sans", Arial, sans-serif')


# ------------------------------------------------------------------ banners
@pytest.mark.parametrize("make", [
    lambda step: ChainScene2D(step, play=False),
    lambda step: ChainScene3D(step, play=False),
    lambda step: RaceScene2D(step, play=False),
    lambda step: LimitsScene2D(step, play=False),
], ids=["chain2d", "chain3d", "race", "limits"])
@pytest.mark.parametrize("step, says", [
    (unwritten, "unwritten n'est pas encore écrite\u202f: écrivez-la dans sa cellule, exécutez la "
                "cellule, puis réessayez."),
    (raises, "raises a levé ZeroDivisionError: division by zero à la ligne "),
    (loops, "loops a dépassé son temps limite et a été arrêtée (une boucle sans fin\u202f?) à la "
            "ligne "),
    (breaks_the_root, "breaks_the_root a cassé la chaîne\u202f: la racine q_0 vaut NaN ou "
                      "l'infini. La scène montre la chaîne telle qu'elle était avant cette "
                      "image. À la ligne "),
], ids=["unwritten", "raises", "loops", "breaks"])
def test_a_failing_step_gets_a_french_banner(make, step, says, french, english_left):
    scene = make(step)
    scene.step()
    assert not scene.playing and scene.banner.startswith(says)
    assert scene.canvas.frame["error"] == scene.banner and english_left(scene.banner) == []


def test_a_step_past_its_limits_gets_a_french_banner(french, english_left):
    scene = LimitsScene2D(turns_too_far, (1.0, 1.0), [-0.5, -0.5], [0.5, 0.5], play=False)
    scene.step()
    assert scene.banner == ("turns_too_far a laissé θ_1 = 1 sortir de ses butées [-0,5, 0,5]. "
                            "La scène montre la chaîne telle qu'elle était avant cette image.")
    assert english_left(scene.banner) == []


def test_an_unexpected_problem_is_said_in_french(french, english_left):
    scene = ChainScene2D(ccd_step_2d, play=False)

    def broken_send(content, buffers=None):
        raise RuntimeError("canal fermé")

    scene.canvas.receive({"type": "view", "open": True, "id": "test"})
    scene.canvas.send = broken_send
    scene.press("up")
    assert scene.banner == ("la scène a rencontré un problème inattendu\u202f: "
                            "RuntimeError: canal fermé")
    assert scene.error.function == "la scène" and english_left(scene.banner) == []


@pytest.mark.parametrize("break_it, says", [
    (lambda c: c._points.__setitem__(2, np.nan), "l'effecteur e vaut NaN ou l'infini"),
    (lambda c: c._points.__setitem__(1, np.nan), "l'articulation q_1 vaut NaN ou l'infini"),
    (lambda c: c._points.__iadd__(1.0), "la racine q_0 a bougé en [1.0, 1.0]\u202f: elle doit "
                                        "rester fixe"),
    (lambda c: c._points.__setitem__(2, [3.0, 0.0]), "la barre c_1 a pour longueur 2,000 au "
                                                     "lieu de 1,000\u202f: une rotation garde la "
                                                     "longueur de chaque barre"),
    (lambda c: c._lengths.__imul__(2), "ses longueurs de barres disent que la barre c_0 a pour "
                                       "longueur 2,000 au lieu de 1,000"),
    (lambda c: c._directions.__setitem__(0, 0.0), "les directions de ses barres ne "
                                                  "correspondent plus à ses points"),
    (lambda c: setattr(c, "_points", "n'importe quoi"), "les points de la chaîne ne sont plus "
                                                        "des nombres"),
    (lambda c: setattr(c, "_points", np.zeros((2, 2))), "la chaîne n'a plus 2 barres en 2D"),
])
def test_what_broke_a_chain_is_said_in_french(break_it, says, french, english_left):
    chain = Chain.straight([1.0, 1.0])
    break_it(chain)
    problem = chain_problem(chain, np.array([1.0, 1.0]), np.zeros(2))
    assert problem.startswith(says) and english_left(problem) == []


def test_the_locked_chain_refuses_in_french(french, english_left):
    chain = LockedChain.of(Chain.straight([1.0]))
    with pytest.raises(AttributeError) as refused:
        chain._points = np.zeros((2, 2))
    assert str(refused.value).startswith(
        "chain._points appartient à la chaîne\u202f: un pas de CCD")
    assert "se contente de faire tourner des articulations" in str(refused.value)
    assert english_left(str(refused.value)) == []


def test_a_stuck_chain_is_said_in_french(french, english_left):
    scene = ChainScene2D(ccd_step_2d, lengths=(1.0, 0.8), target=(0.7, 0.0), play=False)
    scene.chain = Chain.from_points([(0.0, 0.0), (1.0, 0.0), (0.2, 0.0)])  # folded flat
    for _ in range(STUCK_FRAMES):
        scene.step()
    note = scene.canvas.frame["note"]
    assert note.startswith("CCD est bloqué\u00a0: vus de chaque articulation, e et t")
    assert "Déplacez la cible" in note and english_left(note) == []


# ------------------------------------------------------------------ the watch
def test_the_watch_made_in_french_speaks_french(french, english_left):
    watch = WatchScene(clock_forward, clock_inverse)
    shown = labels(watch)
    assert {"θ", "régler à", "h", "Régler la montre"} <= set(shown)
    assert set_row_words() == ("régler à", "h")
    assert "la montre indique 2\u00a0h\u00a015" in watch.canvas.frame["lines"]
    assert watch.canvas.config["texts"] == {"hint": say("scenes.hint.watch")}
    watch.set_time(2, 30)
    assert watch.message == ("2\u00a0h\u00a030\u202f: l'extrémité de l'aiguille des minutes est "
                             "en (0,000\u202f; -1,000)\u202f; clock_inverse donne θ = -1,571, "
                             "et la montre indique 2\u00a0h\u00a030.")
    watch.set_time(2, 50)  # f⁻¹ gives 5π/6: the right minute hand, one hour early
    assert ("l'aiguille des minutes est bien placée, mais la montre indique "
            "1\u00a0h\u00a050 et non 2\u00a0h\u00a050\u202f: f⁻¹ ne voit que la position de "
            "l'aiguille des minutes, pas l'heure.") in watch.message
    assert "2π" not in watch.message  # θ + 2π would be exercise 1.3's answer
    assert [(text, english_left(text)) for text in words_shown(watch) + [watch.message]
            if english_left(text)] == []


def test_the_watch_says_a_wrong_minute_hand_in_french(french, english_left):
    watch = WatchScene(clock_forward, lambda x, y: 0.0)
    watch.set_time(2, 30)
    assert ("l'aiguille des minutes n'est pas en (0,000\u202f; -1,000) mais en "
            "(1,000\u202f; 0,000)") in watch.message
    assert watch.message.endswith("Vérifiez clock_inverse avec check(clock_inverse).")
    assert english_left(watch.message) == []
    alone = WatchScene(clock_forward)
    alone.set_time(2, 30)
    assert alone.message == ("donnez votre clock_inverse à WatchScene pour régler la montre à "
                             "une heure")


@pytest.mark.parametrize("forward, says", [
    (lambda theta: None, "<lambda> doit renvoyer le point (x, y), un tableau de 2 nombres\u202f; "
                         "elle a renvoyé "),
    (lambda theta: 1 / 0, "<lambda> a levé ZeroDivisionError: division by zero à "
                          "la ligne "),
    (lambda theta: loops(None, None, None), "<lambda> a dépassé son temps limite"),
])
def test_the_watch_gets_a_french_banner_when_clock_forward_fails(forward, says, french,
                                                                 english_left):
    watch = WatchScene(forward)
    assert watch.banner.startswith(says)
    reason = read_array(None, (2,)).reason  # the words of ccd.values (another catalogue)
    assert english_left(watch.banner.replace(reason, "")) == []


def test_the_watch_gets_a_french_banner_when_clock_inverse_returns_nothing(french,
                                                                           english_left):
    watch = WatchScene(clock_forward, lambda x, y: None)
    assert watch.set_time(2, 30) is None
    said = ("<lambda> doit renvoyer un angle θ en radians dans [−2π, 2π[\u202f; elle a renvoyé "
            + read_number(None).reason)
    assert watch.banner == said
    assert english_left(watch.banner.replace(read_number(None).reason, "")) == []


def test_the_watch_refuses_a_wrong_time_in_french(french):
    watch = WatchScene(clock_forward, clock_inverse)
    with pytest.raises(ValueError, match="l'heure doit être entre 1 et 12 et les minutes entre "
                                         "0 et 59\u202f; reçu\u202f: 13\u00a0h\u00a00"):
        watch.set_time(13, 0)
    with pytest.raises(ValueError, match="θ doit être dans \\[−2π, 2π\\[, reçu\u202f: 7\\.0"):
        watch.theta = 7.0


# ------------------------------------------------------------------ the teach panel
def test_the_teach_panel_made_in_french_speaks_french(french, english_left):
    panel = TeachPanel(fk, [1.0, 1.0])
    assert [s.description for s in panel.sliders] == ["θ_0", "θ_1"]
    assert panel.canvas.config["texts"] == {"hint": "déplacez les curseurs θ_i"}
    assert [(text, english_left(text)) for text in words_shown(panel) if english_left(text)] == []


@pytest.mark.parametrize("function, says", [
    (lambda lengths, thetas: None, "<lambda> doit renvoyer les 3 points q_0 … e, un tableau de "
                                   "forme (3, 2)\u202f; elle a renvoyé "),
    (lambda lengths, thetas: fk(lengths, thetas) + 1.0,
     "<lambda> doit renvoyer les 3 points q_0 … e, un tableau de forme (3, 2)\u202f; "
     "elle a renvoyé q_0 (ligne 0) en (1\u202f; 1)\u202f: la racine doit être à l'origine "
     "(0\u202f; 0)"),
    (lambda lengths, thetas: 2 * fk(lengths, thetas),
     "la barre c_0 a pour longueur 2,000, mais lengths[0] = 1,000"),
    (lambda lengths, thetas: loops(None, None, None), "<lambda> a dépassé son temps limite"),
])
def test_the_teach_panel_gets_a_french_banner(function, says, french, english_left):
    panel = TeachPanel(function, [1.0, 1.0])
    assert panel.banner.startswith(says)
    reason = read_array(None, (3, 2)).reason  # the words of ccd.values (another catalogue)
    assert english_left(panel.banner.replace(reason, "")) == []


def test_the_teach_panel_refuses_wrong_angles_in_french(french):
    with pytest.raises(ValueError, match="thetas doit contenir 2 angles finis θ_0 … θ_1"):
        TeachPanel(fk, [1.0, 1.0], thetas=[0.0])
    with pytest.raises(ValueError, match=r"chaque θ_i doit être dans \[−π, π\]"):
        TeachPanel(fk, [1.0, 1.0], thetas=[0.0, 4.0])


# ------------------------------------------------------------------ what came back, in French
def test_the_returns_helpers_speak_french(french, english_left):
    with pytest.raises(ValueError) as tip:
        as_tip([1, 2, 3], "clock_forward")
    with pytest.raises(ValueError) as theta:
        as_theta(7.0, "clock_inverse")
    with pytest.raises(ValueError) as points:
        as_points([[1, 0], [2, 0]], np.array([1.0]))
    assert str(tip.value).startswith("clock_forward doit renvoyer le point (x, y)")
    assert str(theta.value) == ("clock_inverse doit renvoyer un angle θ en radians dans "
                                "[−2π, 2π[\u202f; elle a renvoyé 7.0")
    assert str(points.value).endswith("q_0 (ligne 0) en (1\u202f; 0)\u202f: la racine doit être à "
                                      "l'origine (0\u202f; 0)")
    assert english_left(str(theta.value)) == english_left(str(points.value)) == []


# ------------------------------------------------------------------ the race
def test_the_race_reads_in_french(french, english_left):
    scene = RaceScene2D(ccd_step_2d, play=False)
    for _ in range(30):
        scene.step()
    lines = scene.canvas.frame["lines"]
    assert lines[0].startswith("CCD (le vôtre)\u202f: ") and "(cible atteinte en " in lines[1]
    assert lines[2].startswith("moindres carrés amortis\u202f: ") and lines[3].startswith("image ")
    rows = [racer["text"] for racer in scene.canvas.frame["racers"]]
    assert rows[0].startswith("CCD (le vôtre)  ") and rows[1].startswith("FABRIK  ")
    assert re.search(r"  \d+ images?$", rows[1])
    assert [text for text in lines + rows if english_left(text)] == []


def test_a_race_not_run_yet_shows_an_ellipsis():
    scene = RaceScene2D(ccd_step_2d, play=False)
    assert [racer["text"].endswith("  …") for racer in scene.canvas.frame["racers"]] == [True] * 3


def test_french_counts_zero_and_one_image_in_the_singular(french):
    assert [_frames(n) for n in (0, 1, 2)] == ["0 image", "1 image", "2 images"]


def test_english_counts_only_one_frame_in_the_singular():
    assert [_frames(n) for n in (0, 1, 2)] == ["0 frames", "1 frame", "2 frames"]


# ------------------------------------------------------------------ the joint limits
def test_wrong_limits_are_refused_in_french(french):
    with pytest.raises(ValueError, match=r"lower et upper doivent contenir chacun n = 4 angles"):
        LimitsScene2D(ccd_step_2d_limited, lower=[-1.0] * 3, upper=[1.0] * 3, play=False)
    with pytest.raises(ValueError, match=r"la chaîne part droite \(chaque θ_i = 0\)"):
        LimitsScene2D(ccd_step_2d_limited, lower=[0.1] * 4, upper=[1.0] * 4, play=False)


def test_a_step_that_is_not_a_function_is_refused_in_french(french):
    with pytest.raises(ValueError, match="step doit être la fonction du pas de CCD, par exemple "
                                         "ccd_step_3d, reçu\u202f: 42"):
        ChainScene3D(42)


# ------------------------------------------------------------------ where the scene cannot run
@pytest.mark.parametrize("make, name", [
    (lambda: ChainScene2D(ccd_step_2d, play=False), "La scène 2D interactive"),
    (lambda: ChainScene3D(ccd_step_3d, play=False), "La scène 3D interactive"),
    (lambda: WatchScene(clock_forward), "La montre interactive"),
    (lambda: TeachPanel(fk, [1.0]), "Le panneau des angles θ_i (un curseur par "
                                    "articulation)"),
    (lambda: RaceScene2D(ccd_step_2d, play=False), "La course interactive de CCD, FABRIK et des "
                                                   "moindres carrés amortis"),
    (lambda: LimitsScene2D(ccd_step_2d_limited, play=False), "La scène interactive avec butées "
                                                             "articulaires"),
])
def test_the_offline_notice_of_each_scene_is_french(make, name, french, english_left):
    scene = make()
    assert repr(scene) == (f"[{name}\u202f: exécutez le notebook (Run → Run All Cells) pour "
                           "l'essayer.]")
    html = scene._repr_mimebundle_()[0]["text/html"] if isinstance(
        scene._repr_mimebundle_(), tuple) else scene._repr_mimebundle_()["text/html"]
    assert html.endswith(notice_html(name) + ("</div>" if "ccd-still" in html else ""))
    assert "exécutez le notebook (<i>Run" in html
    assert english_left(repr(scene).replace(RUN_ALL_MENU, "")) == []


def test_a_scene_made_in_english_says_its_notice_in_the_language_it_is_shown_in():
    scene = ChainScene2D(ccd_step_2d, play=False)
    assert repr(scene).startswith("[The live 2D scene: run the notebook")
    with speaking("fr"):
        assert repr(scene).startswith("[La scène 2D interactive\u202f: exécutez le notebook")


# ------------------------------------------------------------------ said when shown
MODULES = sorted(Path(ccd.scenes.__file__).parent.glob("*.py")) + [
    Path(ccd.scenes.__file__).parents[1] / name for name in ("replay.py", "student.py",
                                                               "offline.py")]


def said_at_import(path: Path) -> list[int]:
    """The lines of `path` where ``say(...)`` runs when the module is imported (in a module
    constant, a class body, a default argument), not when a message is shown."""
    import ast

    tree = ast.parse(path.read_text(encoding="utf-8"))
    later = set()  # the nodes that run only when a function is called
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            body = node.body if isinstance(node.body, list) else [node.body]
            later.update(id(inner) for part in body for inner in ast.walk(part))
    return [node.lineno for node in ast.walk(tree) if isinstance(node, ast.Call)
            and getattr(node.func, "id", None) == "say" and id(node) not in later]


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_no_message_is_formed_at_import_time(path):
    assert said_at_import(path) == []


def test_the_import_time_finder_finds_a_constant(tmp_path):
    module = tmp_path / "frozen.py"
    module.write_text('NAME = say("x")\n\ndef f(a=say("y")):\n    return say("z")\n')
    assert said_at_import(module) == [1, 3]
