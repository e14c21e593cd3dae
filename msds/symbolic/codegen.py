"""Emit ``msds/generated/*.py`` from the SymPy derivations.

Usage::

    python -m msds.symbolic.codegen          # (re)write msds/generated/
    python -m msds.symbolic.codegen --check  # regenerate in memory, exit 1 on any difference

The output depends only on the derivations: SymPy's printers order terms by
their canonical sort key, common subexpressions are numbered in a fixed
order, and no set or dict iteration order reaches the text, so it is
byte-identical whatever ``PYTHONHASHSEED`` is (a test runs it under two seeds).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from . import beam_element, interference_fit, rotating_fit, timoshenko_element

GENERATED_DIR = Path(__file__).resolve().parent.parent / "generated"


class _Printer(NumPyPrinter):
    """NumPy printer that writes ``np.`` instead of ``numpy.``."""

    def __init__(self):
        super().__init__({"fully_qualified_modules": False, "inline": True, "allow_unknown_functions": False})
        self._module = "np"

    def _module_format(self, fqn, register=True):
        for prefix in ("numpy.", "np."):  # e.g. np.sqrt, which the base class would print bare
            if fqn.startswith(prefix):
                return "np." + fqn[len(prefix):]
        name = super()._module_format(fqn, register)
        return name.replace("numpy.", "np.")


def _print(expr, names):
    reps = {s: sp.Symbol(n) for s, n in names.items()}
    reps[sp.pi] = sp.Symbol("np.pi")
    return _Printer().doprint(expr.subs(reps, simultaneous=True))


@dataclass(frozen=True)
class Arg:
    name: str  #: Python argument name
    symbol: sp.Symbol  #: symbol in the derivation
    doc: str  #: meaning and unit


@dataclass(frozen=True)
class MatrixFunc:
    name: str
    matrix: sp.Matrix
    args: tuple
    summary: str
    model: str  #: LaTeX of the energy it comes from
    dofs: str


@dataclass(frozen=True)
class ScalarFunc:
    name: str
    expr: sp.Expr
    args: tuple
    summary: str
    model: str
    returns: str
    stages: tuple = ()  #: (symbol, expression) evaluated in order before ``expr``


def _header(sources):
    src = ", ".join(sources)
    return (
        f'"""Generated from {src} by ``python -m msds.symbolic.codegen``. Do not edit.\n\n'
        "Every function broadcasts over leading batch axes: pass arrays of shape\n"
        "``(...)`` for any argument and get results of shape ``(...)`` (scalars) or\n"
        '``(..., n, n)`` (matrices).\n"""\n\n'
        "# fmt: off\n"
        "import numpy as np\n\n"
    )


def _params_doc(args):
    lines = ["    Parameters", "    ----------"]
    for a in args:
        lines.append(f"    {a.name} : array_like")
        lines.append(f"        {a.doc}")
    return lines


def _prologue(args):
    names = ", ".join(a.name for a in args)
    lines = [f"    {a.name} = np.asarray({a.name}, dtype=float)" for a in args]
    if len(args) > 1:
        lines.append(f"    {names} = np.broadcast_arrays({names})")
    return lines


def _emit_matrix(f: MatrixFunc):
    n = f.matrix.shape[0]
    names = {a.symbol: a.name for a in f.args}
    sig = ", ".join(a.name for a in f.args)
    lines = [f"def {f.name}({sig}):", f'    r"""{f.summary}', "", f"    {f.model}", ""]
    lines += _params_doc(f.args)
    lines += [
        "",
        "    Returns",
        "    -------",
        "    ndarray",
        f"        Shape ``(..., {n}, {n})``; DOF order {f.dofs}.",
        '    """',
    ]
    lines += _prologue(f.args)
    lines.append(f"    out = np.zeros({f.args[0].name}.shape + ({n}, {n}))")
    for i in range(n):
        for j in range(n):
            e = sp.factor(f.matrix[i, j])
            if e != 0:
                lines.append(f"    out[..., {i}, {j}] = {_print(e, names)}")
    lines += ["    return out", "", ""]
    return lines


def _emit_scalar(f: ScalarFunc):
    names = {a.symbol: a.name for a in f.args}
    sig = ", ".join(a.name for a in f.args)
    lines = [f"def {f.name}({sig}):", f'    r"""{f.summary}', "", f"    {f.model}", ""]
    lines += _params_doc(f.args)
    lines += ["", "    Returns", "    -------", "    ndarray", f"        {f.returns}", '    """']
    lines += _prologue(f.args)
    # Evaluate only the stages the result needs, in the derivation's order.
    needed, frontier = set(), set(f.expr.free_symbols)
    for sym, sub in reversed(f.stages):
        if sym in frontier:
            needed.add(sym)
            frontier |= sub.free_symbols
    for sym, sub in f.stages:
        if sym in needed:
            names[sym] = sym.name
            lines.append(f"    {sym.name} = {_print(sub, names)}")
    lines.append(f"    return {_print(f.expr, names)} + np.zeros_like({f.args[0].name})")
    lines += ["", ""]
    return lines


_ELEMENT_DOFS = "``[x1, y1, theta_x1, theta_y1, x2, y2, theta_x2, theta_y2]``"
_NODE_DOFS = "``[x, y, theta_x, theta_y]``"


def _beam_module():
    s = beam_element.symbols()
    L = Arg("length", s["L"], "Element length, m (> 0).")
    mats = beam_element.element_matrices()
    disc = beam_element.disc_matrices()
    m, Id, Ip = sp.symbols("m I_d I_p", positive=True)
    funcs = [
        MatrixFunc(
            "shaft_stiffness",
            mats["K"],
            (L, Arg("EI", s["EI"], "Bending stiffness E*I, N m^2.")),
            "Euler-Bernoulli bending stiffness matrix K of a shaft element.",
            r":math:`U = \frac12 \int_0^L EI\,(x''^2 + y''^2)\,dz`, cubic Hermite interpolation.",
            _ELEMENT_DOFS,
        ),
        MatrixFunc(
            "shaft_translational_mass",
            mats["M_T"],
            (L, Arg("mu", s["mu"], "Mass per unit length rho*A, kg/m.")),
            "Consistent translational mass matrix of a shaft element.",
            r":math:`T = \frac12 \int_0^L \mu\,(\dot x^2 + \dot y^2)\,dz`.",
            _ELEMENT_DOFS,
        ),
        MatrixFunc(
            "shaft_rotary_inertia",
            mats["M_R"],
            (L, Arg("rho_Id", s["rId"], "Diametral inertia per unit length rho*I, kg m.")),
            "Consistent rotary-inertia mass matrix of a shaft element.",
            r":math:`T = \frac12 \int_0^L \rho I_d\,(\dot\theta_x^2 + \dot\theta_y^2)\,dz`.",
            _ELEMENT_DOFS,
        ),
        MatrixFunc(
            "shaft_gyroscopic",
            mats["G"],
            (L, Arg("rho_Ip", s["rIp"], "Polar inertia per unit length rho*J = 2 rho*I, kg m.")),
            "Gyroscopic matrix G of a shaft element per unit spin speed (skew-symmetric).",
            r"From :math:`\Omega\int_0^L \rho I_p\,\dot\theta_x\theta_y\,dz`; the equation of motion holds :math:`+\Omega G \dot q`.",
            _ELEMENT_DOFS,
        ),
        MatrixFunc(
            "disc_mass",
            disc["M"],
            (Arg("m", m, "Disc mass, kg."), Arg("I_d", Id, "Diametral moment of inertia, kg m^2.")),
            "Mass matrix of a rigid disc at a node.",
            r":math:`T = \frac12 m(\dot x^2+\dot y^2) + \frac12 I_d(\dot\theta_x^2+\dot\theta_y^2)`.",
            _NODE_DOFS,
        ),
        MatrixFunc(
            "disc_gyroscopic",
            disc["G"],
            (Arg("I_p", Ip, "Polar moment of inertia, kg m^2."),),
            "Gyroscopic matrix of a rigid disc per unit spin speed (skew-symmetric).",
            r"From :math:`\Omega I_p \dot\theta_x\theta_y`; the equation of motion holds :math:`+\Omega G \dot q`.",
            _NODE_DOFS,
        ),
    ]
    text = _header(["msds/symbolic/beam_element.py"])
    text += f"__all__ = {[f.name for f in funcs]!r}\n\n\n".replace("'", '"')
    for f in funcs:
        text += "\n".join(_emit_matrix(f)) + "\n"
    return text.rstrip() + "\n"


def _timoshenko_module():
    s = timoshenko_element.symbols()
    L = Arg("length", s["L"], "Element length, m (> 0).")
    phi = Arg("phi", s["Phi"], "Shear parameter Phi = 12 EI / (kappa G A L^2), - (>= 0; 0 gives Euler-Bernoulli).")
    mats = timoshenko_element.element_matrices()
    funcs = [
        MatrixFunc(
            "shaft_stiffness",
            mats["K"],
            (L, Arg("EI", s["EI"], "Bending stiffness E*I, N m^2."), phi),
            "Timoshenko bending-and-shear stiffness matrix K of a shaft element.",
            r":math:`U = \frac12 \int_0^L [EI\,(\psi_x'^2 + \psi_y'^2) + \kappa GA\,(\gamma_x^2 + \gamma_y^2)]\,dz`, "
            r"interdependent interpolation, :math:`\kappa GA = 12 EI / (\Phi L^2)`.",
            _ELEMENT_DOFS,
        ),
        MatrixFunc(
            "shaft_translational_mass",
            mats["M_T"],
            (L, Arg("mu", s["mu"], "Mass per unit length rho*A, kg/m."), phi),
            "Consistent translational mass matrix of a Timoshenko shaft element.",
            r":math:`T = \frac12 \int_0^L \mu\,(\dot x^2 + \dot y^2)\,dz`.",
            _ELEMENT_DOFS,
        ),
        MatrixFunc(
            "shaft_rotary_inertia",
            mats["M_R"],
            (L, Arg("rho_Id", s["rId"], "Diametral inertia per unit length rho*I, kg m."), phi),
            "Consistent rotary-inertia mass matrix of a Timoshenko shaft element (section rotations).",
            r":math:`T = \frac12 \int_0^L \rho I_d\,(\dot\theta_x^2 + \dot\theta_y^2)\,dz`.",
            _ELEMENT_DOFS,
        ),
        MatrixFunc(
            "shaft_gyroscopic",
            mats["G"],
            (L, Arg("rho_Ip", s["rIp"], "Polar inertia per unit length rho*J = 2 rho*I, kg m."), phi),
            "Gyroscopic matrix G of a Timoshenko shaft element per unit spin speed (skew-symmetric).",
            r"From :math:`\Omega\int_0^L \rho I_p\,\dot\theta_x\theta_y\,dz`; the equation of motion holds "
            r":math:`+\Omega G \dot q`.",
            _ELEMENT_DOFS,
        ),
    ]
    nu, m = sp.symbols("nu m", real=True)
    kappa = ScalarFunc("shear_coefficient", timoshenko_element.shear_coefficient_cowper(),
                       (Arg("nu", nu, "Poisson ratio, -."), Arg("m", m, "Radius ratio r_i / r_o, - (0 <= m < 1).")),
                       "Cowper's (1966) shear coefficient of a hollow circular section.",
                       r":math:`\kappa = 6(1+\nu)(1+m^2)^2 / [(7+6\nu)(1+m^2)^2 + (20+12\nu)m^2]`.", "-, in (0, 1).")
    text = _header(["msds/symbolic/timoshenko_element.py"])
    text += f"__all__ = {[f.name for f in funcs] + [kappa.name]!r}\n\n\n".replace("'", '"')
    for f in funcs:
        text += "\n".join(_emit_matrix(f)) + "\n"
    text += "\n".join(_emit_scalar(kappa)) + "\n"
    return text.rstrip() + "\n"


def _rotating_module():
    s = rotating_fit.symbols()
    docs = {
        "r": "Radius, m (r_in <= r <= r_out, > 0).", "r_in": "Inner radius, m (>= 0).", "r_out": "Outer radius, m.",
        "p_in": "Pressure on the inner surface, Pa (> 0 compresses).", "p_out": "Pressure on the outer surface, Pa.",
        "delta": "Radial interference at rest, m (> 0).", "omega": "Spin speed, rad/s.",
        "a": "Shaft bore radius, m (0 <= a < b).", "b": "Shaft outer (interface) radius, m.",
        "c": "Sleeve outer radius, m (> b).", "E": "Young's modulus, Pa.", "nu": "Poisson ratio, -.",
        "rho": "Density, kg/m^3.", "E1": "Shaft Young's modulus, Pa.", "nu1": "Shaft Poisson ratio, -.",
        "rho1": "Shaft density, kg/m^3.", "E2": "Sleeve Young's modulus, Pa.", "nu2": "Sleeve Poisson ratio, -.",
        "rho2": "Sleeve density, kg/m^3.",
    }
    order = list(docs)

    def args_of(expr):
        free = {str(x) for x in expr.free_symbols}
        return tuple(Arg(k, s[k], docs[k]) for k in order if s[k].name in free)

    sig_r, sig_t, u = rotating_fit.annulus_fields()
    body = r"\rho\omega^2 r"
    scalars = [
        ("annulus_radial_stress", sig_r, "Radial stress of a spinning plane-stress annulus with surface pressures.",
         rf"Lame with the body force :math:`{body}`: :math:`\sigma_r(r_{{in}}) = -p_{{in}}`, "
         r":math:`\sigma_r(r_{out}) = -p_{out}`.", "Pa (> 0 in tension)."),
        ("annulus_hoop_stress", sig_t, "Hoop stress of a spinning plane-stress annulus with surface pressures.",
         rf"Lame with the body force :math:`{body}`.", "Pa (> 0 in tension)."),
        ("annulus_radial_displacement", u, "Radial displacement of a spinning plane-stress annulus.",
         r":math:`u = C_1 r + C_2/r - (1-\nu^2)\rho\omega^2 r^3/(8E)`.", "m (> 0 outwards)."),
        ("contact_pressure", rotating_fit.contact_pressure(), "Contact pressure of a shrink fit spinning at omega.",
         r"From :math:`u_{sleeve}(b) - u_{shaft}(b) = \delta` with the rotating Lame fields; "
         r":math:`P = (\delta - \Delta(\omega))/C`.", "Pa (<= 0 once the fit has opened)."),
        ("interference_loss", rotating_fit.interference_loss(), "Centrifugal loss of radial interference.",
         r":math:`\Delta(\omega) = u^{free}_{sleeve}(b) - u^{free}_{shaft}(b)`, proportional to "
         r":math:`\omega^2`.", "m (> 0: the fit loosens)."),
        ("opening_speed", rotating_fit.opening_speed(), "Speed at which the fit opens (contact pressure zero).",
         r":math:`\omega_{open} = \sqrt{\delta\,\omega^2/\Delta(\omega)}`; defined for a positive loss "
         r"(the sleeve grows faster than the shaft).", "rad/s."),
    ]
    funcs = [ScalarFunc(n, e, args_of(e), summ, mod, ret) for n, e, summ, mod, ret in scalars]
    text = _header(["msds/symbolic/rotating_fit.py"])
    text += f"__all__ = {[f.name for f in funcs]!r}\n\n\n".replace("'", '"')
    for f in funcs:
        text += "\n".join(_emit_scalar(f)) + "\n"
    return text.rstrip() + "\n"


def _fit_module():
    s = interference_fit.symbols()
    A = {
        "delta": Arg("delta", s["delta"], "Radial interference, m (> 0)."),
        "a": Arg("a", s["a"], "Shaft bore radius, m (0 <= a < b)."),
        "b": Arg("b", s["b"], "Shaft outer (interface) radius, m."),
        "c": Arg("c", s["c"], "Sleeve outer radius, m (> b)."),
        "E1": Arg("E1", s["E1"], "Shaft Young's modulus, Pa."),
        "nu1": Arg("nu1", s["nu1"], "Shaft Poisson ratio, -."),
        "E2": Arg("E2", s["E2"], "Sleeve Young's modulus, Pa."),
        "nu2": Arg("nu2", s["nu2"], "Sleeve Poisson ratio, -."),
        "P": Arg("P", s["P"], "Contact pressure, Pa (> 0 in compression)."),
        "r": Arg("r", s["r"], "Radius, m."),
        "eta": Arg("eta", s["eta"], "Partial-composite factor, 0 <= eta <= 1."),
    }
    order = list(A)

    stages = tuple(interference_fit.staged_quantities())

    def args_of(expr):
        # Inputs an expression needs, directly or through the stages.
        free = set(expr.free_symbols)
        for sym, sub in reversed(stages):
            if sym in free:
                free = (free - {sym}) | sub.free_symbols
        free = {str(x) for x in free}
        return tuple(A[k] for k in order if A[k].symbol.name in free)

    sig_r, sig_t, u_sh = interference_fit.shaft_fields()
    sl_r, sl_t, u_sl = interference_fit.sleeve_fields()
    ks = interference_fit.stiffness_coefficients(staged=True)
    scalars = [
        ("contact_pressure", stages[0][1],
         "Contact pressure of the shrink fit (Eq. 5 with radii and radial interference).",
         r"From :math:`u_{sleeve}(b) - u_{shaft}(b) = \delta` with plane-stress Lame fields.", "Pa (> 0)."),
        ("shaft_radial_stress", sig_r, "Signed radial stress in the shaft (Eq. 6, sign restored).",
         r":math:`\sigma_r = -\frac{P b^2}{b^2-a^2}(1 - a^2/r^2)`.", "Pa (<= 0: compression)."),
        ("shaft_hoop_stress", sig_t, "Signed hoop stress in the shaft.",
         r":math:`\sigma_\theta = -\frac{P b^2}{b^2-a^2}(1 + a^2/r^2)`.", "Pa (< 0)."),
        ("shaft_radial_displacement", u_sh, "Signed radial displacement of the shaft (Eq. 6-7, sign restored).",
         r":math:`u = \frac{r}{E_1}(\sigma_\theta - \nu_1 \sigma_r)`.", "m (< 0: contraction)."),
        ("sleeve_radial_displacement", u_sl, "Signed radial displacement of the sleeve.",
         r":math:`u = \frac{r}{E_2}(\sigma_\theta - \nu_2 \sigma_r)`.", "m (> 0: expansion)."),
        ("sleeve_radial_stress", sl_r, "Signed radial stress in the sleeve.",
         r":math:`\sigma_r = \frac{P b^2}{c^2-b^2}(1 - c^2/r^2)`.", "Pa (<= 0: compression)."),
        ("sleeve_hoop_stress", sl_t, "Signed hoop stress in the sleeve.",
         r":math:`\sigma_\theta = \frac{P b^2}{c^2-b^2}(1 + c^2/r^2)`.", "Pa (> 0: tension)."),
    ]
    k_docs = {
        "shaft": "Shaft section only, E1 pi/4 (b^4 - a^4) (sleeve as mass).",
        "sleeve": "The sleeve's own section, E2 pi/4 (c^4 - b^4).",
        "bonded": "Shaft and sleeve perfectly bonded, E1 I1 + E2 I2.",
        "partial": "Partial composite, E1 I1 + eta E2 I2.",
        "contracted": "Shaft section contracted by the fit, ``E1 pi/4 [(b+u_o)^4 - (a+u_i)^4]``.",
        "literal": "Eq. (13) as printed: ``E1 pi/64 [(b-|u_o|)^4 - (a-|u_i|)^4] + pi b |sigma| |u_o|`` "
        "(dimensionally inconsistent).",
        "literal_pi4": "Eq. (13) with the pi/4 section: ``E1 I_contracted + pi b |sigma| |u_o|`` "
        "(dimensionally inconsistent).",
        "prestress": "The term ``pi b |sigma_r(b)| |u_o|`` of Eq. (13) alone.",
    }
    for key, doc in k_docs.items():
        if key == "prestress":
            unit = "N (a force, not N m^2)."
        elif key.startswith("literal"):
            unit = "The SI number of the sum, labelled N m^2 (dimensionally inconsistent)."
        else:
            unit = "N m^2."
        scalars.append((f"stiffness_{key}", ks[key], f"Bending-stiffness coefficient K_i, model ``{key}``.", doc, unit))
    funcs = [ScalarFunc(n, e, args_of(e), summ, mod, ret, stages) for n, e, summ, mod, ret in scalars]
    text = _header(["msds/symbolic/interference_fit.py"])
    text += f"__all__ = {[f.name for f in funcs]!r}\n\n\n".replace("'", '"')
    for f in funcs:
        text += "\n".join(_emit_scalar(f)) + "\n"
    return text.rstrip() + "\n"


def generate():
    """Return ``{filename: source}`` for every generated module."""
    init = (
        '"""Generated NumPy code (see :mod:`msds.symbolic.codegen`). Do not edit."""\n\n'
        "from . import beam_element, interference_fit, rotating_fit, timoshenko_element\n\n"
        '__all__ = ["beam_element", "interference_fit", "rotating_fit", "timoshenko_element"]\n'
    )
    return {"__init__.py": init, "beam_element.py": _beam_module(), "interference_fit.py": _fit_module(),
            "rotating_fit.py": _rotating_module(), "timoshenko_element.py": _timoshenko_module()}


def differences(files, out):
    """What ``--check`` reports: ``(stale, extra)``, the names of ``files`` (``{filename: source}``, as from
    :func:`generate`) whose copy in the folder ``out`` is missing or differs, and the ``*.py`` files in ``out``
    that are not generated."""
    out = Path(out)
    stale = [n for n, src in files.items() if not (out / n).exists() or (out / n).read_text() != src]
    extra = sorted(p.name for p in out.glob("*.py") if p.name not in files)
    return stale, extra


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m msds.symbolic.codegen", description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="regenerate in memory and exit 1 on any difference")
    parser.add_argument("--out", type=Path, default=GENERATED_DIR, help="output folder (default: msds/generated)")
    ns = parser.parse_args(argv)
    files = generate()
    if ns.check:
        stale, extra = differences(files, ns.out)
        for n in stale:
            print(f"stale: {ns.out / n}", file=sys.stderr)
        for n in extra:
            print(f"not generated: {ns.out / n}", file=sys.stderr)
        if stale or extra:
            return 1
        print(f"up to date: {len(files)} files in {ns.out}", file=sys.stderr)
        return 0
    ns.out.mkdir(parents=True, exist_ok=True)
    for n, src in files.items():
        (ns.out / n).write_text(src)
    print(f"wrote {len(files)} files to {ns.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
