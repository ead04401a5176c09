"""Registry entries: rotorlib.widgets (explorers draw one frame into a small figure; sliders over tiny frames)."""

from matplotlib.figure import Figure
from registry import Entry

from rotorlib import widgets

_FIG = Figure(figsize=(2.0, 1.5))


def _tiny(fig, *, amplitude=0.5, phase=0.0):
    fig.add_subplot().plot([0.0, 1.0], [phase, amplitude])


def _explorer(target, kwargs, **options):
    """An explorer entry drawing into the one small figure (cleared first, so frames do not pile up)."""
    def call(**kw):
        _FIG.clear()
        return target(**kw)
    return Entry(target, {"fig": _FIG, **kwargs}, call=call, draws=True, **options)


ENTRIES = [
    Entry(widgets.live, dict(draw=_tiny, figsize=(1.0, 1.0), amplitude=(0.0, 1.0, 0.5), phase=[0.0, 1.0]),
          draws=True),
    Entry(widgets.scrubber, dict(draw=_tiny, figsize=(1.0, 1.0), dpi=10, amplitude=[0.0, 1.0]), counts=("dpi",),
          draws=True),
    _explorer(widgets.free_vibration_explorer, dict(damping_ratio=0.3, natural_frequency=6.0, x0=1.0, v0=0.5,
                                                    duration=2.0)),
    _explorer(widgets.forced_vibration_explorer, dict(damping_ratio=0.1, frequency_ratio=0.8, beta_max=2.0,
                                                      periods=3), counts=("periods",)),
    _explorer(widgets.two_dof_explorer, dict(mass_ratio=0.5, stiffness_ratio=1.0, points=50), counts=("points",)),
    _explorer(widgets.beam_mode_explorer, dict(boundary="clamped-free", mode=2), counts=("mode",)),
    _explorer(widgets.inflow_explorer, dict(advance_ratio=0.2, model="drees", thrust_coefficient=0.006,
                                            disk_angle_deg=3.0)),
    _explorer(widgets.flap_explorer, dict(advance_ratio=0.3, lock_number=8.0, n_harmonics=3),
              counts=("n_harmonics",)),
    _explorer(widgets.time_element_explorer, dict(n_nodes=6, n_elements=2, n_harmonics=2, nodes="lobatto"),
              counts=("n_nodes", "n_elements", "n_harmonics")),
    _explorer(widgets.rotating_beam_explorer, dict(speed=3.0, root="clamped", n_elements=3, n_modes=2),
              counts=("n_elements", "n_modes")),
    _explorer(widgets.transition_matrix_explorer, dict(n_steps=8, q=1.0, a=1.0), counts=("n_steps",)),
    _explorer(widgets.mathieu_explorer, dict(a=2.0, q=1.0)),
    _explorer(widgets.flap_stability_explorer, dict(lock_number=8.0, advance_ratio=0.3, flap_frequency=1.05)),
    _explorer(widgets.hover_stability_explorer, dict(lock_number=5.5, n_modes=2), counts=("n_modes",)),
    _explorer(widgets.forward_flight_explorer, dict(advance_ratio=0.3, collective=8.5, cyclic_sin=-5.4,
                                                    inflow="uniform")),
]
