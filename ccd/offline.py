"""What a live widget shows where it cannot run: a notebook read without its kernel.

JupyterLab draws a widget only in a trusted notebook whose kernel (or saved state)
holds it. Elsewhere it shows something else, and each case gets the same calm notice,
"▶ The live 2D scene: run the cell to play with it":

- a notebook never run here (a teacher reading ``solutions/``, a static viewer) falls
  back on the output's other representations: by default the widget's ``repr``, a wall
  of ``VBox(children=(...))``; :class:`OfflineNotice` gives its HTML and text instead;
- a notebook the student ran, saved and opens again later (a new kernel, which never
  heard of the widget) is trusted, so JupyterLab tries the widget and writes "Error
  displaying widget: model not found" in its place. Just before the widget, a tiny
  HTML output (empty to the eye) carries a script that, in that case only, puts the
  notice in place of the error. Live, it does nothing.

- a static rendering (nbgrader's feedback page, nbconvert's HTML, a notebook viewed on a
  forge) has no widget code at all: it shows the output's HTML, which is the picture of
  the widget as it stood when the cell ran (:meth:`OfflineNotice.offline_picture`, a PNG
  also given as ``image/png``) above the notice. A widget without a picture shows the
  notice alone.

It imports neither ipywidgets nor anywidget: the replay (:mod:`ccd.replay`) and the
live scenes (:mod:`ccd.scenes`) both use it without loading each other. Its one sentence
is the message ``student.offline.notice`` (:func:`notice_text`), in the notebook's language.
"""

from __future__ import annotations

import base64
import html
import json

from .messages import say
from .palette import PALETTE

#: JupyterLab's menu that runs every cell (its own words: JupyterLab speaks English).
RUN_ALL_MENU = "Run → Run All Cells"
NOTICE_STYLE = (f"border:1px dashed {PALETTE.notice_edge};padding:8px 12px;"
                f"color:{PALETTE.notice_text}")
#: The text JupyterLab's widget manager writes where a saved widget has no model.
MISSING_MODEL = "Error displaying widget"
#: How long (ms) the script watches the widget's output for that text.
WATCH_MS = 120_000

_REVIVE = """<div class="ccd-offline-revive" hidden></div><script>
(function () {
  const me = document.currentScript;
  const child = me && me.closest('.jp-OutputArea-child');
  const next = child && child.nextElementSibling;
  if (me) me.remove();  // its text is not for the eyes (nor for a search of the page)
  if (!next) return;
  const notice = %(notice)s, missing = %(missing)s;
  const revive = () => {
    next.querySelectorAll('.jupyter-widgets').forEach(output => {
      if (output.textContent.trim().startsWith(missing)) {
        output.innerHTML = notice;
        output.classList.add('ccd-offline');
      }
    });
  };
  const watch = new MutationObserver(revive);
  watch.observe(next, {childList: true, subtree: true, characterData: true});
  revive();
  setTimeout(() => watch.disconnect(), %(watch_ms)d);
})();
</script>"""


def notice_text(name: str) -> str:
    """The notice of the widget called `name`, as text.

    Examples
    --------
    >>> notice_text("The live scene")
    '[The live scene: run the notebook (Run → Run All Cells) to play with it.]'
    """
    return "[" + say("student.offline.notice", name=name, menu=RUN_ALL_MENU) + "]"


def notice_html(name: str) -> str:
    """The calm HTML notice of the widget called `name`.

    Examples
    --------
    >>> "run the notebook (<i>Run" in notice_html("The live scene")
    True
    """
    text = say("student.offline.notice", name=html.escape(name),
               menu=f"<i>{html.escape(RUN_ALL_MENU)}</i>")
    return f'<div style="{NOTICE_STYLE}">▶ {text}</div>'


def still_html(name: str, picture: bytes | None) -> str:
    """The HTML of a widget where no widget can be drawn: its `picture` (a PNG, as it stood
    when the cell ran) above its notice, or the notice alone when there is no picture.

    Examples
    --------
    >>> still_html("The live scene", None) == notice_html("The live scene")
    True
    >>> still_html("The live scene", b"PNG").startswith('<div class="ccd-still"><img src="data:')
    True
    """
    if not picture:
        return notice_html(name)
    source = "data:image/png;base64," + base64.b64encode(picture).decode("ascii")
    alt = html.escape(say("student.offline.still", name=name), quote=True)
    return (f'<div class="ccd-still"><img src="{source}" alt="{alt}" '
            f'style="max-width:100%">{notice_html(name)}</div>')


def revive_html(name: str) -> str:
    """The HTML output shown just before a widget: nothing visible, and a script that
    replaces JupyterLab's "model not found" error by :func:`notice_html` when the notebook
    is opened again without the widget's kernel."""
    return _REVIVE % {"notice": json.dumps(notice_html(name)),
                      "missing": json.dumps(MISSING_MODEL), "watch_ms": WATCH_MS}


class OfflineNotice:
    """Mixin for widgets: a calm notice wherever the widget cannot be drawn.

    Subclasses set `offline_name_key` to the key of their name in the catalogue of messages,
    e.g. ``"scenes.offline.chain2d"`` ("The live 2D scene"): the name is said when the
    notice is shown, in the notebook's language.

    Examples
    --------
    >>> class Demo(OfflineNotice):
    ...     offline_name_key = "scenes.offline.chain2d"
    >>> repr(Demo())
    '[The live 2D scene: run the notebook (Run → Run All Cells) to play with it.]'
    """

    offline_name_key = "student.offline.widget"

    @property
    def offline_name(self) -> str:
        """The widget's name in its notice, in the notebook's language."""
        return say(self.offline_name_key)

    def offline_picture(self) -> bytes | None:
        """The widget as it stands, as a PNG, for the renderings that cannot draw it
        (subclasses; None: the notice alone)."""
        return None

    def _still_picture(self) -> bytes | None:
        """:meth:`offline_picture`, or None when drawing it failed: a picture never stops
        the widget from being shown."""
        try:
            return self.offline_picture()
        except Exception:  # the live widget matters more than its still picture
            return None

    def __repr__(self) -> str:
        return notice_text(self.offline_name)

    def _repr_mimebundle_(self, **kwargs):
        bundle = super()._repr_mimebundle_(**kwargs)
        data = bundle[0] if isinstance(bundle, tuple) else bundle
        picture = self._still_picture()
        data["text/html"] = still_html(self.offline_name, picture)
        if picture:
            data["image/png"] = base64.b64encode(picture).decode("ascii")
        return bundle

    def _ipython_display_(self) -> None:
        """Display the widget after its :func:`revive_html` (IPython calls this)."""
        from IPython.display import display

        display({"text/html": revive_html(self.offline_name)}, raw=True)
        bundle = self._repr_mimebundle_()
        data, metadata = bundle if isinstance(bundle, tuple) else (bundle, {})
        display(data, metadata=metadata, raw=True)
