"""Diagrams for the Chapter 1 vibration pages (our drawings, after the book's).

Writes, beside this script:

- ``ch01_vibration_two_dof.svg``: two masses and two springs (after Fig. 1.8);
- ``ch01_vibration_cantilever.svg``: the clamped-free beam and its boundary
  conditions (after Fig. 1.11);
- ``ch01_vibration_pinned_free.svg``: the pinned (simply supported)-free beam
  and its boundary conditions (after Fig. 1.13).

Run ``python book/figures/ch01_vibration.py``; the output is deterministic
(fixed SVG hash salt, no date), so rerunning it changes no file.
"""

import matplotlib.pyplot as plt
import numpy as np
from _drawing import BLUE, GREEN, SKY, STYLE, VERMILLION, canvas, save
from matplotlib.patches import Circle, FancyArrowPatch, Polygon, Rectangle

plt.rcParams.update(STYLE)


def _arrow(ax, start, end, color="black", lw=1.4, style="-|>", both=False):
    style = "<|-|>" if both else style
    ax.add_patch(
        FancyArrowPatch(
            start,
            end,
            arrowstyle=style,
            mutation_scale=14,
            color=color,
            lw=lw,
            shrinkA=0,
            shrinkB=0,
        )
    )


def _hatch_wall(ax, x, y0, y1, side="left", depth=0.25):
    """A fixed wall at x, hatched on the side away from the structure."""
    ax.plot([x, x], [y0, y1], color="black", lw=2.5)
    sign = -1 if side == "left" else 1
    for y in np.arange(y0, y1, 0.15):
        ax.plot([x, x + sign * depth], [y + 0.15, y], color="black", lw=0.9)


def _hatch_ground(ax, x0, x1, y, depth=0.2):
    ax.plot([x0, x1], [y, y], color="black", lw=2.0)
    for x in np.arange(x0, x1, 0.15):
        ax.plot([x, x + 0.15], [y - depth, y], color="black", lw=0.9)


def _spring(ax, x0, x1, y, coils=6, height=0.16, color="black"):
    """A zig-zag spring between (x0, y) and (x1, y)."""
    lead = 0.12 * (x1 - x0)
    xs = np.linspace(x0 + lead, x1 - lead, 2 * coils + 1)
    ys = y + height * np.array(
        [0] + [(-1) ** k for k in range(2 * coils - 1)] + [0]
    )
    ax.plot([x0, *xs, x1], [y, *ys, y], color=color, lw=1.6)


def two_dof():
    """Wall, spring k1, mass m1, spring k2, mass m2, with x1, x2, P1, P2."""
    fig, ax = canvas(8.0, 3.0, (-0.6, 8.4), (-0.7, 2.6))
    _hatch_wall(ax, 0.0, -0.4, 1.8)
    _hatch_ground(ax, 0.0, 8.2, -0.4)
    y, h, w = 0.7, 1.1, 1.3
    boxes = [(2.6, "$m_1$"), (6.0, "$m_2$")]
    for x, label in boxes:
        ax.add_patch(
            Rectangle(
                (x, y - h / 2), w, h, facecolor=SKY, edgecolor="black", lw=1.6
            )
        )
        ax.text(x + w / 2, y, label, ha="center", va="center", fontsize=17)
        for xc in (x + 0.3, x + w - 0.3):  # rollers on the floor
            ax.add_patch(
                Circle(
                    (xc, -0.4 + 0.075),
                    0.075,
                    facecolor="white",
                    edgecolor="black",
                )
            )
    _spring(ax, 0.0, 2.6, y, color=BLUE)
    _spring(ax, 2.6 + w, 6.0, y, color=BLUE)
    ax.text(1.3, y + 0.32, "$k_1$", ha="center", fontsize=16, color=BLUE)
    ax.text(4.75, y + 0.32, "$k_2$", ha="center", fontsize=16, color=BLUE)
    for x, name in ((2.6, "1"), (6.0, "2")):
        top = y + h / 2 + 0.35
        ax.plot([x, x], [y + h / 2, top + 0.15], color="0.4", lw=1, ls=":")
        _arrow(ax, (x, top), (x + 1.0, top), color=VERMILLION)
        ax.text(
            x + 1.1,
            top,
            f"$x_{name}$",
            va="center",
            fontsize=16,
            color=VERMILLION,
        )
        _arrow(ax, (x + w, y - 0.38), (x + w + 0.7, y - 0.38), color=GREEN)
        ax.text(
            x + w + 0.75,
            y - 0.38,
            f"$P_{name}(t)$",
            va="center",
            fontsize=14,
            color=GREEN,
        )
    return save(fig, "ch01_vibration_two_dof.svg")


def _beam_axes(ax, length):
    """The x axis along the undeformed beam and the w axis at the root."""
    _arrow(ax, (0.0, 0.0), (length + 0.7, 0.0), color="0.35", lw=1.1)
    ax.text(length + 0.75, -0.02, "$x$", va="center", fontsize=16)
    _arrow(ax, (0.0, 0.0), (0.0, 1.25), color="0.35", lw=1.1)
    ax.text(0.08, 1.28, "$w$", va="bottom", fontsize=16)


def _beam(ax, x, shape, length, amplitude=0.75):
    """The undeformed beam (a bar) and the deflected centre line w(x)."""
    ax.add_patch(
        Rectangle(
            (0.0, -0.07),
            length,
            0.14,
            facecolor="0.85",
            edgecolor="black",
            lw=1.3,
        )
    )
    w = amplitude * shape / np.max(np.abs(shape))
    ax.plot(x * length, w, color=BLUE, lw=2.4)
    return w


def _length_bar(ax, length, y=-0.75):
    _arrow(ax, (0.0, y), (length, y), both=True, lw=1.1)
    ax.text(length / 2, y - 0.08, "$L$", ha="center", va="top", fontsize=16)
    for x in (0.0, length):
        ax.plot([x, x], [y - 0.1, y + 0.15], color="black", lw=0.8)


def _end_conditions(ax, length, root_x, root):
    """The boundary conditions written beside the root (``root`` at ``root_x``) and beside the free tip."""
    tip = "free tip\n$w'' = 0,\\ w''' = 0$"
    for x, y, text, ha in ((root_x, 1.45, root, "right"), (length + 0.15, 1.25, tip, "left")):
        ax.text(x, y, text, ha=ha, va="center", fontsize=13, color=GREEN)


def cantilever():
    """Clamped at x = 0, free at x = L, first-mode deflection w(x)."""
    length = 6.0
    fig, ax = canvas(8.6, 3.6, (-2.9, 9.6), (-1.25, 1.9))
    _hatch_wall(ax, 0.0, -0.9, 0.9, depth=0.3)
    lam = 1.875104068711961  # first root, cos cosh = -1
    x = np.linspace(0.0, 1.0, 201)
    sigma = (np.cosh(lam) + np.cos(lam)) / (np.sinh(lam) + np.sin(lam))
    shape = (
        np.cosh(lam * x)
        - np.cos(lam * x)
        - sigma * (np.sinh(lam * x) - np.sin(lam * x))
    )
    w = _beam(ax, x, shape, length, amplitude=1.0)
    _beam_axes(ax, length)
    xm = 0.8
    i = int(xm * 200)
    _arrow(ax, (xm * length, 0.0), (xm * length, w[i]), color=VERMILLION)
    ax.text(
        xm * length - 0.1,
        0.45 * w[i],
        "$w(x)$",
        fontsize=15,
        ha="right",
        va="center",
        color=VERMILLION,
    )
    _length_bar(ax, length)
    _end_conditions(ax, length, -0.45, "clamped root\n$w = 0,\\ w' = 0$")
    return save(fig, "ch01_vibration_cantilever.svg")


def pinned_free():
    """Pinned (simply supported) at x = 0, free at x = L, first elastic mode."""
    length = 6.0
    fig, ax = canvas(8.6, 3.6, (-2.9, 9.6), (-1.25, 1.9))
    lam = 3.926602312047919  # first elastic root
    x = np.linspace(0.0, 1.0, 201)
    shape = np.sin(lam * x) + np.sin(lam) / np.sinh(lam) * np.sinh(lam * x)
    w = _beam(ax, x, shape, length, amplitude=0.7)
    ax.add_patch(
        Polygon(
            [(0.0, 0.0), (-0.3, -0.5), (0.3, -0.5)],
            closed=True,
            facecolor="white",
            edgecolor="black",
            lw=1.4,
            zorder=3,
        )
    )
    ax.add_patch(
        Circle(
            (0.0, 0.0),
            0.08,
            facecolor="white",
            edgecolor="black",
            lw=1.4,
            zorder=4,
        )
    )
    _hatch_ground(ax, -0.5, 0.5, -0.5, depth=0.15)
    _beam_axes(ax, length)
    i = 80
    _arrow(ax, (x[i] * length, 0.0), (x[i] * length, w[i]), color=VERMILLION)
    ax.text(
        x[i] * length + 0.1,
        0.45 * w[i],
        "$w(x)$",
        fontsize=15,
        va="center",
        color=VERMILLION,
    )
    _length_bar(ax, length, y=-0.95)
    _end_conditions(ax, length, -0.5, "pinned root\n$w = 0,\\ w'' = 0$")
    return save(fig, "ch01_vibration_pinned_free.svg")


def main():
    for draw in (two_dof, cantilever, pinned_free):
        print(draw())


if __name__ == "__main__":
    main()
