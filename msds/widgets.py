"""Interactive explorers for teaching (ipywidgets).  Imported lazily: ``import msds`` does not import this.

Each function returns an :class:`Explorer`: display it in Jupyter (or serve the notebook with Voila)
and move its controls.  An explorer renders with a figure of its own (no pyplot state) into an
``Image`` widget, times every update (``last_ms``), shows invalid input in its status line rather
than raising, and carries a PNG snapshot so that a static renderer (the book) shows its state.

``interference_explorer``  interference, reading, sleeve radius -> contact pressure, K_i of every model
``campbell_explorer``      AMB gains, inter-shaft stiffness, speed ratio -> Campbell diagram, critical speeds
``orbit_explorer``         speed, speed ratio, unbalance, eccentricity, uncertain degree -> orbit band, lambda
``runup_explorer``         uncertain degree, acceleration -> run-up envelope band (with a progress bar)
"""

from __future__ import annotations

import base64
import io
import time

import ipywidgets as W
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ._validate import ParameterError

__all__ = ["Explorer", "interference_explorer", "campbell_explorer", "orbit_explorer", "runup_explorer"]

_UNBALANCE = {"discs 1 and 2 (inner)": ("disc1", "disc2"), "discs 3 and 4 (outer)": ("disc3", "disc4"),
              "discs 1, 2 and 3": ("disc1", "disc2", "disc3"), "discs 2 and 3 (Fig. 4-5)": ("disc2", "disc3")}


class Explorer:
    """Controls, a rendered figure and the data behind it.

    Attributes
    ----------
    controls : dict of ipywidgets
    widget : ipywidgets.VBox
        What is displayed.
    data : dict
        The numbers behind the current figure (for tests and for reading off values).
    last_ms : float
        Duration of the last update (compute and render), ms.
    """

    def __init__(self, title, help_html, controls, *, figsize=(7.0, 3.8), dpi=80, extra=()):
        self.controls = controls
        self.fig = Figure(figsize=figsize, dpi=dpi)
        FigureCanvasAgg(self.fig)
        self.image = W.Image(format="png", layout=W.Layout(width=f"{int(figsize[0] * dpi)}px"))
        self.status = W.HTML()
        self.data = {}
        self.last_ms = float("nan")
        box = W.VBox(list(controls.values()), layout=W.Layout(width="360px"))
        self.widget = W.VBox([W.HTML(f"<h4>{title}</h4><p>{help_html}</p>"), W.HBox([box, self.image]), *extra,
                              self.status])
        self.widget.explorer = self
        for c in controls.values():
            c.observe(self._changed, names="value")

    def values(self):
        return {k: c.value for k, c in self.controls.items()}

    def _changed(self, change):
        self.update()

    def compute_and_draw(self, values):  # pragma: no cover - overridden
        raise NotImplementedError

    def update(self):
        """Recompute and re-render from the current control values."""
        t0 = time.perf_counter()
        try:
            self.fig.clear()
            note = self.compute_and_draw(self.values())
            buf = io.BytesIO()
            self.fig.savefig(buf, format="png", dpi=self.fig.dpi, metadata={"Software": None})
            self.image.value = buf.getvalue()
            self.last_ms = 1e3 * (time.perf_counter() - t0)
            self.status.value = f"<small>{note or ''} (updated in {self.last_ms:.0f} ms)</small>"
        except ParameterError as exc:
            self.last_ms = 1e3 * (time.perf_counter() - t0)
            self.status.value = f"<b style='color:#b00'>invalid input:</b> {exc}"
        return self

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        data, meta = (bundle if isinstance(bundle, tuple) else (bundle, {}))
        data = dict(data)
        data["image/png"] = base64.b64encode(self.image.value).decode("ascii")
        return data, meta


# ---------------------------------------------------------------- interference


class _Interference(Explorer):
    def compute_and_draw(self, v):
        from .fit import InterferenceFit, bending_stiffness, fit_state, stiffness_table

        delta = v["delta_um"] * 1e-6
        fit = InterferenceFit(delta=delta, sleeve_outer_radius=v["sleeve_mm"] * 1e-3, reading=v["reading"])
        st = fit_state(fit)
        table = {k: float(x) for k, (x, _, _) in stiffness_table(fit).items()}
        d = np.linspace(5e-6, 20e-6, 31)
        many = InterferenceFit(delta=d, sleeve_outer_radius=v["sleeve_mm"] * 1e-3, reading=v["reading"])
        ei = table["shaft"]
        curves = {"Eq. (13) as printed (π/64)": bending_stiffness(many, "literal"),
                  "Eq. (13), π/4 section": bending_stiffness(many, "literal", section="pi/4"),
                  "consistent (contracted)": bending_stiffness(many, "contracted")}
        ax1, ax2 = self.fig.subplots(1, 2, gridspec_kw={"width_ratios": [3, 2]})
        for name, k in curves.items():
            ax1.plot(d * 1e6, 100 * (k / ei - 1), label=name)
        ax1.axvline(v["delta_um"], color="k", lw=0.8)
        ax1.set_xlabel("interference δ (µm)")
        ax1.set_ylabel("K_i / (E I_shaft) - 1 (%)")
        ax1.legend(fontsize=7)
        ax1.grid(alpha=0.3)
        names = ["shaft", "contracted", "literal", "literal_pi4", "bonded"]
        ax2.barh(names, [table[n] for n in names], color=["C7", "C2", "C0", "C1", "C3"])
        ax2.set_xscale("log")
        ax2.set_xlabel("K_i (N m²)")
        ax2.set_title(f"P = {st.contact_pressure / 1e6:.1f} MPa", fontsize=9)
        self.fig.subplots_adjust(left=0.1, right=0.97, bottom=0.15, top=0.9, wspace=0.45)
        self.data = {"contact_pressure": float(st.contact_pressure), "u_outer": float(st.u_outer), "K_i": table,
                     "curves": {k: c.tolist() for k, c in curves.items()}}
        return f"P = {st.contact_pressure / 1e6:.2f} MPa, u_o = {st.u_outer * 1e6:.3f} µm"


def interference_explorer():
    """Interference, its reading and the sleeve radius -> contact pressure and K_i under every model."""
    c = {"delta_um": W.FloatSlider(value=15.0, min=5.0, max=20.0, step=0.5, description="δ (µm)"),
         "reading": W.Dropdown(options=["radial", "diametral"], value="radial", description="reading"),
         "sleeve_mm": W.FloatSlider(value=30.0, min=14.0, max=40.0, step=0.5, description="sleeve c (mm)")}
    return _Interference("Interference fit and bending stiffness (Sec. 3.1)",
                         "Move δ and watch which readings of Eq. (13) make the stiffness grow. Only the printed "
                         "π/64 formula changes it by more than 1 %; the consistent model makes it fall slightly.",
                         c).update()


# ---------------------------------------------------------------- campbell


class _Campbell(Explorer):
    speeds = np.linspace(0.0, 1500.0, 31)

    def compute_and_draw(self, v):
        from .fe import assemble
        from .plotting import campbell_diagram
        from .presets.paper_rotor import paper_model, paper_stiffness
        from .solvers import campbell, critical_speeds

        model = paper_model({"amb_kp": v["kp"], "amb_kd": v["kd_ms"] * 1e-3, "intershaft_k": 10 ** v["log_kisb"],
                             "speed_ratio": v["ratio"]})
        rotor = assemble(model, **paper_stiffness())
        cmp = campbell(rotor, self.speeds, n_modes=8)
        crit = critical_speeds(cmp, forward_only=True)
        ax = self.fig.subplots()
        campbell_diagram(cmp, crit, ax=ax)
        ax.set_ylim(0, 1600)
        ax.legend(fontsize=6, loc="upper left")
        self.fig.subplots_adjust(left=0.1, right=0.97, bottom=0.15, top=0.9, wspace=0.45)
        amb = model.bearings[0]
        self.data = {"k_eq": amb.k_eq, "c_eq": amb.c_eq, "criticals": [c.to_dict() for c in crit],
                     "frequencies": cmp.frequencies.tolist()}
        near = [c.speed for c in crit if "inner" in getattr(c, "shafts", (c.excitation,))]
        return (f"AMB k_eq = {amb.k_eq / 1e6:.2f} MN/m, c_eq = {amb.c_eq:.0f} N s/m; forward inner criticals: "
                + ", ".join(f"{x:.0f}" for x in near) + " rad/s")


def campbell_explorer():
    """AMB gains, inter-shaft stiffness and speed ratio -> Campbell diagram and critical speeds."""
    from .presets import load_preset

    a = load_preset()["assumptions"]
    c = {"kp": W.FloatSlider(value=a["amb_kp"]["value"], min=1.3, max=4.0, step=0.05, description="AMB kp"),
         "kd_ms": W.FloatSlider(value=a["amb_kd"]["value"] * 1e3, min=0.5, max=5.0, step=0.02,
                                description="AMB kd (ms)"),
         "log_kisb": W.FloatSlider(value=float(np.log10(a["intershaft_k"]["value"])), min=7.0, max=8.0, step=0.05,
                                   description="log10 k_isb"),
         "ratio": W.FloatSlider(value=1.2, min=1.0, max=2.0, step=0.05, description="r_u")}
    return _Campbell("Campbell diagram (Sec. 2)",
                     "The AMB gain sets the bearing stiffness; watch the low, bearing-dominated modes rise with it "
                     "while the critical speeds (red marks, where a forward branch meets the 1x or r_u x line) move.",
                     c).update()


# ---------------------------------------------------------------- orbit


class _Orbit(Explorer):
    def compute_and_draw(self, v):
        from .solvers.harmonic import steady_state, unbalance_set
        from .uncertainty import RotorProblem, interval_analysis, vertices

        discs = _UNBALANCE[v["unbalance"]]
        prob = RotorProblem(response="steady", variables="fits", degree=v["degree"],
                            stiffness_model=v["model"], unbalance=discs, eccentricity=10 ** v["log_e"],
                            speed=v["speed"], speed_ratio=v["ratio"])
        res = interval_analysis(prob, prob.r)
        rotor = prob.rotor()
        ub = unbalance_set(rotor, discs, prob.eccentricity)
        X = vertices(3)
        band = steady_state(rotor, v["speed"], ub, factors=prob.factors(X), points_per_rev=48)
        nom = steady_state(rotor, v["speed"], ub, points_per_rev=48)
        ax1, ax2 = self.fig.subplots(1, 2, gridspec_kw={"width_ratios": [2, 3]})
        for i in range(len(X)):
            ax1.plot(band.x[i] * 1e6, band.y[i] * 1e6, color="0.7", lw=0.6)
        ax1.plot(nom.x * 1e6, nom.y * 1e6, "k-", lw=1)
        ax1.plot(nom.x[0] * 1e6, nom.y[0] * 1e6, "o", mfc="none", mec="k")
        ax1.set_aspect("equal", "datalim")
        ax1.set_xlabel("x (µm)")
        ax1.set_ylabel("y (µm)")
        r_nom = np.hypot(nom.x, nom.y)
        ax2.plot(nom.t * 1e3, r_nom * 1e6, "k-", lw=1, label="deterministic")
        ax2.axhline(res.lower * 1e6, color="tab:green", ls="--", lw=0.8, label="Z lower")
        ax2.axhline(res.upper * 1e6, color="tab:red", ls="--", lw=0.8, label="Z upper")
        ax2.set_xlabel("t (ms)")
        ax2.set_ylabel("radius (µm)")
        ax2.set_title(f"λ = {res.lambda_peak:.2%}", fontsize=9)
        ax2.legend(fontsize=7)
        self.fig.subplots_adjust(left=0.1, right=0.97, bottom=0.15, top=0.9, wspace=0.45)
        self.data = {"amplitude": float(res.nominal), "lower": float(res.lower), "upper": float(res.upper),
                     "lambda": float(res.lambda_peak), "x": nom.x.tolist(), "y": nom.y.tolist()}
        return f"Z = {res.nominal * 1e6:.2f} µm in [{res.lower * 1e6:.2f}, {res.upper * 1e6:.2f}], λ = {res.lambda_peak:.2%}"


def orbit_explorer():
    """Speed, speed ratio, unbalance placement, eccentricity and uncertain degree -> disc 1 orbit band and lambda."""
    c = {"speed": W.FloatSlider(value=580.0, min=50.0, max=1500.0, step=10.0, description="ω_L (rad/s)"),
         "ratio": W.FloatSlider(value=1.2, min=1.0, max=2.0, step=0.05, description="r_u"),
         "unbalance": W.Dropdown(options=list(_UNBALANCE), value="discs 1 and 2 (inner)", description="unbalance"),
         "log_e": W.FloatSlider(value=np.log10(2e-4), min=np.log10(2e-5), max=np.log10(2e-3), step=0.1,
                                description="log10 e (m)"),
         "degree": W.FloatSlider(value=0.6, min=0.05, max=0.9, step=0.05, description="uncertain deg."),
         "model": W.Dropdown(options=["literal", "contracted"], value="literal", description="stiffness")}
    return _Orbit("Steady orbit of disc 1 with its interval band (Sec. 4.3)",
                  "Change the unbalance and its size: the orbit grows but λ does not move (the model is linear). "
                  "With two unbalanced shafts the orbit becomes a ring; change r_u to see its period change.",
                  c).update()


# ---------------------------------------------------------------- run-up


class _RunUp(Explorer):
    def __init__(self, *a, **k):
        self.progress = W.FloatProgress(value=0.0, min=0.0, max=1.0, description="computing")
        super().__init__(*a, extra=(self.progress,), **k)

    def compute_and_draw(self, v):
        from .uncertainty import RotorProblem, interval_analysis

        prob = RotorProblem(response="runup", variables="fits", degree=v["degree"], stiffness_model=v["model"],
                            alpha=v["alpha"], speed_end=v["speed_end"])
        self.progress.value = 0.0
        res = interval_analysis(prob, prob.r, order=v["order"], progress=lambda f: setattr(self.progress, "value", f))
        w = prob.axis()
        ax = self.fig.subplots()
        ax.fill_between(w, res.lower * 1e6, res.upper * 1e6, color="tab:blue", alpha=0.3, label="interval band")
        ax.plot(w, res.nominal * 1e6, "k-", lw=1, label="deterministic")
        ax.set_xlabel("inner-rotor speed ω_L (rad/s)")
        ax.set_ylabel("disc 1 amplitude (µm)")
        ax.set_title(f"λ on the peak {res.lambda_peak:.2%}, largest pointwise {res.lambda_max:.1%}", fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        self.fig.subplots_adjust(left=0.1, right=0.97, bottom=0.15, top=0.9, wspace=0.45)
        self.data = {"speed": w.tolist(), "nominal": res.nominal.tolist(), "lower": res.lower.tolist(),
                     "upper": res.upper.tolist(), "lambda_peak": res.lambda_peak, "evaluations": res.evaluations}
        return f"{res.evaluations} run-ups"


def runup_explorer():
    """Uncertain degree and acceleration -> the run-up envelope of disc 1 with its interval band."""
    c = {"degree": W.FloatSlider(value=0.6, min=0.05, max=0.9, step=0.05, description="uncertain deg.",
                                 continuous_update=False),
         "alpha": W.FloatSlider(value=500.0, min=100.0, max=1500.0, step=50.0, description="α (rad/s²)",
                                continuous_update=False),
         "speed_end": W.FloatSlider(value=800.0, min=300.0, max=1500.0, step=50.0, description="up to (rad/s)",
                                    continuous_update=False),
         "order": W.Dropdown(options=[2, 4], value=2, description="order n"),
         "model": W.Dropdown(options=["literal", "contracted"], value="literal", description="stiffness")}
    return _RunUp("Run-up with uncertain fits (Sec. 4.2)",
                  "Each change runs (n+1)^3 run-ups in one batch, a second or two; the bar shows the progress. "
                  "Raise the acceleration: the peaks shift to higher speed and drop.", c).update()
