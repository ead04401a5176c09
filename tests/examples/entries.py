"""Registry entries: rotorlib.examples (the chapter-5 rotor and flight cases)."""

from registry import Entry

from rotorlib import examples

_ROTOR = dict(n_blades=4, lock_number=5.5, solidity=0.07, lift_slope=5.73, drag_coefficient=0.01, speed=6.9,
              root="clamped", hub_offset=0.0, flexural_stiffness=1.0, mass_per_length=1.0, name="test")
_DIMENSIONS = dict(name="test", n_blades=4, radius_m=4.91, rotor_speed_rad_s=44.4, chord_m=0.27,
                   flap_inertia_kg_m2=231.7, flap_spring_n_m_rad=113330.0, lift_slope=6.113, source="test")
_CASE = dict(advance_ratio=0.3, collective=0.15, twist=-0.14, cyclic_cos=0.03, cyclic_sin=-0.09, disk_angle=0.07)

ENTRIES = [
    Entry(examples.Rotor, _ROTOR),
    Entry(examples.Rotor.blade, dict(n_elements=8, order=5), counts=("n_elements",),
          call=lambda **kw: examples.Rotor(**_ROTOR).blade(**kw)),
    Entry(examples.hingeless_rotor, {}),
    Entry(examples.FlightCase, _CASE),
    Entry(examples.FlightCase.from_degrees, dict(advance_ratio=0.3, collective=8.5, twist=-8.0, cyclic_cos=1.8,
                                                  cyclic_sin=-5.4, disk_angle=3.9)),
    Entry(examples.book_flight_cases, {}),
    Entry(examples.RotorDimensions, _DIMENSIONS),
    Entry(examples.RotorDimensions.lock_number, dict(air_density=1.225),
          call=lambda **kw: examples.RotorDimensions(**_DIMENSIONS).lock_number(**kw)),
    Entry(examples.RotorDimensions.flexural_stiffness, dict(speed=6.9),
          call=lambda **kw: examples.RotorDimensions(**_DIMENSIONS).flexural_stiffness(**kw)),
    Entry(examples.bo105_dimensions, {}),
    Entry(examples.Rotor.modal_basis, dict(n_modes=2), counts=("n_modes",),
          call=lambda **kw: examples.Rotor(**_ROTOR).modal_basis(**kw)),
    Entry(examples.Rotor.aero_scale, dict(lock_number=3.0),
          call=lambda **kw: examples.Rotor(**_ROTOR).aero_scale(**kw)),
]

ENTRIES += [
    Entry(examples.mathieu_system, dict(a=1.0, q=0.5)),
    Entry(examples.book_oscillator, dict(n_harmonics=3), counts=("n_harmonics",)),
    Entry(examples.OscillatorExample, dict(system=examples.book_oscillator(n_harmonics=1).system,
                                           solution=examples.book_oscillator(n_harmonics=1).solution,
                                           n_harmonics=1),
          skip={"system": "a record: stored as given", "solution": "a record: stored as given",
                "n_harmonics": "a record: stored as given"}),
]
