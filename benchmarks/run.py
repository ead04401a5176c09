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


def benchmark(name, target_ratio=None):
    """Register ``func() -> (candidate, baseline, check)``; each a zero-argument callable."""

    def register(func):
        BENCHMARKS.append((name, func, target_ratio))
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
        return rl.vibration.amplification_factor(beta, zeta)

    def baseline():
        return [1.0 / math.sqrt((1 - b * b) ** 2 + (2 * zeta * b) ** 2) for b in beta_list]

    def check():
        return np.max(np.abs(candidate() - np.array(baseline())))

    return candidate, baseline, check


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats")
    args = parser.parse_args(argv)
    repeat = 3 if args.quick else 7
    failed = False
    print(f"{'benchmark':66s} {'time':>10s} {'baseline':>10s} {'speed-up':>9s}  target")
    for name, func, target in BENCHMARKS:
        candidate, baseline, check = func()
        diff = check()
        t_new, t_base = best_of(candidate, repeat), best_of(baseline, repeat)
        ratio = t_base / t_new
        ok = target is None or ratio >= target
        failed |= not ok
        print(f"{name:66s} {t_new * 1e3:8.2f}ms {t_base * 1e3:8.1f}ms {ratio:8.1f}x  "
              f"{'>= ' + format(target, 'g') + 'x' if target else '-':>6s} {'ok' if ok else 'BELOW TARGET'}"
              f"   (max difference {diff:.1e})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
