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
"""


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
    return {"parallel_read_safe": True, "parallel_write_safe": True}
