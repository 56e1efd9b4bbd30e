"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("hw_p5",
         (Slider("F0", (10, 20, 40, 60), "N", default=20, tex="F_0"),
          Slider("t_f", (0.25, 0.5, 1), "s", default=1, tex="t_f"),
          Slider("mu", (0.1, 0.3, 0.6), "", default=0.3, label="μ", tex=r"\mu")),
         ((TIME, in_si("x_rel", "x_rel", "m")), (TIME, in_si("x_dot", "x'", "m/s")),
          (TIME, in_si("friction_ratio", "|F_f|/(μN)", ""))), 5.0,
         note="a run stops where the cylinder would slip"),
]}
