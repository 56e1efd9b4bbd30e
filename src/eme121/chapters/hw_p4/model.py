"""Homework problem 4 (document 3.1.4, 3.2.5, keys 3.1.6 and 3.2.7): a block on a vertical,
frictionless guide, pushed up by a force F(t), carrying an inverted pendulum.

A block of mass M slides without friction along a VERTICAL guide; x is its height (up). A
massless rod of length L is pinned without friction to the block and carries a point mass m;
theta is the rod's angle from the UPWARD vertical (theta = 0: the pendulum stands straight up
above the pin, an inverted pendulum). The force F(t) pushes the block up along the guide.

The figure is missing; the geometry is read off the document's own expressions:

- the guide is vertical and gravity acts along x: the student's block equation (1) of 3.1.4,
  "F(t) - Mg - R cos(theta) = M x''" under an up-arrow, has the block's weight; so do both
  potential energies ("V = Mgx + mg(L cos(theta) + x)" in 3.2.5, and "mgx + mg[x + L cos(theta)]"
  in 3.2.7, where the first m is a slip for M) and the key's x equation, which has
  "+(m + M) g". The key's Newton block in 3.1.6, "F - T cos(theta) = M x''", is the one line that
  lacks Mg: an erratum, not a horizontal guide (a horizontal guide would put no g in any x
  equation);
- the mass sits ABOVE the pin and theta is measured from the upward vertical: the potential
  energy of m is mg(x + L cos(theta)) (3.2.5 and 3.2.7), and the tangential equation
  "mg sin(theta) = m(-x'' sin(theta) + theta'' L)" has gravity driving theta away from 0;
- the mass's velocity has the vertical part x' - L theta' sin(theta) and the horizontal part
  L theta' cos(theta) (the key's T in 3.2.7): the mass is at height x + L cos(theta) and at
  L sin(theta) to the side of the guide (positive theta toward +horizontal);
- the rod force (the student's R, the key's T) acts along the rod and is positive when the rod
  PUSHES the mass away from the pin (compression): the radial equation (3),
  "R - mg cos(theta) = m(x'' cos(theta) - (theta')^2 L)", and the block's "-R cos(theta)". For the
  upright pendulum at rest on a held block R = mg: the rod carries the mass's weight.
- the guide's reaction N on the block is horizontal (across x); the document never needs it
  (it does not enter the x equation). Here it is the fourth unknown of Newton-Euler, N =
  R sin(theta). The guide holds the block on both sides and the rod can push or pull, so no
  force here is one-sided: the model needs no Condition.

The forcing (the document gives no F(t) and no numbers): F(t) = s (M + m) g + F0 sin(Omega t)
for n_cycles whole periods, then s (M + m) g. With s = 1 the steady part holds the whole
assembly's weight, so the burst of shaking is what moves it; s = 0 with F0 = 0 lets it fall
freely (the pendulum then keeps its angle: a check). The net impulse of a whole number of
cycles is zero. In the derivation F is a plain symbol (the document's equations hold for any F);
the model substitutes this forcing for the numerics.

Parameters (the document gives none): M = 2 kg, m = 0.5 kg, L = 0.4 m, a bench-top rig with
m/M = 1/4, so that the pendulum's reaction visibly moves the block; g = 9.81 m/s^2. The burst:
F0 = 15 N at Omega = 8 rad/s (1.6 times the pendulum's sqrt(g/L) = 4.95 rad/s) for two periods:
it tips the pendulum over and lifts the centre of mass by F0 t_f / ((M + m) Omega) = 1.18 m,
well inside the guide (2 m each way from the start; the model stops a run at its ends).

Frames: I inertial, I.x horizontal (to the side the pendulum leans for theta > 0), I.y up along
the guide. A turns with the rod, clockwise by theta: A.y along the rod from the pin to the mass,
A.x across it, in the direction of increasing theta.
"""
from __future__ import annotations

import math

import numpy as np

from ...display.sketch import Disk, Path, Sketch, cos, sin
from ...lazymodule import mechanics as me
from ...lazymodule import sympy as sp
from ...model import Derivation, Display, Example, Model, Param, StateLimit
from ...symbolic.inputs import BURST
from ...symbolic.mechanics import (
    EquationsOfMotion,
    agreement,
    first_order,
    lagrange,
    newton,
    plain_symbols,
    to_plain,
)

G = 9.81  # standard gravity to three figures (the document gives no number)
GUIDE = 2.0  # the guide reaches 2 m above and below the block's start (m)

RANGES = {"theta": (-math.pi, math.pi), "theta_dot": (-3, 3), "x_dot": (-3, 3), "x": (-1, 1),
          "F": (-50, 50), "x_ddot": (-3, 3), "theta_ddot": (-3, 3)}


#: the burst part of the input (:data:`eme121.symbolic.inputs.BURST`); F adds the static part
BURST_PART = BURST


def forcing(M, m, g, s, F0, Omega, n_cycles, t=None):
    """F(t) = s (M + m) g + F0 sin(Omega t) for 0 <= t < 2 pi n_cycles / Omega, then s (M + m) g."""
    return s * (M + m) * g + BURST_PART.symbolic(F0, Omega, n_cycles, t=t)


def forcing_value(t, p):
    """The forcing at time(s) t (numpy), for a parameter dict p."""
    return p["s"] * (p["M"] + p["m"]) * p["g"] + BURST_PART.value(t, p)


def derive() -> Derivation:
    x, theta = me.dynamicsymbols("x theta")
    q = (x, theta)
    M, m, L, g = sp.symbols("M m L g", positive=True)
    F = sp.Symbol("F", real=True)
    s_, F0, Omega, n_cycles = sp.symbols("s F0 Omega n_cycles", real=True)
    T, N = sp.symbols("T N")  # rod force (compression positive), guide reaction on the block

    I = me.ReferenceFrame("I")
    A = I.orientnew("A", "Axis", (-theta, I.z))  # the rod, clockwise by theta from I.y
    O = me.Point("O")  # the block's starting point on the guide
    O.set_vel(I, 0)
    B = O.locatenew("B", x * I.y)  # the block (and the pin)
    B.set_vel(I, x.diff() * I.y)
    B.set_acc(I, x.diff(me.dynamicsymbols._t, 2) * I.y)
    P = B.locatenew("P", L * A.y)  # the pendulum's mass
    # the transfer formulas with the rod frame A and the moving base B (P is fixed in A):
    # v_P = v_B + omega x r_P/B, a_P = a_B + alpha x r_P/B + omega x (omega x r_P/B)
    P.v2pt_theory(B, I, A)
    P.a2pt_theory(B, I, A)

    on_mass = T * A.y - m * g * I.y
    on_block = F * I.y - M * g * I.y - T * A.y + N * I.x
    equations = (
        *newton(P, m, on_mass, I, [A.y, A.x]),  # the document's (3) along the rod, (2) across
        *newton(B, M, on_block, I, [I.y, I.x]),  # (1) along the guide; across it: N
    )
    newton_eom = EquationsOfMotion("Newton-Euler", q, equations, reactions=(T, N),
                                   solver="trig-rational")

    block = me.Particle("block", B, M)
    bob = me.Particle("bob", P, m)
    block.potential_energy = M * g * B.pos_from(O).dot(I.y)
    bob.potential_energy = m * g * P.pos_from(O).dot(I.y)
    lagrangian = me.Lagrangian(I, block, bob)
    # F acts on the block along the guide; N (across the guide) and T (internal) do no work
    lagrange_eom = lagrange(lagrangian, q, forcelist=[(B, F * I.y)], frame=I).with_solver(
        "trig-rational")

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    (xs, ths), (xds, thds), _ = plain_symbols(q)
    kinetic = sp.expand(to_plain(block.kinetic_energy(I) + bob.kinetic_energy(I), q))
    kinetic = sp.simplify(kinetic)
    potential = sp.expand(to_plain(block.potential_energy + bob.potential_energy, q))
    reactions = newton_eom.reaction_forces
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=first_order(newton_eom),
        energy=kinetic + potential,
        outputs={
            "T": reactions[T],
            "N": reactions[N],
            "F": F,
            "power": F * xds,  # the only working force besides gravity (which is in V)
            "p_x": (M + m) * xds - m * L * thds * sp.sin(ths),  # vertical momentum
            "kinetic_energy": kinetic,
            "potential_energy": potential,
            "lagrangian": kinetic - potential,
            "bob_side": L * sp.sin(ths),
            "bob_height": xs + L * sp.cos(ths),
        },
        # the student calls the rod force R, the key T
        symbols={"M": M, "m": m, "L": L, "g": g, "F": F, "R": T, "T": T, "N": N},
        substitutions={F: forcing(M, m, g, s_, F0, Omega, n_cycles)},
        frames=(I, A),
        points={"O": O, "B": B, "P": P},
        lagrangian=lagrangian,
        extra={
            "velocity": P.vel(I),
            "acceleration": P.acc(I),
            "forces": {"block": on_block, "mass": on_mass},
            "reactions": (T, N),
            "F_symbol": F,
            "document_states": ("x", "theta", "x_dot", "theta_dot"),
        },
    )


# --- closed forms for the checks ----------------------------------------------------------------

def base_frequency(p, F=None):
    """sqrt((g + a)/L): the pendulum about the hanging position (or the inverted pendulum's
    growth rate about the upright one) when the block accelerates up at a = (F - (M+m) g)/(M+m)
    (the pendulum feels the effective gravity g + a; to first order in theta the block's
    acceleration does not depend on theta)."""
    F = forcing_value(0.0, p) if F is None else F
    a = (float(F) - (p["M"] + p["m"]) * p["g"]) / (p["M"] + p["m"])
    return math.sqrt((p["g"] + a) / p["L"])


def drift_free_velocity(p):
    """The initial block velocity -F0/((M + m) Omega) that cancels the burst's mean lift: from
    it the assembly's centre of mass oscillates about a fixed height instead of rising."""
    return -p["F0"] / ((p["M"] + p["m"]) * p["Omega"])


def kapitza_frequency(p):
    """The slow frequency of the inverted pendulum held up by fast vertical shaking (Kapitza):
    the base moves with amplitude A = F0/((M + m) Omega^2) (to first order in theta and in m/M's
    coupling), and averaging over the fast period gives the effective stiffness
    omega_s^2 = (A Omega)^2 / (2 L^2) - s g / L. NaN where it is negative (too little shaking:
    the upright pendulum falls)."""
    A = p["F0"] / ((p["M"] + p["m"]) * p["Omega"] ** 2)
    w2 = (A * p["Omega"]) ** 2 / (2 * p["L"] ** 2) - p["s"] * p["g"] / p["L"]
    return math.sqrt(w2) if w2 > 0 else math.nan


def slow_part(t, x, Omega):
    """``x`` averaged over one forcing period 2 pi / Omega (a moving mean on evenly spaced
    samples ``t``): the slow motion without the fast wiggle. Returns (t, mean)."""
    t, x = np.asarray(t, float), np.asarray(x, float)
    n = max(1, round(2 * math.pi / Omega / (t[1] - t[0])))
    mean = np.convolve(x, np.ones(n) / n, mode="valid")
    return t[n // 2: n // 2 + mean.size], mean


# --- drawing ---------------------------------------------------------------------------------

def _nearest_integer(v):
    """The integer nearest ``v`` (a number or an expression: floor(v + 1/2), as round() but for
    halves, which it rounds up), for the drawing's tie positions."""
    if hasattr(v, "free_symbols"):
        return sp.floor(v + sp.Rational(1, 2))
    return math.floor(v + 0.5)


def draw(t, y, p):
    """The block between the guide's rails, the rod and the mass. The rails are drawn over a
    window around the block (the guide is 4 m long, the rod 0.4 m), with cross ties at fixed
    heights every L/2, so the block's motion shows against them. Traced once: see
    eme121.display.sketch."""
    x, theta = y[0], y[1]
    L = p["L"]
    w, h = 0.35 * L, 0.25 * L  # the block, drawn as a box centred on the pin
    block = [(-w, x - h), (w, x - h), (w, x + h), (-w, x + h), (-w, x - h)]
    rail = 0.04 * L
    step = 0.5 * L
    lo, hi = x - 2.5 * step, x + 2.5 * step
    rails = [Path(f"guide_{i}", [(xr, lo), (xr, hi)], color="#95a5a6", width=1.0)
             for i, xr in enumerate((-w - rail, w + rail))]
    base = _nearest_integer(x / step)
    ties = [Path(f"tie_{k + 2}", [(-w - 2 * rail, (base + k) * step),
                                  (w + 2 * rail, (base + k) * step)],
                 color="#d5dbdb", width=1.0) for k in range(-2, 3)]
    pin = (0.0, x)
    bob = (L * sin(theta), x + L * cos(theta))
    return [
        *ties,
        *rails,
        Path("block", block, color="#2c3e50", width=2.0),
        Path("rod", [pin, bob], color="#34495e", width=2.5),
        Disk("pin", pin, 0.04 * L, color="#000000"),
        Disk("bob", bob, 0.1 * L, color="#c0392b"),
    ]


MODEL = Model(
    id="hw_p4",
    title="Block on a vertical guide with an inverted pendulum",
    section="3.1.4, 3.2.5 (keys 3.1.6, 3.2.7)",
    params=[
        Param("M", 2.0, "kg", "mass of the block", low=0.0),
        Param("m", 0.5, "kg", "mass of the pendulum", low=0.0),
        Param("L", 0.4, "m", "length of the pendulum", low=0.0),
        Param("g", G, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
        Param("s", 1.0, "", "support: the steady part of F is s (M + m) g", low=0.0, high=10.0,
              strict_low=False, strict_high=False),
        Param("F0", 15.0, "N", "amplitude of the burst F0 sin(Omega t) in F(t)"),
        Param("Omega", 8.0, "rad/s", "frequency of the burst", low=0.0),
        Param("n_cycles", 2.0, "", "length of the burst in periods (steady F after)", low=0.0,
              high=1.0e4, strict_low=False, strict_high=False),
    ],
    initial=[
        Param("x0", 0.0, "m", "initial height x(0) of the block", low=-GUIDE, high=GUIDE),
        Param("theta0", math.radians(5.0), "rad", "initial angle theta(0) from the upward vertical",
              low=-math.pi, high=math.pi, strict_low=False, strict_high=False),
        Param("x_dot0", 0.0, "m/s", "initial velocity x'(0)"),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    sample_ranges=RANGES,
    power="power",
    breakpoints=(BURST_PART.breakpoint,),  # the end of the burst: F's slope jumps there
    limits=(StateLimit("x", low=-GUIDE, high=GUIDE,
                       why=f"the block reaches an end of the guide ({GUIDE:g} m above or below "
                           "its start)",
                       example=Example(3.0, params={"F0": 60.0})),),
    display={
        "x": Display("block height x", 1.0, "m"),
        "theta": Display("pendulum angle theta (from up)", 180.0 / math.pi, "deg"),
        "x_dot": Display("x'", 1.0, "m/s"),
        "theta_dot": Display("theta'", 180.0 / math.pi, "deg/s"),
        "T": Display("rod force T (compression)", 1.0, "N"),
        "N": Display("guide reaction N", 1.0, "N"),
        "F": Display("force F(t)", 1.0, "N"),
        "power": Display("power of F", 1.0, "W"),
        "p_x": Display("vertical momentum", 1.0, "N s"),
        "bob_side": Display("mass, across the guide", 1.0, "m"),
        "bob_height": Display("mass, height", 1.0, "m"),
    },
)
