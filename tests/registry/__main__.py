"""Print the tally of the registry's mutations: ``python tests/registry`` from the repository root."""

import sys
import warnings
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import registry  # after the path insert above


def main():
    tally, failures = Counter(), []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for entry in registry.entries():
            for argument, _label, value in registry.mutations(entry):
                try:
                    tally[registry.outcome(entry, argument, value)] += 1
                except registry.Unacceptable as exc:
                    failures.append(str(exc))
    import matplotlib.pyplot as plt

    plt.close("all")
    calls = sum(tally.values()) + len(failures)
    print(f"{len(registry.entries())} entries, {calls} mutated calls: {tally[registry.NAMED]} named errors, "
          f"{tally[registry.FINITE]} finite results, {len(failures)} unacceptable")
    for line in failures:
        print("  " + line)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
