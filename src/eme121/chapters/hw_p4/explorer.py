"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_degrees, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("hw_p4",
         (Slider("s", (0.95, 1, 1.05), "", default=1),
          Slider("F0", (0, 15, 30), "N", default=15, tex="F_0"),
          Slider("Omega", (4, 8, 12), "rad/s", default=8, label="Ω", tex=r"\Omega")),
         ((TIME, in_degrees("theta", "θ")), (TIME, in_si("x", "x", "m")), (TIME, in_si("T", "T", "N"))), 5.0,
         note="a run stops where the block leaves its guide (|x| = 2 m)"),
]}
