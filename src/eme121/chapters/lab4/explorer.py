"""The chapter's live explorer: the controls it features first (their span, start and unit: angles
in degrees), the plots and the run length; every other parameter and initial condition gets a
control too. See :mod:`eme121.web.live`."""
from ...web.live import DEG, FT, LBF, MPH, TIME, Series, Slider, Spec, in_degrees

EXPLORERS = {s.model_id: s for s in [
    *(Spec(model_id,
           (Slider("k_u", (0.5, 0.9, 1.0, 1.1), "", default=0.9, label="k_u", tex="k_u"),
            Slider("U", (10, 20, 40, 60), "mph", MPH, 20),
            Slider("delta0", (0.5, 1, 2), "deg", DEG, 1, "δ0", tex=r"\delta_0")),
           # the GUI's panels: the path, the lateral speed, the yaw rate, the tire forces, the
           # slip angles
           ((Series("X", "X (ft)", FT), Series("Y", "Y (ft)", FT)),
            (TIME, Series("v", "lateral speed v (mph)", MPH)), (TIME, in_degrees("r", "yaw rate r")),
            (TIME, Series("Y_f", "front tire force Y_f (lbf)", LBF),
             Series("Y_r", "rear tire force Y_r (lbf)", LBF)),
            (TIME, in_degrees("alpha_f", "front slip angle"), in_degrees("alpha_r", "rear slip angle"))),
           30.0, n_points=301, note=note)
      for model_id, note in (
          ("lab4_nonlinear", "a run stops where a slip angle passes 15 deg (the linear tire law's limit)"),
          ("lab4_linear", "the small-angle equations the GUI integrates; a run stops where a slip "
                          "angle passes 15 deg"))),
]}
