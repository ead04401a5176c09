"""Fetch the JavaScript the HTML book serves itself, so its pages work offline.

By default a built Jupyter Book loads MathJax, RequireJS and the Jupyter widget
manager from CDNs: without network the equations stay raw TeX and the widgets
stay empty. This script installs them with npm from the versions and integrity
hashes pinned in ``book/tools/npm/package-lock.json`` and copies the files the
pages use into ``book/tools/npm/static`` (served through ``html_static_path``,
see ``_config.yml``).

They are fetched rather than committed: about 30 MB of third-party files would
otherwise sit in every clone and every diff, while the lock file already makes
the fetch reproducible and tamper-evident. Needs Node.js's ``npm``.

Usage: ``python book/tools/vendor.py`` (``make book`` runs it).
"""

import json
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent / "npm"
MODULES = HERE / "node_modules"
STATIC = HERE / "static"
STAMP = STATIC / ".installed-from-lock"

# (source inside node_modules, destination inside static, files to skip)
COPIES = [
    ("mathjax/es5", "mathjax", ("*.map",)),
    ("requirejs/require.js", "require.js", ()),
    ("@jupyter-widgets/html-manager/dist", "html-manager", ("*.map", "embed.js", "embed.js.*", "libembed-amd.js")),
]


def main():
    lock = (HERE / "package-lock.json").read_text()
    if STAMP.exists() and STAMP.read_text() == lock:
        STAMP.touch()  # newer than the venv, so make does not ask again
        print("vendor: offline assets up to date")
        return 0
    npm = shutil.which("npm")
    if npm is None:
        sys.exit("vendor: npm (Node.js) is needed to fetch MathJax and the widget manager for offline pages")
    subprocess.run([npm, "ci", "--no-audit", "--no-fund", "--ignore-scripts", "--loglevel=error"],
                   cwd=HERE, check=True)
    if STATIC.exists():
        shutil.rmtree(STATIC)
    STATIC.mkdir(parents=True)
    for src, dst, skip in COPIES:
        source, target = MODULES / src, STATIC / dst
        if source.is_dir():
            shutil.copytree(source, target, ignore=shutil.ignore_patterns(*skip))
        else:
            shutil.copy2(source, target)
    versions = {name: json.loads((MODULES / name / "package.json").read_text())["version"]
                for name in json.loads((HERE / "package.json").read_text())["dependencies"]}
    STAMP.write_text(lock)
    print("vendor: installed " + ", ".join(f"{k} {v}" for k, v in versions.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
