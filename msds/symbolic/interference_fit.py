r"""Shrink fit of an AMB sleeve (hub) on a hollow shaft, and Eq. (5)-(13) of the paper (SymPy only).

Geometry (radii, m): shaft bore ``a``, shaft outer / interface ``b``, sleeve
outer ``c`` (``0 <= a < b < c``).  Shaft: ``E1, nu1``; sleeve: ``E2, nu2``.
``delta`` is the **radial** interference (m): the sleeve bore is ``b - delta``
before assembly.  Plane-stress Lame solution, stresses positive in tension,
displacements positive outwards.

Derivation
----------
Each cylinder has :math:`\sigma_r = A - B/r^2`, :math:`\sigma_\theta = A + B/r^2`
and :math:`u = \frac{r}{E}(\sigma_\theta - \nu\sigma_r)`.  Boundary
conditions: shaft :math:`\sigma_r(a) = 0`, :math:`\sigma_r(b) = -P`; sleeve
:math:`\sigma_r(b) = -P`, :math:`\sigma_r(c) = 0`.  Compatibility at the
interface, :math:`u_{hub}(b) - u_{shaft}(b) = \delta`, gives the contact
pressure, which is the paper's Eq. (5) read with radii and a radial
interference (Shigley's form).

Errata handled here (see the book's "Auditing the paper" and errata pages):

* Eq. (6)-(7) drop the signs: the shaft is under external pressure, so
  :math:`\sigma_r(b) = -P` and :math:`u < 0`.  We keep signed values.
* Eq. (9) uses :math:`\pi/64`, the diameter formula, with radii: 16 times too
  small.  Both forms are provided.
* Eq. (13) adds :math:`\pi b \sigma u_o` (N) to :math:`EI` (N m^2): see
  :mod:`msds.symbolic.units_check`.
"""

from __future__ import annotations

import sympy as sp

__all__ = [
    "symbols",
    "lame_coefficients",
    "shaft_fields",
    "sleeve_fields",
    "contact_pressure",
    "contact_pressure_paper",
    "second_moment",
    "staged_quantities",
    "stiffness_coefficients",
]


def symbols():
    """Symbols of the fit: radii ``a, b, c`` (m), moduli ``E1, E2`` (Pa),
    Poisson ratios ``nu1, nu2``, radial interference ``delta`` (m), pressure
    ``P`` (Pa), radius ``r`` (m), partial-composite factor ``eta`` (-)."""
    a = sp.Symbol("a", nonnegative=True)
    b, c, E1, E2, delta, P, r = sp.symbols("b c E1 E2 delta P r", positive=True)
    nu1, nu2, eta = sp.symbols("nu1 nu2 eta", real=True)
    return dict(a=a, b=b, c=c, E1=E1, E2=E2, nu1=nu1, nu2=nu2, delta=delta, P=P, r=r, eta=eta)


def lame_coefficients(r_in, r_out, p_in, p_out):
    """Lame constants ``(A, B)`` of a cylinder with surface pressures.

    ``sigma_r(r_in) = -p_in`` and ``sigma_r(r_out) = -p_out``.
    """
    A, B = sp.symbols("A B")
    sol = sp.solve([sp.Eq(A - B / r_in**2, -p_in), sp.Eq(A - B / r_out**2, -p_out)], [A, B], dict=True)[0]
    return sp.simplify(sol[A]), sp.simplify(sol[B])


def _fields(A, B, E, nu, r):
    sigma_r = A - B / r**2
    sigma_t = A + B / r**2
    u = r / E * (sigma_t - nu * sigma_r)
    return sp.simplify(sigma_r), sp.simplify(sigma_t), sp.simplify(u)


def shaft_fields():
    """Signed ``(sigma_r, sigma_theta, u)`` in the shaft, ``a <= r <= b``, as functions of ``P``."""
    s = symbols()
    A, B = lame_coefficients(s["a"], s["b"], 0, s["P"])
    return _fields(A, B, s["E1"], s["nu1"], s["r"])


def sleeve_fields():
    """Signed ``(sigma_r, sigma_theta, u)`` in the sleeve, ``b <= r <= c``, as functions of ``P``."""
    s = symbols()
    A, B = lame_coefficients(s["b"], s["c"], s["P"], 0)
    return _fields(A, B, s["E2"], s["nu2"], s["r"])


def contact_pressure():
    """Contact pressure ``P(delta)`` from interface compatibility (radial delta, radii)."""
    s = symbols()
    u_shaft = shaft_fields()[2].subs(s["r"], s["b"])
    u_hub = sleeve_fields()[2].subs(s["r"], s["b"])
    sol = sp.solve(sp.Eq(u_hub - u_shaft, s["delta"]), s["P"], dict=True)[0][s["P"]]
    return sp.simplify(sol)


def contact_pressure_paper():
    """Eq. (5) exactly as printed, in the symbols of :func:`symbols`."""
    s = symbols()
    a, b, c, E1, E2, nu1, nu2 = (s[k] for k in ("a", "b", "c", "E1", "E2", "nu1", "nu2"))
    return s["delta"] / (
        b / E2 * ((c**2 + b**2) / (c**2 - b**2) + nu2) + b / E1 * ((b**2 + a**2) / (b**2 - a**2) - nu1)
    )


def second_moment(u_o, u_i, form="pi/4"):
    r"""Second moment of the deformed shaft section.

    ``form="pi/4"``: :math:`\frac{\pi}{4}[(b+u_o)^4 - (a+u_i)^4]` with signed
    (negative) displacements and radii: the consistent form.
    ``form="pi/64"``: Eq. (9) as printed,
    :math:`\frac{\pi}{64}[(b-|u_o|)^4 - (a-|u_i|)^4]`, which is the diameter
    formula applied to radii.
    """
    s = symbols()
    if form == "pi/4":
        return sp.pi / 4 * ((s["b"] + u_o) ** 4 - (s["a"] + u_i) ** 4)
    if form == "pi/64":
        return sp.pi / 64 * ((s["b"] - sp.Abs(u_o)) ** 4 - (s["a"] - sp.Abs(u_i)) ** 4)
    raise ValueError(f"form must be 'pi/4' or 'pi/64', got {form!r}")


def staged_quantities():
    """The fit's intermediate quantities as ``(symbol, expression)`` stages.

    ``P`` (Eq. 5), ``u_o = u(b)`` and ``u_i = u(a)`` (Eq. 7, signed) and
    ``sigma_b = sigma_r(b)`` (Eq. 6, signed); each stage uses only the fit's
    inputs and earlier stages.  Generated code evaluates them in this order.
    """
    s = symbols()
    _, _, u = shaft_fields()
    sig_r = shaft_fields()[0]
    P, u_o, u_i, sigma_b = sp.symbols("P u_o u_i sigma_b", real=True)
    return [
        (P, contact_pressure_paper()),
        (u_o, u.subs(s["r"], s["b"]).subs(s["P"], P)),
        (u_i, u.subs(s["r"], s["a"]).subs(s["P"], P)),
        (sigma_b, sp.simplify(sig_r.subs(s["r"], s["b"]).subs(s["P"], P))),
    ]


def stiffness_coefficients(staged=False):
    """Bending-stiffness coefficients K_i (the factor of the Eq. 13 matrix) for every model.

    Parameters
    ----------
    staged : bool
        If True, the expressions use the stage symbols ``P, u_o, u_i,
        sigma_b`` of :func:`staged_quantities`; otherwise those are
        substituted and the expressions depend on the inputs only.

    Returns
    -------
    dict
        Keyed by model name:

        * ``shaft``: E1 pi/4 (b^4 - a^4), the sleeve as mass only (lower bound of Sec. 4.1).
        * ``sleeve``: E2 pi/4 (c^4 - b^4), the sleeve's own section.
        * ``bonded``: shaft + sleeve, perfectly bonded composite (upper bound of Sec. 4.1).
        * ``partial``: shaft + eta * sleeve, 0 <= eta <= 1 (partial composite).
        * ``contracted``: E1 I of the contracted shaft section (pi/4, signed u), about -0.2 %.
        * ``literal``: Eq. (13) as printed, E1 I_pi/64 + pi b abs(sigma) abs(u_o) (SI numbers).
        * ``literal_pi4``: the same with the pi/4 section.
        * ``prestress``: the term pi b abs(sigma_r(b)) abs(u_o) alone (N, not N m^2).
    """
    s = symbols()
    stages = staged_quantities()
    P, u_o, u_i, sigma_b = (sym for sym, _ in stages)
    I_shaft = sp.pi / 4 * (s["b"] ** 4 - s["a"] ** 4)
    I_sleeve = sp.pi / 4 * (s["c"] ** 4 - s["b"] ** 4)
    # sigma_b < 0 and u_o < 0: the printed product of magnitudes equals the signed product,
    # and b - |u_o| = b + u_o.
    prestress = sp.pi * s["b"] * sigma_b * u_o
    out = {
        "shaft": s["E1"] * I_shaft,
        "sleeve": s["E2"] * I_sleeve,
        "bonded": s["E1"] * I_shaft + s["E2"] * I_sleeve,
        "partial": s["E1"] * I_shaft + s["eta"] * s["E2"] * I_sleeve,
        "contracted": s["E1"] * sp.pi / 4 * ((s["b"] + u_o) ** 4 - (s["a"] + u_i) ** 4),
        "literal": s["E1"] * sp.pi / 64 * ((s["b"] + u_o) ** 4 - (s["a"] + u_i) ** 4) + prestress,
        "literal_pi4": s["E1"] * sp.pi / 4 * ((s["b"] + u_o) ** 4 - (s["a"] + u_i) ** 4) + prestress,
        "prestress": prestress,
    }
    if staged:
        return out
    subs = {}
    for sym, expr in stages:
        subs[sym] = expr.subs(subs)
    return {k: v.subs(subs) for k, v in out.items()}
