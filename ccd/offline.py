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

It imports neither ipywidgets nor anywidget: the replay (:mod:`ccd.replay`) and the
live scenes (:mod:`ccd.scenes`) both use it without loading each other. Every sentence
it shows is in :data:`NOTICE`.
"""

from __future__ import annotations

import html
import json

#: The notice, with the widget's name in ``{name}``: text, then HTML.
NOTICE = ("[{name}: run the notebook (Run → Run All Cells) to play with it.]",
          "▶ {name}: run the notebook (<i>Run → Run All Cells</i>) to play with it.")
NOTICE_STYLE = "border:1px dashed #9aa5b1;padding:8px 12px;color:#52606d"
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


def notice_html(name: str) -> str:
    """The calm HTML notice of the widget called `name`.

    Examples
    --------
    >>> "run the notebook" in notice_html("The live scene")
    True
    """
    text = NOTICE[1].format(name=html.escape(name))
    return f'<div style="{NOTICE_STYLE}">{text}</div>'


def revive_html(name: str) -> str:
    """The HTML output shown just before a widget: nothing visible, and a script that
    replaces JupyterLab's "model not found" error by :func:`notice_html` when the notebook
    is opened again without the widget's kernel."""
    return _REVIVE % {"notice": json.dumps(notice_html(name)),
                      "missing": json.dumps(MISSING_MODEL), "watch_ms": WATCH_MS}


class OfflineNotice:
    """Mixin for widgets: a calm notice wherever the widget cannot be drawn.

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
        return NOTICE[0].format(name=self.offline_notice)

    def _repr_mimebundle_(self, **kwargs):
        bundle = super()._repr_mimebundle_(**kwargs)
        data = bundle[0] if isinstance(bundle, tuple) else bundle
        data["text/html"] = notice_html(self.offline_notice)
        return bundle

    def _ipython_display_(self) -> None:
        """Display the widget after its :func:`revive_html` (IPython calls this)."""
        from IPython.display import display

        display({"text/html": revive_html(self.offline_notice)}, raw=True)
        bundle = self._repr_mimebundle_()
        data, metadata = bundle if isinstance(bundle, tuple) else (bundle, {})
        display(data, metadata=metadata, raw=True)
