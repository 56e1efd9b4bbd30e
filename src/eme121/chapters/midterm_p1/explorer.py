"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import DEG, TIME, Slider, Spec, in_degrees, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("midterm_p1",
         (Slider("theta0", (5, 10, 20, 30, 45), "deg", DEG, 5, "θ(0)", tex=r"\theta(0)"),
          Slider("phi0", (-30, -15, 0, 15, 30), "deg", DEG, 0, "φ(0)", tex=r"\phi(0)"),
          Slider("m", (0.1, 0.25, 0.5, 1.0), "kg", default=0.25)),
         ((TIME, in_degrees("theta", "θ")), (TIME, in_degrees("phi", "φ")), (TIME, in_si("N", "N", "N"))), 0.6,
         note="a run stops where the guide's normal force N would turn negative (lift-off)"),
]}
