"""The built HTML book in headless chromium, with every off-machine request refused.

Run after ``make book`` (``make test`` does both). The pages are those of
``_toc.yml``, so a new page is checked on its first build. On each page:
equations typeset by the vendored MathJax (no raw TeX left), every image
loaded, zero JavaScript errors (uncaught or logged), every internal link and
cross-reference resolving to a page and an anchor that exist, scrubber
pictures shown at full size and responding to their slider without a kernel,
and no request trying to leave the machine. Set ``ROTORLIB_SCREENSHOTS`` to a
folder to keep a full-page screenshot of every page.
"""

import functools
import http.server
import json
import os
import re
import threading
from pathlib import Path
from urllib.parse import urljoin, urlparse

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
CHROMIUM = "/usr/bin/chromium"


def _toc_files():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]

    def walk(entries):
        for entry in entries:
            if "file" in entry:
                files.append(entry["file"])
            walk(entry.get("sections", []))

    for part in toc.get("parts", []):
        walk(part.get("chapters", []))
    return files


def _expectations(source):
    """What a page must show, read from its source (not from the HTML under test)."""
    notebook = ROOT / f"{source}.ipynb"
    if notebook.exists():
        cells = json.loads(notebook.read_text())["cells"]
        shown = [c for c in cells if "remove-cell" not in c.get("metadata", {}).get("tags", [])]
        text = "".join("".join(c["source"]) for c in shown if c["cell_type"] == "markdown")
        code = "".join("".join(c["source"]) for c in shown if c["cell_type"] == "code")
        return {"math": "$" in text, "figures": "plt." in code or "rl.plotting" in code or ".plot(" in code,
                "widgets": "rl.widgets.scrubber(" in code}
    text = re.sub(r"```.*?```", "", (ROOT / f"{source}.md").read_text(), flags=re.S)
    return {"math": bool(re.search(r"\$[^$\s]|\{math\}", text)), "figures": False, "widgets": False}


_FILES = _toc_files()
PAGES = {("index" if f == _FILES[0] else f) + ".html": _expectations(f) for f in _FILES}
pytestmark = pytest.mark.browser


def _missing():
    if not (HTML / "index.html").exists():
        return "the book is not built (run `make book`)"
    if not Path(CHROMIUM).exists():
        return f"{CHROMIUM} is not installed (apt-get install chromium)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the playwright package is not installed"
    return None


@pytest.fixture(scope="module")
def site():
    reason = _missing()
    if reason:
        if os.environ.get("CI"):
            pytest.fail(f"browser checks cannot run in CI: {reason}")
        pytest.skip(reason)
    handler = functools.partial(_QuietHandler, directory=str(HTML))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def browser(site):
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        # background-networking flags: otherwise chromium calls home at start-up
        b = p.chromium.launch(
            executable_path=CHROMIUM,
            args=["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync"],
        )
        yield b
        b.close()


@pytest.fixture
def page(browser, site):
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    escaped, errors, missing = [], [], []

    def route(r):
        host = urlparse(r.request.url).hostname
        if r.request.url.startswith(("data:", "blob:")) or host == "127.0.0.1":
            r.continue_()
        else:
            escaped.append(r.request.url)
            r.abort()

    context.route("**/*", route)
    pg = context.new_page()
    pg.on("pageerror", lambda exc: errors.append(str(exc)))
    pg.on("console", lambda msg: msg.type == "error" and errors.append(f"console: {msg.text}"))
    pg.on("response", lambda r: r.status >= 400 and not r.url.endswith("/favicon.ico")
          and missing.append(f"{r.status} {r.url}"))
    pg.escaped, pg.errors, pg.missing = escaped, errors, missing
    yield pg
    context.close()


def _open(page, site, path):
    # Wait for what the checks read (scripts and images loaded, MathJax done), not for the network to go quiet:
    # "networkidle" wants 500 ms without a request, which a loaded machine's slow page can miss for 30 s.
    page.goto(site + path, wait_until="load", timeout=60000)
    page.wait_for_function("() => Array.from(document.images).every(img => img.complete)", timeout=30000)
    # wait until MathJax has finished typesetting the page (Sphinx loads it only where there is math)
    if page.locator("script[src*='mathjax']").count():
        page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=15000)
        page.evaluate("() => MathJax.startup.promise")


RAW_TEX = """() => {
  const left = [];
  for (const el of document.querySelectorAll('.math, .MathJax_Preview')) {
    const raw = /\\\\[a-zA-Z(\\[]|\\$\\$/.test(el.textContent);
    if (raw && !el.querySelector('mjx-container')) left.push(el.textContent.slice(0, 60));
  }
  return left;
}"""

# MathJax's own error boxes (an environment it refuses), and $...$ left untypeset in the text (Markdown that
# was not parsed for math, such as a table printed by a cell).
MATH_ERRORS = """() => Array.from(document.querySelectorAll('mjx-merror')).map(e => e.textContent.slice(0, 60))"""
RAW_DOLLARS = r"""() => {
  const walker = document.createTreeWalker(document.querySelector('article') || document.body, NodeFilter.SHOW_TEXT);
  const left = [];
  while (walker.nextNode()) {
    const node = walker.currentNode;
    if (node.parentElement.closest('pre, code, script, style, mjx-container, .highlight, textarea')) continue;
    if (/\$[^\s$][^$]*\$/.test(node.textContent)) left.push(node.textContent.trim().slice(0, 60));
  }
  return left;
}"""

BROKEN_IMAGES = """() => Array.from(document.images)
  .filter(img => !(img.complete && img.naturalWidth > 0))
  .map(img => img.src.slice(0, 80))"""


# Pictures may be shown smaller than drawn only so far that their smallest text stays about 9 px tall on a
# 1280-pixel screen: the frames' text is at least 9 pt (tests/plotting/test_plotting.py), 10 px at the scrubbers'
# 80 dpi, so a scrubber must keep 90 % of its size; a figure's smallest text (a 12-pt style's "small",
# 10 pt) is 14 px at 100 dpi, so a figure may shrink to 65 %.
SHRUNK_PICTURES = """() => Array.from(document.querySelectorAll('.widget-html img, .cell_output img'))
  .filter(img => img.offsetParent !== null && img.naturalWidth > 0)
  .filter(img => img.clientWidth < (img.closest('.widget-html') ? 0.9 : 0.65) * img.naturalWidth)
  .map(img => `${img.alt || img.src.slice(-20)}: ${img.clientWidth} of ${img.naturalWidth} px`)"""

# Every picture says what it shows: a plot's alt text comes from its cell (``mystnb.image.alt``), a
# drawing's from its figure directive, a scrubber frame's from its parameter values. Without one, docutils
# falls back to the file name, a hash that a screen reader would read out.
UNNAMED_PICTURES = """() => Array.from(document.images)
  .filter(img => !img.alt.trim() || /\\.(png|svg|jpe?g|gif)$/i.test(img.alt.trim()))
  .map(img => img.src.split('/').pop().slice(0, 40))"""

LINKS = """() => Array.from(document.querySelectorAll('a[href]')).map(a => a.href)"""

_TARGETS = {}


def _anchors(page, url):
    """The ids of the page at ``url`` (fetched once per test run), or None when it does not load."""
    if url not in _TARGETS:
        response = page.request.get(url)
        _TARGETS[url] = set(re.findall(r'\bid="([^"]+)"', response.text())) if response.ok else None
    return _TARGETS[url]


def _broken_links(page, site):
    broken = []
    for href in sorted(set(page.evaluate(LINKS))):
        parsed = urlparse(href)
        if not href.startswith(site) or "/_sources/" in parsed.path or parsed.path.endswith((".png", ".svg")):
            continue
        target = href.split("#")[0]
        ids = _anchors(page, target)
        if ids is None:
            broken.append(f"{href} (page missing)")
        elif parsed.fragment and parsed.fragment not in ids:
            broken.append(f"{href} (no such anchor)")
    return broken


@pytest.mark.parametrize("path", list(PAGES))
def test_page_renders_offline(page, site, path):
    expect = PAGES[path]
    _open(page, site, path)
    if expect["math"]:
        assert page.locator("mjx-container").count() > 0, "MathJax typeset nothing"
    assert page.evaluate(RAW_TEX) == [], "raw TeX left on the page"
    assert page.evaluate(MATH_ERRORS) == [], "MathJax could not typeset some equations"
    assert page.evaluate(RAW_DOLLARS) == [], "$...$ left untypeset in the text"
    if expect["widgets"]:
        page.wait_for_selector(".widget-slider, .jupyter-widgets", timeout=15000)
        page.wait_for_function("() => document.querySelectorAll('.widget-html img').length > 0", timeout=15000)
    if expect["figures"]:
        assert page.locator("img[src$='.png'], img[src$='.svg']").count() >= 1, "a chapter page shows no figure"
    if path.startswith("chapters/"):  # the download button offers the notebook itself
        href = page.locator("a[href$='.ipynb']").first.get_attribute("href")
        response = page.request.get(urljoin(page.url, href))
        assert response.ok and '"cells"' in response.text(), f"notebook download {href} failed"
    if os.environ.get("ROTORLIB_SCREENSHOTS"):
        shots = Path(os.environ["ROTORLIB_SCREENSHOTS"])
        shots.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(shots / (path.replace("/", "__") + ".png")), full_page=True)
    assert page.evaluate(BROKEN_IMAGES) == [], "some images did not load"
    assert page.evaluate(UNNAMED_PICTURES) == [], "pictures without alt text (their file name stands in)"
    assert page.evaluate(SHRUNK_PICTURES) == [], "pictures shrunk so far that their labels become illegible"
    assert _broken_links(page, site) == [], "links or cross-references that do not resolve"
    assert page.escaped == [], f"requests tried to leave the machine: {page.escaped}"
    assert page.errors == [], f"JavaScript errors: {page.errors}"
    assert page.missing == [], f"files the page asked for are missing: {page.missing}"


VISIBLE_IMAGE = """(root) => {
  const imgs = Array.from(root.querySelectorAll('.widget-html img')).filter(i => i.offsetParent !== null);
  return imgs.map(i => i.src.length + ':' + i.src.slice(-40));
}"""


@pytest.mark.parametrize("path", [p for p, e in PAGES.items() if e["widgets"]])
def test_scrubber_works_without_kernel(page, site, path):
    """On every page with scrubbers, moving the first one's slider must change the picture it shows."""
    _open(page, site, path)
    page.wait_for_selector(".widget-slider .noUi-handle", timeout=15000)
    box = page.locator(".widget-vbox").filter(has=page.locator(".noUi-handle")).first
    box.scroll_into_view_if_needed()
    before = box.evaluate(VISIBLE_IMAGE)
    assert len(before) == 1, f"expected one visible picture, saw {len(before)}"
    handle = box.locator(".noUi-handle").first
    handle.focus()
    for _ in range(3):
        handle.press("ArrowRight")
    for _ in range(50):   # the widgets answer within ~100 ms, later on a loaded machine
        page.wait_for_timeout(100)
        after = box.evaluate(VISIBLE_IMAGE)
        if after != before:
            break
    assert len(after) == 1 and after != before, "slider moved but the picture stayed (for 5 s)"
    assert page.escaped == [] and page.errors == []


def test_validation_report_lists_every_page_with_claims(page, site):
    """The generated report links every chapter page of _toc.yml at least once, in tables of claims."""
    _open(page, site, "chapters/validation/validation_report.html")
    rows = page.locator("table tbody tr")
    assert rows.count() >= 100
    linked = {urlparse(h).path.split("/chapters/")[-1] for h in page.evaluate(LINKS) if "/chapters/" in h}
    chapters = {p.split("chapters/")[-1] for p in PAGES if p.startswith("chapters/ch")}
    assert chapters - linked == set(), "chapter pages with no claim in the report"
    assert page.locator("img[src$='.png']").count() >= 1, "the report's plot is missing"


def test_api_reference_documents_every_public_name():
    """Every public callable and constant of rotorlib has an entry (an anchor) in the built API reference."""
    import importlib
    import inspect
    import pkgutil
    import sys

    import rotorlib

    sys.path.insert(0, str(ROOT / "tests"))
    import registry

    if not (HTML / "book" / "api" / "index.html").exists():
        if os.environ.get("CI"):
            pytest.fail("the API reference is not built")
        pytest.skip("the book is not built (run `make book`)")
    ids = set()
    for html in (HTML / "book" / "api").glob("*.html"):
        ids |= set(re.findall(r'\bid="(rotorlib\.[^"]+)"', html.read_text()))
    aliases = {}  # where each public object is exported: its names in every __all__
    constants = {}  # public names bound to data (a tuple, a dict, a number), not to a callable or module
    for info in pkgutil.walk_packages(rotorlib.__path__, "rotorlib."):
        module_name = info.name
        module = importlib.import_module(module_name)
        public = not any(part.startswith("_") for part in module_name.split("."))
        for attr in getattr(module, "__all__", ()):
            obj = getattr(module, attr)
            aliases.setdefault(id(obj), set()).add(f"{module_name}.{attr}")
            if public and not callable(obj) and not inspect.ismodule(obj):
                constants[f"{module_name}.{attr}"] = obj
    callables = registry.public_callables()
    missing = []
    for name, obj in callables.items():
        owner, _, attr = name.rpartition(".")
        names = aliases.get(id(obj), set()) | {name}
        if owner in callables:  # a method: documented under any exported name of its class
            names |= {f"{n}.{attr}" for n in aliases.get(id(callables[owner]), set())}
        if not names & ids:
            missing.append(name)
    for name, obj in constants.items():
        # a re-exported constant is documented where it is defined (autodoc reads its #: comment there);
        # aliases must share the name too, since equal small numbers are one object
        attr = name.rpartition(".")[2]
        names = {n for n in aliases.get(id(obj), set()) if n.rpartition(".")[2] == attr} | {name}
        if not names & ids:
            missing.append(name)
    assert missing == [], f"public names without an API entry: {missing}"
