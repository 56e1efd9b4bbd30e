"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("lab2",
         (Slider("omega_des", (1, 3.142, 5.655, 8), "rad/s", default=3.142, label="ω_des", tex=r"\omega_{des}"),
          Slider("K_p", (0, 5, 10, 20), "N m s/rad", default=10, tex="K_p"),
          Slider("f_n", (0.5, 1, 2), "Hz", default=1, tex="f_n")),
         ((TIME, in_si("y", "y", "m")), (TIME, in_si("theta_dot", "θ'", "rad/s")), (TIME, in_si("tau", "τ", "N m"))),
         10.0, n_points=301, note="a run stops where the mass leaves the disk"),
]}
