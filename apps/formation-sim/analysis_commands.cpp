#include "analysis_commands.hpp"

#include <memory>

#include "compare_command.hpp"
#include "diff_command.hpp"

namespace formation {
namespace {

CLI::App* add_compare_command(CLI::App& app, CompareOptions* compare) {
  CLI::App* compare_cmd = app.add_subcommand(
      "compare",
      "the controllers of one result file side by side, and the verdict of each tested pair");
  compare_cmd->footer(
      "Pairs: mmpc against smpc by default; --pair A,B (repeatable) tests A against B,\n"
      "--baseline B every other controller against B.\n"
      "Single-run files: rows are every metric of the controller groups and 'completed';\n"
      "columns each controller and the ratio mmpc/smpc. One run is one draw of the noise, not a\n"
      "test: 'A better in this run' when A's IAE is below (1 - tolerance) x B's and A settles\n"
      "no later (never settled = later than any time); 'B better in this run' the mirror case;\n"
      "else 'no winner in this run'. Fly paired runs (run --runs R) for a test.\n"
      "Monte Carlo files: paired statistics of A - B per metric; the verdict on IAE from the\n"
      "relative differences r = (A - B) / B: 'A better' (B better) when a one-sided Wilcoxon test\n"
      "finds r beyond -tolerance (+tolerance), 'equivalent within +-tolerance' when two one-\n"
      "sided tests (TOST) find it inside, else 'inconclusive' with roughly the runs that would\n"
      "decide it; the two-sided Wilcoxon p of the direction is always stated. Settling: the runs\n"
      "where only one of the two settles, McNemar's exact test. With several pairs every\n"
      "p-value is Holm-adjusted across them (docs/monte-carlo.md).\n"
      "Exit codes: 0 success; 1 --expect not met (on the first pair); 2 not a formation-sim\n"
      "result file, an unknown controller in --pair or --baseline, or --expect given and no\n"
      "verdict possible (no such group, a run incomplete).");
  compare_cmd->add_option("result", compare->result_path, "formation-sim result file (HDF5)")
      ->required();
  compare_cmd->add_option("--tolerance", compare->tolerance,
                          "relative IAE difference that matters (practical tolerance)")
      ->default_val(0.02);
  compare_cmd->add_option("--expect", compare->expect,
                          "first pair: exit 1 unless the verdict is 'A better' (mmpc-better) or "
                          "anything but 'B better' (no-worse)")
      ->check(CLI::IsMember({"mmpc-better", "no-worse"}));
  compare_cmd->add_option("--alpha", compare->alpha,
                          "Monte Carlo files: significance level of every test")
      ->default_val(0.01)
      ->check(CLI::Range(0.0, 0.5));
  compare_cmd->add_option("--pair", compare->pairs,
                          "A,B: test controller A against B (repeatable; default mmpc,smpc)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  compare_cmd->add_option("--baseline", compare->baseline,
                          "test every other controller of the file against this one");
  compare_cmd->add_flag("--json", compare->json,
                        "print controllers, metrics, every pair's verdict and tolerance as JSON "
                        "(NaN and infinity as null)");
  return compare_cmd;
}

CLI::App* add_diff_command(CLI::App& app, DiffCommandOptions* diff) {
  CLI::App* diff_cmd = app.add_subcommand(
      "diff", "regression check: a candidate result file against a baseline");
  diff_cmd->footer(
      "Equal means: every controller group and metric of the baseline in the candidate (a group\n"
      "or a metric only in the candidate is reported as added, and is a regression only with\n"
      "--strict); the same datasets with the same shapes and\n"
      "units; every dataset value and every metric attribute (and 'completed') within\n"
      "|baseline - candidate| <= atol + rtol |baseline|, NaN equal to NaN. Not compared (not\n"
      "reproducible): datasets solver/solve_time_us, solver/qp_time_us and metrics\n"
      "solve_time_*_us, qp_time_*_us. Prints per controller the first differing dataset with\n"
      "its index, both values and the difference, and how many datasets differ.\n"
      "Exit codes: 0 equal within tolerance (groups may have been added); 1 regression (a\n"
      "group or metric missing from the candidate, any value or layout difference, or with\n"
      "--strict an added group or metric); 2 unusable input (missing file, not\n"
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
                     "a controller group or metric only in the candidate is a regression too");

  return diff_cmd;
}

}  // namespace

std::function<int()> add_analysis_commands(CLI::App& app) {
  // Owned by the returned function: CLI11 writes the parsed values into them.
  auto compare = std::make_shared<CompareOptions>();
  auto diff = std::make_shared<DiffCommandOptions>();
  CLI::App* compare_cmd = add_compare_command(app, compare.get());
  CLI::App* diff_cmd = add_diff_command(app, diff.get());
  return [=]() -> int {
    if (*compare_cmd) return compare_command(*compare);
    if (*diff_cmd) return diff_command(*diff);
    return -1;
  };
}

}  // namespace formation
