"""Timing benchmarks: each prints its time, a baseline timed in the same run, and the ratio.

These machines are shared and noisy, so absolute times mean little; a ratio
against a baseline measured seconds earlier on the same machine does. Each
timing is the best of several repeats (the least disturbed one).

Usage: ``python benchmarks/run.py`` (``make bench``); ``--quick`` for fewer repeats.
"""

import argparse
import math
import sys
import timeit

import numpy as np

import rotorlib as rl

BENCHMARKS = []


def benchmark(name, target_ratio=None, target_seconds=None):
    """Register ``func() -> (candidate, baseline, check)``; each a zero-argument callable.

    ``target_ratio``: the baseline must take at least this many times longer;
    ``target_seconds``: the candidate must take less than this (an absolute
    target, for the record; shared machines make it the noisier of the two).
    """

    def register(func):
        BENCHMARKS.append((name, func, target_ratio, target_seconds))
        return func

    return register


def best_of(func, repeat):
    timer = timeit.Timer(func)
    number, _ = timer.autorange()
    return min(timer.repeat(repeat=repeat, number=number)) / number


@benchmark("amplification factor, 10^6 points: vectorized vs Python loop", target_ratio=20.0)
def amplification_factor():
    beta = np.linspace(0.0, 3.0, 1_000_000)
    zeta = 0.1
    beta_list = beta.tolist()

    def candidate():
        return rl.vibration.amplification_factor(beta, damping_ratio=zeta)

    def baseline():
        return [1.0 / math.sqrt((1 - b * b) ** 2 + (2 * zeta * b) ** 2) for b in beta_list]

    def check():
        return np.max(np.abs(candidate() - np.array(baseline())))

    return candidate, baseline, check


def _book_cubic_frequencies(speed, n_elements=200, n_modes=5):
    """The book's approach: cubic elements assembled one by one in a Python loop, dense eigensolver."""
    from scipy.linalg import eigh

    h = 1.0 / n_elements
    n = 2 * (n_elements + 1)
    m_glob, k_glob = np.zeros((n, n)), np.zeros((n, n))
    me = h / 420 * np.array([[156, 22 * h, 54, -13 * h], [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                             [54, 13 * h, 156, -22 * h], [-13 * h, -3 * h * h, -22 * h, 4 * h * h]])
    ke = 1 / h**3 * np.array([[12, 6 * h, -12, 6 * h], [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                              [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h * h, -6 * h, 4 * h * h]])
    t, w = np.polynomial.legendre.leggauss(4)  # exact: G quadratic times H' H' quartic
    for e in range(n_elements):
        kg = np.zeros((4, 4))
        for tq, wq in zip(t, w, strict=True):   # G(x) H' H'^T, G = lam^2 (1 - x^2)/2
            s = 0.5 * (tq + 1.0)
            x = (e + s) * h
            d = np.array([(-6 * s + 6 * s * s) / h, 1 - 4 * s + 3 * s * s, (6 * s - 6 * s * s) / h, 3 * s * s - 2 * s])
            kg += 0.5 * h * wq * 0.5 * speed**2 * (1 - x * x) * np.outer(d, d)
        idx = slice(2 * e, 2 * e + 4)
        m_glob[idx, idx] += me
        k_glob[idx, idx] += ke + kg
    free = slice(2, n)
    vals = eigh(k_glob[free, free], m_glob[free, free], eigvals_only=True)
    return np.sqrt(vals[:n_modes])


@benchmark("rotating beam, 5 modes at λ = 12: default vs book (200 cubic, loop, dense)", target_ratio=30.0)
def rotating_beam():
    def candidate():
        return rl.fem.uniform_beam_frequencies(speed=12.0, n_modes=5)

    def baseline():
        return _book_cubic_frequencies(12.0)

    def check():  # default is the more accurate one: the difference is the book approach's error
        return np.max(np.abs(baseline() / candidate() - 1))

    return candidate, baseline, check


@benchmark("Campbell sweep, 100 speeds x 5 modes (target < 1 s) vs 100 book solves", target_seconds=1.0)
def campbell_sweep():
    speeds = np.linspace(0.0, 12.0, 100)
    beam = rl.fem.RotatingBeam.uniform()

    def candidate():
        return rl.fem.campbell(beam, speeds=speeds, n_modes=5).frequencies

    def baseline():
        return np.array([_book_cubic_frequencies(s) for s in speeds])

    def check():  # the book approach's error: round-off of its dense solve, ~1e-6 on mode 1 at low speed
        return np.max(np.abs(np.array([_book_cubic_frequencies(s) for s in speeds[::20]])
                             / rl.fem.campbell(beam, speeds=speeds[::20], n_modes=5).frequencies - 1))

    return candidate, baseline, check


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats")
    args = parser.parse_args(argv)
    repeat = 2 if args.quick else 5
    failed = False
    print(f"{'benchmark':78s} {'time':>11s} {'baseline':>11s} {'speed-up':>9s}  {'target':>8s}")
    for name, func, target, seconds in BENCHMARKS:
        candidate, baseline, check = func()
        diff = check()
        t_new, t_base = best_of(candidate, repeat), best_of(baseline, repeat)
        ratio = t_base / t_new
        ok = (target is None or ratio >= target) and (seconds is None or t_new < seconds)
        failed |= not ok
        goal = f">= {target:g}x" if target else f"< {seconds:g} s" if seconds else "-"
        print(f"{name:78s} {t_new * 1e3:9.2f}ms {t_base * 1e3:9.1f}ms {ratio:8.1f}x  {goal:>8s} "
              f"{'ok' if ok else 'MISSED'}   (max difference {diff:.1e})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
