#!/usr/bin/python3
"""The moorfarm Python package (src/python) against the command line and the C interface.

    PYTHONPATH=build/python tests/python/test_module.py SOURCE_DIR BUILD_DIR

Each check compares with what another path through the engine gives for the same farm, or
with a validated number, so a package that loads but computes or reports wrongly fails.
"""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import moorfarm

SRC, BUILD = sys.argv[1], sys.argv[2]
OC4 = os.path.join(SRC, "farm", "oc4_semi.yaml")
CLI = os.path.join(BUILD, "src", "moorfarm")


class Package(unittest.TestCase):
    def test_statics_gives_the_validated_fairlead_tension(self):
        # tests/README.md, "Validation": the OC4 fairlead at rest with 20 segments, 1.1038 MN (the elastic
        # catenary 1.1054 MN); 1e-4: the number is given to 5 digits.
        eq = moorfarm.statics(OC4)
        self.assertTrue(eq["converged"])
        self.assertEqual(eq["tension"].shape, (len(eq["lines"]), 2))
        for k, name in enumerate(eq["lines"]):
            self.assertAlmostEqual(eq["tension"][k, 1] / 1.1038e6, 1.0, delta=1e-4, msg=name)

    def test_run_with_overrides_writes_what_the_command_line_writes(self):
        with tempfile.TemporaryDirectory() as d:
            over = {"solver.duration": 4.0, "output.interval": 0.5,
                    "templates.oc4.motion": {"type": "harmonic", "amplitude": [2, 0, 0, 0, 0, 0], "period": [20, 0, 0, 0, 0, 0]}}
            r = moorfarm.run(OC4, os.path.join(d, "py.h5"), overrides=over)
            with r:
                t, tension, names = r.line_tension()
                units = r.dataset("/lines/tension_a")[1]
                status = r.attributes["status"]
            sets = []
            for k, v in over.items():
                sets += ["--set", f"{k}={v}" if not isinstance(v, dict) else
                         f"{k}={{type: harmonic, amplitude: [2, 0, 0, 0, 0, 0], period: [20, 0, 0, 0, 0, 0]}}"]
            subprocess.run([CLI, "run", OC4, "-o", os.path.join(d, "cli.h5"), "-q"] + sets, check=True, capture_output=True)
            with moorfarm.open_results(os.path.join(d, "cli.h5")) as c:
                t2, tension2, names2 = c.line_tension()
        self.assertEqual(status, "complete")
        self.assertEqual(units, "N")
        self.assertEqual(len(t), 9)  # 0 .. 4 s every 0.5 s
        self.assertEqual(names, names2)
        np.testing.assert_array_equal(tension, tension2)  # the same engine: to the bit

    def test_bad_input_names_file_line_and_key(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaises(moorfarm.InputError) as e:
                moorfarm.run(OC4, os.path.join(d, "x.h5"), overrides={"solver.dtt": 1})
        self.assertIsInstance(e.exception, ValueError)
        self.assertIn("solver.dtt", str(e.exception))
        self.assertIn("unknown key 'dtt'", str(e.exception))
        with self.assertRaises(moorfarm.ResultError):
            moorfarm.open_results(os.path.join(SRC, "README.md"))

    def test_coupling_gives_what_the_c_interface_gives(self):
        # src/app/coupling_example.c through the C interface prints the surge force every 10 s
        # of a 4 m, 60 s surge; the same motion through the Python class, the same numbers.
        example = subprocess.run([os.path.join(BUILD, "src", "moorfarm_coupling_example"), OC4], check=True,
                                 capture_output=True, text=True).stdout.split("\n")
        expected = [line.split() for line in example if line and not line.startswith("#")]
        c = moorfarm.Coupling(OC4)
        self.assertEqual(c.platforms, ["T1"])
        pose = np.zeros((1, 6))
        c.init(pose)
        got = []
        for i in range(1, 1201):
            pose[0, 0] = 4.0 * np.sin(2.0 * np.pi * i * 0.1 / 60.0)
            c.step(pose, 0.1)
            if i % 100 == 0:
                got.append([f"{c.time:.1f}", f"{pose[0, 0]:.4f}", f"{c.loads()[0, 0]:.1f}"])
        self.assertEqual(got, expected)
        self.assertEqual(c.line_tensions()["tension"].shape, (3, 2))
        with self.assertRaises(ValueError):
            c.step(np.zeros(5), 0.1)  # 6 per platform


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
