"""The first watch has no "Set the watch" row: it appears only with a clock_inverse."""

import ipywidgets
import numpy as np
import pytest

from ccd.messages import say, speaking
from ccd.scenes import WatchScene


def clock_forward(theta):
    return np.array([np.cos(theta), np.sin(theta)])


def clock_inverse(x, y):
    return float(np.arccos(x) * (1 if y >= 0 else -1))


def widgets_in(widget) -> list:
    """`widget` and every widget inside it."""
    inside = getattr(widget, "children", ())
    return [widget, *(w for child in inside for w in widgets_in(child))]


def buttons(scene) -> list[str]:
    return [w.description for w in widgets_in(scene) if isinstance(w, ipywidgets.Button)]


@pytest.mark.parametrize("language", ["en", "fr"])
def test_the_first_watch_shows_no_set_the_watch_button(language):
    with speaking(language):
        first = WatchScene(clock_forward)
        second = WatchScene(clock_forward, clock_inverse)
        set_words = say("scenes.watch.button_set")
    assert set_words not in buttons(first)
    assert not any(isinstance(w, ipywidgets.BoundedIntText) for w in widgets_in(first))
    assert set_words in buttons(second)


def test_the_button_the_second_watch_shows_sets_it():
    watch = WatchScene(clock_forward, clock_inverse)
    button = next(w for w in widgets_in(watch) if isinstance(w, ipywidgets.Button)
                  and w.description == say("scenes.watch.button_set"))
    hours, minutes = [w for w in widgets_in(watch) if isinstance(w, ipywidgets.BoundedIntText)]
    hours.value, minutes.value = 2, 30
    button.click()
    assert watch.reading.minutes == 30 and watch.error is None and watch.message


@pytest.mark.parametrize("language", ["en", "fr"])
def test_the_first_watch_s_hint_offers_the_slider_only(language):
    with speaking(language):
        first = WatchScene(clock_forward)
        second = WatchScene(clock_forward, clock_inverse)
        slider_only, with_set = say("scenes.hint.watch_slider"), say("scenes.hint.watch")
    assert first.canvas.config["texts"] == {"hint": slider_only}
    assert second.canvas.config["texts"] == {"hint": with_set}
