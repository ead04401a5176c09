"""Drawings for the Chapter 2 pages (finite elements in space).

Run from anywhere: ``python book/figures/ch02_fem.py``. Writes, beside this
script and deterministically (fixed SVG hash salt, no date):

- ``ch02_fem_bar_element.svg``: the two-node bar element (after the book's
  Fig. 2.2);
- ``ch02_fem_hermite_element.svg``: the cubic Hermite beam element and its
  four degrees of freedom;
- ``ch02_fem_beam_mesh.svg``: the rotating blade cut into elements, with node
  numbers, the two unknowns per node, the clamped root and the element being
  assembled (after the book's Fig. 2.8).

Colours are Okabe-Ito (colour-blind safe).
"""


import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt
import numpy as np
from _drawing import BLACK, BLUE, GREEN, HERE, PURPLE, SKY, VERMILLION
from matplotlib.patches import Arc, FancyArrowPatch, Rectangle

plt.rcParams["svg.hashsalt"] = "rotorlib"
plt.rcParams["font.size"] = 13
plt.rcParams["mathtext.fontset"] = "cm"


def _arrow(ax, start, end, color, lw=2.0, style="-|>", scale=16, **kw):
    ax.add_patch(
        FancyArrowPatch(
            start,
            end,
            arrowstyle=style,
            mutation_scale=scale,
            color=color,
            lw=lw,
            shrinkA=0,
            shrinkB=0,
            **kw,
        )
    )


def _dimension(ax, x0, x1, y, text, color=BLACK):
    """A dimension line with arrows at both ends and the text below its middle."""
    _arrow(ax, (x0, y), (x1, y), color, lw=1.2, style="<|-|>", scale=12)
    for x in (x0, x1):
        ax.plot([x, x], [y - 0.08, y + 0.08], color=color, lw=1.0)
    ax.text(0.5 * (x0 + x1), y - 0.12, text, ha="center", va="top", color=color)


def _rotation(ax, centre, radius, color, label, label_offset, start=-60, end=60):
    """A curved arrow (counter-clockwise from start to end degrees) for a slope unknown."""
    ax.add_patch(
        Arc(centre, 2 * radius, 2 * radius, theta1=start, theta2=end - 8, color=color, lw=2.0)
    )
    tip = np.radians(end)
    back = np.radians(end - 14)
    _arrow(
        ax,
        (centre[0] + radius * np.cos(back), centre[1] + radius * np.sin(back)),
        (centre[0] + radius * np.cos(tip), centre[1] + radius * np.sin(tip)),
        color,
        scale=14,
    )
    ax.text(
        centre[0] + label_offset[0],
        centre[1] + label_offset[1],
        label,
        color=color,
        ha="center",
        va="center",
    )


def _wall(ax, x, y0, y1, side=-1):
    """A hatched clamp: a vertical line at x with hatching on the side ``side`` (-1 left)."""
    ax.plot([x, x], [y0, y1], color=BLACK, lw=2.5)
    for y in np.linspace(y0, y1, 9)[:-1]:
        ax.plot([x, x + side * 0.18], [y + 0.12, y], color=BLACK, lw=1.0)


def _finish(fig, ax, name):
    ax.set_aspect("equal")
    ax.axis("off")
    path = HERE / f"{name}.svg"
    fig.savefig(path, metadata={"Date": None}, bbox_inches="tight", pad_inches=0.05)
    plt.close(fig)
    return path


def bar_element():
    """Two-node bar element: nodes 1 and 2, axial displacements q1 and q2, coordinate x, length L."""
    fig, ax = plt.subplots(figsize=(8.0, 3.0))
    x0, x1, half = 0.0, 6.0, 0.28
    ax.add_patch(
        Rectangle((x0, -half), x1 - x0, 2 * half, facecolor=SKY, alpha=0.35, edgecolor=BLUE, lw=1.5)
    )
    for x, n in ((x0, 1), (x1, 2)):
        ax.plot(x, 0, "o", ms=11, color=BLUE, mec=BLACK, zorder=5)
        ax.text(x, -half - 0.22, f"node {n}", ha="center", va="top")
    # nodal displacements, along the axis
    _arrow(ax, (x0, half + 0.35), (x0 + 1.1, half + 0.35), VERMILLION)
    ax.text(
        x0 + 0.55, half + 0.5, r"$q_1$", fontsize=15, color=VERMILLION, ha="center", va="bottom"
    )
    _arrow(ax, (x1, half + 0.35), (x1 + 1.1, half + 0.35), VERMILLION)
    ax.text(
        x1 + 0.55, half + 0.5, r"$q_2$", fontsize=15, color=VERMILLION, ha="center", va="bottom"
    )
    for x in (x0, x1):
        ax.plot([x, x], [half, half + 0.45], color=VERMILLION, lw=1.0, ls=":")
    # axial coordinate from node 1
    ax.plot([x0, x1 + 1.4], [0, 0], color=BLACK, lw=0.8, ls="--")
    _arrow(ax, (x1 + 1.3, 0), (x1 + 1.9, 0), BLACK, lw=1.2, scale=12)
    ax.text(x1 + 2.0, 0, r"$x$", ha="left", va="center")
    ax.text(
        0.5 * (x0 + x1),
        0.0,
        r"$EA,\ u(x) = (1 - x/L)\,q_1 + (x/L)\,q_2$",
        ha="center",
        va="center",
        fontsize=12,
        color=BLACK,
        bbox=dict(facecolor="white", edgecolor="none", alpha=0.8),
    )
    _dimension(ax, x0, x1, -half - 0.85, r"$L$ (element length)")
    ax.text(x0 - 0.15, 0.0, r"$x = 0$", ha="right", va="center")
    ax.set_xlim(x0 - 1.0, x1 + 2.4)
    ax.set_ylim(-half - 1.4, half + 1.1)
    return _finish(fig, ax, "ch02_fem_bar_element")


def hermite_element():
    """Cubic Hermite beam element: deflections w1, w2 and slopes w1', w2' at its two nodes."""
    fig, ax = plt.subplots(figsize=(8.0, 3.6))
    x0, x1 = 0.0, 6.0
    ax.plot([x0, x1], [0, 0], color=BLUE, lw=5, solid_capstyle="butt")
    # a deflected cubic for the nodal values below (dashed)
    q = np.array([0.9, 0.35, 1.6, -0.25])  # w1, w1', w2, w2' in drawing units
    s = np.linspace(0, 1, 101)
    length = x1 - x0
    shape = np.column_stack(
        [
            1 - 3 * s**2 + 2 * s**3,
            length * (s - 2 * s**2 + s**3),
            3 * s**2 - 2 * s**3,
            length * (s**3 - s**2),
        ]
    )
    ax.plot(x0 + length * s, shape @ q, color=GREEN, lw=1.8, ls="--")
    ax.text(
        x0 + 0.55 * length,
        (shape @ q)[55] + 0.18,
        r"$w(x) = H_1w_1 + H_2w_1' + H_3w_2 + H_4w_2'$",
        color=GREEN,
        ha="center",
        va="bottom",
        fontsize=12,
    )
    for x, n, w in ((x0, 1, q[0]), (x1, 2, q[2])):
        ax.plot(x, 0, "o", ms=11, color=BLUE, mec=BLACK, zorder=5)
        ax.text(x, -0.3, f"node {n}", ha="center", va="top")
        _arrow(ax, (x, 0.0), (x, w), VERMILLION)
        ax.text(x - 0.22, 0.55 * w, rf"$w_{n}$", color=VERMILLION, ha="right", va="center")
    _rotation(ax, (x0, q[0]), 0.55, PURPLE, r"$w_1'$", (0.95, 0.05))
    _rotation(ax, (x1, q[2]), 0.55, PURPLE, r"$w_2'$", (0.95, 0.05))
    _arrow(ax, (x1 + 0.9, 0), (x1 + 1.6, 0), BLACK, lw=1.2, scale=12)
    ax.plot([x1, x1 + 0.9], [0, 0], color=BLACK, lw=0.8, ls="--")
    ax.text(x1 + 1.7, 0, r"$x$", ha="left", va="center")
    _arrow(ax, (x0 - 0.8, 0.0), (x0 - 0.8, 0.8), BLACK, lw=1.2, scale=12)
    ax.text(x0 - 0.8, 0.9, r"$w$", ha="center", va="bottom")
    _dimension(ax, x0, x1, -0.9, r"$L$")
    ax.set_xlim(x0 - 1.2, x1 + 2.1)
    ax.set_ylim(-1.45, 2.55)
    return _finish(fig, ax, "ch02_fem_hermite_element")


def beam_mesh():
    """The blade in N elements: node numbers, w and w' per node, clamped root, element i assembled."""
    fig, ax = plt.subplots(figsize=(10.0, 5.0))
    n_el, length = 5, 10.0
    h = length / n_el
    nodes = np.arange(n_el + 1) * h
    active = 2  # element i (0-based) drawn highlighted
    # rotation axis and speed
    ax.plot([-1.2, -1.2], [-1.6, 2.4], color=BLACK, lw=1.2, ls="-.")
    ax.add_patch(Arc((-1.2, 2.0), 1.0, 0.4, theta1=200, theta2=160, color=BLACK, lw=1.4))
    _arrow(ax, (-0.85, 1.86), (-0.72, 1.93), BLACK, lw=1.4, scale=12)
    ax.text(-0.55, 2.05, r"$\Omega$", ha="left", va="center", fontsize=15)
    _wall(ax, 0.0, -0.7, 0.7)
    ax.plot([-1.2, 0.0], [0, 0], color=BLACK, lw=0.8, ls=":")
    for e in range(n_el):
        colour = VERMILLION if e == active else BLUE
        ax.plot(
            [nodes[e], nodes[e + 1]],
            [0, 0],
            color=colour,
            lw=7 if e == active else 4,
            solid_capstyle="butt",
        )
        ax.text(
            0.5 * (nodes[e] + nodes[e + 1]),
            0.22,
            f"({e + 1})",
            ha="center",
            va="bottom",
            fontsize=12,
            color=colour,
        )
    for k, x in enumerate(nodes, start=1):
        ax.plot(x, 0, "o", ms=10, color="white", mec=BLACK, zorder=5)
        ax.text(
            x + (0.22 if k == 1 else 0.0),
            -0.3,
            f"{k}",
            ha="center",
            va="top",
            fontsize=13,
            fontweight="bold",
        )
    ax.text(-0.15, -0.95, "clamped root:  " r"$w_1 = w_1' = 0$", ha="left", va="top", fontsize=12)
    # the two unknowns at the nodes of the element being assembled
    for x, k in ((nodes[active], "i"), (nodes[active + 1], "i+1")):
        _arrow(ax, (x, 0.12), (x, 1.25), GREEN)
        ax.text(x - 0.1, 0.95, rf"$w_{{{k}}}$", color=GREEN, ha="right", va="center", fontsize=14)
        _rotation(ax, (x, 0.0), 0.55, PURPLE, rf"$w_{{{k}}}'$", (0.55, 0.75), start=-50, end=60)
    ax.text(
        nodes[active] + 0.5 * h,
        1.65,
        r"element $i$ assembled: $q = (w_i,\ w_i',\ w_{i+1},\ w_{i+1}')$",
        ha="center",
        va="bottom",
        fontsize=12,
        color=VERMILLION,
    )
    # coordinates
    _dimension(ax, 0.0, nodes[active], -1.55, r"$x_i$")
    _dimension(ax, nodes[active], nodes[active + 1], -1.55, r"$l = R/N$", color=VERMILLION)
    _dimension(ax, 0.0, length, -2.45, r"$R$  (here $N = 5$ elements, $N + 1 = 6$ nodes)")
    _arrow(ax, (length + 0.3, 0), (length + 1.1, 0), BLACK, lw=1.2, scale=12)
    ax.text(length + 1.2, 0, r"$x$", ha="left", va="center")
    ax.set_xlim(-1.6, length + 1.6)
    ax.set_ylim(-3.1, 2.5)
    return _finish(fig, ax, "ch02_fem_beam_mesh")


if __name__ == "__main__":
    for draw in (bar_element, hermite_element, beam_mesh):
        print(draw())
