"""What a live widget shows where it cannot run: a notebook read without its kernel.

JupyterLab draws a widget only in a trusted notebook whose kernel (or saved state)
holds it; elsewhere (a teacher reading ``solutions/`` before running it, a static
viewer) it falls back on the output's other representations. By default that is
the widget's ``repr``, a wall of ``VBox(children=(...))``; :class:`OfflineNotice`
replaces it by one friendly sentence.

It imports neither ipywidgets nor anywidget: the replay (:mod:`ccd.replay`) and the
live scenes (:mod:`ccd.scenes`) both use it without loading each other.
"""

from __future__ import annotations

import html


class OfflineNotice:
    """Mixin for widgets: a short text and HTML notice instead of the raw ``repr``.

    Subclasses set `offline_notice`, e.g. ``"The live 2D scene"``.

    Examples
    --------
    >>> class Demo(OfflineNotice):
    ...     offline_notice = "The live scene"
    >>> repr(Demo())
    '[The live scene: run the notebook (Run → Run All Cells) to play with it.]'
    """

    offline_notice = "A live widget"

    def __repr__(self) -> str:
        return f"[{self.offline_notice}: run the notebook (Run → Run All Cells) to play with it.]"

    def _repr_mimebundle_(self, **kwargs):
        bundle = super()._repr_mimebundle_(**kwargs)
        data = bundle[0] if isinstance(bundle, tuple) else bundle
        data["text/html"] = (
            '<div style="border:1px dashed #9aa5b1;padding:8px 12px;color:#52606d">'
            f"▶ {html.escape(self.offline_notice)}: run the notebook "
            "(<i>Run → Run All Cells</i>) to play with it.</div>"
        )
        return bundle
