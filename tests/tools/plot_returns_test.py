#!/usr/bin/python3
"""tools/plot.py's returns reader, numeric tables, curve cache and smoothing, which
tools/report shares: the fast CSV path gives the line-by-line parser's array, every
fault still names its file and line, a point's curve is computed once and cannot be
changed by a caller, and the vectorised moving average equals the textbook loop.
Usage: plot_returns_test.py SOURCE_DIR"""
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(sys.argv.pop(1), "tools"))
import plot  # noqa: E402


def write(folder, text):
    path = os.path.join(folder, "returns.csv")
    with open(path, "w") as f:
        f.write(text)
    return path


def naive_smooth(returns, window):
    out = np.empty_like(returns)
    for e in range(returns.shape[1]):
        lo = max(0, e - window + 1)
        out[:, e] = returns[:, lo:e + 1].sum(axis=1) / (e - lo + 1)
    return out


class ReadReturns(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.addCleanup(self.folder.cleanup)

    def error_of(self, text):
        path = write(self.folder.name, text)
        with self.assertRaises(plot.PlotError) as caught:
            plot.read_returns(path)
        return str(caught.exception).replace(path, "returns.csv")

    def test_fast_path_equals_the_line_by_line_parser(self):
        rng = np.random.default_rng(7)
        values = rng.normal(-1, 0.5, (5, 40))
        text = "agent," + ",".join(str(e) for e in range(1, 41)) + "\n" + "".join(
            f"{a}," + ",".join(repr(float(v)) for v in row) + "\n" for a, row in enumerate(values))
        path = write(self.folder.name, text)
        self.assertIsNotNone(plot._parse_returns_csv(text))
        fast = plot.read_returns(path)
        slow = plot._parse_returns_csv_line_by_line(path, text)
        self.assertEqual(fast.dtype, np.float64)
        self.assertEqual(fast.shape, (5, 40))
        np.testing.assert_array_equal(fast, slow)
        np.testing.assert_array_equal(fast, values)  # 17 digits: every value exact

    def test_one_agent_and_one_episode_stay_a_matrix(self):
        self.assertEqual(plot.read_returns(write(self.folder.name, "agent,1\n0,-2.5\n")).shape, (1, 1))
        self.assertEqual(plot.read_returns(write(self.folder.name, "agent,1,2\n0,1,2\n")).shape, (1, 2))

    def test_windows_line_ends_are_read(self):
        returns = plot.read_returns(write(self.folder.name, "agent,1,2\r\n0,1,2\r\n1,3,4\r\n"))
        np.testing.assert_array_equal(returns, [[1, 2], [3, 4]])

    def test_faults_name_the_file_and_line(self):
        self.assertEqual(self.error_of("agent,1,2\n"), "returns.csv: no agents")
        self.assertEqual(self.error_of("episode,1,2\n0,1,2\n"),
                         "returns.csv:1: expected a header 'agent,1,2,...'")
        self.assertEqual(self.error_of("agent,1,2\n0,1,2\n1,1\n"),
                         "returns.csv:3: 2 fields, the header has 3")
        self.assertEqual(self.error_of("agent,1,2\n0,1,2\n\n1,1,2\n"),
                         "returns.csv:3: 0 fields, the header has 3")
        self.assertIn("returns.csv:2: could not convert string to float: 'x'",
                      self.error_of("agent,1,2\n0,1,x\n"))
        self.assertEqual(self.error_of("agent,1,2\n0,1,2\n1,nan,2\n"),
                         "returns.csv:3: a value is not finite")
        self.assertEqual(self.error_of("agent,1,2\n0,inf,2\n"), "returns.csv:2: a value is not finite")


class NumericTable(unittest.TestCase):
    def test_reads_from_the_first_column_asked(self):
        lines = ["a,b,c", "1,2,3", "4,5,6"]
        np.testing.assert_array_equal(plot.numeric_table(lines), [[1, 2, 3], [4, 5, 6]])
        np.testing.assert_array_equal(plot.numeric_table(lines, first_column=2), [[3], [6]])

    def test_anything_off_is_none_for_the_line_by_line_parser(self):
        for lines in (["a,b"], ["a,b", "1,2", "3"], ["a,b", "1,2,3"], ["a,b", "1,x"],
                      ["a,b", "1,nan"], ["a,b", "1,-inf"], ["a,b", ""], ["a", "1"]):
            self.assertIsNone(plot.numeric_table(lines, first_column=1), lines)


class PointCurve(unittest.TestCase):
    def test_computed_once_read_only_and_equal_to_curve(self):
        with tempfile.TemporaryDirectory() as folder:
            path = write(folder, "agent,1,2,3\n0,1,2,3\n1,3,2,1\n")
            first = plot.point_curve(path, 2)
            self.assertEqual(first[3], 2)
            for got, expected in zip(first[:3], plot.curve(plot.read_returns(path), 2)):
                np.testing.assert_array_equal(got, expected)
                self.assertFalse(got.flags.writeable)
            os.remove(path)  # a second call for the same file and window reads nothing
            self.assertIs(plot.point_curve(path, 2), first)
            with self.assertRaises(plot.PlotError):
                plot.point_curve(path, 3)


class Smooth(unittest.TestCase):
    def test_equals_the_loop_for_every_window(self):
        returns = np.random.default_rng(3).normal(0, 1, (4, 25))
        for window in (1, 2, 10, 25, 40):
            np.testing.assert_allclose(plot.smooth(returns, window), naive_smooth(returns, window),
                                       rtol=0, atol=1e-12)

    def test_the_first_episodes_average_what_there_is(self):
        smoothed = plot.smooth(np.array([[2.0, 4.0, 6.0, 8.0]]), 3)
        np.testing.assert_array_equal(smoothed, [[2.0, 3.0, 4.0, 6.0]])


if __name__ == "__main__":
    unittest.main(verbosity=1)
