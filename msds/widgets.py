"""Interactive explorers for teaching (ipywidgets).  Imported lazily: ``import msds`` does not import this.

Each function returns an :class:`Explorer`: display it in Jupyter (or serve the notebook with Voila)
and move its controls.  An explorer renders with a figure of its own (no pyplot state) into an
``Image`` widget, times every update (``last_ms``), shows invalid input in its status line rather
than raising, and carries a PNG snapshot so that a static renderer (the book) shows its state.

``interference_explorer``  interference, reading, sleeve radius -> change of K_i per model, contact
                           pressure, Lame stresses
``campbell_explorer``      AMB gains, inter-shaft stiffness, speed ratio -> Campbell diagram, forward and
                           backward critical speeds
``orbit_explorer``         speed, speed ratio, unbalance, eccentricity, uncertain degree -> orbit band, lambda,
                           response against speed, the AMB air gap
``runup_explorer``         uncertain degree, acceleration, stiffness reading -> run-up trace and envelope band
                           (on a Chebyshev surrogate, checked against direct computations)

Speed
-----
An update must feel instant (50 ms, issue 13).  What makes it so:

* the figure and its artists are built once; an update changes their data.  Artists that change are
  *animated*: the rest of the figure (axes, ticks, labels, legends) is drawn once into a background
  that is reused (blitting) until a limit or a title changes;
* the PNG is written straight from the canvas buffer, lightly compressed (:func:`_png`);
* an axes whose scale follows the data (the orbit's) draws its ticks with the animated artists
  (:meth:`Explorer.free_axes`), and other limits snap to a ladder with hysteresis, so most moves
  keep the background;
* what does not depend on the moved control is cached on the explorer (models, assemblies,
  sleeve stiffness factors, curves over the whole slider range, responses at unit eccentricity);
* the run-up explorer shows a Chebyshev surrogate built once per acceleration and reading (the
  interval method's own surrogate over the 90 % box, read on the sub-box of the chosen degree with
  :func:`msds.uncertainty.narrower`); :meth:`RunUpExplorer.check` measures its error against a
  direct computation.

Texts
-----
The widget (live: Jupyter, the dashboard) carries the instructions; the book shows the PNG snapshot.
:func:`show` displays an explorer with its caption, a :class:`ContextNote` whose live form is empty
and whose static form (what the book renders) describes the picture without pretending it moves.
"""

from __future__ import annotations

import base64
import html
import re
import time
from collections import OrderedDict

import ipywidgets as W
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from . import _validate as _v
from ._validate import ParameterError

__all__ = ["Explorer", "RunUpExplorer", "ContextNote", "show", "dashboard_intro", "interference_explorer",
           "campbell_explorer", "orbit_explorer", "runup_explorer", "RUNUP_SURROGATE_TOLERANCE"]

_UNBALANCE = {"discs 1 and 2 (inner)": ("disc1", "disc2"), "discs 3 and 4 (outer)": ("disc3", "disc4"),
              "discs 1, 2 and 3": ("disc1", "disc2", "disc3"), "discs 2 and 3 (Fig. 4-5)": ("disc2", "disc3")}

#: Smallest text in an explorer's figure, pt (the book's legibility check assumes 10 pt at the PNG's dpi).
FONT = 10
#: The paper's reference speed (its Fig. 4-5 resonance near 580 rad/s), rad/s.
ANCHOR = 580.0
#: zlib level of the explorers' PNGs (see :func:`_png`).
PNG_LEVEL = 1

#: Stated error of the run-up surrogate against a direct computation, by expansion order: ``bounds``, the
#: largest difference of the envelope bounds as a fraction of the nominal peak; ``lambda_peak``, of lambda on
#: the peak (absolute).  Measured on the preset, 0-800 rad/s, alpha = 250, 500, 1000 rad/s^2 and beta = 0.2,
#: 0.45, 0.7 (Eq. 13 as printed): order 4 up to 4.4 % (alpha = 250; 2.5 % at 500) and 1.5e-4; order 2 up to
#: 8.5 % and 3.7e-3; the consistent reading 1e-5.  ``journals``: of the upper bounds of the AMB journals' largest
#: radii (what the air gap is checked on), as a fraction of the largest (alpha = 500 rad/s^2, beta = 0.2, 0.45, 0.7:
#: order 2 up to 0.35 %, order 4 up to 0.15 %).  The explorer states these bounds; :meth:`RunUpExplorer.check`
#: and the tests measure them.
RUNUP_SURROGATE_TOLERANCE = {2: {"bounds": 0.10, "lambda_peak": 5e-3, "journals": 0.01},
                             4: {"bounds": 0.05, "lambda_peak": 1e-3, "journals": 0.005}}

_STYLE = {"description_width": "initial"}


def _air_gap():
    from .presets import load_preset

    return float(load_preset()["assumptions"]["amb_air_gap"]["value"])


def _nice_ceiling(x):
    """The smallest of 1, 1.5, 2, 3, 5, 7.5 times a power of ten that is >= x (> 0).

    Axis limits snapped to this ladder stay put under small moves, so the cached background stays valid.
    """
    x = float(x)
    if not np.isfinite(x) or x <= 0:
        return 1.0
    e = np.floor(np.log10(x))
    for m in (1.0, 1.5, 2.0, 3.0, 5.0, 7.5, 10.0):
        if m * 10 ** e >= x * (1 - 1e-12):
            return float(m * 10 ** e)
    return float(10 ** (e + 1))


def _keep_or_grow(current, needed, *, low=0.4):
    """An axis limit for data reaching ``needed``: ``current`` while it fits (``low * current <= needed <=
    current``), else a new one from :func:`_nice_ceiling`.  The hysteresis keeps the cached background valid
    across most moves of a control (a new limit means drawing the whole figure again)."""
    if current and low * current <= needed <= current:
        return current
    return _nice_ceiling(needed)


def _png(rgba, dpi):
    """PNG bytes of an opaque RGBA image (h, w, 4), its dpi recorded (pHYs, which the book's legibility check reads).

    RGB rows without a filter, deflated at :data:`PNG_LEVEL`: about 2 ms for an explorer's figure, against 5 ms
    for Pillow at level 1 (its adaptive filters cost more than they save on mostly white figures) and 20 ms for
    matplotlib's savefig, and no larger.
    """
    import struct
    import zlib

    rgb = np.asarray(rgba)[..., :3]
    h, w = rgb.shape[:2]
    rows = np.empty((h, 1 + 3 * w), np.uint8)
    rows[:, 0] = 0  # filter type None
    rows[:, 1:] = rgb.reshape(h, -1)

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    ppm = int(round(dpi / 0.0254))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
            + chunk(b"pHYs", struct.pack(">IIB", ppm, ppm, 1))
            + chunk(b"IDAT", zlib.compress(rows.tobytes(), PNG_LEVEL)) + chunk(b"IEND", b""))


def _plain(text):
    return html.unescape(re.sub(r"<[^>]+>", "", text)).strip()


class ContextNote:
    """A text with one form for a live front end and another for a static page.

    Displayed in Jupyter or the Voila dashboard, a widget showing ``live`` (which may be empty);
    rendered by a static page (the book, which shows no widgets) or as plain text, ``static``.

    Parameters
    ----------
    live, static : str
        HTML.
    """

    def __init__(self, live="", static=""):
        self.live = live
        self.static = static
        self.widget = W.HTML(live)

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        data, meta = (bundle if isinstance(bundle, tuple) else (bundle, {}))
        data = dict(data)
        data["text/html"] = self.static
        data["text/plain"] = _plain(self.static)
        return data, meta


def dashboard_intro():
    """Notebook 07's opening note: how to use the explorers, in the words that fit where it is read.

    Returns
    -------
    ContextNote
        Live (Jupyter, the dashboard): the explorers respond to their controls.  Static (the book):
        the pictures are initial states, and how to run them.
    """
    live = ("<p>Each explorer below is live: change a control and its figure is recomputed from the model "
            "(the time each update took is shown under it). Each explorer's header says what to try; the "
            "exercises at the end ask you to predict first.</p>")
    static = ("<p>On this page each explorer appears as a picture of its initial state, with what to notice "
              "under it. To use their controls, open this notebook in Jupyter (<code>bash scripts/lab.sh</code>) "
              "or start the dashboard on your own machine, no internet needed: "
              "<code>bash scripts/dashboard.sh</code>, then open http://127.0.0.1:8866/. The exercises ask you to "
              "predict a result first, then to check it with the running explorer.</p>")
    return ContextNote(live, static)


def show(explorer):
    """Display ``explorer`` and its caption (the caption appears on static pages only)."""
    from IPython.display import display

    display(explorer, explorer.caption())


class Explorer:
    """Controls, a rendered figure and the data behind it.

    Subclasses build their artists once in :meth:`build` (marking those that change with
    :meth:`dynamic`) and update them in :meth:`compute_and_draw`, which returns the status text.

    Parameters
    ----------
    title : str
    help_html : str
        Instructions shown in the live widget (it may talk about the controls).
    notice : str
        One line, "what to notice", shown under the figure, live and in the static caption; it
        describes the physics, not the controls.
    controls : dict of ipywidgets
    figsize : (float, float)
        Inches; at most about 5.5 wide, so that 10 pt text stays legible on a phone.
    dpi : float
        100: a 5.5 in figure is 550 px wide, its 10 pt text 14 px.
    extra : sequence of widgets
        Shown between the figure and the status line.

    Attributes
    ----------
    controls : dict of ipywidgets
    widget : ipywidgets.VBox
        What is displayed.
    data : dict
        The numbers behind the current figure (for tests and for reading off values).
    warnings : list of str
        Warnings about the current state (e.g. the orbit exceeds the AMB air gap), also in the status line.
    last_ms : float
        Duration of the last update (compute and render), ms.
    """

    def __init__(self, title, help_html, notice, controls, *, figsize=(5.5, 3.6), dpi=100, extra=()):
        self.title = title
        self.notice = notice
        self.controls = controls
        self.fig = Figure(figsize=figsize, dpi=dpi)
        FigureCanvasAgg(self.fig)
        self._animated = []
        self._free_axes = []
        self._background = None
        self._background_key = None
        self.static_key = ()  # what, besides axis limits and titles, the background depends on
        self.cache = OrderedDict()
        self.data = {}
        self.warnings = []
        self.last_ms = float("nan")
        for c in controls.values():
            if hasattr(c.style, "description_width"):
                c.style.description_width = _STYLE["description_width"]
            c.layout.width = "100%"
        self.build()
        width = int(round(figsize[0] * dpi))
        self.image = W.Image(format="png", layout=W.Layout(width=f"{width}px", max_width="100%", height="auto"))
        self.status = W.HTML()
        box = W.VBox(list(controls.values()), layout=W.Layout(width="380px", max_width="100%"))
        self.widget = W.VBox([W.HTML(f"<h4>{title}</h4><p>{help_html}</p>"),
                              W.HBox([box, self.image], layout=W.Layout(flex_flow="row wrap")), *extra,
                              self.status, W.HTML(f"<p><em>What to notice:</em> {notice}</p>")])
        self.widget.explorer = self
        for c in controls.values():
            c.observe(self._changed, names="value")

    # -- subclass interface

    def build(self):  # pragma: no cover - overridden
        """Create the axes and artists (once)."""
        raise NotImplementedError

    def compute_and_draw(self, values):  # pragma: no cover - overridden
        """Compute for ``values`` (a dict of control values), update the artists, set ``data``; return the status."""
        raise NotImplementedError

    def state(self):
        """A short description of the current state, for the static caption."""
        return ", ".join(f"{c.description} = {c.value}" for c in self.controls.values() if hasattr(c, "value"))

    def dynamic(self, artist):
        """Mark ``artist`` as changing with the controls (drawn on top of the cached background)."""
        artist.set_animated(True)
        self._animated.append(artist)
        return artist

    def free_axes(self, ax):
        """Let the limits of ``ax`` change without redrawing the whole figure: its axes (ticks, labels,
        grid) are drawn with the animated artists, a few ms, instead of invalidating the background."""
        self.dynamic(ax.xaxis)
        self.dynamic(ax.yaxis)
        self._free_axes.append(ax)
        return ax

    def cached(self, key, compute, size=64):
        """``compute()`` once per ``key`` (kept on this explorer, the least recently used dropped)."""
        if key in self.cache:
            self.cache.move_to_end(key)
            return self.cache[key]
        value = compute()
        self.cache[key] = value
        while len(self.cache) > size:
            self.cache.popitem(last=False)
        return value

    # -- machinery

    def values(self):
        return {k: c.value for k, c in self.controls.items() if hasattr(c, "value")}

    def _changed(self, change):
        self.update()

    def _key(self):
        parts = [self.static_key]
        for ax in self.fig.axes:
            limits = () if ax in self._free_axes else (ax.get_xlim(), ax.get_ylim())
            parts.append((limits, ax.get_title(), ax.get_xlabel(), ax.get_ylabel()))
        return tuple(parts)

    def render(self):
        """Draw the figure (background once, animated artists every time) and return it as PNG bytes."""
        canvas = self.fig.canvas
        key = self._key()
        if self._background is None or key != self._background_key:
            canvas.draw()  # animated artists are left out of this
            self._background = canvas.copy_from_bbox(self.fig.bbox)
            self._background_key = key
        else:
            canvas.restore_region(self._background)
        for a in self._animated:
            if a.get_visible():
                self.fig.draw_artist(a)
        return _png(canvas.buffer_rgba(), self.fig.dpi)

    def update(self):
        """Recompute and re-render from the current control values."""
        t0 = time.perf_counter()
        try:
            self.warnings = []
            note = self.compute_and_draw(self.values())
            self.image.value = self.render()
            self.last_ms = 1e3 * (time.perf_counter() - t0)
            warn = "".join(f"<br><b style='color:#b00'>warning:</b> {w}" for w in self.warnings)
            self.status.value = f"<small>{note or ''} (updated in {self.last_ms:.0f} ms)</small>{warn}"
        except ParameterError as exc:
            self.last_ms = 1e3 * (time.perf_counter() - t0)
            self.status.value = f"<b style='color:#b00'>invalid input:</b> {html.escape(str(exc))}"
        return self

    def caption(self):
        """The text under the explorer on a static page (the book): what the picture shows, what to notice."""
        warn = "".join(f" <b>Warning:</b> {w}" for w in self.warnings)
        static = (f"<p><em>What to notice:</em> {self.notice}</p>"
                  f"<p><small>The picture shows the explorer's initial state ({html.escape(self.state())}).{warn} "
                  "It is computed live in Jupyter or in the dashboard (<code>bash scripts/dashboard.sh</code>)."
                  "</small></p>")
        return ContextNote(live="", static=static)

    def set_notice(self, notice):
        """Replace the "what to notice" line (live and in the static caption): for a line that states numbers read
        off the explorer's first update, so that none of them is typed."""
        self.notice = notice
        self.widget.children[-1].value = f"<p><em>What to notice:</em> {notice}</p>"
        return self

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        data, meta = (bundle if isinstance(bundle, tuple) else (bundle, {}))
        data = dict(data)
        data["image/png"] = base64.b64encode(self.image.value).decode("ascii")
        return data, meta


def _style(ax):
    ax.tick_params(labelsize=FONT)
    ax.xaxis.label.set_size(FONT)
    ax.yaxis.label.set_size(FONT)
    ax.title.set_size(FONT)


# ---------------------------------------------------------------- interference

#: The delta-dependent readings of Eq. (13): (name in msds.fit, options, panel title).
_FIT_MODELS = (("literal", {}, "Eq. (13) as printed (π/64)"),
               ("literal", {"section": "pi/4"}, "Eq. (13) with π/4 section"),
               ("contracted", {}, "consistent (contracted)"))


class _Interference(Explorer):
    delta_um = np.linspace(0.0, 20.0, 41)

    def build(self):
        from .fit import InterferenceFit, bending_stiffness, fit_state

        fig = self.fig
        gs = fig.add_gridspec(3, 2, height_ratios=[1, 1, 1.25], left=0.13, right=0.97, bottom=0.08, top=0.95,
                              hspace=0.75, wspace=0.42)
        self.k_axes = [fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[0, 1]), fig.add_subplot(gs[1, 0])]
        self.p_ax = fig.add_subplot(gs[1, 1])
        self.s_ax = fig.add_subplot(gs[2, :])
        # Fixed limits, from the extremes of the controls' ranges: the curves and markers move, the axes do not.
        c_max = 1e-3 * self.controls["sleeve_mm"].max
        d = 1e-6 * np.maximum(self.delta_um, 1e-9)
        self.k_lines, self.k_marks = [], []
        for ax, (model, opts, title) in zip(self.k_axes, _FIT_MODELS):
            lo, hi = 0.0, 0.0
            for c in (1e-3 * self.controls["sleeve_mm"].min, c_max):
                k = bending_stiffness(InterferenceFit(delta=d, sleeve_outer_radius=c), model, **opts)
                pc = 100 * (k / k[0] - 1)
                lo, hi = min(lo, pc.min()), max(hi, pc.max())
            pad = 0.08 * (hi - lo)
            ax.set_ylim(lo - pad, hi + pad)
            ax.set_xlim(0, 20)
            ax.set_title(title)
            ax.set_xlabel("δ (µm)")
            ax.grid(alpha=0.3)
            self.k_lines.append(self.dynamic(ax.plot([], [], "-", color="tab:blue", lw=1.5)[0]))
            self.k_marks.append(self.dynamic(ax.plot([], [], "o", color="tab:red", ms=6)[0]))
            _style(ax)
        for ax in self.k_axes[0::2]:
            ax.set_ylabel("ΔK_i (%)")
        p_max = float(fit_state(InterferenceFit(delta=20e-6, sleeve_outer_radius=c_max)).contact_pressure)
        self.p_ax.set_xlim(0, 20)
        self.p_ax.set_ylim(0, 1.08e-6 * p_max)
        self.p_ax.set_title("contact pressure")
        self.p_ax.set_xlabel("δ (µm)")
        self.p_ax.set_ylabel("P (MPa)")
        self.p_ax.grid(alpha=0.3)
        self.p_line = self.dynamic(self.p_ax.plot([], [], "-", color="tab:purple", lw=1.5)[0])
        self.p_mark = self.dynamic(self.p_ax.plot([], [], "o", color="tab:red", ms=6)[0])
        _style(self.p_ax)
        # Lame field: the largest magnitudes are at the shaft bore (hoop) and the sleeve bore (hoop).
        from .fit import stress_field

        s = stress_field(InterferenceFit(delta=20e-6, sleeve_outer_radius=c_max), 2)
        ax = self.s_ax
        ax.set_xlim(0, 1e3 * c_max)
        ax.set_ylim(1.1e-6 * s.sigma_theta_shaft.min(), 1.15e-6 * s.sigma_theta_sleeve.max())
        ax.axhline(0, color="0.5", lw=0.6)
        b = 1e3 * InterferenceFit(delta=1e-5).shaft_outer_radius
        ax.axvline(b, color="0.3", ls="--", lw=0.8)
        ax.text(b, ax.get_ylim()[0], " interface b", va="bottom", ha="left", fontsize=FONT, color="0.3")
        ax.set_xlabel("radius r (mm)")
        ax.set_ylabel("stress (MPa)")
        ax.set_title("Lamé stresses: shaft (left of b) and sleeve")
        ax.grid(alpha=0.3)
        self.s_lines = {}
        for key, colour, label in (("r", "tab:blue", "σ_r radial"), ("t", "tab:orange", "σ_θ hoop")):
            self.s_lines[key] = (self.dynamic(ax.plot([], [], "-", color=colour, lw=1.5, label=label)[0]),
                                 self.dynamic(ax.plot([], [], "-", color=colour, lw=1.5)[0]))
        self.c_line = self.dynamic(ax.axvline(30, color="tab:green", ls=":", lw=1.2, label="sleeve surface c"))
        ax.legend(fontsize=FONT, loc="lower right", ncol=1, handlelength=1.2, borderaxespad=0.3, labelspacing=0.2)
        _style(ax)

    def _curves(self, reading, c):
        from .fit import InterferenceFit, bending_stiffness, fit_state

        d = 1e-6 * np.maximum(self.delta_um, 1e-9)  # delta = 0 itself is not a fit: 1e-15 m stands for it
        many = InterferenceFit(delta=d, sleeve_outer_radius=c, reading=reading)
        curves = {}
        for model, opts, title in _FIT_MODELS:
            k = bending_stiffness(many, model, **opts)
            curves[title] = (k[0], 100 * (k / k[0] - 1))
        return curves, fit_state(many).contact_pressure

    def compute_and_draw(self, v):
        from .fit import InterferenceFit, bending_stiffness, fit_state, stiffness_table, stress_field

        delta, c = v["delta_um"] * 1e-6, v["sleeve_mm"] * 1e-3
        fit = InterferenceFit(delta=delta, sleeve_outer_radius=c, reading=v["reading"])
        st = fit_state(fit)
        table = {k: float(x) for k, (x, _, _) in stiffness_table(fit).items()}
        curves, pressure = self.cached((v["reading"], c), lambda: self._curves(v["reading"], c))
        now = {}
        for (model, opts, title), line, mark in zip(_FIT_MODELS, self.k_lines, self.k_marks):
            k0, pc = curves[title]
            line.set_data(self.delta_um, pc)
            now[title] = float(100 * (bending_stiffness(fit, model, **opts) / k0 - 1))
            mark.set_data([v["delta_um"]], [now[title]])
        self.p_line.set_data(self.delta_um, 1e-6 * pressure)
        self.p_mark.set_data([v["delta_um"]], [1e-6 * float(st.contact_pressure)])
        s = stress_field(fit)
        for key, (shaft_line, sleeve_line) in self.s_lines.items():
            shaft_line.set_data(1e3 * s.r_shaft, 1e-6 * (s.sigma_r_shaft if key == "r" else s.sigma_theta_shaft))
            sleeve_line.set_data(1e3 * s.r_sleeve, 1e-6 * (s.sigma_r_sleeve if key == "r" else s.sigma_theta_sleeve))
        self.c_line.set_xdata([1e3 * c, 1e3 * c])
        self.data = {"contact_pressure": float(st.contact_pressure), "u_outer": float(st.u_outer), "K_i": table,
                     "curves": {k: pc.tolist() for k, (_, pc) in curves.items()}, "delta_um": self.delta_um.tolist(),
                     "percent_change": now,
                     "stress": {"r_shaft": s.r_shaft.tolist(), "sigma_r_shaft": s.sigma_r_shaft.tolist(),
                                "sigma_theta_shaft": s.sigma_theta_shaft.tolist(), "r_sleeve": s.r_sleeve.tolist(),
                                "sigma_r_sleeve": s.sigma_r_sleeve.tolist(),
                                "sigma_theta_sleeve": s.sigma_theta_sleeve.tolist()}}
        changes = "; ".join(f"{t.split(' (')[0] if t.startswith('consistent') else t}: {x:+.2f} %"
                            for t, x in now.items())
        return (f"P = {st.contact_pressure / 1e6:.1f} MPa, u_o = {st.u_outer * 1e6:.2f} µm; "
                f"K_i from δ = 0: {changes}; "
                f"the shaft-only ({table['shaft']:.0f} N m²) and bonded ({table['bonded']:.0f} N m²) bounds do not "
                "depend on δ")

    def state(self):
        v = self.values()
        return f"δ = {v['delta_um']:g} µm, {v['reading']} reading, sleeve c = {v['sleeve_mm']:g} mm"


def interference_explorer():
    """Interference, its reading and the sleeve radius -> change of K_i per model, contact pressure, Lame stresses.

    Returns
    -------
    Explorer
        ``data``: ``contact_pressure`` (Pa), ``u_outer`` (m), ``K_i`` (every model, N m^2), ``curves``
        (percent change of K_i from delta = 0 over ``delta_um``, per delta-dependent reading),
        ``percent_change`` (at the current delta) and ``stress`` (Lame field, m and Pa).
    """
    from .presets import load_preset

    a = load_preset()["assumptions"]
    d_lo, d_hi = (1e6 * x for x in a["interference"]["range"])
    c_lo, c_hi = (1e3 * x for x in a["sleeve_outer_radius"]["range"])
    c = {"delta_um": W.FloatSlider(value=1e6 * a["interference"]["value"], min=d_lo, max=d_hi, step=0.5,
                                   description="interference δ (µm)"),
         "reading": W.Dropdown(options=["radial", "diametral"], value=a["interference_reading"]["value"],
                               description="δ read as"),
         "sleeve_mm": W.FloatSlider(value=1e3 * a["sleeve_outer_radius"]["value"], min=c_lo, max=c_hi, step=0.5,
                                    description="sleeve outer radius c (mm)")}
    ex = _Interference(
        "Interference fit and bending stiffness (Sec. 3.1)",
        "Move δ: each reading of Eq. (13) changes by its own amount (each panel has its own scale), the contact "
        "pressure grows in proportion and so do both stresses. Switch δ to the diametral reading: everything halves. "
        "Thicken the sleeve (c): the pressure rises, the shaft is squeezed harder.",
        "", c, figsize=(5.5, 6.4)).update()
    # The notice's numbers: the ends of the curves drawn (the initial sleeve and reading, the largest delta drawn).
    printed, quarter, consistent = (ex.data["curves"][t][-1] for _, _, t in _FIT_MODELS)
    return ex.set_notice(
        f"at δ = {ex.delta_um[-1]:g} µm the printed π/64 formula changes K_i by {printed:+.0f} %, the π/4 section "
        f"by {quarter:+.1f} % and the consistent model by {consistent:+.1f} %: only the dimensionally inconsistent "
        "prestress term makes the fit matter; the stresses are linear in δ, compressive in the shaft and tensile "
        "(hoop) in the sleeve.")


# ---------------------------------------------------------------- campbell


class _Campbell(Explorer):
    #: Speeds of the diagram, rad/s: 16 (100 rad/s apart) draw the same curves and critical speeds to 1 rad/s
    #: as 31 at the preset's gains, for half the eigen-solves (most of an update's time).
    speeds = np.linspace(0.0, 1500.0, 16)
    n_modes = 8
    n_labels = 8

    def build(self):
        ax = self.ax = self.fig.add_axes([0.13, 0.39, 0.84, 0.57])
        ax.set_xlim(self.speeds[0], self.speeds[-1])
        ax.set_ylim(0, 1600)
        ax.set_xlabel("inner-rotor speed ω_L (rad/s)")
        ax.set_ylabel("natural frequency (rad/s)")
        ax.grid(alpha=0.3)
        ax.axvline(ANCHOR, color="tab:green", ls="--", lw=0.8)
        self.fwd = [self.dynamic(ax.plot([], [], "-", color="tab:blue", lw=1.3)[0]) for _ in range(self.n_modes)]
        self.bwd = [self.dynamic(ax.plot([], [], "--", color="0.55", lw=1.0)[0]) for _ in range(self.n_modes)]
        self.lines = {"inner": self.dynamic(ax.plot([], [], "k-", lw=0.9)[0]),
                      "outer": self.dynamic(ax.plot([], [], "k:", lw=1.2)[0])}
        self.crit_f = self.dynamic(ax.plot([], [], "o", color="tab:red", ms=6, ls="none")[0])
        self.crit_b = self.dynamic(ax.plot([], [], "s", mfc="none", mec="tab:red", ms=6, ls="none")[0])
        self.labels = [self.dynamic(ax.text(0, 0, "", fontsize=FONT, color="tab:red", clip_on=True))
                       for _ in range(self.n_labels)]
        handles = [ax.plot([], [], "-", color="tab:blue")[0], ax.plot([], [], "--", color="0.55")[0],
                   ax.plot([], [], "k-")[0], ax.plot([], [], "k:")[0],
                   ax.plot([], [], "o", color="tab:red", ls="none")[0],
                   ax.plot([], [], "s", mfc="none", mec="tab:red", ls="none")[0],
                   ax.plot([], [], "--", color="tab:green")[0]]
        names = ["forward whirl", "backward whirl", "1× ω_L (inner)", "r_u ω_L (outer)", "critical, forward",
                 "critical, backward", f"{ANCHOR:g} rad/s (paper)"]
        self.fig.legend(handles, names, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=3, fontsize=FONT,
                        handlelength=1.6, columnspacing=0.9, frameon=False)
        self.summary = self.dynamic(self.fig.text(0.5, 0.255, "", ha="center", va="top", fontsize=FONT))
        _style(ax)

    def _rotor(self, kp, kd, k_isb):
        from .fe import assemble
        from .presets.paper_rotor import paper_model, paper_stiffness

        st = self.cached("stiffness", paper_stiffness)
        model = paper_model({"amb_kp": kp, "amb_kd": kd, "intershaft_k": k_isb})
        return model, assemble(model, **st)

    def compute_and_draw(self, v):
        from dataclasses import replace

        from .solvers import campbell, critical_speeds

        kp, kd, k_isb = v["kp"], v["kd_ms"] * 1e-3, 10 ** v["log_kisb"]
        model, rotor = self.cached(("rotor", kp, kd, k_isb), lambda: self._rotor(kp, kd, k_isb))
        # The speed ratio enters the assembled rotor only as the outer shaft's factor on its gyroscopic
        # matrix and its excitation line: change that, not the assembly.
        ratios = np.array(rotor.speed_ratios, dtype=float)
        ratios[list(rotor.dofs.shaft_names).index("outer")] = v["ratio"]
        rotor = replace(rotor, speed_ratios=ratios, model=model.with_speed_ratio(v["ratio"], shaft="outer"))
        cmp = campbell(rotor, self.speeds, n_modes=self.n_modes)
        crit = critical_speeds(cmp, order="forward-first")
        w = cmp.speeds
        for j in range(self.n_modes):
            f = cmp.frequencies[:, j] if j < cmp.n_modes else np.full(w.size, np.nan)
            fwd = cmp.whirl[:, j] == "forward" if j < cmp.n_modes else np.zeros(w.size, bool)
            # Where a tracked branch hands over to another mode (a branch entering the lowest n_modes from
            # below, e.g. a gyroscopically stiffened rigid-body mode) its frequency jumps: break the line there
            # rather than draw a segment no mode follows.
            jump = np.nonzero(np.abs(np.diff(f)) > 0.3 * np.maximum(f[1:], f[:-1]))[0] + 1
            ws, fs, fw_ = np.insert(w, jump, np.nan), np.insert(f, jump, np.nan), np.insert(fwd, jump, False)
            self.fwd[j].set_data(ws, np.where(fw_, fs, np.nan))
            self.bwd[j].set_data(ws, np.where(~fw_ & np.isfinite(ws), fs, np.nan))
        for label, line in self.lines.items():
            r = cmp.excitations.get(label, np.nan)
            line.set_data(w, r * w)
        fw = [c for c in crit if c.whirl == "forward"]
        bw = [c for c in crit if c.whirl != "forward"]
        self.crit_f.set_data([c.speed for c in fw], [c.frequency for c in fw])
        self.crit_b.set_data([c.speed for c in bw], [c.frequency for c in bw])
        inner_f = [c for c in fw if "inner" in c.shafts]
        outer_f = [c for c in fw if "inner" not in c.shafts]
        for t in self.labels:
            t.set_visible(False)
        for t, c in zip(self.labels, inner_f):  # label the forward, inner-excited ones: the run-up's resonances
            t.set_position((c.speed + 15, c.frequency - 20))
            t.set_text(f"{c.speed:.0f}")
            t.set_va("top")
            t.set_visible(True)
        fmt = lambda cs: ", ".join(f"{c.speed:.0f}" for c in cs) or "none"  # noqa: E731
        self.summary.set_text(f"forward criticals, inner 1×: {fmt(inner_f)} rad/s\n"
                              f"forward, outer {v['ratio']:g}×: {fmt(outer_f)}; backward: {len(bw)} crossings")
        amb = model.bearings[0]
        self.data = {"k_eq": amb.k_eq, "c_eq": amb.c_eq, "criticals": [c.to_dict(lines=True) for c in crit],
                     "forward_inner": [c.speed for c in inner_f], "frequencies": cmp.frequencies.tolist(),
                     "speeds": w.tolist()}
        return (f"AMB k_eq = {amb.k_eq / 1e6:.2f} MN/m, c_eq = {amb.c_eq:.0f} N s/m; forward criticals excited by "
                f"the inner unbalance: {fmt(inner_f)} rad/s")

    def state(self):
        v = self.values()
        return (f"kp = {v['kp']:.3g}, kd = {v['kd_ms']:.3g} ms, inter-shaft k = {10 ** v['log_kisb']:.2e} N/m, "
                f"r_u = {v['ratio']:g}")


def campbell_explorer():
    """AMB gains, inter-shaft stiffness and speed ratio -> Campbell diagram, forward and backward critical speeds.

    The rotor is the preset's, under its stiffness reading (:func:`msds.presets.paper_rotor.paper_stiffness`).

    Returns
    -------
    Explorer
        ``data``: ``k_eq``, ``c_eq`` (the AMB's equivalent stiffness and damping), ``criticals`` (every
        crossing, forward first, as :meth:`CriticalSpeed.to_dict` with ``lines=True``), ``forward_inner``
        (speeds of the forward crossings of the inner excitation line), ``speeds``, ``frequencies``.
    """
    from .presets import load_preset

    a = load_preset()["assumptions"]
    kp_lo, kp_hi = a["amb_kp"]["range"]
    kd_lo, kd_hi = (1e3 * x for x in a["amb_kd"]["range"])
    k_lo, k_hi = (float(np.log10(x)) for x in a["intershaft_k"]["range"])
    r_lo, r_hi = a["speed_ratio"]["range"]
    c = {"kp": W.FloatSlider(value=a["amb_kp"]["value"], min=kp_lo, max=kp_hi, step=0.05,
                             description="AMB proportional gain kp (-)"),
         "kd_ms": W.FloatSlider(value=a["amb_kd"]["value"] * 1e3, min=kd_lo, max=kd_hi, step=0.02,
                                description="AMB derivative gain kd (ms)"),
         "log_kisb": W.FloatSlider(value=float(np.log10(a["intershaft_k"]["value"])), min=k_lo, max=k_hi, step=0.05,
                                   description="inter-shaft bearing log10 k (N/m)"),
         "ratio": W.FloatSlider(value=a["speed_ratio"]["value"], min=r_lo, max=r_hi, step=0.05,
                                description="speed ratio r_u = ω_H/ω_L")}
    return _Campbell(
        "Campbell diagram (Sec. 2)",
        "Lower kp towards 1.3: the bearing-dominated modes and the critical speeds drop with the bearing stiffness; "
        "kd mostly adds damping. Raise r_u: the outer excitation line steepens and meets the branches at lower "
        "inner speeds.",
        "gyroscopic coupling splits each mode into a forward branch that rises with speed (solid) and a backward "
        "one that falls (dashed); an unbalance excites the forward crossings (filled marks) of its own line.",
        c, figsize=(5.5, 4.8)).update()


# ---------------------------------------------------------------- orbit


def _orbits(rotor, speeds, unbalances, factors=None, *, disc="disc1", points_per_rev=64, stations=()):
    """Disc orbits at several speeds in one batch: x, y of shape (..., n_speeds, n_t) and the amplitudes Z.

    The same window (the common period of the excited shafts' frequencies), sampling and exact amplitude
    (the orbit's true largest radius, :func:`msds.solvers.harmonic.orbit_maximum`) as
    :func:`msds.solvers.harmonic.steady_state`, which takes one speed, so that a response curve and the
    orbit at one of its speeds agree.  ``stations``: ``(x DOF, y DOF)`` pairs whose orbits are wanted too
    (the AMBs' journals, :func:`msds.solvers.harmonic._amb_journals`); their orbits
    ``(..., n_speeds, n_stations, n_t)`` and largest sampled radii ``(..., n_speeds, n_stations)`` are returned
    after Z (empty for none).
    """
    from .solvers.harmonic import common_period, excitation_ratios, harmonic_response, orbit_maximum

    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    resp = harmonic_response(rotor, speeds, unbalances, factors)
    revs = common_period(excitation_ratios(rotor, unbalances))
    n_t = int(np.ceil(points_per_rev * revs)) + 1
    t = np.linspace(0.0, 1.0, n_t)[None, :] * (2 * np.pi * revs / speeds)[:, None]  # (S, n_t)
    ix, iy = rotor.disc_dofs[rotor.disc_index(disc)]
    x = y = 0.0
    for Om, Q in resp.values():
        e = np.exp(1j * Om[:, None] * t)
        x = x + np.real(Q[..., ix, None] * e)
        y = y + np.real(Q[..., iy, None] * e)
    sx = np.array([a for a, _ in stations], int)
    sy = np.array([b for _, b in stations], int)
    jx = jy = 0.0
    for Om, Q in resp.values():
        e = np.exp(1j * Om[:, None, None] * t[:, None, :])
        jx = jx + np.real(Q[..., sx, None] * e)
        jy = jy + np.real(Q[..., sy, None] * e)
    Z = np.empty(np.shape(x)[:-1])
    for k, w in enumerate(speeds):  # the exact maximum, one speed at a time (vectorised over the samples)
        X = np.stack([Q[..., k, ix] for _, Q in resp.values()], axis=-1)
        Y = np.stack([Q[..., k, iy] for _, Q in resp.values()], axis=-1)
        Z[..., k] = orbit_maximum(X, Y, [float(Om[k]) for Om, _ in resp.values()], 2 * np.pi * revs / w)
    # The stations' largest radii from their sampled orbits (points_per_rev a reference revolution: within
    # 1 - cos(pi r / points_per_rev) of the exact maximum for frequencies up to r times the reference, 0.2 % for
    # the paper's 1.2 at 64 points), for a warning; the exact maximum would cost as much again as the disc's.
    J = np.hypot(jx, jy).max(axis=-1)
    return t, x, y, Z, (jx, jy), J


def _sleeve_factors(prob, x, model=None):
    """:meth:`msds.uncertainty.RotorProblem.factors` in one vectorised call per sleeve (it loops over samples).

    ``model``: ``prob.model()``, if already built (building it reads the preset again).
    """
    from .fe.assembly import sleeve_stiffness

    x = np.atleast_2d(np.asarray(x, dtype=float))
    m = prob.model() if model is None else model
    d = prob.delta * (1.0 + prob.degree * (x if prob.variables == "fits" else np.repeat(x, 3, axis=1)))
    opts = dict(prob.stiffness_options)
    ki = sleeve_stiffness(m, prob.stiffness_model, interference=list(d.T), **opts).T
    k0 = sleeve_stiffness(m, prob.stiffness_model, interference=[prob.delta] * len(m.sleeves), **opts)
    return ki / k0


class _Orbit(Explorer):
    curve_speeds = np.linspace(50.0, 1500.0, 59)
    order = 4

    def build(self):
        fig = self.fig
        self.gap = _air_gap()
        ax1 = self.orbit_ax = fig.add_axes([0.14, 0.3, 0.34, 0.6])
        ax2 = self.curve_ax = fig.add_axes([0.62, 0.3, 0.36, 0.6])
        ax1.set_xlabel("x (µm)")
        ax1.set_ylabel("y (µm)")
        ax1.set_title("orbits: disc 1 and an AMB journal")
        ax1.set_aspect("equal", adjustable="box")
        from matplotlib.ticker import MaxNLocator

        for axis in (ax1.xaxis, ax1.yaxis):
            axis.set_major_locator(MaxNLocator(nbins=4, symmetric=True))
        self.free_axes(ax1)  # its scale follows the orbit through a resonance: 30x within 100 rad/s
        self.band = [self.dynamic(ax1.plot([], [], "-", color="0.65", lw=0.7)[0]) for _ in range(8)]
        self.nominal = self.dynamic(ax1.plot([], [], "k-", lw=1.2)[0])
        self.start = self.dynamic(ax1.plot([], [], "o", mfc="none", mec="k", ms=5)[0])
        # The deterministic orbit of the AMB journal that comes nearest its air gap: the circle bounds it.
        self.journal = self.dynamic(ax1.plot([], [], "--", color="tab:purple", lw=1.0)[0])
        th = np.linspace(0, 2 * np.pi, 121)
        self.gap_circle = self.dynamic(ax1.plot(1e6 * self.gap * np.cos(th), 1e6 * self.gap * np.sin(th), ":",
                                                color="tab:purple", lw=1.5)[0])
        self.orbit_note = self.dynamic(ax1.text(0.03, 0.97, "", transform=ax1.transAxes, va="top", ha="left",
                                                fontsize=FONT, color="tab:purple",
                                                bbox=dict(facecolor="white", alpha=0.8, lw=0, pad=1)))
        ax2.set_xlim(self.curve_speeds[0], self.curve_speeds[-1])
        ax2.set_yscale("log")
        ax2.set_xlabel("ω_L (rad/s)")
        ax2.set_ylabel("Z (µm)")
        ax2.set_title("amplitude vs speed")
        ax2.axvline(ANCHOR, color="tab:green", ls="--", lw=0.8)
        ax2.grid(alpha=0.3, which="major")
        self.curve = self.dynamic(ax2.plot([], [], "k-", lw=1.0)[0])
        self.here = self.dynamic(ax2.errorbar([580], [1], yerr=[[0.1], [0.1]], fmt="o", color="tab:red", ms=5,
                                              capsize=3, lw=1.5))
        handles = [ax1.plot([], [], "k-")[0], ax1.plot([], [], "-", color="0.65")[0],
                   ax1.plot([], [], "--", color="tab:purple", lw=1.0)[0],
                   ax1.plot([], [], ":", color="tab:purple", lw=1.5)[0], ax1.plot([], [], "--", color="tab:green")[0],
                   ax1.errorbar([], [], yerr=[], fmt="o", color="tab:red", capsize=3)]
        names = ["deterministic", "at the box vertices", "journal at an AMB", "its air gap", f"{ANCHOR:g} rad/s (paper)",
                 "Z and its interval"]
        fig.legend(handles, names, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=3, fontsize=FONT,
                   handlelength=1.5, columnspacing=0.8, frameon=False)
        _style(ax1)
        _style(ax2)

    def dynamic(self, artist):
        from matplotlib.container import ErrorbarContainer

        if isinstance(artist, ErrorbarContainer):  # its line, caps and bar collection
            line, caps, bars = artist.lines
            for a in (line, *caps, *bars):
                super().dynamic(a)
            return artist
        return super().dynamic(artist)

    def _problem(self, v, ratio, model, degree):
        from .uncertainty import RotorProblem

        return RotorProblem(response="steady", variables="fits", degree=degree, stiffness_model=model,
                            unbalance=_UNBALANCE[v["unbalance"]], eccentricity=1.0, speed=v["speed"],
                            speed_ratio=ratio)

    def _setup(self, v):
        """Problem, model, rotor, unit-eccentricity unbalances and the response curve: independent of speed,
        degree and eccentricity."""
        prob = self._problem(v, v["ratio"], v["model"], 0.5)
        model = prob.model()
        rotor = prob.rotor()
        ub = prob.unbalances(rotor)
        Z = _orbits(rotor, self.curve_speeds, ub)[3]
        return prob, model, rotor, ub, Z

    def _scan_matrix(self):
        """The interval method's surrogate of a scalar response, scanned, as one matrix on the collocation values.

        The Chebyshev fit is linear in the values and so is the surrogate at fixed scan points: the
        scan of :func:`msds.uncertainty.interval_analysis` (``bounds="scan"``, its 5000 points) is
        ``M @ Y``, ``M`` of shape (n_scan, (order + 1)^3), computed once.
        """
        from .uncertainty import fit, scan_points

        m = self.order + 1
        return fit(np.eye(m ** 3), 3, self.order, m)(scan_points(3, max_points=5000))

    def _bounds(self, Y):
        """Nominal, lower and upper bound and lambda of a scalar response ``Y`` (collocation values + nominal)."""
        from .uncertainty.analysis import lambda_metrics

        M = self.cached("scan matrix", self._scan_matrix)
        z = M @ Y[:-1]
        nominal = float(Y[-1])
        lo, hi = min(float(z.min()), nominal), max(float(z.max()), nominal)  # the nominal is a computed point
        return nominal, lo, hi, lambda_metrics(nominal, lo, hi)[1]

    def compute_and_draw(self, v):
        from dataclasses import replace

        from .uncertainty import collocation_points, intervals, vertices

        e = v["eccentricity"]
        if not e > 0:
            raise ParameterError(f"eccentricity must be > 0 m, got {e!r}")
        intervals.uncertain(1.0, v["degree"])  # validates the degree (ParameterError)
        prob, model, rotor, ub, Z_curve = self.cached(("setup", v["ratio"], v["unbalance"], v["model"]),
                                                      lambda: self._setup(v))
        X = np.vstack([collocation_points(3, self.order + 1), np.zeros((1, 3)), vertices(3)])
        F = self.cached(("factors", v["model"], v["degree"]),
                        lambda: _sleeve_factors(replace(prob, degree=v["degree"]), X, model=model))
        n_c = (self.order + 1) ** 3 + 1

        from .solvers.harmonic import _amb_journals

        stations = _amb_journals(rotor)

        def solve():
            t, x, y, Z, (jx, jy), J = _orbits(rotor, [v["speed"]], ub, F, stations=[s[1:] for s in stations])
            # The journals' largest radii over every sample computed (collocation points, nominal, vertices): the
            # air gap limits the journals at the AMBs, not the disc.
            jmax = J[:, 0].max(axis=0)
            w = int(np.argmax(jmax))
            return t[0], x[:, 0], y[:, 0], self._bounds(Z[:n_c, 0]), (jmax, w, jx[n_c - 1, 0, w], jy[n_c - 1, 0, w])

        t, x, y, res, (jmax, worst, jx, jy) = self.cached(
            ("orbit", v["speed"], v["ratio"], v["unbalance"], v["model"], v["degree"]), solve)
        jmax, jx, jy = e * jmax, e * jx, e * jy
        # Linear in the unbalance: responses at unit eccentricity, scaled.
        nom_x, nom_y = e * x[n_c - 1], e * y[n_c - 1]
        Zc, Zl, Zu = (e * z for z in res[:3])
        lam = res[3]
        self._orbit_lim = _keep_or_grow(getattr(self, "_orbit_lim", None),
                                        1.08e6 * max(Zu, e * np.max(np.hypot(x[n_c:], y[n_c:])),
                                                     np.max(np.hypot(jx, jy))))
        lim_um = self._orbit_lim
        # Micrometres up to 2 mm, then millimetres: tick labels stay short.
        k, unit = (1e6, "µm") if lim_um <= 2000 else (1e3, "mm")
        lim = lim_um * k / 1e6
        for line, i in zip(self.band, range(n_c, n_c + 8)):
            line.set_data(k * e * x[i], k * e * y[i])
        self.nominal.set_data(k * nom_x, k * nom_y)
        self.start.set_data([k * nom_x[0]], [k * nom_y[0]])
        self.orbit_ax.set_xlim(-lim, lim)
        self.orbit_ax.set_ylim(-lim, lim)
        self.orbit_ax.set_xlabel(f"x ({unit})")
        self.orbit_ax.set_ylabel(f"y ({unit})")
        g = 1e6 * self.gap
        th = np.linspace(0, 2 * np.pi, 121)
        self.gap_circle.set_data(k * self.gap * np.cos(th), k * self.gap * np.sin(th))
        shown = 0.03 * lim_um <= g <= 1.4 * lim_um  # a circle, neither a dot nor outside the view
        self.gap_circle.set_visible(shown)
        self.orbit_note.set_text("" if shown else f"air gap {g:.0f} µm:\noff this scale")
        Zs = 1e6 * e * Z_curve
        self.curve.set_data(self.curve_speeds, Zs)
        # Decades that hold the curve at every eccentricity of the slider (and its band, and the gap): a new
        # eccentricity moves the curve, not the axis.
        ec = self.controls["eccentricity"]
        e_lo, e_hi = ec.base ** ec.min, ec.base ** ec.max
        self.curve_ax.set_ylim(10 ** np.floor(np.log10(0.5e6 * e_lo * Z_curve.min())),
                               10 ** np.ceil(np.log10(2e6 * e_hi * Z_curve.max())))

        line, caps, bars = self.here.lines
        line.set_data([v["speed"]], [1e6 * Zc])
        caps[0].set_data([v["speed"]], [1e6 * Zl])
        caps[1].set_data([v["speed"]], [1e6 * Zu])
        bars[0].set_segments([[(v["speed"], 1e6 * Zl), (v["speed"], 1e6 * Zu)]])
        name = stations[worst][0]
        self.journal.set_data(k * jx, k * jy)
        exceeds = jmax[worst] > self.gap
        if exceeds:
            self.warnings.append(f"the journal at {name} (up to {jmax[worst] * 1e3:.2f} mm over the box's samples) "
                                 f"exceeds the AMB air gap {self.gap * 1e3:.3f} mm: the rotor would touch that "
                                 "bearing, and the linear model no longer holds")
            self.orbit_note.set_text(f"{name}'s journal\nexceeds the air gap!")
            self.orbit_note.set_color("tab:red")
        else:
            self.orbit_note.set_color("tab:purple")
        self.data = {"amplitude": Zc, "lower": Zl, "upper": Zu, "lambda": float(lam),
                     "x": nom_x.tolist(), "y": nom_y.tolist(), "air_gap": self.gap,
                     "journal_max": {s[0]: float(j) for s, j in zip(stations, jmax)}, "journal_worst": name,
                     "journal_nominal_max": float(np.max(np.hypot(jx, jy))),  # the dashed orbit's largest radius
                     "gap_fraction": float(jmax[worst]) / self.gap, "exceeds_air_gap": bool(exceeds),
                     "warnings": list(self.warnings),
                     "curve_speeds": self.curve_speeds.tolist(), "curve_amplitude": (e * Z_curve).tolist()}
        return (f"Z = {Zc * 1e6:.1f} µm in [{Zl * 1e6:.1f}, {Zu * 1e6:.1f}], λ = {lam:.2%}; "
                f"the journal at {name} uses {jmax[worst] / self.gap:.0%} of the AMB air gap ({g:.0f} µm)")

    def state(self):
        v = self.values()
        return (f"ω_L = {v['speed']:g} rad/s, r_u = {v['ratio']:g}, unbalance on {v['unbalance']}, "
                f"e = {v['eccentricity']:.1e} m, uncertain degree {v['degree']:.0%}, {v['model']} stiffness")


def orbit_explorer():
    """Speed, speed ratio, unbalance placement, eccentricity and uncertain degree -> disc 1 orbit band and lambda.

    The interval is the Chebyshev method of order 4 on the three fits (126 steady solves, one batch).

    Returns
    -------
    Explorer
        ``data``: ``amplitude``, ``lower``, ``upper`` (Z and its bounds, m), ``lambda``, ``x``, ``y`` (the
        deterministic orbit, m), ``air_gap`` (m), ``gap_fraction`` (upper Z / air gap), ``exceeds_air_gap``,
        ``warnings``, ``curve_speeds`` / ``curve_amplitude`` (deterministic Z against speed).
    """
    from .presets import load_preset

    a = load_preset()["assumptions"]
    r_lo, r_hi = a["speed_ratio"]["range"]
    e_lo, e_hi = (float(np.log10(x)) for x in a["fig9_eccentricity"]["range"])
    b_lo, b_hi = a["steady_uncertain_degree"]["range"]
    c = {"speed": W.FloatSlider(value=ANCHOR, min=50.0, max=1500.0, step=10.0, description="inner speed ω_L (rad/s)"),
         "ratio": W.FloatSlider(value=a["speed_ratio"]["value"], min=r_lo, max=r_hi, step=0.05,
                                description="speed ratio r_u"),
         "unbalance": W.Dropdown(options=list(_UNBALANCE), value="discs 1 and 2 (inner)", description="unbalance on"),
         "eccentricity": W.FloatLogSlider(value=a["fig9_eccentricity"]["value"], base=10, min=e_lo, max=e_hi,
                                          step=0.1, readout_format=".1e", description="eccentricity e (m)"),
         "degree": W.FloatSlider(value=a["steady_uncertain_degree"]["value"], min=b_lo, max=b_hi, step=0.05,
                                 description="uncertain degree β"),
         "model": W.Dropdown(options=[("Eq. (13) as printed", "literal"), ("consistent (contracted)", "contracted")],
                             value="literal", description="sleeve stiffness")}
    ex = _Orbit(
        "Steady orbit of disc 1 with its interval band (Sec. 4.3)",
        "Move the speed through a resonance and watch the red mark climb the response curve. Change the "
        "eccentricity over two decades: the orbit scales, λ does not. Put unbalance on two shafts: the orbit becomes "
        "a ring (two frequencies). Switch to the consistent stiffness model: the band all but vanishes.",
        "", c, figsize=(5.5, 3.5)).update()
    # Linear in the unbalance: the journal nearest its gap reaches it at the eccentricity that scales its
    # initial largest radius to the gap, over the box's samples (what the warning reads) and on the nominal orbit
    # drawn (dashed).
    d, e0 = ex.data, ex.controls["eccentricity"].value
    e_gap, e_nominal = e0 / d["gap_fraction"], e0 * d["air_gap"] / d["journal_nominal_max"]
    return ex.set_notice(
        "the model is linear, so λ does not depend on the eccentricity while the orbit grows with it; from "
        f"e = {e_gap:.1e} m on (at {ex.controls['speed'].value:g} rad/s) the journal at {d['journal_worst']} moves "
        f"farther than its air gap (dotted) for some of the box's samples (the warning), and on its nominal orbit "
        f"(dashed) from e = {e_nominal:.1e} m on: a real rotor could not do that, and the air gap limits the journals, "
        "not the disc.")


# ---------------------------------------------------------------- run-up


class RunUpExplorer(Explorer):
    """The run-up explorer: a Chebyshev surrogate per (acceleration, reading), checked against direct solves.

    For each acceleration and stiffness reading, one batch of ``(order + 1)^3 + 1`` run-ups (0 to
    ``speed_end``) at the widest uncertain degree ``beta_max`` gives the interval method's surrogate
    of the envelope and of the peak, and of each AMB journal's largest radius (traced in the same run-ups: the
    air gap is checked on the journals, which it limits, not on disc 1); a degree ``beta`` is read off it on the sub-box
    ``[-beta/beta_max, beta/beta_max]^3`` (:func:`msds.uncertainty.narrower`), in milliseconds.
    :meth:`check` computes the interval analysis at the current degree directly (another batch) and
    reports the difference, which :data:`RUNUP_SURROGATE_TOLERANCE` bounds.
    """

    def __init__(self, *a, order=4, beta_max=0.9, speed_end=800.0, **k):
        self.order, self.beta_max, self.speed_end = int(order), float(beta_max), float(speed_end)
        self.progress = W.FloatProgress(value=0.0, min=0.0, max=1.0, description="computing",
                                        style=dict(_STYLE))
        self.check_button = W.Button(description="check against a direct computation",
                                     layout=W.Layout(width="auto"))
        self.check_button.on_click(lambda _: self.check())
        self.checks = {}
        super().__init__(*a, extra=(W.HBox([self.check_button, self.progress]),), **k)

    @property
    def tolerance(self):
        """The stated bounds on the surrogate's error, a dict with ``bounds`` (a fraction of the nominal peak) and
        ``lambda_peak`` (absolute), from :data:`RUNUP_SURROGATE_TOLERANCE` (orders not measured get order 2's)."""
        return RUNUP_SURROGATE_TOLERANCE.get(self.order, RUNUP_SURROGATE_TOLERANCE[2])

    def build(self):
        ax = self.ax = self.fig.add_axes([0.14, 0.5, 0.83, 0.44])
        dax = self.dev_ax = self.fig.add_axes([0.14, 0.26, 0.83, 0.19], sharex=ax)
        self.gap = _air_gap()
        ax.set_xlim(0, self.speed_end)
        ax.tick_params(labelbottom=False)
        ax.set_ylabel("displacement (µm)")
        # The band is a few per cent of the amplitude: its width gets a panel of its own.
        dax.set_xlabel("inner-rotor speed ω_L (rad/s)")
        dax.set_ylabel("bound − Z (%)")
        dax.axhline(0, color="k", lw=0.8)
        dax.axvline(ANCHOR, color="tab:green", ls="--", lw=0.8)
        dax.grid(alpha=0.3)
        from matplotlib.collections import PolyCollection

        self.dev_band = self.dynamic(dax.add_collection(PolyCollection([np.zeros((0, 2))], facecolor="tab:blue",
                                                                       alpha=0.5, lw=0)))
        self.dev_direct = [self.dynamic(dax.plot([], [], "--", color="tab:red", lw=1.0)[0]) for _ in range(2)]
        self.dev_note = self.dynamic(dax.text(0.01, 0.95, "", transform=dax.transAxes, ha="left", va="top",
                                              fontsize=FONT, bbox=dict(facecolor="white", alpha=0.8, lw=0, pad=1)))
        _style(dax)
        ax.grid(alpha=0.3)
        ax.axvline(ANCHOR, color="tab:green", ls="--", lw=0.8)
        self.trace = ax.plot([], [], "-", color="0.6", lw=0.4)[0]  # changes only with alpha or the reading
        self.env = ax.plot([], [], "k-", lw=1.0)[0]
        self.gap_lines = [ax.axhline(s * 1e6 * self.gap, color="tab:purple", ls=":", lw=1.5) for s in (1, -1)]
        # What the gap limits: +/- the largest radius of the AMB journals per revolution (deterministic).
        self.journal_lines = [ax.plot([], [], "--", color="tab:purple", lw=1.0)[0] for _ in (1, -1)]
        self.gap_note = ax.text(0.01, 0.97, "", transform=ax.transAxes, va="top", ha="left", fontsize=FONT,
                                color="tab:purple")
        self.band = self.dynamic(ax.add_collection(PolyCollection([np.zeros((0, 2))], facecolor="tab:blue",
                                                                  alpha=0.5, lw=0)))
        self.direct = [self.dynamic(ax.plot([], [], "--", color="tab:red", lw=1.0)[0]) for _ in range(2)]
        # A text, not the axes title: the title is part of the cached background, this changes with beta.
        self.title_text = self.dynamic(ax.text(0.5, 1.02, "", transform=ax.transAxes, ha="center", va="bottom",
                                               fontsize=FONT))
        handles = [ax.plot([], [], "-", color="0.6")[0], ax.plot([], [], "k-")[0],
                   ax.fill_between([], [], [], color="tab:blue", alpha=0.5, lw=0),
                   ax.plot([], [], "--", color="tab:red")[0], ax.plot([], [], ":", color="tab:purple", lw=1.5)[0],
                   ax.plot([], [], "--", color="tab:purple", lw=1.0)[0], ax.plot([], [], "--", color="tab:green")[0]]
        names = ["x(t), deterministic", "its envelope", "envelope interval (surrogate)", "direct computation",
                 "AMB air gap", "AMB journals' radius", f"{ANCHOR:g} rad/s (paper)"]
        self.fig.legend(handles, names, loc="lower center", bbox_to_anchor=(0.5, -0.01), ncol=2, fontsize=FONT,
                        handlelength=1.5, columnspacing=0.8, frameon=False)
        _style(ax)

    def problem(self, v, degree=None):
        """The :class:`~msds.uncertainty.RotorProblem` of the controls ``v`` (at ``degree``, default beta_max)."""
        from .uncertainty import RotorProblem

        return RotorProblem(response="runup", variables="fits", degree=self.beta_max if degree is None else degree,
                            stiffness_model=v["model"], alpha=float(v["alpha"]), speed_end=self.speed_end)

    def _bands(self, prob):
        """Interval results of the envelope and the peak from one batch (with the progress bar moving)."""
        from .solvers.runup import envelope
        from .uncertainty import interval_from_values, interval_points

        X = interval_points(prob.r, order=self.order)
        self.progress.value = 0.0
        # The AMB journals (what the air gap limits) from the same march as disc 1.
        res = prob.run(X, progress=lambda f: setattr(self.progress, "value", f), journals=True)
        self.progress.value = 1.0
        env = envelope(res, revolutions=prob.revolutions)
        out = {}
        for name, y in (("envelope", env.amplitude), ("peak", res.peak_amplitude),
                        ("journal_peak", res.journal_peak_amplitude)):  # the last (n_journals,) per sample
            out[name] = interval_from_values(y, prob.r, order=self.order)
        out["speed"] = env.speed
        out["trace_speed"] = res.speed
        out["trace"] = res.x[-1]
        out["journals"] = res.journals
        # The deterministic journals' largest radius per window, the largest over the journals.
        out["journal_envelope"] = envelope(res, revolutions=prob.revolutions, journals=True).amplitude[-1].max(axis=0)
        return out

    def surrogate(self, v):
        """The surrogate for the controls ``v`` (built on first use, then cached)."""
        return self.cached(("surrogate", float(v["alpha"]), v["model"]), lambda: self._bands(self.problem(v)))

    def read(self, v, degree):
        """Bounds at ``degree`` from the surrogate: ``(envelope, peak)`` IntervalResults."""
        from .uncertainty import narrower

        s = self.surrogate(v)
        scale = degree / self.beta_max
        # 10^3 scan points: the bounds agree with 5000 points to 1e-4 of the peak here, at a fifth of the cost.
        return (narrower(s["envelope"], scale, scan_max_points=1000), narrower(s["peak"], scale))

    def journal_bounds(self, v, degree):
        """The AMB journals' largest radii over the run-up at ``degree``: an IntervalResult of shape (n_journals,)
        (in the order of ``surrogate(v)["journals"]``), read off the journals' own surrogate like the peak's."""
        from .uncertainty import narrower

        return narrower(self.surrogate(v)["journal_peak"], degree / self.beta_max)

    def compute_and_draw(self, v):
        from .uncertainty import intervals

        degree = v["degree"]
        intervals.uncertain(1.0, degree)  # validates 0 < degree < 1 (ParameterError)
        if degree > self.beta_max:
            raise ParameterError(f"uncertain degree must be <= {self.beta_max} (the surrogate's box), got {degree!r}")
        s = self.surrogate(v)
        env, peak = self.read(v, degree)
        w = s["speed"]
        nominal, lo, hi = env.nominal, env.lower, env.upper
        key = (float(v["alpha"]), v["model"])
        jpk = self.journal_bounds(v, degree)
        names = s["journals"]
        if self.static_key != key:  # a new surrogate: the trace, its envelope and the scale change
            self.trace.set_data(s["trace_speed"], 1e6 * s["trace"])
            self.env.set_data(w, 1e6 * nominal)
            jenv = 1e6 * s["journal_envelope"]
            for line, sgn in zip(self.journal_lines, (1, -1)):
                line.set_data(w, sgn * jenv)
            top = 1e6 * max(s["envelope"].upper.max(), np.abs(s["trace"]).max(), s["journal_peak"].upper.max())
            g = 1e6 * self.gap
            show_gap = g <= 2.5 * top
            lim = _nice_ceiling(1.1 * max(top, g if show_gap else 0.0))
            self.ax.set_ylim(-lim, lim)
            for line in self.gap_lines:
                line.set_visible(show_gap)
            self.gap_note.set_text("" if show_gap else f"AMB air gap ±{g:.0f} µm: off this scale "
                                                       f"(the journals reach {jenv.max() / g:.0%})")
            wide = s["envelope"]
            dev = 100 * max(np.max(wide.upper - wide.nominal), np.max(wide.nominal - wide.lower)) / wide.nominal.max()
            d_lim = _nice_ceiling(1.15 * dev)
            self.dev_ax.set_ylim(-d_lim, d_lim)
            self.static_key = key
        self.band.set_verts([np.column_stack([np.r_[w, w[::-1]], 1e6 * np.r_[lo, hi[::-1]]])])
        peak_z = nominal.max()
        self.dev_band.set_verts([np.column_stack([np.r_[w, w[::-1]],
                                                  100 * np.r_[lo - nominal, (hi - nominal)[::-1]] / peak_z])])
        chk = self.checks.get((key, round(degree, 6)))
        for line, dline, b in zip(self.direct, self.dev_direct, ("lower", "upper")):
            line.set_visible(chk is not None)
            dline.set_visible(chk is not None)
            if chk is not None:
                line.set_data(w, 1e6 * np.asarray(chk[b]))
                dline.set_data(w, 100 * (np.asarray(chk[b]) - nominal) / peak_z)
        # The air gap limits the AMB journals, not disc 1: their largest radius over the run-up, its upper bound at
        # this degree (the journals' own surrogate), against the gap.
        worst = int(np.argmax(jpk.upper))
        exceeds = bool(jpk.upper[worst] > self.gap)
        if exceeds:
            self.warnings.append(f"the journal at {names[worst]} reaches up to {jpk.upper[worst] * 1e3:.3f} mm in the "
                                 f"run-up (upper bound at β = {degree:.0%}), beyond the AMB air gap "
                                 f"{self.gap * 1e3:.3f} mm: the rotor would touch that bearing, and the linear model "
                                 "no longer holds")
        lam = f"λ on the peak {peak.lambda_peak:.2%}" + (f" ({chk['lambda_peak']:.2%} direct)" if chk else "")
        self.title_text.set_text(f"β = {degree:.0%}, α = {v['alpha']:g} rad/s²: {lam}")
        self.dev_note.set_text(f"surrogate vs direct (measured): {chk['error']:.1%} of the peak" if chk else
                               f"surrogate, stated error ≤ {self.tolerance['bounds']:.0%} of the peak")
        n_eval = (self.order + 1) ** 3 + 1
        self.data = {"speed": w.tolist(), "nominal": nominal.tolist(), "lower": lo.tolist(), "upper": hi.tolist(),
                     "lambda_peak": float(peak.lambda_peak), "lambda_envelope": float(env.lambda_peak),
                     "evaluations": n_eval, "surrogate": {"order": self.order, "degree": self.beta_max,
                                                          "tolerance": self.tolerance},
                     "peak_speed": float(w[np.argmax(nominal)]), "air_gap": self.gap,
                     "journal_max": {n: float(u) for n, u in zip(names, jpk.upper)},
                     "journal_nominal": {n: float(z) for n, z in zip(names, jpk.nominal)},
                     "journal_worst": names[worst], "gap_fraction": float(jpk.upper[worst]) / self.gap,
                     "exceeds_air_gap": exceeds, "warnings": list(self.warnings), "check": chk}
        note = (f"surrogate: order {self.order} over the {self.beta_max:.0%} box ({n_eval} run-ups), read at "
                f"{degree:.0%}; peak {nominal.max() * 1e6:.1f} µm at {self.data['peak_speed']:.0f} rad/s; "
                f"the air gap is checked on the AMB journals, not disc 1: the journal at {names[worst]} uses up to "
                f"{self.data['gap_fraction']:.0%} of it ({1e6 * self.gap:.0f} µm); ")
        if chk is not None:
            note += (f"<b>measured</b> against a direct computation at this β: bounds within {chk['error']:.2%} of "
                     f"the peak, λ on the peak {chk['lambda_peak']:.2%} direct (stated: "
                     f"{self.tolerance['bounds']:.0%} and {100 * self.tolerance['lambda_peak']:.1g} points)")
        else:
            done = [c for (k, _), c in self.checks.items() if k == key]
            worst = max(done, key=lambda c: c["error"]) if done else None
            note += (f"its error against a direct computation is stated as within {self.tolerance['bounds']:.0%} "
                     f"of the peak for the bounds and {100 * self.tolerance['lambda_peak']:.1g} points for λ"
                     + (f" (largest measured here: {worst['error']:.2%} at β = {worst['degree']:.0%})"
                        if worst else "")
                     + "; press the button to measure it at this β")
        return note

    def check(self):
        """Compute the interval analysis at the current degree directly and compare it with the surrogate.

        Returns
        -------
        dict
            ``error`` (largest difference of the envelope bounds, fraction of the nominal peak), ``lower``,
            ``upper`` (direct bounds, m), ``lambda_peak`` (direct) and ``lambda_peak_surrogate``, ``degree``,
            ``journal_max`` (AMB name -> direct upper bound of its journal's largest radius, m) and
            ``journal_error`` (largest difference of the surrogate's from those, fraction of the largest).
        """
        v = self.values()
        key = ((float(v["alpha"]), v["model"]), round(v["degree"], 6))
        if key not in self.checks:
            env, peak = self.read(v, v["degree"])
            d = self._bands(self.problem(v, v["degree"]))
            lower, upper = d["envelope"].lower, d["envelope"].upper
            s = self.surrogate(v)
            if d["speed"].shape != s["speed"].shape or not np.allclose(d["speed"], s["speed"]):
                # Another time step (a degree whose stiffness range changes the stable step): other windows.
                lower, upper = (np.interp(s["speed"], d["speed"], b) for b in (lower, upper))
            scale = float(np.max(d["envelope"].nominal))
            err = max(np.max(np.abs(env.lower - lower)), np.max(np.abs(env.upper - upper)))
            j_direct, j_sur = d["journal_peak"].upper, self.journal_bounds(v, v["degree"]).upper
            self.checks[key] = {"degree": float(v["degree"]), "error": float(err / scale),
                                "lower": np.asarray(lower).tolist(), "upper": np.asarray(upper).tolist(),
                                "lambda_peak": float(d["peak"].lambda_peak),
                                "lambda_peak_surrogate": float(peak.lambda_peak),
                                "journal_max": {n: float(u) for n, u in zip(d["journals"], j_direct)},
                                "journal_error": float(np.max(np.abs(j_sur - j_direct)) / np.max(j_direct))}
        self.update()
        return self.checks[key]

    def state(self):
        v = self.values()
        out = (f"uncertain degree {v['degree']:.0%}, α = {v['alpha']:g} rad/s², {v['model']} stiffness, "
               f"0-{self.speed_end:g} rad/s; the band is read off a surrogate of order {self.order}")
        chk = self.data.get("check")
        if chk:
            out += (f", whose bounds differ from a direct computation by at most {chk['error']:.1%} of the peak "
                    f"(λ on the peak {self.data['lambda_peak']:.2%}, direct {chk['lambda_peak']:.2%})")
        return out


def runup_explorer(*, order=4, degree=0.6):
    """Uncertain degree, acceleration and stiffness reading -> disc 1's run-up with its envelope interval band.

    Parameters
    ----------
    order : int
        Chebyshev order of the surrogate ((order + 1)^3 + 1 run-ups per acceleration and reading; 4 is the
        paper's, 2 is quicker and coarser).
    degree : float
        Initial uncertain degree.

    Returns
    -------
    RunUpExplorer
        ``data``: ``speed`` (window centres, rad/s), ``nominal``, ``lower``, ``upper`` (envelope, m),
        ``lambda_peak``, ``evaluations``, ``surrogate`` (order, degree, stated tolerance), ``check`` (the
        direct computation at this degree, if measured), ``air_gap`` (m), ``journal_max`` (AMB name -> the upper
        bound at this degree of its journal's largest radius over the run-up, m; the journals are traced in the
        same run-ups as disc 1 and have a surrogate of their own), ``journal_nominal`` (the same, deterministic),
        ``journal_worst``, ``gap_fraction`` (its ``journal_max`` / air gap), ``exceeds_air_gap`` (what the warning
        reads: a journal, not disc 1, beyond the gap), ``warnings``.
    """
    _v.integer("order", order, 1, 8)
    c = {"degree": W.FloatSlider(value=degree, min=0.1, max=0.9, step=0.05, description="uncertain degree β"),
         "alpha": W.SelectionSlider(options=[250, 500, 1000], value=500, description="acceleration α (rad/s²)",
                                    continuous_update=False),
         "model": W.Dropdown(options=[("Eq. (13) as printed", "literal"), ("consistent (contracted)", "contracted")],
                             value="literal", description="sleeve stiffness")}
    ex = RunUpExplorer(
        "Run-up with uncertain fits (Sec. 4.2)",
        "Move β: the band is read off a surrogate at once. A new acceleration or stiffness reading runs one batch of "
        f"run-ups first (a few seconds; the bar shows it). Raise α: the resonance near {ANCHOR:g} rad/s moves to a "
        "higher speed and drops (the rotor has less time to build up). The button computes the band at this β "
        "directly and shows the surrogate's error.",
        "", c, order=order, figsize=(5.5, 5.2)).update()
    d, small = ex.data, 0.01
    width = np.subtract(d["upper"], d["lower"]) / np.max(d["nominal"])  # of the nominal peak
    widest, quiet = d["speed"][int(np.argmax(width))], d["speed"][int(np.argmax(width > small))]
    return ex.set_notice(
        f"the band is widest at {widest:.0f} rad/s, by the envelope's peak ({d['peak_speed']:.0f} rad/s; the paper's "
        f"resonance: {ANCHOR:g} rad/s), where a small change of stiffness moves the resonance; below {quiet:.0f} "
        f"rad/s, before the first resonance, it is narrower than {small:.0%} of the peak: there the uncertain fits "
        "hardly matter.")
