#!/usr/bin/python3
"""The YAML reading behind scripts/plot.py: formation_sim's reader of the resolved scenario
(PyYAML, with YAML 1.2 floats) against hand-written expected values, and plot.scenario_settings
and plot.follower_settings on the parsed scenarios.
Usage: test_plot_yaml.py PATH/TO/plot.py"""
import importlib.util
import sys
import unittest

PLOT_PATH = sys.argv.pop(1)
spec = importlib.util.spec_from_file_location("plot", PLOT_PATH)
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)
plot.reader()   # formation_sim: ../python beside the script, put on sys.path by the launcher
from formation_sim import _scenario  # noqa: E402

# As formation-sim's resolved-YAML printer writes it (flow lists), plus distractors: the same
# key names in other sections, comments, quoted strings with '#' and ':'.
RESOLVED = """name: paper_turn
description: "Leader: 20 s straight # not a comment"
duration: 20
leader:
  position: [0, 0]
  speed: 40
  path:
    - {duration: 20, turn_rate: 0}
follower:
  relative: [-100, -100]
  speed: 40   # follower speed, not a limit
formation:
  target: [-50, -50]
limits:
  speed: [35, 45]      # m/s
  turn_rate: [-0.1, 0.1]
  speed_step: 0.5
metrics:
  settle_tolerance: 2.5
controllers: [smpc, mmpc]
"""

# Block lists and another indentation width.
BLOCK = """limits:
    turn_rate:
      - -0.25
      - 0.2
    speed:
      - 30
      - 50
formation:
    target: [10.5, -3]
"""


# A `followers:` list in block and flow style, with per-follower limits.
FOLLOWERS = """followers:
  - name: f1
    relative: [-100, -100]
    target: [-50, -50]
  - {name: wing_2, relative: [-100, 100], limits: {speed: [30, 50]}}
events:
  - time: 10
    follower: f1
    target: [-40, -60]
"""


class ScenarioReader(unittest.TestCase):
    def test_flow_lists_and_scalars(self):
        doc = _scenario.parse(RESOLVED, "t")
        self.assertEqual(doc["limits"]["speed"], [35, 45])
        self.assertEqual(doc["limits"]["turn_rate"], [-0.1, 0.1])
        self.assertEqual(doc["formation"]["target"], [-50, -50])
        self.assertEqual(doc["metrics"]["settle_tolerance"], 2.5)
        self.assertEqual(doc["follower"]["speed"], 40)
        self.assertEqual(doc["description"], "Leader: 20 s straight # not a comment")
        self.assertEqual(doc["leader"]["path"], [{"duration": 20, "turn_rate": 0}])
        self.assertEqual(doc["controllers"], ["smpc", "mmpc"])
        self.assertNotIn("speed", doc["metrics"])

    def test_block_lists(self):
        doc = _scenario.parse(BLOCK, "t")
        self.assertEqual(doc["limits"]["speed"], [30, 50])
        self.assertEqual(doc["limits"]["turn_rate"], [-0.25, 0.2])
        self.assertEqual(doc["formation"]["target"], [10.5, -3.0])

    def test_yaml_12_floats(self):
        # PyYAML's YAML 1.1 rules read 1e-10 as a string; formation-sim writes YAML 1.2.
        doc = _scenario.parse("mpc: {nmpc_tolerance: 1e-10, x: 2E+3, y: .5}\n", "t")
        self.assertEqual(doc["mpc"], {"nmpc_tolerance": 1e-10, "x": 2000.0, "y": 0.5})

    def test_not_a_map(self):
        with self.assertRaisesRegex(ValueError, r"^t: root attribute resolved_yaml is not a "
                                                r"YAML map \(found list\)"):
            _scenario.parse("- a\n- b\n", "t")
        with self.assertRaisesRegex(ValueError, r"^t: root attribute resolved_yaml is not "
                                                r"readable YAML"):
            _scenario.parse("a: [1, 2\n", "t")

    def test_settings(self):
        expected = {"speed_limits_mps": (35.0, 45.0), "turn_rate_limits_radps": (-0.1, 0.1),
                    "target_m": (-50.0, -50.0), "settle_tolerance_m": 2.5}
        self.assertEqual(plot.scenario_settings(_scenario.parse(RESOLVED, "t")), expected)

    def test_follower_settings(self):
        doc = _scenario.parse(FOLLOWERS, "t")
        settings = {"speed_limits_mps": (35.0, 45.0), "turn_rate_limits_radps": (-0.1, 0.1),
                    "target_m": None}
        got = plot.follower_settings(doc, ["f1", "wing_2"], settings)
        self.assertEqual(got["f1"], {"target_m": (-50.0, -50.0), "speed_limits_mps": (35.0, 45.0),
                                     "turn_rate_limits_radps": (-0.1, 0.1)})
        self.assertEqual(got["wing_2"], {"target_m": None, "speed_limits_mps": (30.0, 50.0),
                                         "turn_rate_limits_radps": (-0.1, 0.1)})

    def test_bad_limits_are_input_errors(self):
        doc = _scenario.parse(RESOLVED.replace("speed: [35, 45]", "speed: [35]"), "t")
        with self.assertRaisesRegex(plot.InputError, r"limits\.speed: expected a pair"):
            plot.scenario_settings(doc)


if __name__ == "__main__":
    unittest.main()
