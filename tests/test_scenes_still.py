"""The still picture of a widget, for the renderings that cannot draw widgets (nbgrader's
feedback page, nbconvert's HTML, a forge): in the output's HTML, above the notice, and as
``image/png`` (tests/test_teacher_kit.py looks at a real feedback page in Chromium)."""

from __future__ import annotations

import base64
import io

import numpy as np
import pytest
from matplotlib.image import imread

from ccd.offline import notice_html
from ccd.replay import replay_figure_9
from ccd.scenes import ChainScene2D, ChainScene3D, TeachPanel
from ccd.scenes.still import chain_picture
from ccd.solvers.ccd import ccd_step_2d, ccd_step_3d


def forward_kinematics_2d(lengths, thetas):
    angles = np.cumsum(thetas)
    steps = np.column_stack([np.cos(angles), np.sin(angles)]) * np.asarray(lengths)[:, None]
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def bundle_of(widget) -> dict:
    bundle = widget._repr_mimebundle_()
    return bundle[0] if isinstance(bundle, tuple) else bundle


def pixels(png: bytes) -> np.ndarray:
    return imread(io.BytesIO(png))


@pytest.mark.parametrize("make", [lambda: ChainScene2D(ccd_step_2d, play=False),
                                  lambda: ChainScene3D(ccd_step_3d, play=False),
                                  replay_figure_9,
                                  lambda: TeachPanel(forward_kinematics_2d, [1.0, 0.5])],
                         ids=["2d", "3d", "replay", "teach"])
def test_the_bundle_holds_the_picture_as_html_above_the_notice_and_as_png(make):
    widget = make()
    data = bundle_of(widget)
    png = widget.offline_picture()
    assert base64.b64decode(data["image/png"]) == png
    encoded = base64.b64encode(png).decode("ascii")
    assert data["text/html"].startswith(f'<div class="ccd-still"><img src="data:image/png;'
                                        f'base64,{encoded}"')
    assert data["text/html"].endswith(notice_html(widget.offline_name) + "</div>")
    assert "application/vnd.jupyter.widget-view+json" in data  # live, the widget itself


def test_the_scenes_picture_is_the_chain_as_it_stands():
    scene = ChainScene2D(ccd_step_2d, play=False)
    before = scene.offline_picture()
    scene.step()
    assert scene.offline_picture() != before


def test_the_picture_holds_the_chain_and_the_target_in_their_colours():
    from matplotlib.colors import to_rgb

    from ccd.palette import PALETTE

    image = pixels(chain_picture([[0, 0], [1, 0], [1, 1]], [2.0, 2.0]))[..., :3]
    for colour in (PALETTE.target, PALETTE.bar):
        assert (np.abs(image - to_rgb(colour)).max(axis=-1) < 0.05).sum() > 20, colour


def test_a_picture_that_cannot_be_drawn_leaves_the_notice_alone(monkeypatch):
    scene = ChainScene2D(ccd_step_2d, play=False)
    monkeypatch.setattr(type(scene), "offline_picture", lambda self: 1 / 0)
    data = bundle_of(scene)
    assert data["text/html"] == notice_html(scene.offline_name) and "image/png" not in data


def test_a_panel_whose_function_drew_nothing_shows_its_notice_alone():
    def forward_kinematics_2d(lengths, thetas):
        raise NotImplementedError()

    panel = TeachPanel(forward_kinematics_2d, [1.0])
    data = bundle_of(panel)
    assert data["text/html"] == notice_html(panel.offline_name) and "image/png" not in data
