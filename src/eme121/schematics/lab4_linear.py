"""Lab 4's linear model draws as the nonlinear one (the same car, frames and names)."""
from .lab4_nonlinear import SPEC  # noqa: F401
