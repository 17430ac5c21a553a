"""Statistics of the study: Wilson intervals, seeded bootstrap intervals, paired tests.

All functions take plain sequences and return floats (NaN where undefined), so they are
tested against hand-computed values and scipy references.
"""
import math

import numpy as np
from scipy import stats as sps

Z95 = 1.959963984540054  # two-sided 95 % normal quantile
BOOTSTRAP_RESAMPLES = 5000
BOOTSTRAP_SEED = 20240612


def wilson(k, n, z=Z95):
    """Wilson score interval (lo, hi) of a binomial proportion k/n; (nan, nan) for n == 0."""
    if n <= 0:
        return float("nan"), float("nan")
    if not 0 <= k <= n:
        raise ValueError("wilson: k=%s not in [0, n=%s]" % (k, n))
    p = k / n
    z2 = z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / denom
    return max(0.0, centre - half), min(1.0, centre + half)


def bootstrap_mean_ci(values, resamples=BOOTSTRAP_RESAMPLES, seed=BOOTSTRAP_SEED, level=0.95):
    """Percentile bootstrap interval (lo, hi) of the mean; seeded, so reproducible.
    (nan, nan) for no values; (v, v) for one value or all equal."""
    x = np.asarray([v for v in values if v is not None and not _isnan(v)], dtype=float)
    if x.size == 0:
        return float("nan"), float("nan")
    if resamples < 2000:
        raise ValueError("bootstrap: use >= 2000 resamples (got %d)" % resamples)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, x.size, size=(resamples, x.size))
    means = x[idx].mean(axis=1)
    a = (1.0 - level) / 2.0
    lo, hi = np.quantile(means, [a, 1.0 - a])
    return float(lo), float(hi)


def mcnemar_exact(ref_success, other_success):
    """Exact McNemar test on paired binary outcomes: two-sided binomial test of the
    discordant pairs (b = ref only, c = other only) against p = 1/2.
    Returns (p, b, c); p = 1 when there is no discordant pair."""
    if len(ref_success) != len(other_success):
        raise ValueError("mcnemar: paired sequences differ in length")
    b = sum(1 for r, o in zip(ref_success, other_success) if r and not o)
    c = sum(1 for r, o in zip(ref_success, other_success) if o and not r)
    if b + c == 0:
        return 1.0, b, c
    p = min(1.0, 2.0 * sps.binom.cdf(min(b, c), b + c, 0.5))
    return float(p), b, c


def wilcoxon_paired(ref, other):
    """Two-sided Wilcoxon signed-rank test over the pairs where both values are defined.
    Returns (p, n_pairs): no pair -> p = nan; all differences zero -> p = 1 (no evidence
    of a difference); else scipy's p (exact for small n without ties, else normal)."""
    if len(ref) != len(other):
        raise ValueError("wilcoxon: paired sequences differ in length")
    pairs = [(float(a), float(b)) for a, b in zip(ref, other)
             if a is not None and b is not None and not _isnan(a) and not _isnan(b)]
    n = len(pairs)
    if n == 0:
        return float("nan"), 0
    d = np.array([a - b for a, b in pairs])
    d = d[d != 0]  # Wilcoxon's own zero handling: zero differences carry no sign
    if d.size == 0:
        return 1.0, n
    # exact null distribution for up to 50 non-zero differences, normal approximation above
    res = sps.wilcoxon(d, alternative="two-sided", method="exact" if d.size <= 50 else "approx")
    return float(res.pvalue), n


def _isnan(v):
    try:
        return math.isnan(v)
    except TypeError:
        return False
