"""Schematic drawings of chapter 3 (finite elements in time).

Writes, deterministically, ``ch03_time_elements.svg`` beside this script:
one period [0, 2π] cut into time elements, each with its nodes (equally
spaced above, Gauss-Lobatto below), the nodal values q_i, and the periodicity
condition q(0) = q(2π) that joins the ends.

Run:  python book/figures/ch03_time.py
"""


import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from _drawing import BLUE, GREEN, HERE, VERMILLION
from matplotlib.patches import FancyArrowPatch

N_ELEMENTS, N_NODES = 4, 5


def lobatto(n):
    """Gauss-Lobatto points on [0, 1]: the ends and the roots of P'_(n-1)."""
    inner = np.polynomial.legendre.Legendre.basis(n - 1).deriv().roots()
    return (np.concatenate([[-1.0], np.sort(inner.real), [1.0]]) + 1) / 2


def response(psi):
    """A smooth periodic motion to draw the nodal values on."""
    return 0.55 + 0.3 * np.sin(psi + 0.4) + 0.12 * np.cos(2 * psi)


def panel(ax, local, title, colour):
    h = 2 * np.pi / N_ELEMENTS
    edges = h * np.arange(N_ELEMENTS + 1)
    fine = np.linspace(0, 2 * np.pi, 400)
    ax.plot(fine, response(fine), color="0.55", lw=1.5, zorder=1)
    ax.axhline(0, color="black", lw=1.2, zorder=2)
    for x in edges:
        ax.plot([x, x], [-0.07, 0.07], color="black", lw=1.6, zorder=3)
    for e in range(N_ELEMENTS):
        ax.annotate("", (edges[e] + 0.04, -0.2), (edges[e + 1] - 0.04, -0.2),
                    arrowprops=dict(arrowstyle="<->", color="0.3", lw=1))
        ax.text(edges[e] + h / 2, -0.3, f"element {e + 1}", ha="center",
                va="top", fontsize=11, color="0.2")
    nodes = np.unique(np.round(
        (edges[:-1, None] + h * local[None, :]).ravel(), 12))
    values = response(nodes)
    ax.vlines(nodes, 0, values, color=colour, lw=1.2, zorder=2)
    shared = np.isin(np.round(nodes, 9), np.round(edges, 9))
    ax.plot(nodes[~shared], values[~shared], "o", color=colour, ms=6,
            zorder=4)
    ax.plot(nodes[shared], values[shared], "s", color=colour, ms=7,
            mec="black", zorder=4)
    ax.plot(nodes, np.zeros_like(nodes), "o", color="white", mec=colour,
            ms=5, zorder=4)
    last = len(nodes) - 1
    for i in (0, 1, 2, last - 1, last):
        label = f"$q_{{{i + 1}}}$" if i < last else rf"$q_{{{i + 1}}} = q_1$"
        ax.text(nodes[i], values[i] + 0.06, label, ha="center",
                va="bottom", fontsize=11, color=colour)
    ax.text(nodes[2 * N_NODES], values[2 * N_NODES] + 0.06, r"$q_i$",
            ha="center", va="bottom", fontsize=11, color=colour)
    ax.set_title(title, loc="left", fontsize=12)
    arrow = FancyArrowPatch((2 * np.pi, values[-1] + 0.25),
                            (0, values[0] + 0.25),
                            connectionstyle="arc3,rad=0.13",
                            arrowstyle="<|-|>", mutation_scale=12,
                            color=VERMILLION, lw=1.4)
    ax.add_patch(arrow)
    return nodes


def main():
    plt.rcParams["svg.hashsalt"] = "rotorlib"
    plt.rcParams["font.family"] = "DejaVu Sans"
    fig, axes = plt.subplots(2, 1, figsize=(10, 7.4), sharex=True)
    n_eq = N_NODES
    panel(axes[0], np.linspace(0, 1, n_eq),
          f"equally spaced nodes ({N_NODES} per element, the book's kind)",
          BLUE)
    panel(axes[1], lobatto(N_NODES),
          f"Gauss–Lobatto nodes ({N_NODES} per element, crowded towards "
          "the element ends)", GREEN)
    axes[0].text(np.pi, 1.72, r"periodicity: $q(0) = q(2\pi)$, "
                 r"$v(0) = v(2\pi)$ (the last node is the first)",
                 ha="center", va="bottom", fontsize=11, color=VERMILLION)
    axes[1].text(np.pi, 1.72, r"$q(0) = q(2\pi)$, $v(0) = v(2\pi)$",
                 ha="center", va="bottom", fontsize=11, color=VERMILLION)
    for ax in axes:
        ax.set_ylim(-0.55, 2.05)
        ax.set_yticks([])
        for side in ("left", "right", "top"):
            ax.spines[side].set_visible(False)
        ax.spines["bottom"].set_visible(False)
        ax.tick_params(axis="x", length=0, labelsize=11)
    axes[1].set_xticks(np.pi / 2 * np.arange(5),
                       ["0", "π/2", "π", "3π/2", "2π"])
    axes[1].set_xlabel("ψ (one period; element length h = 2π/4)",
                       fontsize=11)
    axes[0].plot([], [], "s", color="0.5", mec="black",
                 label="node shared by two elements")
    axes[0].plot([], [], "o", color="0.5", label="interior node")
    axes[0].plot([], [], color="0.55", lw=1.5, label="q(ψ), interpolated")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center",
               ncol=3, fontsize=10, frameon=False)
    fig.savefig(HERE / "ch03_time_elements.svg", metadata={"Date": None})
    plt.close(fig)


if __name__ == "__main__":
    main()
