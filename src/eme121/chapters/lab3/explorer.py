"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import TIME, Slider, Spec, in_si

EXPLORERS = {s.model_id: s for s in [
    Spec("lab3",
         (Slider("tau0", (3, 7, 12), "N m", default=7, label="τ0", tex=r"\tau_0"),
          Slider("zeta", (0.1, 0.2, 0.5, 0.9), "", default=0.2, label="ζ", tex=r"\zeta"),
          Slider("f_n", (10, 30, 100), "Hz", default=100, tex="f_n")),
         ((TIME, in_si("rpm", "speed", "rpm")), (TIME, in_si("delta", "δ", "m")),
          (TIME, in_si("F_piston", "F_piston", "N")), (TIME, in_si("a_g", "a_g", "m/s^2"))), 1.0,
         n_points=301,
         # it starts at the stiff spring: the drawing magnifies the deflection 50 times, which at
         # 10 Hz swings the piston metres off the crank and shrinks the mechanism to a dot
         note="the spring's deflection x - f(θ) is drawn 50 times magnified"),
    # the rigid rod (no spring): the crank's speed and the piston's force alone
    Spec("lab3_rigid",
         (Slider("tau0", (3, 7, 12), "N m", default=7, label="τ0", tex=r"\tau_0"),),
         ((TIME, in_si("rpm", "speed", "rpm")), (TIME, in_si("F_piston", "F_piston", "N")),
          (TIME, in_si("a_g", "a_g", "g"))), 1.0, n_points=301),
]}
