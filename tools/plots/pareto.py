"""Pareto fronts of error against time, and the speed-up of one method over another at equal
error, from the CSV files of `volshadow-bench sweep` (docs/accuracy-vs-time.md).

Pure Python (no numpy, no matplotlib) so that its test runs anywhere; plot_fronts.py draws.
"""

import csv
import math

METHODS = ("minmax", "raymarch", "incremental")
# The error columns of a sweep's CSV: against the reference on the point's own shadow map
# (the integration error alone) and against the reference with exact visibility.
ERRORS = ("error_same_map", "error_exact")
TIMES = ("frame_ms", "scatter_ms")

_NUMBERS = {
    "shadow_size", "steps", "slices", "columns", "terms", "svd_grid", "epipole_angle",
    "sample_spacing", "error_same_map", "error_exact", "frame_ms", "scatter_ms", "cpu_ms", "svd_terms_used",
    "marched_pixels", "bound_hits", "seconds",
}


def read_points(path):
    """The rows of a sweep CSV as dicts, numeric columns as floats (None where empty)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for key in _NUMBERS & row.keys():
            row[key] = float(row[key]) if row[key] != "" else None
        # Sweeps written before epipolar sampling walked every pixel.
        row.setdefault("sample_spacing", 0.0)
    return rows


def default_shadow_size(points, method):
    """The shadow size of `method`'s default point (knobs "default..."), or None."""
    for p in points:
        if p["method"] == method and p["knobs"].split("+")[0] == "default":
            return p["shadow_size"]
    return None


SETTINGS = ("method", "path", "shadow_size", "steps", "slices", "columns", "terms", "svd_grid",
            "epipole_angle", "sample_spacing")


def same_settings(points, point):
    """The point of `points` with `point`'s settings (every column SETTINGS names), or None."""
    for p in points:
        if all(p.get(k) == point.get(k) for k in SETTINGS):
            return p
    return None


def candidates(points, method, error_key):
    """The points of `method` that the metric can rank. The same-map error cannot see the
    shadow map's resolution (the reference shares the map), so a smaller map would look free:
    for it, only the points on the method's default map take part."""
    chosen = [p for p in points if p["method"] == method]
    if error_key == "error_same_map":
        size = default_shadow_size(points, method)
        if size is not None:
            chosen = [p for p in chosen if p["shadow_size"] == size]
    return chosen


def front(points, error_key="error_same_map", time_key="frame_ms"):
    """The Pareto front: the points no other point beats on both error and time, cheapest
    first (time increasing, error strictly decreasing). Each entry is (ms, error, point)."""
    ranked = sorted(
        (p for p in points if p[error_key] is not None and p[time_key] is not None),
        key=lambda p: (p[time_key], p[error_key]))
    out = []
    for p in ranked:
        if not out or p[error_key] < out[-1][1]:
            out.append((p[time_key], p[error_key], p))
    return out


# A target within this relative distance of a front point's error is that error (log-spaced
# targets land on round numbers only to rounding).
_ROUNDING = 1e-9


def _log(x):
    return math.log(max(x, 1e-300))


def time_at(fr, target):
    """What the front `fr` needs to reach error <= target: (ms, bounded), or None when its most
    accurate point does not reach it. Between two front points the time is interpolated
    linearly in log(ms) against log(error). Where even the cheapest point reaches the target,
    the answer is that point's ms with bounded=True: the method needs at most that much (the
    sweep measured nothing cheaper)."""
    if not fr or target < fr[-1][1] * (1.0 - _ROUNDING):
        return None
    if target > fr[0][1] * (1.0 + _ROUNDING) or len(fr) == 1:
        return fr[0][0], target > fr[0][1] * (1.0 + _ROUNDING)
    target = min(max(target, fr[-1][1]), fr[0][1])
    for (t0, e0, _), (t1, e1, _) in zip(fr, fr[1:]):
        if e1 <= target <= e0:
            if e0 == e1:
                return t1, False
            w = (_log(target) - _log(e0)) / (_log(e1) - _log(e0))
            return math.exp(_log(t0) + w * (_log(t1) - _log(t0))), False
    return None  # not reached: the loop covers [fr[-1].error, fr[0].error]


def targets(high=0.10, low=0.001, count=41):
    """Error targets from `high` down to `low`, evenly spaced in log."""
    return [math.exp(_log(high) + (_log(low) - _log(high)) * i / (count - 1))
            for i in range(count)]


def speedup(slow, fast, target_list):
    """The speed-up of front `fast` over front `slow` at equal error: for each target that both
    reach, (target, slow_ms / fast_ms, bound). bound is "" where both times are interpolated on
    their fronts; ">=" where `fast` was taken at its cheapest measured point (it may need less,
    so the speed-up is at least this), "<=" where `slow` was, "?" where both were."""
    out = []
    for e in target_list:
        a, b = time_at(slow, e), time_at(fast, e)
        if a is not None and b is not None:
            bound = {(False, False): "", (False, True): ">=", (True, False): "<=",
                     (True, True): "?"}[(a[1], b[1])]
            out.append((e, a[0] / b[0], bound))
    return out


def ratio_at(slow, fast, target):
    """The speed-up of front `fast` over `slow` at one error target: (ratio, bound) as in
    speedup(), or None where either does not reach it."""
    curve = speedup(slow, fast, [target])
    return (curve[0][1], curve[0][2]) if curve else None
