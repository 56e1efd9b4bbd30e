"""The model contract: the declarations a model module makes (:mod:`.declarations`),
:class:`Model` and :class:`Bound` (:mod:`.model`), and the registry of the book's models
(:mod:`.registry`)."""
from .declarations import Condition, Derivation, Display, Example, InputSwitch, Param, ParamRule, StateLimit
from .model import Bound, Model

__all__ = ["Bound", "Condition", "Derivation", "Display", "Example", "InputSwitch", "Model", "Param", "ParamRule",
           "StateLimit"]
