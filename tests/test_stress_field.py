"""The Lame stress field of a fit (msds.fit.stress_field, from the generated sleeve and shaft stresses)."""

import numpy as np
import pytest

from msds.fit import InterferenceFit, fit_state, stress_field


@pytest.mark.parametrize("a", [0.0, 0.0075])
def test_boundary_conditions_and_interface(a):
    fit = InterferenceFit(delta=1.5e-5, shaft_inner_radius=a)
    s, P = stress_field(fit), float(fit_state(fit).contact_pressure)
    assert s.r_shaft[-1] == s.r_sleeve[0] == fit.shaft_outer_radius
    assert s.sigma_r_shaft[-1] == pytest.approx(-P) and s.sigma_r_sleeve[0] == pytest.approx(-P)  # continuous
    assert s.sigma_r_sleeve[-1] == pytest.approx(0.0, abs=1e-6 * P)  # free outer surface
    if a > 0:
        assert s.sigma_r_shaft[0] == pytest.approx(0.0, abs=1e-6 * P)  # free bore
    else:
        assert np.allclose(s.sigma_r_shaft, -P) and np.allclose(s.sigma_theta_shaft, -P)  # solid: uniform
    assert np.all(s.sigma_theta_shaft < 0) and np.all(s.sigma_theta_sleeve > 0)
    # Lame: sigma_r + sigma_theta is constant in each part (plane stress, no body force)
    assert np.ptp(s.sigma_r_sleeve + s.sigma_theta_sleeve) < 1e-9 * P


def test_batched_and_linear_in_delta():
    s = stress_field(InterferenceFit(delta=np.array([1e-5, 2e-5])), n_points=7)
    assert s.sigma_theta_sleeve.shape == (2, 7) and s.r_sleeve.shape == (7,)
    assert np.allclose(s.sigma_theta_sleeve[1], 2 * s.sigma_theta_sleeve[0])
