"""Final exam, problem 4 (document 2.3.4): the printed equations and claims, checked."""
import sympy as sp

from . import Entry


def _model():
    from ..models.final_p4 import MODEL
    return MODEL


def _entries():
    MID = "final_p4"

    def bracket(s, with_L=True):  # I_x / M = I_z / M about O (with L^2) or at the c.g.
        return s["R"] ** 2 / 4 + s["h"] ** 2 / 12 + (s["L"] ** 2 if with_L else 0)

    def wd(s):  # the no-slip result of part (b), substituted where the document still has it
        return s["L"] / s["R"] * s["omega_0"]

    def zero(matrix):
        return all(sp.simplify(x) == 0 for x in matrix)

    def syms():
        d = _model().derivation
        return d.symbols

    def i_cg():
        d, s = _model().derivation, syms()
        M, R, h = s["M"], s["R"], s["h"]
        printed = sp.diag(M * (3 * R**2 + h**2) / 12, M * R**2 / 2, M * (3 * R**2 + h**2) / 12)
        ok = zero(printed - d.extra["I_cg"])
        return ok, ("equals the centroidal tensor integrated over the solid cylinder in "
                    "cylindrical coordinates (axis along y)")

    def i_o_parallel():
        d, s = _model().derivation, syms()
        shift = s["M"] * sp.diag(s["L"] ** 2, 0, s["L"] ** 2)
        ok = zero(d.extra["I_cg"] + shift - d.extra["I_O"])
        return ok, "I_cg + M diag(L^2, 0, L^2) equals I_cg + inertia_of_point_mass(M, L A.y)"

    def i_o():
        d, s = _model().derivation, syms()
        M = s["M"]
        printed = sp.diag(M * bracket(s), M * s["R"] ** 2 / 2, M * bracket(s))
        return zero(printed - d.extra["I_O"]), "equals the parallel-axis tensor about O"

    def h_vector():
        d, s = _model().derivation, syms()
        M = s["M"]
        printed = sp.Matrix([0, -M * s["R"] ** 2 / 2 * wd(s), M * bracket(s) * s["omega_0"]])
        return (zero(printed - d.extra["H_O"]),
                "equals RigidBody.angular_momentum(O, N) in Oxyz, with omega_disk = L omega0/R")

    def h_label():
        # the vector printed as "H_0" in part (e) is dH_0/dt, not H_0
        d, s = _model().derivation, syms()
        vec = sp.Matrix([s["M"] * s["R"] ** 2 / 2 * wd(s) * s["omega_0"], 0, 0])
        is_rate = zero(vec - d.extra["dH"])
        is_not_h = not zero(vec - d.extra["H_O"])
        return is_rate and is_not_h, ("the vector (M R^2/2 omega_disk omega0, 0, 0) equals dH_0/dt "
                                      "(Vector.dt in N), and differs from H_0 = (0, -M R L omega0/2, "
                                      "I_z omega0)")

    def frame_rate_twice():
        d = _model().derivation
        H = d.extra["H_O"]  # components in Oxyz at the prescribed motion: constants
        N, A, D = d.extra["frames"]
        s = syms()
        # in general H_0's Oxyz components hold only the rates psi', phi' (no angles): with the
        # rates constant they are constant, and the derivative relative to Oxyz vanishes
        from sympy.physics.mechanics import dynamicsymbols, find_dynamicsymbols
        psi, phi = dynamicsymbols("psi phi")
        tt = dynamicsymbols._t
        rates = {psi.diff(tt): sp.Symbol("a"), phi.diff(tt): sp.Symbol("b")}
        found = set().union(*(find_dynamicsymbols(e.xreplace(rates))
                              for e in d.extra["H_O_general"]))
        relative_zero = not found  # no angle left once the rates are named
        w = sp.Matrix([0, 0, s["omega_0"]])
        cross = w.cross(H)
        ok = relative_zero and zero(cross - d.extra["dH"]) and zero(d.extra["dH_frame"] - d.extra["dH"])
        return ok, ("H_0's components in Oxyz are constant, so (dH_0/dt)_Oxyz = 0 and "
                    f"dH_0/dt = omega x H_0 = ${sp.latex(cross.T)}^T$; the printed sum counts "
                    "omega x H_0 twice")

    def centripetal_claim():
        d = _model().derivation
        r = d.extra["reactions"]
        rs = d.extra["reaction_symbols"]
        N, A, D = d.extra["frames"]
        O, C, P = d.extra["points"]
        s = syms()
        M, R, L, w0, g = s["M"], s["R"], s["L"], s["omega_0"], s["g"]
        friction = rs["F_r"] * A.y
        m_fric = sp.simplify(P.pos_from(O).cross(friction).dot(A.x).subs(r))
        m_normal = sp.simplify(P.pos_from(O).cross(rs["N_n"] * A.z).dot(A.x).subs(r))
        m_weight = C.pos_from(O).cross(-M * g * A.z).dot(A.x)
        net = sp.simplify(m_fric + m_normal + m_weight)
        ok = (sp.simplify(m_fric + M * L * R * w0**2) == 0
              and sp.simplify(net - d.extra["dH"][0]) == 0
              and sp.simplify(net - M * L * R * w0**2) != 0)
        return ok, (f"about O along x: friction ${sp.latex(m_fric)}$, normal force "
                    f"${sp.latex(m_normal)}$, gravity ${sp.latex(m_weight)}$; net "
                    f"${sp.latex(net)}$ = dH_0/dt (with the document's assumption of no radial "
                    "pivot force)")

    return [
        Entry("final_p4-icg", MID, "2.3.4 (a), the centroidal tensor",
              r"\begin{bmatrix} \frac{1}{12}M(3R^2 + h^2) & 0 & 0 \\ 0 & \frac{MR^2}{2} & 0 \\ 0 & 0 & \frac{1}{12}M(3R^2 + h^2) \end{bmatrix}",
              kind="claim", verify=i_cg, notation="code"),
        Entry("final_p4-parallel", MID, "2.3.4 (a), the parallel-axis theorem",
              r"[I_0] &= [I_{cg}] + M \begin{bmatrix} L^2 & 0 & 0 \\ 0 & 0 & 0 \\ 0 & 0 & L^2 \end{bmatrix}",
              kind="claim", verify=i_o_parallel, notation="code"),
        Entry("final_p4-io", MID, "2.3.4 (a), the tensor about O",
              r"\begin{bmatrix} M\left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right) & 0 & 0 \\ 0 & \frac{MR^2}{2} & 0 \\ 0 & 0 & M\left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right) \end{bmatrix}",
              kind="claim", verify=i_o, notation="code"),
        Entry("final_p4-noslip", MID, "2.3.4 (b), the no-slip condition",
              r"R\omega_{disk} = L\omega_0", quantity="omega_disk",
              build=lambda s: sp.Eq(s["R"] * s["omega_disk"], s["L"] * s["omega_0"]),
              evidence="the contact point's velocity (v2pt_theory) set to zero"),
        Entry("final_p4-wdisk", MID, "2.3.4 (b), the spin rate",
              r"\omega_{disk} = \frac{L}{R}\omega_0", quantity="omega_disk",
              build=lambda s: s["L"] / s["R"] * s["omega_0"]),
        Entry("final_p4-T1", MID, "2.3.4 (c), the kinetic energy, first line",
              r"T &= \frac{1}{2}M(L\omega_0)^2 + \frac{1}{2}I_2\omega_{disk}^2 + \frac{1}{2}I_3\omega_0^2",
              quantity="kinetic_energy",
              build=lambda s: s["M"] * (s["L"] * s["omega_0"]) ** 2 / 2
              + s["M"] * s["R"] ** 2 / 4 * wd(s) ** 2
              + s["M"] * bracket(s, False) * s["omega_0"] ** 2 / 2,
              evidence=("with I_2, I_3 the centroidal moments of (a) (Koenig's theorem: mass "
                        "centre plus rotation about it) and omega_disk = L omega0/R")),
        Entry("final_p4-T2", MID, "2.3.4 (c), the kinetic energy, second line",
              r"&= \frac{1}{2}ML^2\omega_0^2 + \frac{1}{2}\frac{MR^2}{2}\omega_{disk}^2 + \frac{1}{2}M\left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right)\omega_0^2",
              status="erratum", quantity="kinetic_energy",
              build=lambda s: s["M"] * s["L"] ** 2 * s["omega_0"] ** 2 / 2
              + s["M"] * s["R"] ** 2 / 4 * wd(s) ** 2
              + s["M"] * bracket(s) * s["omega_0"] ** 2 / 2,
              correct=lambda s: s["M"] * s["L"] ** 2 * s["omega_0"] ** 2 / 2
              + s["M"] * s["R"] ** 2 / 4 * wd(s) ** 2
              + s["M"] * bracket(s, False) * s["omega_0"] ** 2 / 2,
              correct_text=r"\frac{1}{2}ML^2\omega_0^2 + \frac{1}{2}\frac{MR^2}{2}\omega_{disk}^2 + \frac{1}{2}M\left(\frac{R^2}{4} + \frac{h^2}{12}\right)\omega_0^2",
              evidence=("I_3 here must be the centroidal moment; the value about O (with M L^2) "
                        "counts the orbital term 1/2 M L^2 omega0^2 a second time. "
                        "(omega_disk = L omega0/R substituted to compare.)")),
        Entry("final_p4-T3", MID, "2.3.4 (c), the kinetic energy with the no-slip rate",
              r"&= \frac{1}{2}ML^2\omega_0^2 + \frac{MR^2}{4}\frac{L^2}{R^2}\omega_0^2 + \frac{1}{2}M\left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right)\omega_0^2",
              status="erratum", quantity="kinetic_energy",
              build=lambda s: s["M"] * s["L"] ** 2 * s["omega_0"] ** 2 / 2
              + s["M"] * s["L"] ** 2 / 4 * s["omega_0"] ** 2
              + s["M"] * bracket(s) * s["omega_0"] ** 2 / 2,
              correct=lambda s: s["M"] * s["L"] ** 2 * s["omega_0"] ** 2 / 2
              + s["M"] * s["L"] ** 2 / 4 * s["omega_0"] ** 2
              + s["M"] * bracket(s, False) * s["omega_0"] ** 2 / 2,
              correct_text=r"\frac{1}{2}ML^2\omega_0^2 + \frac{MR^2}{4}\frac{L^2}{R^2}\omega_0^2 + \frac{1}{2}M\left(\frac{R^2}{4} + \frac{h^2}{12}\right)\omega_0^2",
              evidence="carries the double-counted M L^2 of the line before"),
        Entry("final_p4-T4", MID, "2.3.4 (c), the kinetic energy expanded",
              r"&= \frac{h^2M\omega_0^2}{24} + ML^2\omega_0^2 + \frac{1}{8}MR^2\omega_0^2 + \frac{L^2MR^2\omega_0^2}{4R^2}",
              status="erratum", quantity="kinetic_energy",
              build=lambda s: s["h"] ** 2 * s["M"] * s["omega_0"] ** 2 / 24
              + s["M"] * s["L"] ** 2 * s["omega_0"] ** 2
              + s["M"] * s["R"] ** 2 * s["omega_0"] ** 2 / 8
              + s["L"] ** 2 * s["M"] * s["R"] ** 2 * s["omega_0"] ** 2 / (4 * s["R"] ** 2),
              correct=lambda s: s["h"] ** 2 * s["M"] * s["omega_0"] ** 2 / 24
              + s["M"] * s["L"] ** 2 * s["omega_0"] ** 2 / 2
              + s["M"] * s["R"] ** 2 * s["omega_0"] ** 2 / 8
              + s["L"] ** 2 * s["M"] * s["R"] ** 2 * s["omega_0"] ** 2 / (4 * s["R"] ** 2),
              correct_text=r"\frac{h^2M\omega_0^2}{24} + \frac{1}{2}ML^2\omega_0^2 + \frac{1}{8}MR^2\omega_0^2 + \frac{L^2MR^2\omega_0^2}{4R^2}",
              evidence="the expansion is faithful to the wrong line; the orbital term is 1/2 M L^2 omega0^2"),
        Entry("final_p4-T", MID, "2.3.4 (c), the kinetic energy, result",
              r"T = \frac{M\omega_0^2}{24}(h^2 + 30L^2 + 3R^2)",
              status="erratum", quantity="kinetic_energy",
              build=lambda s: s["M"] * s["omega_0"] ** 2 / 24
              * (s["h"] ** 2 + 30 * s["L"] ** 2 + 3 * s["R"] ** 2),
              correct=lambda s: s["M"] * s["omega_0"] ** 2 / 24
              * (s["h"] ** 2 + 18 * s["L"] ** 2 + 3 * s["R"] ** 2),
              correct_text=r"T = \frac{M\omega_0^2}{24}(h^2 + 18L^2 + 3R^2)",
              evidence=("three derivations agree on 18 L^2: 1/2 w.I_O.w about the fixed point O, "
                        "the mass centre plus the centroidal tensor, and 1/2 |v|^2 dm integrated "
                        "over the disk")),
        Entry("final_p4-H", MID, "2.3.4 (d), the angular momentum about O",
              r"\mathbf{H}_0 = 0 \mathbf{i} - \left(\frac{MR^2}{2}\omega_{disk}\right) \mathbf{j} + M\left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right)\omega_0 \mathbf{k}",
              kind="claim", verify=h_vector, notation="latex"),
        Entry("final_p4-Hmag1", MID, "2.3.4 (d), the magnitude of H_0",
              r"|\mathbf{H}_0| = \sqrt{\left(\frac{MR^2}{2}\omega_{disk}\right)^2 + \left(M\left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right)\omega_0\right)^2}",
              quantity="H",
              build=lambda s: sp.sqrt((s["M"] * s["R"] ** 2 / 2 * wd(s)) ** 2
                                      + (s["M"] * bracket(s) * s["omega_0"]) ** 2),
              evidence="omega_disk = L omega0/R substituted to compare"),
        Entry("final_p4-Hmag2", MID, "2.3.4 (d), the magnitude of H_0 with the no-slip rate",
              r"|\mathbf{H}_0| = \sqrt{\left(\frac{MR^2 L}{2 R}\omega_0\right)^2 + \left(M\left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right)\omega_0\right)^2}",
              quantity="H",
              build=lambda s: sp.sqrt((s["M"] * s["R"] ** 2 * s["L"] / (2 * s["R"]) * s["omega_0"]) ** 2
                                      + (s["M"] * bracket(s) * s["omega_0"]) ** 2)),
        Entry("final_p4-Hmag3", MID, "2.3.4 (d), the magnitude of H_0 expanded",
              r"|\mathbf{H}_0| = \sqrt{\frac{M^2 R^2 L^2 \omega_0^2}{4} + M^2 \left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right) \omega_0^2}",
              status="erratum", quantity="H",
              build=lambda s: sp.sqrt(s["M"] ** 2 * s["R"] ** 2 * s["L"] ** 2 * s["omega_0"] ** 2 / 4
                                      + s["M"] ** 2 * bracket(s) * s["omega_0"] ** 2),
              correct=lambda s: sp.sqrt(s["M"] ** 2 * s["R"] ** 2 * s["L"] ** 2 * s["omega_0"] ** 2 / 4
                                        + s["M"] ** 2 * bracket(s) ** 2 * s["omega_0"] ** 2),
              correct_text=r"|\mathbf{H}_0| = \sqrt{\frac{M^2 R^2 L^2 \omega_0^2}{4} + M^2 \left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right)^2 \omega_0^2}",
              evidence="the square of the bracket is lost (it is back in the next line)"),
        Entry("final_p4-Hmag4", MID, "2.3.4 (d), the magnitude of H_0 factored",
              r"= M\omega_0 \sqrt{\frac{R^2 L^2}{4} + \left(\frac{R^2}{4} + \frac{h^2}{12} + L^2\right)^2}",
              quantity="H",
              build=lambda s: s["M"] * s["omega_0"] * sp.sqrt(s["R"] ** 2 * s["L"] ** 2 / 4
                                                               + bracket(s) ** 2),
              evidence="for omega0 > 0 (the range checked)"),
        Entry("final_p4-dH", MID, "2.3.4 (e), the rate of H_0",
              r"\frac{\Delta \mathbf{H}_0}{\Delta t} = H_y \omega_0 \mathbf{i}", quantity="H_rate",
              build=lambda s: s["M"] * s["R"] ** 2 / 2 * wd(s) * s["omega_0"],
              evidence=("with H_y = M R^2/2 omega_disk as the document says (its magnitude); "
                        "compared with the x component of H_0.dt(N), the only one")),
        Entry("final_p4-dH-label", MID, "2.3.4 (e), the name of the vector",
              r"Therefore, in vector form,  $\mathbf{H}_0$  can be written as",
              kind="claim", status="erratum", verify=h_label,
              correct_text="in vector form, dH_0/dt can be written as",
              evidence=("the vector (H_y omega0, 0, 0) printed next (and again after "
                        "'simplifies H_0 resulting in') is the rate of change of H_0; H_0 itself "
                        "is (0, -H_y, H_z)")),
        Entry("final_p4-dH-value", MID, "2.3.4 (e), the rate of H_0 with the no-slip rate",
              r"= \begin{bmatrix} \frac{MR}{2}L\omega_0^2 \\ 0 \\ 0 \end{bmatrix}", quantity="H_rate",
              notation="code",
              build=lambda s: s["M"] * s["R"] / 2 * s["L"] * s["omega_0"] ** 2,
              evidence="the value is right; the document calls it H_0 (entry final_p4-dH-label)"),
        Entry("final_p4-F", MID, "2.3.4 (f), the centripetal force",
              r"F = ML\omega_0^2", quantity="friction",
              build=lambda s: s["M"] * s["L"] * s["omega_0"] ** 2,
              evidence=("the ground's friction toward the post, under the document's assumption "
                        "that it supplies the whole centripetal force (no radial pivot force); "
                        "without it the split is statically indeterminate")),
        Entry("final_p4-tau-f", MID, "2.3.4 (f), the torque of the centripetal force",
              r"\tau = MLR\omega_0^2", kind="claim", status="erratum", verify=centripetal_claim,
              correct_text=("the friction's moment about O is -M L R omega0^2 i (along -x); with "
                            "the normal force's L N i and gravity's -M g L i the net torque is "
                            "M R L omega0^2/2 i"),
              evidence=("the document takes the centripetal friction's moment alone, says it "
                        "points along +x, and calls it equal to dH_0/dt; it points along -x, and "
                        "the normal force (which exceeds the weight by 3/2 M R omega0^2) must be "
                        "counted")),
        Entry("final_p4-tau-frame", MID, "2.3.4 (f), dH_0/dt by the rotating-frame formula",
              r"&= \begin{bmatrix} \frac{MR}{2}L\omega_0^2 \\ 0 \\ 0 \end{bmatrix} + \det \begin{vmatrix}",
              kind="claim", status="erratum", verify=frame_rate_twice,
              correct_text=("(dH_0/dt)_Oxyz = 0, so tau_0 = omega x H_0 = (M R/2) L omega0^2 i"),
              evidence=("(dH_0/dt)_Oxyz is set to the rate already found in (e), which was "
                        "omega x H_0 itself: the same term is added twice")),
        Entry("final_p4-tau0", MID, "2.3.4 (f), the torque about O",
              r"\tau_0 = MRL\omega_0^2 \mathbf{i} + 0\mathbf{j} + 0\mathbf{k}",
              status="erratum", quantity="torque",
              build=lambda s: s["M"] * s["R"] * s["L"] * s["omega_0"] ** 2,
              correct=lambda s: s["M"] * s["R"] * s["L"] * s["omega_0"] ** 2 / 2,
              correct_text=r"\tau_0 = \frac{1}{2}MRL\omega_0^2 \mathbf{i}",
              evidence=("the moment about O of gravity, the contact force and the pivot force, "
                        "equal to H_0.dt(N)")),
        Entry("final_p4-tau", MID, "2.3.4 (f), the torque's magnitude",
              r"\tau = MRL\omega_0^2", status="erratum", quantity="torque",
              build=lambda s: s["M"] * s["R"] * s["L"] * s["omega_0"] ** 2,
              correct=lambda s: s["M"] * s["R"] * s["L"] * s["omega_0"] ** 2 / 2,
              correct_text=r"\tau = \frac{1}{2}MRL\omega_0^2",
              evidence="as above; it is 'the same as was found above' only because both are wrong"),
    ]


ENTRIES = _entries()
