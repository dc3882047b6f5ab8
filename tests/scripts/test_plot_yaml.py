#!/usr/bin/python3
"""The YAML reading behind scripts/plot.py: formation_sim's fallback reader (used when
python3-yaml is missing) against hand-written expected values and against PyYAML on the same
documents, and plot.scenario_settings on the parsed scenario with PyYAML hidden giving the same
settings as with it.
Usage: test_plot_yaml.py PATH/TO/plot.py"""
import importlib.util
import sys
import unittest

PLOT_PATH = sys.argv.pop(1)
spec = importlib.util.spec_from_file_location("plot", PLOT_PATH)
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)
plot.reader()   # puts formation_sim (../python beside the script) on sys.path
from formation_sim import _scenario, _yaml_fallback  # noqa: E402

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


class FallbackReader(unittest.TestCase):
    def test_flow_lists_and_scalars(self):
        doc = _yaml_fallback.parse_document(RESOLVED)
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
        doc = _yaml_fallback.parse_document(BLOCK)
        self.assertEqual(doc["limits"]["speed"], [30, 50])
        self.assertEqual(doc["limits"]["turn_rate"], [-0.25, 0.2])
        self.assertEqual(doc["formation"]["target"], [10.5, -3.0])

    def test_agrees_with_pyyaml(self):
        try:
            import yaml  # noqa: F401
        except ImportError:
            self.skipTest("python3-yaml not installed")
        for text in (RESOLVED, BLOCK, FOLLOWERS):
            self.assertEqual(_yaml_fallback.parse_document(text), _scenario.parse(text, "t"))

    def test_settings_without_pyyaml(self):
        expected = {"speed_limits_mps": (35.0, 45.0), "turn_rate_limits_radps": (-0.1, 0.1),
                    "target_m": (-50.0, -50.0), "settle_tolerance_m": 2.5}
        saved = sys.modules.get("yaml")
        sys.modules["yaml"] = None   # makes `import yaml` raise ImportError
        try:
            self.assertEqual(plot.scenario_settings(_scenario.parse(RESOLVED, "t")), expected)
        finally:
            if saved is None:
                del sys.modules["yaml"]
            else:
                sys.modules["yaml"] = saved
        self.assertEqual(plot.scenario_settings(_scenario.parse(RESOLVED, "t")), expected)

    def test_bad_limits_are_input_errors(self):
        doc = _scenario.parse(RESOLVED.replace("speed: [35, 45]", "speed: [35]"), "t")
        with self.assertRaisesRegex(plot.InputError, r"limits\.speed: expected a pair"):
            plot.scenario_settings(doc)


if __name__ == "__main__":
    unittest.main()
