"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_degrees, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("final_p1",
         (Slider("Omega", (6, 8, 10, 10.49, 12, 14), "rad/s", default=10, label="Ω", tex=r"\Omega"),
          Slider("n_cycles", (2, 4, 8), "", default=4, label="periods", tex="n_{cycles}"),
          Slider("F0", (250, 500, 1000), "N", default=500, tex="F_0")),
         ((TIME, in_degrees("theta", "θ")), (TIME, in_si("x", "x", "m")), (TIME, in_si("T", "T", "N"))), 8.0),
]}
