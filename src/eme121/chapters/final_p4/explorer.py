"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
import math

from ...web.live import TIME, Slider, Spec, in_degrees, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("final_p4",
         (Slider("omega0", (0.5, 1, 2, 4, 8), "rad/s", default=2, label="ω0", tex=r"\omega_0"),
          Slider("L", (0.15, 0.3, 0.45), "m", default=0.3),
          Slider("R", (0.05, 0.1, 0.15), "m", default=0.1)),
         ((TIME, in_degrees("psi", "ψ")), (TIME, in_degrees("phi", "φ")), (TIME, in_si("normal", "normal force", "N"))),
         math.pi),
]}
