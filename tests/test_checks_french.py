"""The checks in French: every word a report shows comes from the French catalogue.

Each function of the contract is checked on typical wrong answers (a sign error, a missing
``return``, an exception, an endless loop, an unwritten function, …) with the messages in
French. The report — as text, its headline and as HTML — must hold no English word (the
student's code, the exception Python wrote and what the function printed set aside), and
find the very mistakes the English report finds.
"""

from __future__ import annotations

import html
import math
import re
import types

import numpy as np
import pytest

import ccd.checks as checks_package
from ccd import check
from ccd.checks import CHECKS, CheckReport
from ccd.checks.report import Case
from ccd.messages import catalogue, speaking


def named(name):
    """Give a wrong answer the contract's name, as the student's cell would."""
    def rename(function):
        function.__name__ = name
        return function
    return rename


def _angle(a, b):
    """The signed angle from a to b (0 for a zero vector), written here."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if min(np.linalg.norm(a), np.linalg.norm(b)) < 1e-12:
        return 0.0
    return float(np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b))


def _turn(chain, target, i, sign=1.0):
    q = chain.joint(i)
    chain.rotate_around(i, sign * _angle(chain.effector - q, np.asarray(target) - q))


def _rotation(a, b):
    """A unit axis and an angle in [0, π] turning a onto b (any axis when parallel)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if min(np.linalg.norm(a), np.linalg.norm(b)) < 1e-12:
        return np.array([0.0, 0.0, 1.0]), 0.0
    normal = np.cross(a, b)
    if np.linalg.norm(normal) <= 1e-9 * np.linalg.norm(a) * np.linalg.norm(b):
        normal = np.cross(a, np.eye(3)[int(np.argmin(np.abs(a)))])
    angle = float(np.arctan2(np.linalg.norm(np.cross(a, b)), a @ b))
    return normal / np.linalg.norm(normal), angle


def _turn_3d(chain, target, i, sign=1.0):
    q = chain.joint(i)
    axis, angle = _rotation(chain.effector - q, np.asarray(target) - q)
    chain.rotate_around(i, angle, sign * axis)


# ------------------------------------------------------------------ clock_forward
@named("clock_forward")
def forward_swapped(theta):
    return np.array([np.sin(theta), np.cos(theta)])


@named("clock_forward")
def forward_no_return(theta):
    np.array([np.cos(theta), np.sin(theta)])


@named("clock_forward")
def forward_scalar(theta):
    return np.cos(theta)


@named("clock_forward")
def forward_crashes(theta):
    return np.array([theta / 0, 0.0])


@named("clock_forward")
def forward_endless(theta):
    while True:
        theta += 1


@named("clock_forward")
def forward_chatty(theta):
    print("θ =", theta)
    return np.array([np.cos(theta), np.sin(theta)])


# ------------------------------------------------------------------ clock_inverse
def sgn(y):
    return -1.0 if y < 0 else 1.0


@named("clock_inverse")
def inverse_reversed(x, y):
    return -math.acos(x) * sgn(y)


@named("clock_inverse")
def inverse_half_circle(x, y):
    return math.acos(x)


@named("clock_inverse")
def inverse_degrees(x, y):
    return math.degrees(math.acos(x) * sgn(y))


@named("clock_inverse")
def inverse_text(x, y):
    return "pi"


@named("clock_inverse")
def inverse_complex(x, y):
    return complex(x, y)


@named("clock_inverse")
def inverse_unwritten(x, y):
    raise NotImplementedError()


# ------------------------------------------------------------------ forward_kinematics_2d
def _points(lengths, thetas):
    phis = np.cumsum(thetas)
    bars = np.column_stack([np.cos(phis), np.sin(phis)]) * np.asarray(lengths)[:, None]
    return np.vstack([np.zeros(2), np.cumsum(bars, axis=0)])


@named("forward_kinematics_2d")
def fk_not_accumulated(lengths, thetas):
    return _points(lengths, np.diff(thetas, prepend=0.0))


@named("forward_kinematics_2d")
def fk_missing_root(lengths, thetas):
    return _points(lengths, thetas)[1:]


@named("forward_kinematics_2d")
def fk_transposed(lengths, thetas):
    return _points(lengths, thetas).T


@named("forward_kinematics_2d")
def fk_effector_only(lengths, thetas):
    return _points(lengths, thetas)[-1]


@named("forward_kinematics_2d")
def fk_no_return(lengths, thetas):
    _points(lengths, thetas)


# ------------------------------------------------------------------ compute_angle_2d
@named("compute_angle_2d")
def angle_unsigned(a, b):
    cos = np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b))
    return float(np.arccos(np.clip(cos, -1.0, 1.0)))


@named("compute_angle_2d")
def angle_reversed(a, b):
    return -_angle(a, b)


@named("compute_angle_2d")
def angle_degrees(a, b):
    return math.degrees(_angle(a, b))


@named("compute_angle_2d")
def angle_not_normalised(a, b):
    return np.arccos(np.dot(a, b))


@named("compute_angle_2d")
def angle_crashes(a, b):
    return float(a[0]) / 0


# ------------------------------------------------------------------ ccd_step_2d
@named("ccd_step_2d")
def step_single(chain, target, joint):
    _turn(chain, target, joint)


@named("ccd_step_2d")
def step_wrong_sign(chain, target, joint):
    for i in range(joint, -1, -1):
        _turn(chain, target, i, sign=-1.0)


@named("ccd_step_2d")
def step_from_root(chain, target, joint):
    for i in range(joint + 1):
        _turn(chain, target, i)


@named("ccd_step_2d")
def step_seed_slip(chain, target, joint):
    _turn(chain, target, joint)
    if joint > 1:
        step_seed_slip(chain, target, joint - 1)


@named("ccd_step_2d")
def step_past_root(chain, target, joint):
    _turn(chain, target, joint)
    step_past_root(chain, target, joint - 1)


@named("ccd_step_2d")
def step_stale_effector(chain, target, joint):
    effector = chain.effector  # read once, before the sweep
    for i in range(joint, -1, -1):
        q = chain.joint(i)
        chain.rotate_around(i, _angle(effector - q, np.asarray(target) - q))


@named("ccd_step_2d")
def step_overwrites_target(chain, target, joint):
    target -= chain.joint(0)


@named("ccd_step_2d")
def step_endless(chain, target, joint):
    while True:
        _turn(chain, target, joint)


# ------------------------------------------------------------------ compute_rotation_3d
@named("compute_rotation_3d")
def rotation_reversed(a, b):
    axis, angle = _rotation(a, b)
    return -axis, angle


@named("compute_rotation_3d")
def rotation_swapped(a, b):
    axis, angle = _rotation(a, b)
    return angle, axis


@named("compute_rotation_3d")
def rotation_one_value(a, b):
    return _rotation(a, b)[0]


@named("compute_rotation_3d")
def rotation_not_unit(a, b):
    axis, angle = _rotation(a, b)
    return 2.5 * axis, angle


@named("compute_rotation_3d")
def rotation_naive(a, b):
    axis = np.cross(a, b)
    cos = np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b))
    return axis / np.linalg.norm(axis), float(np.arccos(np.clip(cos, -1, 1)))


# ------------------------------------------------------------------ ccd_step_3d
@named("ccd_step_3d")
def step_3d_single(chain, target, joint):
    _turn_3d(chain, target, joint)


@named("ccd_step_3d")
def step_3d_reversed_axis(chain, target, joint):
    for i in range(joint, -1, -1):
        _turn_3d(chain, target, i, sign=-1.0)


@named("ccd_step_3d")
def step_3d_does_nothing(chain, target, joint):
    return None


# ------------------------------------------------------------------ ccd_step_2d_limited
def _alpha(chain, target, i):
    pivot = chain.joint(i)
    return _angle(chain.effector - pivot, np.asarray(target) - pivot)


@named("ccd_step_2d_limited")
def limited_ignores_limits(chain, target, joint, lower, upper):
    for i in range(joint, -1, -1):
        chain.rotate_around(i, _alpha(chain, target, i))


@named("ccd_step_2d_limited")
def limited_on_alpha(chain, target, joint, lower, upper):
    for i in range(joint, -1, -1):
        chain.rotate_around(i, float(np.clip(_alpha(chain, target, i), lower[i], upper[i])))


@named("ccd_step_2d_limited")
def limited_root_skipped(chain, target, joint, lower, upper):
    for i in range(joint, 0, -1):
        theta = chain.thetas[i]
        chain.rotate_around(i, float(np.clip(theta + _alpha(chain, target, i), lower[i],
                                             upper[i]) - theta))


@named("ccd_step_2d_limited")
def limited_changes_limits(chain, target, joint, lower, upper):
    lower[:] = -np.pi
    upper[:] = np.pi
    for i in range(joint, -1, -1):
        chain.rotate_around(i, _alpha(chain, target, i))


# ------------------------------------------------------------------ a step and its helper
NOTEBOOK = '''
def compute_angle_2d(a, b):
    {angle}

def ccd_step_2d(chain, target, joint):
    pivot = chain.joint(joint)
    alpha = compute_angle_2d(chain.effector - pivot, np.asarray(target) - pivot)
    chain.rotate_around(joint, {turn})
    if joint > 0:
        ccd_step_2d(chain, target, joint - 1)
'''
UNSIGNED = ("return float(np.arccos(np.clip(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)), "
            "-1, 1)))")


def notebook_step(angle: str = UNSIGNED, turn: str = "alpha"):
    """The ccd_step_2d of a notebook whose compute_angle_2d is `angle` (a wrong one)."""
    namespace = {"np": np}
    exec(NOTEBOOK.format(angle=angle, turn=turn), namespace)
    return namespace["ccd_step_2d"]


WRONG = [
    forward_swapped, forward_no_return, forward_scalar, forward_crashes, forward_endless,
    forward_chatty,
    inverse_reversed, inverse_half_circle, inverse_degrees, inverse_text, inverse_complex,
    inverse_unwritten,
    fk_not_accumulated, fk_missing_root, fk_transposed, fk_effector_only, fk_no_return,
    angle_unsigned, angle_reversed, angle_degrees, angle_not_normalised, angle_crashes,
    step_single, step_wrong_sign, step_from_root, step_seed_slip, step_past_root,
    step_stale_effector, step_overwrites_target, step_endless,
    rotation_reversed, rotation_swapped, rotation_one_value, rotation_not_unit, rotation_naive,
    step_3d_single, step_3d_reversed_axis, step_3d_does_nothing,
    limited_ignores_limits, limited_on_alpha, limited_root_skipped, limited_changes_limits,
]
"""Wrong answers to every function of the contract (the mistakes of the other tests)."""


def _id(function) -> str:
    return function.__code__.co_name


def test_every_function_of_the_contract_has_wrong_answers_here():
    assert {f.__name__ for f in WRONG} == set(CHECKS)


def _not_the_checks(report: CheckReport) -> list[str]:
    """What a report shows that is not the check's own words: the student's code, the
    exception Python (or the chain) wrote, what the student's function printed."""
    theirs = []
    for result in report.cases:
        if result.error is not None:
            theirs += [result.error.exception, result.error.line]
    if report.error is not None:
        theirs += [report.error.exception, report.error.line]
    theirs += [m.group(1) for note in report.notes for m in re.finditer(r"'([^']*)'", note)]
    return sorted({text for text in theirs if text}, key=len, reverse=True)


def shown(report: CheckReport) -> dict[str, str]:
    """The texts a student sees, the student's own text set aside: the text report, the
    headline and the HTML report without its tags."""
    page = html.unescape(re.sub(r"<[^>]+>", " ", report._repr_html_()))
    texts = {"text": str(report), "headline": report.headline, "html": page}
    for theirs in _not_the_checks(report):
        texts = {kind: text.replace(theirs, " ") for kind, text in texts.items()}
        texts = {kind: text.replace(html.escape(theirs), " ") for kind, text in texts.items()}
    return texts


def mistakes(report: CheckReport) -> tuple:
    """What a report found, without its words: status, and the hint codes of each case."""
    return report.status, report.hint_codes, tuple(result.codes for result in report.cases)


@pytest.mark.parametrize("wrong", WRONG, ids=_id)
def test_a_french_report_is_all_french_and_finds_the_same_mistakes(wrong, french, english_left):
    report = check(wrong)
    for kind, text in shown(report).items():
        assert english_left(text) == [], f"{kind}:\n{text}"
    with speaking("en"):
        english = check(wrong)
    assert mistakes(report) == mistakes(english)
    assert not report.passed or report.notes


@pytest.mark.parametrize("step, note", [
    (notebook_step(), "Corrigez d'abord compute_angle_2d"),
    (notebook_step(angle="raise NotImplementedError()"), "n'est pas encore écrite"),
    (notebook_step(turn="-alpha"), "puis vérifiez de nouveau ccd_step_2d"),
], ids=["right-step-wrong-helper", "unwritten-helper", "wrong-step-wrong-helper"])
def test_a_step_with_a_wrong_helper_says_in_french_what_to_fix_first(step, note, french,
                                                                     english_left):
    report = check(step)
    assert note in report.notes[0]
    for kind, text in shown(report).items():
        assert english_left(text) == [], f"{kind}:\n{text}"


def test_the_words_around_the_cases_are_french(french):
    text = str(check(inverse_half_circle))
    assert text.startswith("✘ clock_inverse a échoué à 17 vérifications sur 37.")
    assert "\nLe plus probable : Pour y < 0, votre angle est positif" in text
    assert "    attendu : un angle θ dans [-π, π]" in text and "    obtenu :  θ = " in text
    assert "[régler la montre à 2h30 (figure 2)]" in text and "[aléatoire]" in text
    assert "indice [half_circle] : Même erreur que « Le plus probable » en haut." in text
    assert "… et 12 autres cas en échec (indices : half_circle ×12)." in text
    assert "✔ 20 autres cas réussis." in text
    page = check(inverse_half_circle)._repr_html_()
    for title in ("entrée", "attendu", "ce qui est revenu", "erreur probable"):
        assert f">{title}</th>" in page
    assert "cas réussis (cliquez pour les voir)" in page


def test_one_failing_case_is_said_in_the_singular(french):
    @named("compute_angle_2d")
    def angle_wrong_once(a, b):
        return 1.0 if list(a) == [1.0, 0.0] and list(b) == [0.0, 1.0] else _angle(a, b)

    assert check(angle_wrong_once).headline.endswith("a échoué à 1 vérification sur 44.")


@pytest.mark.parametrize("value, words", [
    (42, "mais a reçu un objet int"), ("clock_inverse", "sans guillemets"),
    (None, "qu'on ne peut pas appeler")])
def test_a_non_callable_is_told_in_french(value, words, french, english_left):
    report = check(value)
    assert report.status == "not_callable" and words in report.headline
    assert english_left(str(report)) == [] and english_left(report._repr_html_()) == []


def test_an_unknown_name_is_told_in_french(french, english_left):
    def my_angle(a, b):
        return 0.0

    report = check(my_angle)
    assert report.status == "unknown_function"
    assert "Il n'existe pas de vérification pour une fonction nommée 'my_angle'" in report.message
    assert english_left(str(report)) == []


def test_a_bug_of_the_check_itself_is_told_in_french(french, english_left, monkeypatch):
    def broken_check():
        raise RuntimeError("panne")

    monkeypatch.setitem(CHECKS, "clock_forward", broken_check)
    report = check(forward_swapped)
    assert report.status == "internal_error"
    assert "C'est un bogue du cours, pas de votre code" in report.headline
    assert english_left(report.headline.replace("RuntimeError: panne", "")) == []


def test_the_guarded_call_speaks_french(french):
    report = check(forward_endless)
    got = report.cases[0].got
    assert got.startswith("une erreur : TimeLimit: elle a dépassé son temps limite"), got
    error = report.cases[0].error
    assert error.summary.startswith("clock_forward a dépassé son temps limite")
    unwritten = check(inverse_unwritten).message
    assert "n'est pas encore écrite : écrivez-la dans sa cellule" in unwritten


# ------------------------------------------------------------------ nothing frozen in English
def test_a_case_made_in_french_is_labelled_in_french(french):
    assert Case("f(0)", (0,)).note == "aléatoire"
    with speaking("en"):
        assert Case("f(0)", (0,)).note == "random"


def _modules():
    import ccd.recording
    import ccd.sandbox
    import ccd.values

    package = [getattr(checks_package, name) for name in dir(checks_package)]
    return [m for m in package if isinstance(m, types.ModuleType)
            and m.__name__.startswith("ccd.checks")] + [ccd.values, ccd.sandbox, ccd.recording]


def _words(value) -> list[str]:
    """Every text a module-level value holds (strings, tuples, dicts, hints)."""
    if isinstance(value, str):
        return [value]
    if isinstance(value, (tuple, list, frozenset, set)):
        return [w for item in value for w in _words(item)]
    if isinstance(value, dict):
        return [w for pair in value.items() for w in _words(pair)]
    message = getattr(value, "message", None)
    return [message] if isinstance(message, str) else []


def test_no_module_holds_a_message_formed_at_import_time():
    """A sentence of the catalogue kept in a module constant would stay in the language of
    the import: every message is formed when it is shown (single words are identifiers)."""
    messages = {text for code in ("en", "fr") for text in catalogue(code).values()}
    prefixes = {text.split("{")[0] for text in messages if len(text.split("{")[0]) > 12}
    frozen = [(module.__name__, name) for module in _modules()
              for name, value in vars(module).items() if not name.startswith("__")
              for text in _words(value)
              if " " in text and (text in messages or any(text.startswith(p) for p in prefixes))]
    assert frozen == []


def test_the_catalogues_of_the_checks_hold_every_hint_of_the_package():
    """Each hint code a check can give is a key of the catalogue (no message in the code)."""
    english = catalogue("en")
    for section, codes in [
        ("checks.errors", checks_package.errors.ERROR_HINTS),
        ("checks.limits", checks_package.limits.HINTS),
    ]:
        assert all(f"{section}.{code}" in english for code in codes)
