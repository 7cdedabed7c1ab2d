"""The Python module against the command line and the files it writes.

Run by `make test` (ctest's python_bindings) with PYTHONPATH at build/python and STSOPT_CLI
naming the stsopt binary of the same build.
"""
import csv
import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import stsopt

CLI = os.environ["STSOPT_CLI"]
SOURCE_DIR = os.environ["STSOPT_SOURCE_DIR"]


def cli_solve(out_dir, *arguments):
    """`stsopt solve` into out_dir; its solution.json and trajectory.csv rows."""
    # Exit 4: converged but not verified, still written (README, exit codes).
    done = subprocess.run([CLI, "solve", *arguments, "--out", out_dir, "--no-figures",
                           "--quiet"], stderr=subprocess.DEVNULL)
    assert done.returncode in (0, 4), done.returncode
    with open(os.path.join(out_dir, "solution.json")) as f:
        solution = json.load(f)
    with open(os.path.join(out_dir, "trajectory.csv")) as f:
        rows = list(csv.DictReader(f))
    return solution, rows


class PaperSolve(unittest.TestCase):
    """The paper's single phase at alpha 0.5: the same solve as the CLI's, number for number."""

    @classmethod
    def setUpClass(cls):
        cls.scenario = stsopt.Scenario("paper")
        cls.solution = stsopt.solve(cls.scenario, 0.5, phases="spatial")
        cls.folder = tempfile.TemporaryDirectory()
        cls.cli, cls.cli_rows = cli_solve(os.path.join(cls.folder.name, "cli"), "paper",
                                          "--alpha", "0.5", "--phases", "spatial")

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def test_matches_the_command_line(self):
        s = self.solution
        self.assertEqual(self.cli["status"], "converged")
        self.assertLessEqual(abs(s.objective - self.cli["objective"]),
                             1e-12 * abs(self.cli["objective"]))
        self.assertLessEqual(abs(s.final_time - self.cli["final_time"]),
                             1e-12 * self.cli["final_time"])
        self.assertEqual(s.iterations, self.cli["iterations"])
        # The paper's objective at N 100, d 1 (README): a second, independent check.
        self.assertAlmostEqual(s.objective, 1.4738862, places=6)

    def test_the_arrays_are_trajectory_csvs_columns(self):
        arrays = self.solution.trajectory
        self.assertEqual(list(arrays), list(self.cli_rows[0]))
        points = len(self.cli_rows)
        for name, values in arrays.items():
            self.assertIsInstance(values, np.ndarray)
            self.assertEqual(values.shape, (points,), name)
            self.assertEqual(values.dtype, np.float64, name)
            cli_values = np.array([float(row[name]) for row in self.cli_rows])
            np.testing.assert_allclose(values, cli_values, rtol=1e-12, atol=1e-12, err_msg=name)

    def test_the_arrays_are_in_si(self):
        a = self.solution.trajectory
        paper = self.scenario.to_dict()
        # x_p in m from start.x to end.x, t in s from 0 to t_f, and time only grows.
        self.assertAlmostEqual(a["x_p"][0], paper["start"]["x"], places=9)
        self.assertAlmostEqual(a["x_p"][-1], paper["end"]["x"], places=9)
        self.assertEqual(a["t"][0], 0.0)
        self.assertAlmostEqual(a["t"][-1], self.solution.final_time, places=9)
        self.assertTrue(np.all(np.diff(a["t"]) >= 0))
        # The energies in J: the last point's E_T + E_H is what the drives drew.
        self.assertAlmostEqual(a["E_T"][-1] + a["E_H"][-1], self.solution.energy, places=9)
        # P_T = F_T * dx_T/dt, in W from N and m/s.
        np.testing.assert_allclose(a["P_T"], a["F_T"] * a["trolley_speed"], rtol=1e-9,
                                   atol=1e-12)

    def test_every_summary_number_and_the_verdict(self):
        d = self.solution.to_dict()
        self.assertEqual(d["objective"], self.solution.objective)
        self.assertEqual(d["verification"]["verified"], self.cli["verification"]["verified"])
        self.assertEqual(self.solution.verified, self.cli["verification"]["verified"])
        again = stsopt.verify(self.solution)
        self.assertEqual(again["verified"], self.solution.verified)
        self.assertIn("objective", self.solution.report())


class BadInput(unittest.TestCase):
    def test_a_bad_field_raises_value_error_naming_it(self):
        paper = stsopt.Scenario("paper").to_dict()
        paper["limits"]["sway_angle"] = -0.1
        with self.assertRaisesRegex(ValueError, "limits.sway_angle"):
            stsopt.Scenario(paper)

    def test_a_missing_file_and_a_bad_option_raise_value_error(self):
        with self.assertRaisesRegex(ValueError, "no-such-file.json"):
            stsopt.Scenario("no-such-file.json")
        paper = stsopt.Scenario("paper")
        with self.assertRaisesRegex(ValueError, "discretization.intervals"):
            stsopt.solve(paper, intervals=1, phases="spatial")
        with self.assertRaisesRegex(ValueError, "alpha"):
            stsopt.solve(paper, 1.5)
        with self.assertRaisesRegex(ValueError, "backend"):
            stsopt.solve(paper, backend="ma57")
        with self.assertRaises(TypeError):
            stsopt.solve(paper, intervalls=20)

    def test_a_solve_that_does_not_converge_raises_solve_error(self):
        with self.assertRaisesRegex(stsopt.SolveError, "iteration_limit"):
            stsopt.solve(stsopt.Scenario("paper"), 0.5, phases="spatial", verify=False,
                         ipopt_options={"max_iter": 3})


class Pareto(unittest.TestCase):
    def test_points_match_the_command_lines_sweep(self):
        arguments = ["--phases", "spatial", "--intervals", "20"]
        points = stsopt.pareto(stsopt.Scenario("paper"), [0.3, 0.5, 0.7], phases="spatial",
                               intervals=20, verify=False)
        self.assertEqual([p["alpha"] for p in points], [0.3, 0.5, 0.7])
        with tempfile.TemporaryDirectory() as folder:
            subprocess.run([CLI, "pareto", "paper", "--alphas", "0.3,0.5,0.7", *arguments,
                            "--no-verify", "--no-figures", "--quiet", "--out", folder],
                           check=True)
            with open(os.path.join(folder, "pareto.csv")) as f:
                cli = list(csv.DictReader(f))
        self.assertEqual(len(cli), len(points))
        for point, row in zip(points, cli):
            self.assertTrue(point["converged"], point.get("message"))
            self.assertEqual(row["status"], "converged")
            self.assertEqual(point["iterations"], int(row["iterations"]))
            self.assertLessEqual(abs(point["final_time"] - float(row["final_time"])),
                                 1e-12 * point["final_time"])
            self.assertTrue(math.isclose(point["energy_total"],
                                         point["energy_trolley"] + point["energy_hoist"]))


if __name__ == "__main__":
    unittest.main()
