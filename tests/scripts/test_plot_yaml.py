#!/usr/bin/python3
"""The YAML reading of scripts/plot.py: its fallback reader (used when python3-yaml is missing)
against hand-written expected values and against PyYAML on the same documents, and
scenario_settings with PyYAML hidden giving the same settings as with it.
Usage: test_plot_yaml.py PATH/TO/plot.py"""
import importlib.util
import sys
import unittest

PLOT_PATH = sys.argv.pop(1)
spec = importlib.util.spec_from_file_location("plot", PLOT_PATH)
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)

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


class FallbackReader(unittest.TestCase):
    def test_flow_lists_and_scalars(self):
        look = plot.fallback_yaml_lookup
        self.assertEqual(look(RESOLVED, ("limits", "speed")), [35.0, 45.0])
        self.assertEqual(look(RESOLVED, ("limits", "turn_rate")), [-0.1, 0.1])
        self.assertEqual(look(RESOLVED, ("formation", "target")), [-50.0, -50.0])
        self.assertEqual(look(RESOLVED, ("metrics", "settle_tolerance")), 2.5)
        self.assertEqual(look(RESOLVED, ("follower", "speed")), 40.0)
        self.assertIsNone(look(RESOLVED, ("metrics", "speed")))
        self.assertIsNone(look(RESOLVED, ("nosuch", "speed")))

    def test_block_lists(self):
        look = plot.fallback_yaml_lookup
        self.assertEqual(look(BLOCK, ("limits", "speed")), [30.0, 50.0])
        self.assertEqual(look(BLOCK, ("limits", "turn_rate")), [-0.25, 0.2])
        self.assertEqual(look(BLOCK, ("formation", "target")), [10.5, -3.0])

    def test_agrees_with_pyyaml(self):
        try:
            import yaml
        except ImportError:
            self.skipTest("python3-yaml not installed")
        for text in (RESOLVED, BLOCK):
            doc = yaml.safe_load(text)
            for section, node in doc.items():
                if not isinstance(node, dict):
                    continue
                for key, value in node.items():
                    if isinstance(value, (int, float)) or (
                            isinstance(value, list)
                            and all(isinstance(v, (int, float)) for v in value)):
                        expected = ([float(v) for v in value] if isinstance(value, list)
                                    else float(value))
                        self.assertEqual(plot.fallback_yaml_lookup(text, (section, key)),
                                         expected, f"{section}.{key}")

    def test_settings_without_pyyaml(self):
        expected = {"speed_limits_mps": (35.0, 45.0), "turn_rate_limits_radps": (-0.1, 0.1),
                    "target_m": (-50.0, -50.0), "settle_tolerance_m": 2.5}
        saved = sys.modules.get("yaml")
        sys.modules["yaml"] = None   # makes `import yaml` raise ImportError
        try:
            self.assertEqual(plot.scenario_settings(RESOLVED), expected)
        finally:
            if saved is None:
                del sys.modules["yaml"]
            else:
                sys.modules["yaml"] = saved
        try:
            import yaml  # noqa: F401
            self.assertEqual(plot.scenario_settings(RESOLVED), expected)
        except ImportError:
            pass

    def test_bad_limits_are_input_errors(self):
        with self.assertRaisesRegex(plot.InputError, r"limits\.speed: expected a pair"):
            plot.scenario_settings(RESOLVED.replace("speed: [35, 45]", "speed: [35]"))

    def test_controller_order(self):
        self.assertEqual(plot.controller_order(RESOLVED), ["smpc", "mmpc"])
        self.assertEqual(plot.controller_order("controllers:\n  - mmpc\n  - smpc\n"),
                         ["mmpc", "smpc"])


if __name__ == "__main__":
    unittest.main()
