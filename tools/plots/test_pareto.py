"""The front and the speed-up of pareto.py on a synthetic sweep whose answer is known.

The ray march's measured points lie on t = 0.1 / e (1 ms at 10%, 100 ms at 0.1%), min-max's on
t = 0.02 / sqrt(e) (0.1 ms at 4%, 0.4 ms at 0.25%), each with dominated points around them.
Both are straight lines in log-log, so interpolating on the fronts is exact and the speed-up
is (0.1 / e) / (0.02 / sqrt(e)) = 5 / sqrt(e): 50x at 1%.

Run: python3 tools/plots/test_pareto.py (ctest: unit.pareto).
"""

import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pareto  # noqa: E402


def point(method, ms, error, exact=None, shadow=1024, knobs="steps"):
    return {"method": method, "knobs": knobs, "frame_ms": ms, "scatter_ms": ms,
            "error_same_map": error, "error_exact": error if exact is None else exact,
            "shadow_size": shadow}


RAYMARCH_FRONT = [(1.0, 0.1), (10.0, 0.01), (100.0, 0.001)]
MINMAX_FRONT = [(0.1, 0.04), (0.2, 0.01), (0.4, 0.0025)]


def synthetic():
    points = [point("raymarch", t, e) for t, e in RAYMARCH_FRONT]
    points[0]["knobs"] = "default+steps"
    points += [point("raymarch", 20.0, 0.05), point("raymarch", 5.0, 0.2),
               point("raymarch", 100.0, 0.002)]  # slower or worse than a front point
    points += [point("minmax", t, e) for t, e in MINMAX_FRONT]
    points[-1]["knobs"] = "default"
    points += [point("minmax", 0.3, 0.02), point("minmax", 0.15, 0.05)]
    return points


class FrontTest(unittest.TestCase):
    def test_front_keeps_exactly_the_undominated_points(self):
        points = synthetic()
        for method, expected in (("raymarch", RAYMARCH_FRONT), ("minmax", MINMAX_FRONT)):
            fr = pareto.front(pareto.candidates(points, method, "error_same_map"))
            self.assertEqual([(t, e) for t, e, _ in fr], expected, method)

    def test_equal_time_keeps_the_more_accurate_point(self):
        fr = pareto.front([point("raymarch", 1.0, 0.2), point("raymarch", 1.0, 0.1)])
        self.assertEqual([(t, e) for t, e, _ in fr], [(1.0, 0.1)])

    def test_same_map_error_ignores_other_shadow_maps(self):
        # A smaller map looks free against a reference on the same map: it must not enter.
        points = synthetic() + [point("raymarch", 0.5, 0.01, exact=0.5, shadow=256)]
        same = pareto.front(pareto.candidates(points, "raymarch", "error_same_map"))
        self.assertEqual([(t, e) for t, e, _ in same], RAYMARCH_FRONT)
        exact = pareto.front(pareto.candidates(points, "raymarch", "error_exact"), "error_exact")
        self.assertIn((0.5, 0.5), [(t, e) for t, e, _ in exact])


class SpeedupTest(unittest.TestCase):
    def setUp(self):
        points = synthetic()
        self.raymarch = pareto.front(pareto.candidates(points, "raymarch", "error_same_map"))
        self.minmax = pareto.front(pareto.candidates(points, "minmax", "error_same_map"))

    def test_time_at_interpolates_in_log_log(self):
        for e in (0.1, 0.05, 0.01, 0.003, 0.001):
            ms, bounded = pareto.time_at(self.raymarch, e)
            self.assertAlmostEqual(ms, 0.1 / e, places=9)
            self.assertFalse(bounded)

    def test_ratio_is_known_where_both_fronts_reach(self):
        curve = pareto.speedup(self.raymarch, self.minmax, pareto.targets(0.04, 0.0025, 17))
        self.assertEqual(len(curve), 17)
        for e, ratio, bound in curve:
            self.assertAlmostEqual(ratio, 5.0 / math.sqrt(e), delta=1e-9 * ratio)
            self.assertEqual(bound, "")
        self.assertAlmostEqual(pareto.ratio_at(self.raymarch, self.minmax, 0.01)[0], 50.0)

    def test_no_ratio_below_the_most_accurate_point(self):
        self.assertIsNone(pareto.time_at(self.minmax, 0.002))
        self.assertIsNone(pareto.ratio_at(self.raymarch, self.minmax, 0.002))
        # The ray march reaches 0.1%, min-max stops at 0.25%: the curve stops there.
        curve = pareto.speedup(self.raymarch, self.minmax, pareto.targets())
        self.assertAlmostEqual(min(e for e, _, _ in curve), 0.0025, delta=0.0003)

    def test_cheaper_than_the_cheapest_point_is_a_bound(self):
        # At 8% min-max's cheapest point (4%, 0.1 ms) already does: min-max may need less, so
        # the ratio is a lower bound.
        ratio, bound = pareto.ratio_at(self.raymarch, self.minmax, 0.08)
        self.assertEqual(bound, ">=")
        self.assertAlmostEqual(ratio, (0.1 / 0.08) / 0.1)
        # Swapped, the cheapest point is the slow method's: an upper bound.
        self.assertEqual(pareto.ratio_at(self.minmax, self.raymarch, 0.08)[1], "<=")

    def test_targets_span_ten_down_to_a_tenth_of_a_percent(self):
        t = pareto.targets()
        self.assertAlmostEqual(t[0], 0.1)
        self.assertAlmostEqual(t[-1], 0.001)
        self.assertTrue(all(a > b for a, b in zip(t, t[1:])))


class CsvTest(unittest.TestCase):
    def test_reads_the_sweep_columns(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "s.csv")
            with open(path, "w") as f:
                f.write("scene,light,method,knobs,path,shadow_size,steps,slices,error_same_map,"
                        "error_exact,frame_ms,scatter_ms\n"
                        "s,spot,raymarch,default,fragment,1024,256,,0.01,0.02,10.5,9\n")
            (row,) = pareto.read_points(path)
        self.assertEqual(row["method"], "raymarch")
        self.assertEqual(row["steps"], 256.0)
        self.assertIsNone(row["slices"])
        self.assertEqual(pareto.default_shadow_size([row], "raymarch"), 1024.0)


if __name__ == "__main__":
    unittest.main()
