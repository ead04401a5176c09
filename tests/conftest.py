import os

from hypothesis import settings

# Plots in tests are drawn off-screen; set before anything imports matplotlib.
os.environ.setdefault("MPLBACKEND", "Agg")

# Deterministic property tests: the same examples on every run and machine.
settings.register_profile("rotorlib", derandomize=True, deadline=None, database=None)
settings.load_profile("rotorlib")
