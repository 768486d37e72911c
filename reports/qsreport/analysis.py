"""The numbers behind the figures, computed here from the result files, independently of the
solver, so that a figure can check result.json rather than repeat it."""
import numpy as np
from scipy.special import betainc


# ---- Fig. 6: slice lines and their intersection -------------------------------------------

def slice_series(stress):
    """stress.csv columns -> list of (slice id, i sorted ascending, normalized sigma_zz, z_min,
    z_max, fitted mask in the same order or None where stress.csv has no `fitted` column),
    slices ordered bottom (lowest z) first."""
    out = []
    for k in np.unique(stress["slice"]):
        m = stress["slice"] == k
        order = np.argsort(stress["i"][m], kind="stable")
        fitted = stress["fitted"][m][order] == 1 if "fitted" in stress else None
        out.append((int(k), stress["i"][m][order], stress["sigma_zz_normalized"][m][order],
                    float(stress["z_min"][m][0]), float(stress["z_max"][m][0]), fitted))
    out.sort(key=lambda s: s[3])
    return out


def fit_line(x, y):
    """Least-squares y = a + b x; returns (a, b)."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if len(x) < 2 or np.ptp(x) == 0:
        raise ValueError("a line needs two distinct abscissae")
    A = np.column_stack([np.ones_like(x), x])
    (a, b), *_ = np.linalg.lstsq(A, y, rcond=None)
    return float(a), float(b)


def default_points_used(y):
    """Fallback when result.json gives no points_used: the leading run of points above 10 % of
    the first value (the linear, pre-boiling branch)."""
    y = np.asarray(y, float)
    n = 0
    while n < len(y) and y[n] >= 0.1 * y[0]:
        n += 1
    return max(n, 2)


def intersection(intercepts, slopes):
    """(i*, y*) minimizing sum_k (a_k + b_k i* - y*)^2, or None when the lines are parallel."""
    a = np.asarray(intercepts, float)
    b = np.asarray(slopes, float)
    if len(a) < 2:
        return None
    A = np.column_stack([b, -np.ones_like(b)])
    if np.linalg.matrix_rank(A) < 2:
        return None
    (i_star, y_star), *_ = np.linalg.lstsq(A, -a, rcond=None)
    return float(i_star), float(y_star)


def fit_slices(stress, slice_fits=None):
    """Fit every slice through the points stress.csv marks `fitted` (static and converged), or
    where that column is absent (older runs) through its first points_used points (from
    result.json's slice_fits where given, else default_points_used). Returns list of dicts and
    the intersection."""
    given = {int(f["slice"]): f for f in (slice_fits or []) if "slice" in f}
    fits = []
    for k, i, y, z0, z1, fitted in slice_series(stress):
        n = int(given[k]["points_used"]) if k in given and "points_used" in given[k] else None
        fallback = n is None and fitted is None
        if fitted is not None:
            mask = fitted
            n = int(mask.sum())
        else:
            if fallback:
                n = default_points_used(y)
            mask = np.arange(len(i)) < n
        a, b = fit_line(i[mask], y[mask])
        # `used: false` (the solver's rule: a slice nearly empty at rest) keeps it out of the
        # intersection, as in the solver; its line is still drawn.
        used = bool(given[k].get("used", True)) if k in given else True
        fits.append({"slice": k, "z_min": z0, "z_max": z1, "intercept": a, "slope": b,
                     "points_used": n, "fallback": fallback, "i": i, "y": y, "used": used, "mask": mask})
    inc = [f for f in fits if f["used"]]
    return fits, intersection([f["intercept"] for f in inc], [f["slope"] for f in inc])


# ---- column height (validation/quick_column_height.py) ------------------------------------

def height_fit(layers, gaps, fit_from=0):
    """Least squares gap = a + c / layers over the columns of at least `fit_from` layers: (a, c,
    columns fitted), a being the gap of an infinitely tall column; a and c are None with fewer
    than two distinct heights."""
    sel = [(n, g) for n, g in zip(layers, gaps) if n >= fit_from]
    x = np.array([1.0 / n for n, _ in sel])
    if len(np.unique(x)) < 2:
        return None, None, len(sel)
    a, c = fit_line(x, [g for _, g in sel])
    return a, c, len(sel)


# ---- Fig. 4b: grading curve ---------------------------------------------------------------

def beta_cdf(d, d_min, d_max, a, b):
    """Target cumulative fraction passing: regularized incomplete beta of the reduced diameter."""
    dr = np.clip((np.asarray(d, float) - d_min) / (d_max - d_min), 0.0, 1.0)
    return betainc(a, b, dr)


def grading_curve(d):
    """Cumulative volume fraction passing at each sorted diameter (a grain passes a sieve of
    its own size)."""
    d = np.sort(np.asarray(d, float))
    v = d ** 3
    return d, np.cumsum(v) / v.sum()


def ks_distance(d, law):
    """Largest gap between the sample's volume grading curve and the target (both sides of each
    step)."""
    ds, F = grading_curve(d)
    T = beta_cdf(ds, law["d_min"], law["d_max"], law["a"], law["b"])
    before = np.concatenate([[0.0], F[:-1]])
    return float(max(np.max(np.abs(F - T)), np.max(np.abs(before - T))))


# ---- Fig. 5: forces -----------------------------------------------------------------------

def total_over_weight(fz_over_weight, d):
    """Sum of grain forces over the sample's submerged weight. Grains share one density, so
    each submerged weight is proportional to d^3 and the ratio is the d^3-weighted mean."""
    v = np.asarray(d, float) ** 3
    return float(np.sum(np.asarray(fz_over_weight, float) * v) / np.sum(v))


# ---- validation ---------------------------------------------------------------------------

def observed_order(n, err):
    """Slope p of log|err| = c - p log n (error ~ n^-p); returns (p, c) or None."""
    n = np.asarray(n, float)
    e = np.abs(np.asarray(err, float))
    ok = (n > 0) & (e > 0)
    if ok.sum() < 2 or np.ptp(np.log(n[ok])) == 0:
        return None
    c, s = fit_line(np.log(n[ok]), np.log(e[ok]))
    return -s, c


def pareto_front(cost, err):
    """Indices of the points no other point beats in both wall time and error, by cost."""
    cost = np.asarray(cost, float)
    err = np.asarray(err, float)
    order = np.lexsort((err, cost))
    front, best = [], np.inf
    for j in order:
        if err[j] < best:
            front.append(int(j))
            best = err[j]
    return front


def parabola_walls(x, u):
    """Fit u = c0 + c1 x + c2 x^2; return the two zeros (walls) ascending, or None."""
    x = np.asarray(x, float)
    u = np.asarray(u, float)
    if len(x) < 3:
        return None
    c2, c1, c0 = np.polyfit(x, u, 2)
    disc = c1 * c1 - 4 * c2 * c0
    if c2 == 0 or disc <= 0:
        return None
    r = np.sort(np.roots([c2, c1, c0]).real)
    return float(r[0]), float(r[1])
