"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("hw_7_2e",
         (Slider("I_2", (0.09, 0.1, 0.11, 0.12, 0.14, 0.16), "kg m^2", default=0.1, label="I₂", tex="I_2"),
          Slider("q0", (0.01, 0.1, 1), "rad/s", default=0.1, label="q(0)", tex="q(0)"),
          Slider("p0", (5, 10, 20), "rad/s", default=10, label="p(0)", tex="p(0)")),
         ((TIME, in_si("p", "p", "rad/s")), (TIME, in_si("q", "q", "rad/s")), (TIME, in_si("r", "r", "rad/s"))),
         6.0, n_points=301),
]}
