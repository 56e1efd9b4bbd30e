"""eme121: the verified, executable edition of UC Davis EME 121.

The physics lives here; the book's notebooks are narrative over it.
Entry points: :mod:`eme121.models` (the model contract), :func:`eme121.simulate.simulate`.
"""
from .errors import ParameterError, SimulationError, StateLimitError, UnknownModelError

__version__ = "0.1.0"
__all__ = ["ParameterError", "SimulationError", "StateLimitError", "UnknownModelError"]
