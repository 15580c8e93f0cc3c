"""The reference paper's mu(I_v) analysis (its Fig. 10 and the paragraph before it): stateless
functions, numpy only.

- bin_samples: 35 log-spaced bins in I_v over the valid samples, a bin kept with >= 5 samples,
  its geometric centre, its arithmetic mean mu, and its drained and undrained sample counts.
- fit_mu_iv: mu = mu1 + (mu2 - mu1) I_v / (I_v + I0) by least squares over the kept bins, with R^2.
  For a fixed I0 the model is linear in (mu1, mu2), so we search log10 I0 on a grid, solve the
  linear least squares at each point, and refine the best point by golden-section search.
- boyer_2011, houssais_2016: the reference curves mu(I_v) = mu1 + (mu2 - mu1)/(1 + I0/I_v) + I_v
  + (5/2) phi_m sqrt(I_v) with the parameters the paper states (docs/theory.md §8).

I_v = eta_f gamma_dot / P' (dimensionless) and mu = tau / (sigma_n - p_f) throughout.
"""
import math

import numpy as np

#: The paper's binning: 35 logarithmically spaced intervals, a bin kept with at least 5 samples.
PAPER_BINS = 35
PAPER_MIN_SAMPLES = 5

#: The paper's own fit over its binned points (its Sec. "Rheology", R^2 = 0.7771).
PAPER_FIT = {"mu1": 0.0565, "mu2": 0.498, "I0": 4.66e-8, "r2": 0.7771}

#: Boyer, Guazzelli & Pouliquen (2011), PRL 107:188301, with the parameters the paper states.
BOYER_2011 = {"mu1": 0.32, "mu2": 0.70, "I0": 5.0e-3, "phi_m": 0.585}
#: Houssais, Ortiz, Durian & Jerolmack (2016), PRE 94:062609: the paper's "fitted Houssais curve",
#: the same form; their data collapse on it only over about 3e-5 <= I_v <= 2 (creep below).
HOUSSAIS_2016 = {"mu1": 0.27, "mu2": 0.52, "I0": 1.2e-3, "phi_m": 0.589}
HOUSSAIS_2016_RANGE = (3e-5, 2.0)


def valid_samples(iv, mu, drained):
    """The samples the binning uses: finite mu and finite I_v > 0 (log bins need I_v > 0).
    Returns (iv, mu, drained) as arrays (float, float, bool)."""
    iv = np.asarray(iv, dtype=float)
    mu = np.asarray(mu, dtype=float)
    drained = np.broadcast_to(np.asarray(drained, dtype=bool), iv.shape)
    if iv.shape != mu.shape:
        raise ValueError(f"I_v and mu differ in length: {iv.shape} and {mu.shape}")
    keep = np.isfinite(iv) & np.isfinite(mu) & (iv > 0)
    return iv[keep], mu[keep], drained[keep]


def log_bin_edges(iv, bins=PAPER_BINS):
    """`bins` + 1 log-spaced edges from the smallest to the largest I_v (> 0)."""
    iv = np.asarray(iv, dtype=float)
    lo, hi = math.log10(iv.min()), math.log10(iv.max())
    if hi == lo:  # one value: a bin of a tenth of a decade around it
        lo, hi = lo - 0.05, hi + 0.05
    edges = np.logspace(lo, hi, bins + 1)
    if iv.max() > iv.min():  # the end edges exactly at the data, whatever the round-off of 10**x
        edges[0], edges[-1] = iv.min(), iv.max()
    return edges


def bin_samples(iv, mu, drained, bins=PAPER_BINS, min_samples=PAPER_MIN_SAMPLES, edges=None):
    """Bins (I_v, mu, drained) samples in log-spaced I_v bins as the paper does.

    iv, mu: per-sample viscous number and apparent friction; drained: per-sample flag (or one
    flag for all). Samples with I_v <= 0 or a non-finite value are left out first. edges: the
    bin edges (default `bins` log-spaced edges over the valid samples' range); the last bin is
    closed on the right. A bin with fewer than `min_samples` samples is dropped.

    Returns a dict of arrays over the kept bins: centre (geometric, sqrt(lo hi)), mu (arithmetic
    mean), mu_std, count, drained, undrained, cls ("drained", "undrained" or "tied": the class
    with more samples), lo, hi; plus edges, used (valid samples), dropped_bins (non-empty bins
    under min_samples) and dropped_samples (their samples)."""
    iv, mu, drained = valid_samples(iv, mu, drained)
    if iv.size == 0:
        raise ValueError("no sample with a finite I_v > 0 and a finite mu")
    edges = log_bin_edges(iv, bins) if edges is None else np.asarray(edges, dtype=float)
    index = np.searchsorted(edges, iv, side="right") - 1
    index[iv == edges[-1]] = len(edges) - 2  # the last bin includes its upper edge
    inside = (index >= 0) & (index < len(edges) - 1)
    index, iv, mu, drained = index[inside], iv[inside], mu[inside], drained[inside]
    n_bins = len(edges) - 1
    count = np.bincount(index, minlength=n_bins)
    n_drained = np.bincount(index, weights=drained.astype(float), minlength=n_bins).astype(int)
    mu_sum = np.bincount(index, weights=mu, minlength=n_bins)
    mu_sq = np.bincount(index, weights=mu * mu, minlength=n_bins)
    kept = count >= min_samples
    c = count[kept]
    mean = mu_sum[kept] / c
    var = np.maximum(mu_sq[kept] / c - mean * mean, 0.0)
    lo, hi = edges[:-1][kept], edges[1:][kept]
    nd = n_drained[kept]
    nu = c - nd
    cls = np.where(nd > nu, "drained", np.where(nu > nd, "undrained", "tied"))
    small = (count > 0) & ~kept
    return {"centre": np.sqrt(lo * hi), "mu": mean, "mu_std": np.sqrt(var), "count": c,
            "drained": nd, "undrained": nu, "cls": cls, "lo": lo, "hi": hi, "edges": edges,
            "used": int(iv.size), "dropped_bins": int(small.sum()),
            "dropped_samples": int(count[small].sum())}


def mu_iv(iv, mu1, mu2, i0):
    """mu = mu1 + (mu2 - mu1) I_v / (I_v + I0): the paper's empirical fit form."""
    iv = np.asarray(iv, dtype=float)
    return mu1 + (mu2 - mu1) * iv / (iv + i0)


def _linear_fit(iv, mu, i0):
    """(mu1, mu2, sum of squared residuals) of the least-squares fit at a fixed I0."""
    s = iv / (iv + i0)
    a = np.column_stack([1.0 - s, s])
    coef, *_ = np.linalg.lstsq(a, mu, rcond=None)
    res = mu - a @ coef
    return coef[0], coef[1], float(res @ res)


def r_squared(mu, predicted):
    """Coefficient of determination 1 - SS_res / SS_tot (1 for an exact curve)."""
    mu = np.asarray(mu, dtype=float)
    ss_res = float(np.sum((mu - predicted) ** 2))
    ss_tot = float(np.sum((mu - mu.mean()) ** 2))
    return 1.0 - ss_res / ss_tot if ss_tot > 0 else (1.0 if ss_res == 0 else 0.0)


def fit_mu_iv(iv, mu, log10_i0_range=None, grid=601, tol=1e-10):
    """Least-squares fit of mu = mu1 + (mu2 - mu1) I_v/(I_v + I0) to points (iv, mu) (the bins).

    The search over log10 I0 spans the points' I_v range extended by 3 decades each way (or
    log10_i0_range): `grid` points, then golden-section refinement to `tol` in log10 I0 around
    the best one. Returns {mu1, mu2, I0, r2, n, at_bound}; at_bound is true when the best I0 is
    at an end of the searched range (the step lies outside the data, so I0 is not determined)."""
    iv = np.asarray(iv, dtype=float)
    mu = np.asarray(mu, dtype=float)
    if iv.size < 3:
        raise ValueError(f"a fit of 3 parameters needs at least 3 points, got {iv.size}")
    if log10_i0_range is None:
        log10_i0_range = (math.log10(iv.min()) - 3.0, math.log10(iv.max()) + 3.0)
    xs = np.linspace(log10_i0_range[0], log10_i0_range[1], grid)
    sse = np.array([_linear_fit(iv, mu, 10.0 ** x)[2] for x in xs])
    k = int(np.argmin(sse))
    a, b = xs[max(k - 1, 0)], xs[min(k + 1, grid - 1)]
    g = (math.sqrt(5.0) - 1.0) / 2.0
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = _linear_fit(iv, mu, 10.0 ** c)[2], _linear_fit(iv, mu, 10.0 ** d)[2]
    while b - a > tol:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = _linear_fit(iv, mu, 10.0 ** c)[2]
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = _linear_fit(iv, mu, 10.0 ** d)[2]
    x = 0.5 * (a + b)
    if _linear_fit(iv, mu, 10.0 ** x)[2] > sse[k]:
        x = xs[k]
    i0 = 10.0 ** x
    mu1, mu2, _ = _linear_fit(iv, mu, i0)
    return {"mu1": float(mu1), "mu2": float(mu2), "I0": float(i0),
            "r2": r_squared(mu, mu_iv(iv, mu1, mu2, i0)), "n": int(iv.size),
            "at_bound": k == 0 or k == grid - 1}


def boyer_form(iv, mu1, mu2, I0, phi_m):  # noqa: N803 (the paper's symbol)
    """Boyer et al. (2011): mu1 + (mu2 - mu1)/(1 + I0/I_v) + I_v + (5/2) phi_m sqrt(I_v)."""
    iv = np.asarray(iv, dtype=float)
    return mu1 + (mu2 - mu1) / (1.0 + I0 / iv) + iv + 2.5 * phi_m * np.sqrt(iv)


def boyer_2011(iv):
    """The Boyer et al. (2011) dense-suspension curve with the paper's parameters."""
    return boyer_form(iv, **BOYER_2011)


def houssais_2016(iv):
    """The Houssais et al. (2016) sediment-bed curve with the paper's parameters (same form)."""
    return boyer_form(iv, **HOUSSAIS_2016)
