"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import DEG, TIME, Slider, Spec, in_degrees, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("lab1",
         (Slider("f", (0.5, 1, 2), "Hz", default=1),
          Slider("theta0", (10, 30, 45, 55, 80), "deg", DEG, 45, "θ(0)", tex=r"\theta(0)"),
          Slider("r0", (1, 1.5, 2), "m", default=1, label="r(0)", tex="r(0)")),
         ((TIME, in_degrees("theta", "θ")), (TIME, in_si("r", "r", "m")),
          (in_degrees("theta", "θ"), in_si("r", "r", "m"))),
         10.0, n_points=401),
]}
