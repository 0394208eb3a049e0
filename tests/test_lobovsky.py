"""The vendored Lobovsky et al. (2014) dam-break data and the comparisons made against them
(mpsframe.reference): what the files hold, and that a curve compared with itself is exact."""

from __future__ import annotations

import numpy as np
import pytest

from mpsframe.reference import (
    LOBOVSKY_HEIGHT,
    LOBOVSKY_SENSORS,
    ensemble_median,
    lobovsky_front,
    lobovsky_front_rms,
    lobovsky_pressure,
    pressure_against_experiment,
)

RHO, G = 997.0, 9.81


@pytest.mark.parametrize("sensor", sorted(LOBOVSKY_SENSORS))
def test_the_sensor_files_are_percentiles_on_one_time_grid(sensor):
    """tau from 0 to 7.15 every 2.86e-3 (0.5 ms; the source's 6 digits of tau leave +-0.6 %
    in the spacing), median inside its 2.5-97.5 % band where
    the band is given (sensor 3: median only), dry until the surge arrives after tau 2.4."""
    data = lobovsky_pressure(sensor)
    tau = data[:, 0]
    assert data.shape[1] == 4 and tau.size > 2000
    assert np.allclose(np.diff(tau), 2.8592e-3, rtol=1e-2)
    assert 7.1 < tau[-1] < 7.2
    if sensor != 3:
        assert np.mean((data[:, 1] <= data[:, 2]) & (data[:, 2] <= data[:, 3])) > 0.999
    else:
        assert np.isnan(data[:, 1]).all()
    assert np.abs(data[tau < 2.4, 2]).max() < 0.05


def test_the_late_pressure_falls_with_the_sensors_height():
    """After the impact (tau 4-6) the wall pressure is nearly hydrostatic: larger lower down."""
    plateau = [lobovsky_pressure(s)[:, 2][(lobovsky_pressure(s)[:, 0] > 4)
                                           & (lobovsky_pressure(s)[:, 0] < 6)].mean()
               for s in (1, 2, 3)]  # fmt: skip
    assert plateau[0] > plateau[1] > plateau[2] > 0.4


def test_the_median_compared_with_itself_is_exact():
    """The experiment's median as a probe's pressure (in Pa, at the data's times): zero RMS,
    the whole curve in the band, the same arrival, peak and plateau."""
    data = lobovsky_pressure(2)
    time = data[:, 0] * np.sqrt(LOBOVSKY_HEIGHT / G)
    c = pressure_against_experiment(time, data[:, 2] * RHO * G * LOBOVSKY_HEIGHT, RHO, G, 2)
    assert c["rms"] < 1e-9 and c["rms_mean"] < 1e-9 and c["in_band"] == 1.0
    for key in ("arrival", "peak", "peak_tau", "plateau", "noise"):
        assert c[f"{key}_sim"] == pytest.approx(c[f"{key}_exp"], abs=1e-9)
    assert 2.40 < c["arrival_exp"] < 2.50 and 1.8 < c["peak_exp"] < 1.9


def test_the_front_compared_with_itself_is_exact_and_a_shift_is_not():
    """The ETSIN front reaches the downstream wall ((x - a)/H = 3.367) at tau = 2.57; the
    front as a simulation's is exact with no shift and off with one."""
    front = lobovsky_front()
    assert front[:, 1].max() == pytest.approx(1.01 / LOBOVSKY_HEIGHT, abs=2e-3)
    tau, x = front[:, 0], front[:, 1] * LOBOVSKY_HEIGHT + 0.6
    time = tau * np.sqrt(LOBOVSKY_HEIGHT / G)
    assert lobovsky_front_rms(time, x, G) < 1e-12
    assert lobovsky_front_rms(time, x, G, shift=0.1) > 0.02


def test_an_unknown_sensor_is_refused():
    with pytest.raises(ValueError, match=r"sensor must be one of \[1, 2, 3, 4\]"):
        lobovsky_pressure(5)


def test_ensemble_median_takes_the_pointwise_median_on_a_common_grid():
    """Three runs on their own time steps: the median is the middle run's value wherever the
    three are ordered, over the time all of them cover, on the grid asked for."""
    t1, t2, t3 = np.linspace(0, 1, 11), np.linspace(0.1, 1.2, 23), np.linspace(-0.5, 0.9, 15)
    t, m = ensemble_median([t1, t2, t3], [t1 * 0 + 1.0, 2.0 + t2, 3.0 + 0 * t3], 0.05)
    assert t[0] == pytest.approx(0.1) and t[-1] <= 0.9 + 1e-12
    np.testing.assert_allclose(np.diff(t), 0.05)
    np.testing.assert_allclose(m, np.minimum(2.0 + t, 3.0))
