"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, StabilityMap, Sweep, in_degrees, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("lab5_slip",
         (Slider("U", (10, 22.5, 30, 40), "m/s", default=22.5),
          Slider("gain", (0.8, 1.0, 1.2), "", default=0.8, tex=r"\text{gain}"),
          Slider("f", (0.5, 1, 2), "Hz", default=2)),
         ((TIME, in_si("r", "r", "rad/s")), (TIME, in_degrees("theta", "θ")), (TIME, in_si("delta", "δ", "m"))),
         20.0, n_points=401,
         # the handout's gain study: one run per gain overlaid, and where the gain stabilizes
         sweep=Sweep("gain", (0.8, 0.9, 1.0, 1.1, 1.2), "I/(m a b)"),
         stability=StabilityMap("gain", "f", x_span=(0.5, 3.0), y_span=(0.3, 4.0))),
    Spec("lab5_noslip",
         (Slider("U", (10, 22.5, 30, 40), "m/s", default=22.5),
          Slider("gain", (0.8, 1.0, 1.2), "", default=0.8, tex=r"\text{gain}"),
          Slider("f", (0.5, 1, 2), "Hz", default=2)),
         ((TIME, in_si("r", "r", "rad/s")), (TIME, in_degrees("theta", "θ")), (TIME, in_si("delta", "δ", "m"))),
         20.0, n_points=401,
         sweep=Sweep("gain", (0.8, 0.9, 1.0, 1.1, 1.2), "I/(m a b)"),
         stability=StabilityMap("gain", "f", x_span=(0.5, 3.0), y_span=(0.3, 4.0))),
]}
