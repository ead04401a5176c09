"""Registry entries: rotorlib.beams (analytical Euler-Bernoulli beams)."""

import numpy as np
from registry import Entry

from rotorlib import beams

ENTRIES = [
    Entry(beams.characteristic_roots, dict(boundary="clamped-free", n_modes=3), counts=("n_modes",)),
    Entry(beams.asymptotic_roots, dict(boundary="free-free", n_modes=3), counts=("n_modes",)),
    Entry(beams.natural_frequencies, dict(boundary="pinned-free", n_modes=2, flexural_stiffness=2.0,
                                          mass_per_length=0.5, length=3.0), counts=("n_modes",)),
    Entry(beams.mode_shape, dict(boundary="clamped-free", mode=2, x=np.linspace(0.0, 1.5, 5), length=1.5,
                                 derivative=1), counts=("mode", "derivative")),
    Entry(beams.uniform_modes, dict(boundary="pinned-free", n_modes=2, length=2.0, points=9),
          counts=("n_modes", "points")),
    Entry(beams.UniformBeamModes, dict(boundary=None, length=None, x=None, shapes=None, roots=None),
          skip={k: "a record: stores computed values" for k in ("boundary", "length", "x", "shapes", "roots")}),
    Entry(beams.UniformBeamModes.plot, dict(ax=None),
          call=lambda **kw: beams.uniform_modes(boundary="clamped-free", n_modes=2, points=9).plot(**kw), draws=True,
          skip={"ax": "a matplotlib Axes (None draws a new figure)"}),
]
