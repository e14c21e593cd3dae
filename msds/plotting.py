"""Matplotlib views of models and results.  Every function takes ``ax=`` (created when omitted) and returns it.

Imported lazily: ``import msds`` does not import matplotlib.
"""

from __future__ import annotations

import numpy as np

__all__ = ["rotor_layout", "matrix_structure", "campbell_diagram", "mode_shape", "response_curve", "orbit",
           "runup_trace", "interval_band", "steady_traces", "stiffness_readings", "STIFFNESS_READINGS"]

#: The readings of Eq. (13) that :func:`stiffness_readings` draws: (label, keyword arguments of
#: :func:`msds.fit.bending_stiffness`).
STIFFNESS_READINGS = (
    ("Eq. (13) as printed (π/64 section)", {"model": "literal", "section": "pi/64"}),
    ("Eq. (13) with the π/4 section", {"model": "literal", "section": "pi/4"}),
    ("consistent: contracted section", {"model": "contracted"}),
)


def _ax(ax, figsize=(7, 4)):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=figsize)
    return ax


def rotor_layout(model, ax=None):
    """Side view: shafts as bands (radius to scale, exaggerated x5), discs, sleeves, bearings, node labels."""
    ax = _ax(ax, (8, 3))
    colours = {"inner": "tab:blue", "outer": "tab:orange"}
    for k, s in enumerate(model.shafts):
        c = colours.get(s.name, f"C{k}")
        z = np.asarray(s.nodes)
        for e in range(s.n_elements):
            ro = 5 * s.outer_radius[e]
            ax.fill_between([z[e], z[e + 1]], -ro, ro, color=c, alpha=0.35, lw=0)
        ax.plot(z, np.zeros_like(z), "o", color=c, ms=4, label=f"{s.name} shaft (r_s = {s.speed_ratio:g})")
    for d in model.discs:
        z = model.shaft(d.shaft).nodes[d.node]
        ax.plot([z, z], [-0.2, 0.2], lw=5, color="0.3", solid_capstyle="butt")
        ax.annotate(d.name, (z, 0.21), ha="center", fontsize=8)
    from matplotlib.patches import Rectangle

    for s in model.sleeves:
        z0 = s.span[0] if s.distributed else model.shaft(s.shaft).nodes[s.node] - s.length / 2
        ax.add_patch(Rectangle((z0, -5 * s.outer_radius), s.length, 10 * s.outer_radius, fill=False, ec="tab:green"))
    for b in model.bearings:
        if hasattr(b, "shaft_a"):
            z = model.shaft(b.shaft_a).nodes[b.node_a]
            ax.plot(z, 0, marker="X", color="tab:red", ms=10)
            ax.annotate(b.name, (z, -0.26), ha="center", fontsize=8, color="tab:red")
        else:
            z = model.shaft(b.shaft).nodes[b.node]
            ax.plot(z, -0.17, marker="^", color="tab:green", ms=10)
            ax.annotate(b.name, (z, -0.26), ha="center", fontsize=8, color="tab:green")
    ax.set_xlabel("axial position z (m)")
    ax.set_yticks([])
    ax.set_ylim(-0.3, 0.3)
    ax.legend(loc="upper center", fontsize=8, ncol=2)
    return ax


def matrix_structure(A, ax=None, title=None, dofs_per_node=4):
    """Log-magnitude image of a square matrix with node boundaries."""
    ax = _ax(ax, (4, 4))
    with np.errstate(divide="ignore"):
        img = np.log10(np.abs(A))
    img[~np.isfinite(img)] = np.nan
    im = ax.imshow(img, cmap="viridis", interpolation="nearest")
    n = A.shape[0]
    for k in range(0, n + 1, dofs_per_node):
        ax.axhline(k - 0.5, color="w", lw=0.3)
        ax.axvline(k - 0.5, color="w", lw=0.3)
    ax.figure.colorbar(im, ax=ax, shrink=0.8, label="log10 |entry|")
    if title:
        ax.set_title(title)
    return ax


def campbell_diagram(cmp, criticals=(), ax=None, show_backward=True):
    """Tracked damped frequencies against inner speed, one excitation line per shaft speed ratio (from
    ``cmp.excitations``), and the critical speeds, labelled."""
    ax = _ax(ax, (7, 5))
    for j in range(cmp.frequencies.shape[1]):
        fwd = np.array([w == "forward" for w in cmp.whirl[:, j]])
        f = cmp.frequencies[:, j]
        if fwd.any():
            ax.plot(cmp.speeds, np.where(fwd, f, np.nan), "-", color="tab:blue", lw=1.2)
        if show_backward and (~fwd).any():
            ax.plot(cmp.speeds, np.where(~fwd, f, np.nan), "--", color="tab:gray", lw=1.0)
    w = cmp.speeds
    lines = cmp.excitations or ({"inner": 1.0, "outer": cmp.speed_ratio} if cmp.speed_ratio != 1.0 else {"inner": 1.0})
    for k, (label, r) in enumerate(lines.items()):  # labels as before for the paper's rotor: "1x inner", "1.2x (outer)"
        ax.plot(w, r * w, "k" + ("-", ":", "-.", "--")[k % 4], lw=0.8,
                label=f"1x {label}" if r == 1.0 else f"{r:g}x ({label})")
    for c in criticals:
        mk = "o" if c.mode_type == "bending" else "s"
        ax.plot(c.speed, c.frequency, mk, mfc="none", mec="tab:red", ms=7)
        ax.annotate(f"{c.speed:.0f}", (c.speed, c.frequency), textcoords="offset points", xytext=(4, -10),
                    fontsize=7, color="tab:red")
    ax.plot([], [], "-", color="tab:blue", label="forward whirl")
    if show_backward:
        ax.plot([], [], "--", color="tab:gray", label="backward whirl")
    ax.plot([], [], "s", mfc="none", mec="tab:red", label="critical (rigid)")
    ax.plot([], [], "o", mfc="none", mec="tab:red", label="critical (bending)")
    ax.set_xlim(w[0], w[-1])
    ax.set_ylim(0, max(np.nanmax(cmp.frequencies[0]) * 1.05, w[-1] * max(lines.values()) * 1.05))
    ax.set_xlabel("inner-rotor speed ω_L (rad/s)")
    ax.set_ylabel("damped natural frequency (rad/s)")
    ax.legend(fontsize=8, loc="upper left")
    return ax


def mode_shape(rotor, shape, ax=None, label=None):
    """Deflection magnitude along z for each shaft of a complex mode shape (n_dof,)."""
    ax = _ax(ax, (7, 3))
    m = rotor.model
    for k, s in enumerate(m.shafts):
        idx = [rotor.dofs.node(s.name, i) for i in range(len(s.nodes))]
        x, y = shape[4 * np.array(idx)], shape[4 * np.array(idx) + 1]
        r = np.abs(x + 1j * y) / 2 + np.abs(x - 1j * y) / 2  # orbit semi-major axis
        ax.plot(s.nodes, r, "o-", label=f"{s.name}" + (f" ({label})" if label else ""), color=f"C{k}")
    ax.set_xlabel("z (m)")
    ax.set_ylabel("orbit radius (normalised)")
    ax.legend(fontsize=8)
    return ax


def response_curve(speed, amplitude, ax=None, label=None, **kw):
    """Amplitude (m) against inner speed (rad/s), plotted in micrometres."""
    ax = _ax(ax)
    ax.plot(speed, np.asarray(amplitude) * 1e6, label=label, **kw)
    ax.set_xlabel("inner-rotor speed ω_L (rad/s)")
    ax.set_ylabel("amplitude (µm)")
    if label:
        ax.legend(fontsize=8)
    return ax


def orbit(x, y, ax=None, label=None, **kw):
    """Orbit y(x) in micrometres, equal aspect."""
    ax = _ax(ax, (4, 4))
    ax.plot(np.asarray(x) * 1e6, np.asarray(y) * 1e6, label=label, **kw)
    ax.set_aspect("equal", "datalim")
    ax.set_xlabel("x (µm)")
    ax.set_ylabel("y (µm)")
    if label:
        ax.legend(fontsize=8)
    return ax


def runup_trace(result, ax=None, *, sample=None, label="x(t)", envelope=True, revolutions=1.0, colour="0.2",
                air_gap=None, anchor=None):
    """The paper's Fig. 4 form: a disc's x(t) against the reference speed, with its envelope (+/-).

    Parameters
    ----------
    result : RunUp
    sample : int, optional
        Which sample of a batch (default: the first).
    envelope : bool
        Also draw +/- the largest radius per window of ``revolutions`` revolutions
        (:func:`msds.solvers.runup.envelope`).
    air_gap : float, optional
        The AMB air gap, m (> 0): mark +/- it (dotted) and draw what it limits, the AMB journals' radius (the
        shaft nodes the AMBs act on, not the disc): +/- the largest radius of any traced journal in each window of
        ``revolutions`` revolutions (dashed; the envelope of :attr:`RunUp.journal_radius` with ``journals=True``,
        its largest over the journals), labelled with the journal that comes nearest the gap and the fraction of
        the gap it uses.  Needs a run-up that traced its journals (``runup(..., journals=True)``); without them
        a ParameterError, since the disc's trace is not what the gap limits.
    anchor : float, optional
        Mark this speed (rad/s) with a vertical line, e.g. the paper's 580 rad/s.

    Lines, in drawing order: the trace, the envelope (+, -), the air gap (+, -), the journals' radius (+, -).
    """
    from .solvers.runup import envelope as _envelope

    if air_gap is not None:
        from ._validate import ParameterError, positive

        positive("air_gap", air_gap)
        if result.journal_x is None or not result.journals:
            raise ParameterError("air_gap: the AMB air gap limits the AMB journals, and this run-up did not trace "
                                 "them; run it with journals=True (msds.runup(..., journals=True))")
    ax = _ax(ax, (9, 4))
    pick = (lambda a: a) if np.ndim(result.x) == 1 else (lambda a: a[0 if sample is None else sample])
    ax.plot(result.speed, pick(result.x) * 1e6, "-", color=colour, lw=0.4, label=label)
    if envelope:
        env = _envelope(result, revolutions=revolutions)
        amp = pick(env.amplitude) * 1e6
        ax.plot(env.speed, amp, "-", color="tab:red", lw=1.0, label=f"envelope ({revolutions:g} rev.)")
        ax.plot(env.speed, -amp, "-", color="tab:red", lw=1.0)
    if air_gap is not None:
        for sgn in (1, -1):
            ax.axhline(sgn * air_gap * 1e6, color="tab:purple", ls=":", lw=1.0,
                       label=f"AMB air gap ±{air_gap * 1e3:.3g} mm" if sgn > 0 else None)
        jenv = _envelope(result, revolutions=revolutions, journals=True)
        ja = pick(jenv.amplitude)  # (n_journals, n_w)
        worst = int(np.argmax(ja.max(axis=-1)))
        top = ja.max(axis=0) * 1e6
        ax.plot(jenv.speed, top, "--", color="tab:purple", lw=1.0,
                label=f"AMB journals' largest radius ({result.journals[worst]}: "
                      f"{ja[worst].max() / air_gap:.0%} of the gap)")
        ax.plot(jenv.speed, -top, "--", color="tab:purple", lw=1.0)
    if anchor is not None:
        ax.axvline(anchor, color="tab:green", ls="--", lw=0.8, label=f"{anchor:g} rad/s (paper)")
    ax.set_xlabel("inner-rotor speed ω_L (rad/s)")
    ax.set_ylabel("disc displacement x (µm)" if air_gap is None else "displacement (µm)")
    ax.legend(fontsize=8, loc="upper right")
    return ax


def interval_band(speed, lower, upper, nominal=None, ax=None, *, label="interval bounds", colour="tab:blue",
                  scale=1e6, **kw):
    """An interval band (filled between ``lower`` and ``upper``) and the nominal curve, in micrometres."""
    ax = _ax(ax, (9, 4))
    ax.fill_between(speed, np.asarray(lower) * scale, np.asarray(upper) * scale, color=colour, alpha=0.35, lw=0,
                    label=label, **kw)
    if nominal is not None:
        ax.plot(speed, np.asarray(nominal) * scale, "k-", lw=0.8, label="deterministic")
    ax.set_xlabel("inner-rotor speed ω_L (rad/s)")
    ax.set_ylabel("µm")
    ax.legend(fontsize=8)
    return ax


def steady_traces(nominal, band=None, *, ax=None, band_label="range of x(t) over the batch", ylabel=None,
                  xlabel="t (ms)"):
    """A disc's steady time traces: x(t) and y(t) of one steady state, and the range of x(t) over a batch.

    The time-domain half of the paper's Fig. 8 and 9 (their other half is :func:`orbit`).

    Parameters
    ----------
    nominal : SteadyState
        The steady state drawn (:func:`msds.solvers.harmonic.steady_state`, one sample: ``x`` and ``y`` of
        shape (n_t,), m, at the times ``t``, s), e.g. the deterministic rotor's: x(t) solid black, y(t) dashed.
    band : SteadyState, optional
        A batch of steady states at the same times (``x`` of shape (..., n_t), m), e.g. the orbits at the
        collocation points of an interval box: the range of x at each instant, from its smallest to its
        largest over every sample, filled in grey behind the traces.
    ax : matplotlib Axes, optional
    band_label : str
        The legend label of the band.
    ylabel : str, optional
        Default: the disc's name with its number apart ("disc 1 (µm)" for ``nominal.disc == "disc1"``).
    xlabel : str or None
        None leaves the axis unlabelled (e.g. above a shared one).

    Returns
    -------
    Axes
        Time in ms, displacement in µm.  Lines, in drawing order: x(t), y(t); the band (a PolyCollection,
        drawn behind them) is the last legend entry.
    """
    import re

    from ._validate import ParameterError

    ax = _ax(ax, (7, 3))
    if np.ndim(nominal.x) != 1:
        raise ParameterError(f"nominal: one steady state (x of shape (n_t,)), got x of shape {np.shape(nominal.x)}; "
                             "draw a batch as the band")
    t_ms = np.asarray(nominal.t) * 1e3
    ax.plot(t_ms, np.asarray(nominal.x) * 1e6, "k-", lw=1.0, label="x(t), nominal")
    ax.plot(t_ms, np.asarray(nominal.y) * 1e6, "--", color="tab:blue", lw=1.0, label="y(t), nominal")
    if band is not None:
        bx = np.reshape(band.x, (-1, np.shape(band.x)[-1]))
        if bx.shape[-1] != t_ms.size or not np.allclose(band.t, nominal.t, rtol=1e-12, atol=0.0):
            raise ParameterError(f"band: its times must be nominal's ({t_ms.size} from 0 to {t_ms[-1]:.6g} ms), "
                                 f"got {bx.shape[-1]} to {np.max(band.t) * 1e3:.6g} ms")
        ax.fill_between(t_ms, bx.min(axis=0) * 1e6, bx.max(axis=0) * 1e6, color="0.75", lw=0, zorder=1,
                        label=band_label)
    disc = re.sub(r"(\D)(\d+)$", r"\1 \2", nominal.disc or "disc")
    ax.set_ylabel(f"{disc} (µm)" if ylabel is None else ylabel)
    if xlabel:
        ax.set_xlabel(xlabel)
    ax.grid(alpha=0.3)
    return ax


def stiffness_readings(deltas=None, ax=None, readings=STIFFNESS_READINGS):
    """The paper's Fig. 3 under several readings of Eq. (13): the relative change of the sleeve span's bending
    stiffness coefficient K_i (%) from its value at the smallest interference, against the interference (mm).

    ``deltas`` are diametral interferences in m (default 0.005-0.02 mm, the paper's range, 61 points); ``readings``
    pairs of (label, keyword arguments of :func:`msds.fit.bending_stiffness`).  The title gives the bare shaft's
    EI, for scale.  Returns the Axes (the book's landing figure and ``scripts/readme_figure.py``).
    """
    from .fit import InterferenceFit, bending_stiffness

    ax = _ax(ax, (6.4, 3.6))
    deltas = np.linspace(0.005e-3, 0.02e-3, 61) if deltas is None else np.asarray(deltas, dtype=float)
    fit = InterferenceFit(delta=deltas)
    ei = float(bending_stiffness(InterferenceFit(delta=float(deltas[0])), "shaft"))
    for label, kw in readings:
        k = bending_stiffness(fit, **kw)
        ax.plot(deltas * 1e3, 100 * (k / k[0] - 1), label=label)
    ax.set_xlabel("interference δ (mm)")
    ax.set_ylabel(f"change of K_i from δ = {deltas[0] * 1e3:g} mm (%)")
    ax.set_title(f"Fig. 3 recomputed: the reading decides the effect (EI = {ei:.0f} N m²)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return ax
