"""figures.rheology_fit: the paper's mu(I_v) binning and fit (apps/plot/figures/rheology_fit.py).

Run by CTest (figures.rheology_fit) with PYTHONPATH=apps/plot."""
import math
import unittest

import numpy as np

from figures import rheology_fit as rf


class SyntheticRecovery(unittest.TestCase):
    def test_known_curve_with_noise_returns_its_parameters(self):
        # 20 000 samples, log-uniform over 1e-9..1e-5 (the paper's range), from mu1 = 0.06,
        # mu2 = 0.5, I0 = 5e-8, with Gaussian noise of 0.03. A bin holds about 570 samples, so
        # its mean has a noise of 0.03/sqrt(570) = 0.0013; over 40 seeds the fit scattered by
        # 5e-4 (mu1), 4e-4 (mu2) and 0.003 (log10 I0), the largest deviations 0.0012, 0.0007
        # and 0.006. The tolerances are about 4 times those: 0.005, 0.005 and 0.03 in log10 I0
        # (7 %). Binning bias (bin mean vs value at the geometric centre) is below 1e-4.
        rng = np.random.default_rng(18)
        iv = 10.0 ** rng.uniform(-9.0, -5.0, 20000)
        mu = rf.mu_iv(iv, 0.06, 0.5, 5e-8) + rng.normal(0.0, 0.03, iv.size)
        drained = rng.random(iv.size) < 0.5
        bins = rf.bin_samples(iv, mu, drained)
        self.assertEqual(len(bins["centre"]), 35)
        fit = rf.fit_mu_iv(bins["centre"], bins["mu"])
        self.assertAlmostEqual(fit["mu1"], 0.06, delta=0.005)
        self.assertAlmostEqual(fit["mu2"], 0.5, delta=0.005)
        self.assertAlmostEqual(math.log10(fit["I0"]), math.log10(5e-8), delta=0.03)
        self.assertFalse(fit["at_bound"])
        self.assertGreater(fit["r2"], 0.999)  # the bins' noise is 0.0013 against a 0.44 step

    def test_exact_curve_has_r2_of_one_and_its_parameters(self):
        # Points on the curve itself: nothing but round-off is left, so R^2 = 1 to 1e-12 and
        # the parameters come back to 1e-6 (relative), the golden-section tolerance of 1e-10
        # in log10 I0 being far below that.
        iv = np.logspace(-9, -5, 35)
        mu = rf.mu_iv(iv, 0.0565, 0.498, 4.66e-8)
        fit = rf.fit_mu_iv(iv, mu)
        self.assertAlmostEqual(fit["r2"], 1.0, delta=1e-12)
        self.assertAlmostEqual(fit["mu1"], 0.0565, delta=0.0565e-6)
        self.assertAlmostEqual(fit["mu2"], 0.498, delta=0.498e-6)
        self.assertAlmostEqual(fit["I0"], 4.66e-8, delta=4.66e-14)
        self.assertAlmostEqual(rf.r_squared(mu, mu), 1.0, delta=0.0)


class Binning(unittest.TestCase):
    edges = np.array([1e-8, 1e-7, 1e-6, 1e-5])

    def samples(self):
        # 4 samples in [1e-8, 1e-7), 5 in [1e-7, 1e-6), 10 in [1e-6, 1e-5], one of them on the
        # closing edge 1e-5; plus 3 invalid samples (I_v = 0, I_v < 0, mu NaN).
        iv = [2e-8] * 4 + [3e-7] * 5 + [2e-6] * 9 + [1e-5, 0.0, -1e-6, 5e-7]
        mu = [0.1] * 4 + [0.1, 0.2, 0.3, 0.4, 0.5] + [0.3] * 10 + [0.2, 0.2, float("nan")]
        drained = [True] * 4 + [True, True, False, False, False] + [True] * 5 + [False] * 5 + [True] * 3
        return iv, mu, drained

    def test_bins_under_five_samples_are_dropped(self):
        b = rf.bin_samples(*self.samples(), edges=self.edges)
        self.assertEqual(list(b["count"]), [5, 10])  # the 4-sample bin is gone
        self.assertEqual(b["dropped_bins"], 1)
        self.assertEqual(b["dropped_samples"], 4)

    def test_counts_by_drainage_add_up(self):
        b = rf.bin_samples(*self.samples(), edges=self.edges)
        np.testing.assert_array_equal(b["drained"] + b["undrained"], b["count"])
        self.assertEqual(list(b["drained"]), [2, 5])
        self.assertEqual(list(b["cls"]), ["undrained", "tied"])
        self.assertEqual(b["used"], 19)  # the 3 invalid samples are left out first
        self.assertEqual(int(b["count"].sum()) + b["dropped_samples"], b["used"])

    def test_geometric_centre_and_arithmetic_mean(self):
        b = rf.bin_samples(*self.samples(), edges=self.edges)
        np.testing.assert_allclose(b["centre"], [math.sqrt(1e-13), math.sqrt(1e-11)], rtol=1e-14)
        np.testing.assert_allclose(b["mu"], [0.3, 0.3], rtol=1e-14)

    def test_default_edges_are_35_log_spaced_over_the_data(self):
        iv = np.logspace(-9, -5, 1000)
        b = rf.bin_samples(iv, np.ones_like(iv), False)
        self.assertEqual(len(b["edges"]), 36)
        np.testing.assert_allclose(np.diff(np.log10(b["edges"])), 4.0 / 35, rtol=1e-9)
        self.assertEqual(int(b["count"].sum()), 1000)  # the largest sample is in the last bin


class ReferenceCurves(unittest.TestCase):
    def test_boyer_and_houssais_with_the_papers_parameters(self):
        # At I_v = I0 the step is half done: mu1 + (mu2 - mu1)/2 + I0 + 2.5 phi_m sqrt(I0),
        # by hand 0.32 + 0.19 + 0.005 + 1.4625 * 0.0707107 = 0.618414 (Boyer) and
        # 0.27 + 0.125 + 0.0012 + 1.4725 * 0.0346410 = 0.447208 (Houssais).
        self.assertAlmostEqual(float(rf.boyer_2011(5e-3)), 0.618414, delta=1e-6)
        self.assertAlmostEqual(float(rf.houssais_2016(1.2e-3)), 0.447208, delta=1e-6)
        # As I_v -> 0 both tend to their mu1 (0.32 and 0.27), within 2.5 phi_m sqrt(1e-12) ~ 1.5e-6.
        self.assertAlmostEqual(float(rf.boyer_2011(1e-12)), 0.32, delta=2e-6)
        self.assertAlmostEqual(float(rf.houssais_2016(1e-12)), 0.27, delta=2e-6)


if __name__ == "__main__":
    unittest.main()
