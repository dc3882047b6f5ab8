#include "analysis_commands.hpp"

#include <memory>

#include "compare_command.hpp"
#include "diff_command.hpp"

namespace formation {

std::function<int()> add_analysis_commands(CLI::App& app) {
  // Owned by the returned function: CLI11 writes the parsed values into them.
  auto compare = std::make_shared<CompareOptions>();
  auto diff = std::make_shared<DiffCommandOptions>();

  CLI::App* compare_cmd = app.add_subcommand(
      "compare",
      "the controllers of one result file side by side, and the SMPC-vs-MMPC verdict");
  compare_cmd->footer(
      "Rows: every metric of the controller groups (docs/result-format.md) and 'completed';\n"
      "columns: each controller and the ratio mmpc/smpc. Verdict: 'MMPC better' when\n"
      "MMPC's IAE is below (1 - tolerance) x SMPC's and it settles no later (never settled =\n"
      "later than any time); 'SMPC better' the mirror case; else 'no significant difference'.\n"
      "Exit codes: 0 success; 1 --expect not met; 2 not a formation-sim result file, or\n"
      "--expect given and no verdict possible (no smpc or mmpc group, a run incomplete).\n"
      "Monte Carlo files: paired statistics of mmpc - smpc per metric, and the verdict on IAE\n"
      "from the Wilcoxon p-value (--alpha) and the median relative difference (--tolerance).");
  compare_cmd->add_option("result", compare->result_path, "formation-sim result file (HDF5)")
      ->required();
  compare_cmd->add_option("--tolerance", compare->tolerance,
                          "relative IAE difference below which there is no winner")
      ->default_val(0.02);
  compare_cmd->add_option("--expect", compare->expect,
                          "exit 1 unless the verdict is 'MMPC better' (mmpc-better) or anything "
                          "but 'SMPC better' (no-worse)")
      ->check(CLI::IsMember({"mmpc-better", "no-worse"}));
  compare_cmd->add_option("--alpha", compare->alpha,
                          "Monte Carlo files: significance level of the Wilcoxon test")
      ->default_val(0.01)
      ->check(CLI::Range(0.0, 1.0));
  compare_cmd->add_flag("--json", compare->json,
                        "print controllers, metrics, ratios, verdict and tolerance as JSON "
                        "(NaN and infinity as null)");

  CLI::App* diff_cmd = app.add_subcommand(
      "diff", "regression check: a candidate result file against a baseline");
  diff_cmd->footer(
      "Equal means: every controller group of the baseline in the candidate (a group only in\n"
      "the candidate is reported as added, and is a regression only with --strict); the same\n"
      "datasets with the same shapes and\n"
      "units; every dataset value and every metric attribute (and 'completed') within\n"
      "|baseline - candidate| <= atol + rtol |baseline|, NaN equal to NaN. Not compared (not\n"
      "reproducible): datasets solver/solve_time_us, solver/qp_time_us and metrics\n"
      "solve_time_*_us, qp_time_*_us. Prints per controller the first differing dataset with\n"
      "its index, both values and the difference, and how many datasets differ.\n"
      "Exit codes: 0 equal within tolerance (groups may have been added); 1 regression (a\n"
      "group missing from the candidate, any value or layout difference, or with --strict an\n"
      "added group); 2 unusable input (missing file, not\n"
      "a formation-sim result file, bad tolerance).");
  diff_cmd->add_option("baseline", diff->baseline_path, "reference result file (HDF5)")
      ->required();
  diff_cmd->add_option("candidate", diff->candidate_path, "result file to check (HDF5)")
      ->required();
  diff_cmd->add_option("--rtol", diff->tolerances.rtol, "relative tolerance")
      ->default_val(diff->tolerances.rtol);
  diff_cmd->add_option("--atol", diff->tolerances.atol, "absolute tolerance, in each value's units")
      ->default_val(diff->tolerances.atol);
  diff_cmd->add_flag("--metrics-only", diff->tolerances.metrics_only,
                     "compare only the metric attributes of the controller groups");
  diff_cmd->add_flag("--strict", diff->tolerances.strict,
                     "a controller group only in the candidate is a regression too");

  return [=]() -> int {
    if (*compare_cmd) return compare_command(*compare);
    if (*diff_cmd) return diff_command(*diff);
    return -1;
  };
}

}  // namespace formation
