"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_degrees, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("hw_p3",
         (Slider("Omega", (2, 3, 3.81, 4, 5, 6), "rad/s", default=4, label="Ω", tex=r"\Omega"),
          Slider("n_cycles", (1, 3, 6), "", default=3, label="periods", tex="n_{cycles}"),
          Slider("F0", (10, 20, 40), "N", default=20, tex="F_0")),
         ((TIME, in_degrees("theta", "θ")), (TIME, in_si("r", "r", "m")), (TIME, in_si("x", "x", "m"))), 10.0),
]}
