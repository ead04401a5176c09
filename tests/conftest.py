import os

# Plots in tests are drawn off-screen; set before anything imports matplotlib.
os.environ.setdefault("MPLBACKEND", "Agg")
