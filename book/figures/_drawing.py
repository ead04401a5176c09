"""What the drawing scripts of this folder share: the colours, a blank canvas, deterministic SVG files.

The colours are the library's colour-blind-safe palette (``rotorlib.plotting.PALETTE``, Okabe & Ito), so
that drawings and plots agree. SVG files carry a fixed hash salt and no date: rerunning a script changes no
file unless a drawing changed.
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from rotorlib.plotting import PALETTE

BLUE, ORANGE, GREEN, VERMILLION, PURPLE, SKY, BLACK = PALETTE
HERE = Path(__file__).resolve().parent

#: The look of the Chapter 1 drawings (text as paths: the same on every machine).
STYLE = {"svg.hashsalt": "rotorlib", "svg.fonttype": "path", "font.size": 13, "mathtext.fontset": "dejavusans"}


def frame(ax, xlim, ylim):
    """Make ``ax`` show ``xlim`` x ``ylim`` to scale, unframed: a sheet to draw on."""
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.axis("off")
    return ax


def canvas(width, height, xlim, ylim):
    """A figure of ``width`` x ``height`` inches whose one Axes is a :func:`frame` of ``xlim`` x ``ylim``."""
    fig, ax = plt.subplots(figsize=(width, height))
    return fig, frame(ax, xlim, ylim)


def save(fig, name):
    """Write ``fig`` beside the scripts as ``name`` (an .svg), trimmed to its drawing, and close it."""
    path = HERE / name
    fig.savefig(path, metadata={"Date": None}, bbox_inches="tight")
    plt.close(fig)
    return path
