"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_degrees, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("hw_p2",
         (Slider("F0", (0, 5, 10, 20), "N", default=10, tex="F_0"),
          Slider("t_off", (0.25, 0.5, 1), "s", default=0.5, tex="t_{off}"),
          Slider("k", (50, 100, 200), "N/m", default=100)),
         ((TIME, in_degrees("theta", "θ")), (TIME, in_si("x", "x", "m")), (TIME, in_si("N", "N", "N"))), 10.0),
]}
