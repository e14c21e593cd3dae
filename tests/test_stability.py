"""Stability: Jeffcott rotors with cross-coupling and rotating damping (closed forms), the AMB gains, the maps."""

from dataclasses import replace

import numpy as np
import pytest

import msds
from msds._validate import ParameterError
from msds.parameters import Disc, LinearBearing, MagneticBearing, Material, RotorModel, Shaft
from msds.presets.paper_rotor import paper_stiffness
from msds.solvers.stability import (amb_kp_limit, critical_speed_map, cross_coupling_threshold, log_decrement,
                                    lowest_log_decrement, stability_map, with_amb_gains, with_cross_coupling)

# A Jeffcott rotor: a 10 kg disc (no inertia) at mid-span of a pinned, nearly massless shaft, damped at the disc.
L, R, M_DISC = 0.5, 0.01, 10.0
K_SHAFT = 48 * 2.1e11 * np.pi * R**4 / 4 / L**3  # pinned-pinned, load at mid-span
W_N = np.sqrt(K_SHAFT / M_DISC)


def jeffcott(c, q=0.0):
    """Damping ``c`` (N s/m) and cross-coupled stiffness ``q`` (N/m) at the disc; the ends on 1e12 N/m."""
    sh = Shaft("s", (0.0, L / 2, L), R, 0.0, Material(rho=1.0))
    bearings = (LinearBearing("left", "s", 0, 1e12, 1e12), LinearBearing("right", "s", 2, 1e12, 1e12),
                LinearBearing("disc damper", "s", 1, 0.0, 0.0, cxx=c, cyy=c, kxy=q, kyx=-q))
    return msds.assemble(RotorModel((sh,), (Disc("disc", "s", 1, M_DISC, 0.0, 0.0),), (), bearings))


def test_log_decrement_of_known_damping_ratios():
    np.testing.assert_allclose(log_decrement([0.0, 0.1, -0.05]),
                               [0.0, 2 * np.pi * 0.1 / np.sqrt(0.99), -2 * np.pi * 0.05 / np.sqrt(1 - 0.0025)])
    assert np.isinf(log_decrement(1.0))


def test_jeffcott_damping_gives_the_closed_form_log_decrement():
    c = 2 * 0.02 * M_DISC * W_N  # zeta = 0.02
    ld, f, _ = lowest_log_decrement(jeffcott(c), [0.0, 300.0], n_modes=2)
    np.testing.assert_allclose(ld, log_decrement(0.02), rtol=1e-3)
    np.testing.assert_allclose(f, W_N * np.sqrt(1 - 0.02**2), rtol=1e-3)


def test_jeffcott_cross_coupling_threshold_is_c_omega_n():
    """m s^2 + c s + k + i q = 0: unstable for q > c omega_n (stable below); the threshold within 0.2 %."""
    c = 100.0
    q_crit = c * W_N
    assert lowest_log_decrement(jeffcott(c, 0.95 * q_crit), [100.0], n_modes=2)[0][0] > 0
    assert lowest_log_decrement(jeffcott(c, 1.05 * q_crit), [100.0], n_modes=2)[0][0] < 0
    q = cross_coupling_threshold(jeffcott(c), 100.0, [("s", 1)], n_modes=2)
    assert q == pytest.approx(q_crit, rel=2e-3)
    # the same through the rotor-level helper
    rot = with_cross_coupling(jeffcott(c), 1.05 * q_crit, [("s", 1)])
    ld, _, whirl = lowest_log_decrement(rot, [100.0], n_modes=2)
    assert ld[0] < 0 and whirl[0] == "forward"  # q > 0 pushes the forward whirl along
    ld, _, whirl = lowest_log_decrement(with_cross_coupling(jeffcott(c), -1.05 * q_crit, [("s", 1)]), [100.0],
                                        n_modes=2)
    assert ld[0] < 0 and whirl[0] == "backward"


def test_rotating_damping_destabilises_above_the_known_speed():
    """Internal (rotating) damping c_i with stationary c_e: damping c_e + c_i and cross-coupling c_i Omega, unstable
    above Omega = omega_n (1 + c_e / c_i) (the classical result, e.g. Genta 2005, Dynamics of Rotating Systems);
    located within 0.5 %."""
    ce, ci = 30.0, 60.0
    speeds = np.linspace(0.5, 2.5, 41) * W_N
    ld = np.array([lowest_log_decrement(jeffcott(ce + ci, ci * w), [w], n_modes=2)[0][0] for w in speeds])
    assert ld[0] > 0 and ld[-1] < 0
    k = int(np.nonzero(ld < 0)[0][0])
    w_th = speeds[k - 1] + (speeds[k] - speeds[k - 1]) * ld[k - 1] / (ld[k - 1] - ld[k])
    assert w_th == pytest.approx(W_N * (1 + ce / ci), rel=5e-3)


def test_kp_below_the_negative_stiffness_limit_is_refused():
    rotor = msds.assemble(msds.paper_model(), **paper_stiffness())
    lim = amb_kp_limit(rotor)
    phys = dict(msds.paper_model().bearings[0].physics)
    assert lim == pytest.approx(phys["k_s"] / (phys["k_i"] * phys["amplifier_gain"] * phys["sensor_gain"]))
    with pytest.raises(ParameterError, match="kp"):
        with_amb_gains(rotor, 0.99 * lim)
    with pytest.raises(ParameterError, match="negative stiffness"):
        msds.paper_model({"amb_kp": 0.99 * lim})
    done = []
    m = stability_map(rotor, [0.9 * lim, 2.0, 0.8 * lim], [2e-3], [0.0, 500.0], progress=done.append)
    assert np.all(np.isnan(m.log_decrement[[0, 2]])) and np.all(np.isfinite(m.log_decrement[1]))
    assert done == pytest.approx([1 / 3, 2 / 3, 1.0])  # refused rows count as done too


def test_with_amb_gains_equals_rebuilding_the_preset():
    st = paper_stiffness()
    rotor = msds.assemble(msds.paper_model(), **st)
    ref = msds.assemble(msds.paper_model({"amb_kp": 3.3, "amb_kd": 3.1e-3}), **st)
    got = with_amb_gains(rotor, 3.3, 3.1e-3)
    for name in ("K_base", "K_bearings", "C", "M", "G"):
        np.testing.assert_allclose(getattr(got, name), getattr(ref, name), rtol=1e-12,
                                   atol=1e-12 * np.abs(getattr(ref, name)).max(), err_msg=name)
    assert [b.k_eq for b in got.model.bearings[:3]] == pytest.approx([b.k_eq for b in ref.model.bearings[:3]])


def test_amb_damping_is_what_damps_the_preset():
    """Without derivative gain the AMBs add no damping: the lowest log decrement falls by an order of magnitude and
    more derivative gain raises it at a soft kp (where the damping acts most)."""
    rotor = msds.assemble(msds.paper_model(), **paper_stiffness())
    speeds = [0.0, 750.0, 1500.0]
    base = lowest_log_decrement(rotor, speeds)[0]
    none = lowest_log_decrement(with_amb_gains(rotor, kd=0.0), speeds)[0]
    assert np.all(none < 0.1 * base) and np.all(none >= 0)
    m = stability_map(rotor, [1.5], [0.5e-3, 1e-3, 2e-3], speeds)
    assert np.all(np.diff(m.lowest[0]) > 0)
    assert m.preset["kp"] == pytest.approx(dict(rotor.model.bearings[0].physics)["kp"])
    assert m.preset["lowest_log_decrement"] == pytest.approx(base.min())


def test_critical_speeds_against_the_speed_ratio():
    """The map equals the Campbell route at each ratio (tracked modes, then the crossings of each line); at r_u = 1
    both lines coincide; a crossing of the r_u x line has frequency r_u times its speed; the outer line's
    criticals come earlier as the line steepens."""
    st = paper_stiffness()
    ratios, speeds = [1.0, 1.5, 2.0], np.linspace(0, 1500, 151)
    cm = critical_speed_map(msds.paper_model(), ratios, speeds, n_crit=3, **st)
    np.testing.assert_allclose(cm.inner[0], cm.outer[0], rtol=1e-12)
    assert np.all(cm.outer[2] < cm.outer[0])
    for k, ru in enumerate(ratios[1:], 1):
        rotor = msds.assemble(msds.paper_model({"speed_ratio": ru}), **st)
        crit = [c for c in msds.critical_speeds(msds.campbell(rotor, speeds, n_modes=16), forward_only=True)]
        outer = sorted(c.speed for c in crit if "outer" in c.shafts)[:3]
        inner = sorted(c.speed for c in crit if "inner" in c.shafts)[:3]
        np.testing.assert_allclose(cm.outer[k], outer, rtol=1e-9)
        np.testing.assert_allclose(cm.inner[k], inner, rtol=1e-9)
        for c in crit:
            assert c.frequency == pytest.approx(c.ratio * c.speed, rel=1e-12)
    assert set(cm.mode_type_inner.ravel()) <= {"bending", "rigid"}
    with pytest.raises(ParameterError, match="ratios"):
        critical_speed_map(msds.paper_model(), [0.0], [0.0, 1.0])


def test_rigid_body_modes_are_left_out_of_the_lowest_decrement():
    """A disc on a single damped bearing at its own node (m, k, c) with a nearly massless shaft: the shaft tilts
    freely about the bearing (two zero-frequency rigid-body modes, neither decaying nor growing), and the lowest
    log decrement is the disc's closed-form one, log_decrement(c / (2 sqrt(k m))), not the rigid bodies' 0.
    Within 1e-4: the shaft's mass (1.6e-4 kg against 10 kg) is the only difference."""
    k, c = 1e6, 200.0
    sh = Shaft("s", (0.0, L / 2, L), R, 0.0, Material(rho=1.0))
    rotor = msds.assemble(RotorModel((sh,), (Disc("disc", "s", 1, M_DISC, 0.0, 0.0),), (),
                                     (LinearBearing("b", "s", 1, k, k, cxx=c, cyy=c),)))
    ld, f, _ = lowest_log_decrement(rotor, [0.0, 300.0], n_modes=4)
    assert set(msds.campbell(rotor, [0.0], n_modes=4).mode_type[0]) == {"rigid-body", "rigid"}  # both kinds tracked
    np.testing.assert_allclose(ld, log_decrement(c / (2 * np.sqrt(k * M_DISC))), rtol=1e-4)
    np.testing.assert_allclose(f, np.sqrt(k / M_DISC - (c / (2 * M_DISC)) ** 2), rtol=1e-4)


def test_kp_limit_is_set_by_the_weakest_amb():
    """AMB2 with 1.3 times the bias current: the linearised magnet has k_s / k_i = i_0 / g, so its own kp limit
    k_s / (k_i k_a k_sens) is 1.3 times the others'.  The rotor's limit is that one (every AMB must overcome its
    negative stiffness): just above it the gains are accepted and every k_eq > 0, just below AMB2 refuses."""
    model = msds.paper_model()
    amb2 = model.bearings[1]
    p = dict(amb2.physics)
    args = {k: p[k] for k in ("air_gap", "pole_area", "turns", "bias_current", "sensor_gain", "amplifier_gain", "kp",
                              "kd", "pole_half_angle")}
    args["bias_current"] *= 1.3
    stronger = MagneticBearing.from_physics(amb2.name, amb2.shaft, amb2.node, **args)
    bearings = tuple(stronger if b.name == amb2.name else b for b in model.bearings)
    rotor = msds.assemble(replace(model, bearings=bearings), **paper_stiffness())
    nominal = amb_kp_limit(msds.assemble(model, **paper_stiffness()))
    lim = amb_kp_limit(rotor)
    assert lim == pytest.approx(1.3 * nominal, rel=1e-12)
    got = with_amb_gains(rotor, 1.001 * lim)
    assert all(b.k_eq > 0 for b in got.model.bearings if isinstance(b, MagneticBearing))
    with pytest.raises(ParameterError, match="AMB2"):
        with_amb_gains(rotor, 0.999 * lim)


def test_cross_coupling_threshold_limits():
    """The Jeffcott threshold is c omega_n: a search capped below it (q_max = c omega_n / 10) finds no destabilising
    q and says inf; a rotor already unstable without added cross-coupling (rotating damping c_i = 60 N s/m with
    c_e = 30 N s/m at twice the onset speed omega_n (1 + c_e / c_i), see above) has no margin at all: exactly 0."""
    c = 100.0
    assert cross_coupling_threshold(jeffcott(c), 100.0, [("s", 1)], q_max=0.1 * c * W_N, n_modes=2) == np.inf
    # A cap between the last tenfold step and the threshold (the step from 1e4 would reach 1e5): still none.
    assert 1e4 < 0.9 * c * W_N and c * W_N < 1e5
    assert cross_coupling_threshold(jeffcott(c), 100.0, [("s", 1)], q_max=0.9 * c * W_N, n_modes=2) == np.inf
    # A cap just above it: the threshold itself, found inside the last, shortened step.
    q = cross_coupling_threshold(jeffcott(c), 100.0, [("s", 1)], q_max=1.1 * c * W_N, n_modes=2)
    assert q == pytest.approx(c * W_N, rel=1e-3)
    ce, ci, w = 30.0, 60.0, 3.0 * W_N
    unstable = jeffcott(ce + ci, ci * w)
    assert lowest_log_decrement(unstable, [w], n_modes=2)[0][0] < 0
    assert cross_coupling_threshold(unstable, w, [("s", 1)], n_modes=2) == 0.0


def test_stability_map_lowest_is_the_worst_speed():
    """Each map entry's lowest decrement is the worst over the speeds: the minimum of the lowest decrements
    computed one speed at a time on the rotor with those gains (a separate modal solve per speed)."""
    rotor = msds.assemble(msds.paper_model(), **paper_stiffness())
    speeds = [0.0, 750.0, 1500.0]
    m = stability_map(rotor, [1.5, 2.5], [1e-3], speeds)
    for i, kp in enumerate(m.kp):
        tuned = with_amb_gains(rotor, kp, 1e-3)
        each = [lowest_log_decrement(tuned, [w])[0][0] for w in speeds]
        assert np.ptp(each) > 0.01 * np.min(each)  # the speeds differ, so the reduction matters
        assert m.lowest[i, 0] == pytest.approx(min(each), rel=1e-9)
