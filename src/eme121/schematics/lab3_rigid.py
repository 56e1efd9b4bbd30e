"""Lab 3's rigid-rod slider-crank: the drawing of :mod:`.lab3`, with the rigid model's rod force
S and wall force N_P."""
from .lab3 import spec

SPEC = spec(rigid=True)
