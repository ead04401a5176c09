"""Small Sphinx fixes for the companion's HTML pages.

0. Pages with widgets get the vendored RequireJS and widget manager
   (``nb_ipywidgets_js`` is empty in ``_config.yml`` so that myst-nb adds
   nothing from CDNs), in an order that works.

1. The Jupyter widget manager typesets widget labels through the MathJax 2
   API (``MathJax.Hub.Queue``), but the book serves MathJax 3: without a
   bridge, every page with a widget raises a JavaScript error. A few lines
   map ``Hub.Queue`` onto MathJax 3's ``typesetPromise``.

2. The widget manager looks for its icon fonts relative to each page; a
   RequireJS path points it at the vendored copy.

3. sphinx-thebe (loaded by Jupyter Book 1 whether or not live code is used)
   registers its inline configuration script once per environment read, and
   a page can end up declaring ``const THEBE_JS_URL`` twice: a JavaScript
   error on every page. Scripts identical in file and body are emitted once.

4. Claims for the validation report: every check of a notebook
   (``rotorlib.claims.check``) records itself when the kernel finds
   ``ROTORLIB_CLAIMS_DIR`` and ``ROTORLIB_PAGE`` in its environment. The
   build sets the folder once (``_build/claims``) and, just before each page
   is read and executed, the page's name (kernels inherit the environment of
   the build), and it reads the validation report last, so that the report
   sees the claims of every page of this build.

5. Execution time: a notebook that takes more than ``EXECUTION_LIMIT``
   seconds to execute is a build warning (an error under ``-W``).
"""

import os
from pathlib import Path

from sphinx.util import logging

from rotorlib.claims import DIRECTORY_VARIABLE as CLAIMS_DIRECTORY
from rotorlib.claims import PAGE_VARIABLE as CLAIMS_PAGE
from rotorlib.claims import _record_path

LOGGER = logging.getLogger(__name__)
REPORT = "chapters/validation/validation_report"
EXECUTION_LIMIT = 60.0  # seconds per notebook; the execution page states it


def _claims_folder(app, config):
    folder = Path(app.outdir).parent / "claims"
    folder.mkdir(parents=True, exist_ok=True)
    os.environ[CLAIMS_DIRECTORY] = str(folder)


def _report_last(app, env, docnames):
    if REPORT in docnames:
        docnames.remove(REPORT)
        docnames.append(REPORT)


def _page_claims(app, docname, source):
    os.environ[CLAIMS_PAGE] = docname
    _record_path(os.environ[CLAIMS_DIRECTORY], docname).unlink(missing_ok=True)


def _execution_limit(app, env):
    from myst_nb.sphinx_ import NbMetadataCollector

    for docname, data in sorted(NbMetadataCollector.get_doc_data(env).items()):
        runtime = (data.get("exec_data") or {}).get("runtime")
        if runtime is not None and runtime > EXECUTION_LIMIT:
            LOGGER.warning(f"{docname} took {runtime:.1f} s to execute, over the {EXECUTION_LIMIT:.0f} s limit",
                           location=docname)


def _page_scripts(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if not scripts:
        return
    if any(getattr(js, "attributes", {}).get("type") == WIDGET_STATE for js in scripts):
        # A page with widgets. Added last: RequireJS must come after every
        # UMD script (clipboard.js, ...), which would otherwise call its
        # define() anonymously and fail.
        app.add_js_file("require.js")
        app.add_js_file(None, body=WIDGET_ASSET_PATHS)
        app.add_js_file("html-manager/embed-amd.js")
    seen, unique = set(), []
    for script in scripts:
        attributes = getattr(script, "attributes", {})
        # the copies differ only in filename None vs "" (an inline script either way)
        key = (getattr(script, "filename", script) or "", attributes.get("body", ""))
        if key not in seen:
            seen.add(key)
            unique.append(script)
    context["script_files"] = unique


MATHJAX2_BRIDGE = """
(function () {
  function bridge() {
    var mj = window.MathJax;
    if (mj && mj.typesetPromise && !mj.Hub) {
      mj.Hub = {Queue: function (job) {
        var el = Array.isArray(job) ? job[2] : undefined;
        mj.typesetPromise(el ? [el] : undefined).catch(function () {});
      }};
    }
  }
  // MathJax is deferred: it has run by DOMContentLoaded, before widgets render
  document.addEventListener("DOMContentLoaded", bridge);
  window.addEventListener("load", bridge);
})();
"""


WIDGET_STATE = "application/vnd.jupyter.widget-state+json"

# Runs between RequireJS and the widget manager. The manager's modules are
# named AMD modules and webpack derives the URL of their fonts from the module
# path, which RequireJS resolves against the page's folder; point it at the
# vendored copy instead.
WIDGET_ASSET_PATHS = """
if (window.require && window.require.config) {
  var root = document.documentElement.dataset.content_root || "";
  require.config({paths: {
    "@jupyter-widgets/html-manager/dist": root + "_static/html-manager",
    "@jupyter-widgets": root + "_static/html-manager"
  }});
}
"""


def setup(app):
    app.add_js_file(None, body=MATHJAX2_BRIDGE, priority=100)
    app.connect("html-page-context", _page_scripts, priority=900)  # after myst-nb's own
    app.connect("config-inited", _claims_folder)
    app.connect("env-before-read-docs", _report_last)
    app.connect("source-read", _page_claims)
    app.connect("env-updated", _execution_limit)
    return {"parallel_read_safe": False, "parallel_write_safe": True}
