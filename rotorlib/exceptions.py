"""The exceptions and warnings rotorlib raises beyond Python's own (floor 0: no rotorlib imports).

Bad input is a ``ValueError`` or ``TypeError`` naming the argument. What is left are the two ways a method
can fall short on good input, each reported one way everywhere:

- :class:`ConvergenceError`: an iteration (a secant loop, a bracketed root, an adaptive integrator) did not
  reach its tolerance; the message gives the residual and what would help. It is both a ``RuntimeError``
  and a ``ValueError``, so code written against either of the library's earlier reports still catches it.
- :class:`ResolutionWarning`: an answer is returned, but the discretisation is near the edge of what it
  resolves; the message gives a rough error. Beyond that edge the answer is refused (a ``ValueError``).
"""

__all__ = ["ConvergenceError", "ResolutionWarning"]


class ConvergenceError(RuntimeError, ValueError):
    """An iterative method did not reach its tolerance: no answer is returned."""


class ResolutionWarning(RuntimeWarning):
    """The discretisation barely resolves the answer (time elements too long for the fastest motion of the
    system, say): the answer is returned with a rough error estimate, not to be trusted far."""
