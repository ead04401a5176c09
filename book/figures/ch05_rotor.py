"""Schematic drawings of Chapter 5 (rotor in forward flight, hingeless blade).

Run from anywhere: ``python book/figures/ch05_rotor.py``. Writes, next to this
script and deterministically (fixed SVG hash salt, no date):

* ``ch05_forward_flight_disk.svg``: the rotor disk seen from above in forward
  flight (azimuth from the tail, advancing and retreating sides, free stream,
  advance ratio) and a side view (shaft tilted forward, inflow through the
  disk), after Figs 1.17 and 1.19 of the book;
* ``ch05_hingeless_blade.svg``: the hingeless elastic blade clamped at the
  root, bending in flap under its centrifugal tension, after Fig. 1.21.
"""


import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from _drawing import BLUE, GREEN, HERE, VERMILLION, frame
from matplotlib.patches import Arc, Circle, FancyArrowPatch, Polygon

PREVIEW = None            # a folder to also write PNG previews to, or None
ORANGE, PURPLE, SKY = "#E69F00", "#CC79A7", "#56B4E9"
plt.rcParams["svg.hashsalt"] = "rotorlib"
plt.rcParams["font.size"] = 13
plt.rcParams["mathtext.fontset"] = "dejavusans"


def arrow(ax, start, end, color="k", lw=1.8, style="-|>", scale=16, **kw):
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle=style,
                                 mutation_scale=scale, color=color, lw=lw,
                                 shrinkA=0, shrinkB=0, **kw))


def top_view(ax):
    """The disk from above: nose up, the free stream coming from the front."""
    mu = 0.3
    ax.add_patch(Circle((0, 0), 1, fc="#f4f4f4", ec="k", lw=1.5))
    # reverse flow: U_T = x + mu sin(psi) < 0, a circle of diameter mu
    ax.add_patch(Circle((-mu / 2, 0), mu / 2, fc=PURPLE, ec=PURPLE,
                        alpha=0.35, lw=1))
    ax.annotate("reverse flow\n$x < -\\mu\\sin\\psi$", (-0.26, -0.08),
                (-1.2, -1.25), fontsize=11, color="#7a3d63", ha="center",
                arrowprops=dict(arrowstyle="-", color="#7a3d63", lw=0.8))
    # azimuth psi from the tail (psi = 0 aft, pointing down the page)
    places = {0: ("center", "top"), 90: ("left", "center"),
              180: ("center", "bottom"), 270: ("right", "center")}
    for psi, (ha, va) in places.items():
        a = np.radians(psi)
        d = np.array([np.sin(a), -np.cos(a)])
        ax.plot(*np.c_[0.93 * d, 1.0 * d], color="k", lw=1.2)
        ax.text(*(1.06 * d), f"ψ = {psi}°" if psi else "ψ = 0",
                ha=ha, va=va, fontsize=12)
    # one blade at psi = 125 deg and the angle psi from the tail
    psi = np.radians(125)
    tip = np.array([np.sin(psi), -np.cos(psi)])
    ax.plot([0, 0.97 * tip[0]], [0, 0.97 * tip[1]], color=BLUE, lw=5,
            solid_capstyle="round")
    ax.plot([0, 0], [0, -0.93], color="0.4", lw=1, ls="--")
    ax.add_patch(Arc((0, 0), 0.5, 0.5, theta1=-90, theta2=-90 + 121,
                     color="k", lw=1.3))
    end = 0.25 * np.array([np.cos(np.radians(35)), np.sin(np.radians(35))])
    arrow(ax, end + np.array([0.012, -0.02]), end, lw=1.3, scale=12)
    ax.text(0.2, -0.21, "ψ", fontsize=15, ha="center", va="center")
    ax.text(0.5, 0.5, "blade", color=BLUE, fontsize=12, rotation=35,
            ha="center", va="center")
    ax.plot(0, 0, "ko", ms=5)
    # rotation Omega, counter-clockwise seen from above (outside the disk)
    ax.add_patch(Arc((0, 0), 2.3, 2.3, theta1=112, theta2=148, color="k",
                     lw=1.6))
    a = np.radians(150)
    arrow(ax, 1.15 * np.array([np.cos(a - 0.05), np.sin(a - 0.05)]),
          1.15 * np.array([np.cos(a), np.sin(a)]), lw=1.6, scale=15)
    ax.text(-0.96, 0.93, "Ω", fontsize=16, ha="center", va="center")
    # advancing and retreating sides, with the blade's motion there
    ax.text(0.5, -0.5, "advancing\nside\n$U_T = x + \\mu$", ha="center",
            va="center", color=VERMILLION, fontsize=12)
    arrow(ax, (0.84, -0.3), (0.84, 0.2), color=VERMILLION, lw=2.2)
    ax.text(-0.5, 0.5, "retreating\nside\n$U_T = x - \\mu$", ha="center",
            va="center", color=GREEN, fontsize=12)
    arrow(ax, (-0.84, 0.3), (-0.84, -0.2), color=GREEN, lw=2.2)
    # free stream from the front (nose up), and the flight direction
    for x in (-0.6, -0.2, 0.2, 0.6):
        arrow(ax, (x, 1.62), (x, 1.32), color=SKY, lw=2.2)
    ax.text(0.75, 1.47, "free stream $V$", color="#1f6f9a", fontsize=12,
            va="center")
    ax.text(0.0, 1.8, "flight direction ↑ (nose)", ha="center",
            fontsize=12)
    ax.text(0.35, -1.3, "tail", ha="left", fontsize=12)
    ax.text(0.0, -1.62, "$U_T = x + \\mu\\sin\\psi$ (in units of ΩR)",
            ha="center", fontsize=12)
    frame(ax, (-1.7, 1.7), (-1.75, 1.95))
    ax.set_title("(a) seen from above", fontsize=14)


def side_view(ax):
    """The disk edge-on: shaft tilted forward by alpha_s, inflow through it."""
    tilt = np.radians(14)            # drawn larger than in flight
    along = np.array([-np.cos(tilt), -np.sin(tilt)])   # disk, towards nose
    normal = np.array([-np.sin(tilt), np.cos(tilt)])   # shaft, upwards
    c = np.array([0.25, 0.25])
    front, back = c + 1.0 * along, c - 1.0 * along
    ax.plot(*np.c_[front, back], color="k", lw=4, solid_capstyle="round")
    ax.text(*(front + np.array([-0.08, 0.0])), "nose", fontsize=12,
            ha="right", va="center")
    ax.text(*(back + np.array([0.08, 0.0])), "tail", fontsize=12,
            ha="left", va="center")
    ax.text(*(c - 0.55 * along + np.array([0.05, -0.2])), "disk",
            fontsize=12)
    # shaft and the vertical, with the tilt angle between them
    ax.plot(*np.c_[c - 0.7 * normal, c + 1.05 * normal], color="k", lw=2)
    ax.plot([c[0]] * 2, [c[1] - 0.7, c[1] + 1.05], color="0.45", lw=1,
            ls="--")
    ax.add_patch(Arc(c, 1.7, 1.7, theta1=90, theta2=104, color="k", lw=1.3))
    ax.text(c[0] - 0.16, c[1] + 0.9, "$|\\alpha_s|$", fontsize=14,
            ha="right", va="bottom")
    ax.text(*(c + 1.08 * normal), "shaft", fontsize=12, ha="right",
            va="bottom")
    ax.text(c[0] + 0.04, c[1] + 1.0, "vertical", fontsize=11, color="0.35",
            va="bottom")
    # induced inflow through the disk, along the shaft, downwards
    for s in (-0.75, -0.4, 0.4, 0.75):
        p = c + s * along + 0.5 * normal
        arrow(ax, p, p - 0.4 * normal, color=BLUE, lw=2)
    ax.text(*(c + 0.58 * along + 0.6 * normal), "induced $\\lambda_i$",
            color=BLUE, fontsize=12, ha="center", va="bottom")
    # free stream, horizontal, from the front (left); its two components
    start, size = np.array([-1.75, -0.95]), 1.4
    stream = start + np.array([size, 0.0])
    in_plane = start - size * np.cos(tilt) * along
    arrow(ax, start, stream, color=SKY, lw=2.8)
    arrow(ax, start, in_plane, color=VERMILLION, lw=1.8)
    arrow(ax, in_plane, stream, color=GREEN, lw=1.8, scale=11)
    ax.text(*(start + np.array([0.7, -0.07])), "free stream $V$",
            color="#1f6f9a", fontsize=12, ha="center", va="top")
    ax.text(*(start + np.array([0.45, 0.3])),
            "$V\\cos\\alpha_s$ in the disk plane", color=VERMILLION,
            fontsize=12, rotation=np.degrees(tilt), ha="center")
    ax.text(*(stream + np.array([0.08, 0.12])),
            "$V\\sin|\\alpha_s|$ down\nthrough the disk", color=GREEN,
            fontsize=12, va="center")
    ax.text(0.0, -1.5, "$\\mu = V\\cos\\alpha_s/(\\Omega R)$,   "
            "$\\lambda = \\lambda_i - \\mu\\tan\\alpha_s$",
            ha="center", fontsize=13)
    ax.text(0.0, -1.75, "($\\alpha_s < 0$: shaft tilted forward, "
            "the free stream adds to the inflow)", ha="center", fontsize=11)
    frame(ax, (-1.9, 1.9), (-1.9, 1.5))
    ax.set_title("(b) side view (tilt exaggerated)", fontsize=14)


def forward_flight_disk():
    fig, (a, b) = plt.subplots(1, 2, figsize=(12.5, 6.3),
                               gridspec_kw={"width_ratios": [1, 1.02]})
    top_view(a)
    side_view(b)
    fig.subplots_adjust(left=0.01, right=0.99, top=0.93, bottom=0.01,
                        wspace=0.05)
    return fig


def hingeless_blade():
    fig, ax = plt.subplots(figsize=(9.5, 6.4))
    x = np.linspace(0, 1, 200)
    w = 0.32 * (x**2 * (1.6 - 0.6 * x))          # a flap-bent shape
    x0 = 0.25                                     # the clamp in the drawing
    # hub: the shaft axis, the clamp block and the rotation
    ax.plot([0, 0], [-0.55, 0.75], color="0.35", lw=1.2, ls="-.")
    ax.add_patch(Polygon([[0.02, -0.14], [x0, -0.14], [x0, 0.14],
                          [0.02, 0.14]], closed=True, fc="0.8", ec="k",
                         hatch="///", lw=1.2))
    ax.text(0.135, -0.24, "clamped root\n$w(0) = w'(0) = 0$", ha="center",
            va="top", fontsize=12)
    ax.add_patch(Arc((0, 0.6), 0.22, 0.1, theta1=200, theta2=520, color="k",
                     lw=1.5))
    arrow(ax, (0.09, 0.575), (0.105, 0.59), lw=1.5, scale=14)
    ax.text(0.16, 0.6, "Ω", fontsize=16, va="center")
    # undeformed and bent blade
    X = x0 + x * 1.6
    ax.plot([x0, X[-1]], [0, 0], color="0.55", lw=1.5, ls="--")
    ax.plot(X, w, color=BLUE, lw=5, solid_capstyle="round")
    ax.text(X[-1] + 0.04, w[-1], "free tip\n$w'' = w''' = 0$", fontsize=12,
            va="center")
    # w(x) at one station
    k = 120
    arrow(ax, (X[k], 0), (X[k], w[k]), color=VERMILLION, lw=1.6,
          style="<|-|>", scale=12)
    ax.text(X[k] + 0.03, w[k] / 2, "$w(x, \\psi)$", color=VERMILLION,
            fontsize=14, va="center")
    # centrifugal tension, growing towards the root, along the blade
    slope = np.gradient(w, X)
    for j in (10, 70, 130, 175):
        t = np.array([1.0, slope[j]]) / np.hypot(1.0, slope[j])
        p = np.array([X[j], w[j]]) + 0.07 * np.array([-t[1], t[0]])
        size = 0.08 + 0.22 * (1 - x[j] ** 2)
        arrow(ax, p, p + size * t, color=GREEN, lw=2.2, scale=14)
    ax.text(X[55], w[55] + 0.22, "centrifugal tension\n"
            "$T(x) = \\frac{1}{2}\\,m\\Omega^2R^2(1 - x^2)$",
            color=GREEN, fontsize=12, ha="center")
    # flap loads
    for j in (60, 160, 195):
        arrow(ax, (X[j], w[j] - 0.3), (X[j], w[j] - 0.05), color=ORANGE,
              lw=1.5, scale=11)
    ax.text(X[175], w[175] - 0.36, "air load $\\frac{\\gamma}{6}F$",
            color="#a36b00", fontsize=12)
    # coordinate
    arrow(ax, (x0, -0.5), (x0 + 1.6, -0.5), lw=1.2, scale=12)
    ax.text(x0 + 1.6, -0.58, "$x = r/R$", ha="right", va="top", fontsize=13)
    ax.text(x0, -0.58, "0", ha="center", va="top", fontsize=12)
    ax.plot([x0 + 1.6] * 2, [-0.52, -0.48], color="k")
    ax.text(x0 + 1.6, -0.44, "1", ha="center", fontsize=12)
    ax.text(1.1, 0.9, "$\\kappa w'''' + \\ddot w - "
            "[\\frac{1}{2}(1 - x^2)\\,w']' = \\frac{\\gamma}{6}F$, "
            "$\\kappa = EI/(m\\Omega^2R^4) = 1/\\lambda^2$",
            fontsize=13, ha="center")
    frame(ax, (-0.2, 2.35), (-0.72, 1.0))
    fig.subplots_adjust(left=0.01, right=0.99, top=0.99, bottom=0.01)
    return fig


def main():
    for name, make in (("ch05_forward_flight_disk", forward_flight_disk),
                       ("ch05_hingeless_blade", hingeless_blade)):
        fig = make()
        fig.savefig(HERE / f"{name}.svg", metadata={"Date": None})
        if PREVIEW:
            fig.savefig(PREVIEW / f"{name}.png", dpi=80)
        plt.close(fig)


if __name__ == "__main__":
    main()
