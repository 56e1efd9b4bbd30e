"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("midterm_p2",
         (Slider("tau0", (1, 2, 3, 5, 8), "N m", default=3, label="τ0", tex=r"\tau_0"),
          Slider("t_off", (0.5, 1, 2, 3), "s", default=2, tex="t_{off}"),
          Slider("k", (200, 400, 800), "N/m", default=400)),
         ((TIME, in_si("theta_dot", "θ'", "rad/s")), (TIME, in_si("x", "x", "m")),
          (TIME, in_si("friction_ratio", "|F_f|/(μN)", "")),), 6.0,
         note="a run stops where the cylinder would slip"),
]}
