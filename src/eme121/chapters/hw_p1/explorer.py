"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_degrees, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("hw_p1",
         (Slider("F0", (0, 4, 8, 16, 24), "N", default=8, tex="F_0"),
          Slider("t_off", (0.25, 0.5, 1), "s", default=0.5, tex="t_{off}"),
          Slider("k", (25, 50, 100), "N/m", default=50)),
         ((TIME, in_si("x", "x", "m")), (TIME, in_degrees("theta", "θ")), (TIME, in_si("N", "N", "N"))), 8.0),
]}
