"""Known answers the tests and benchmarks compare the fixes against (docs/validation.md): closed
forms and independent solutions, not used by a simulation.

- :mod:`~vortexfiber.reference.beam`: beams and shafts (cantilever deflection, the elastica,
  bending and torsion frequencies).
- :mod:`~vortexfiber.reference.impact`: the bead-wall impact model (restitution, impulse,
  critical angle).
"""
