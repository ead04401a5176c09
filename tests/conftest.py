import os

from hypothesis import settings

# Plots in tests are drawn off-screen; set before anything imports matplotlib.
os.environ.setdefault("MPLBACKEND", "Agg")

# Deterministic property tests: the same examples on every run and machine.
settings.register_profile("rotorlib", derandomize=True, deadline=None, database=None)
settings.load_profile("rotorlib")

# Each area's ``entries.py`` is loaded by the registry (tests/registry), not collected by --doctest-modules:
# the files share a name, one per area directory.
collect_ignore_glob = ["*/entries.py"]
