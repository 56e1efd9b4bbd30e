"""Lab 5's no-slip trailer: the drawing of :mod:`.lab5_slip`, its tire force a reaction."""
from .lab5_slip import spec

SPEC = spec(slip=False)
