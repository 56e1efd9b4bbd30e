"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("final_p3",
         (Slider("U0", (-1, -0.5, 0.5, 1, 2), "m/s", default=1, tex="U_0"),
          Slider("b", (0.2, 0.35, 0.5), "m", default=0.35),
          Slider("r0", (0.02, 0.05, 0.1, 0.2), "rad/s", default=0.05, label="r(0)", tex="r(0)")),
         ((in_si("X", "X", "m"), in_si("Y", "Y", "m")), (TIME, in_si("r", "r", "rad/s"))), 2.5),
]}
