// predgait sensitivity RESULT_DIR [...]: post-optimal sensitivities of a
// solved run (docs/sensitivity.md).
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "predgait/core/error.hpp"
#include "predgait/sensitivity/parameter_file.hpp"
#include "predgait/sensitivity/sensitivity_analysis.hpp"
#include "predgait/sensitivity/sensitivity_report.hpp"

namespace predgait::cli {

int runSensitivity(const Args& given) {
  Args args = given;
  const char* usage =
      "usage: predgait sensitivity RESULT_DIR [--parameters FILE] [--metrics A,B,...] [--out DIR]\n"
      "                            [--validate N|all] [--validation-step S] [--validation-tol X]\n"
      "       predgait sensitivity RESULT_DIR --list-parameters\n";
  if (printedHelp(args, usage,
                  "  At a converged solution, the derivatives of the optimal objective (envelope theorem) and of the\n"
                  "  solution and its metrics (one KKT solve per parameter, exact Hessian) with respect to every\n"
                  "  reconstructed number of the model and problem (default), or those a parameter file names.\n"
                  "  Writes sensitivity.json, sensitivity.md and sensitivity.svg into DIR (default\n"
                  "  RESULT_DIR/sensitivity). --validate re-solves the N parameters with the largest objective\n"
                  "  elasticities (or all) at +-S (default 0.02) from the solution and compares (--validation-tol:\n"
                  "  Ipopt's tol for those re-solves; default the problem's).\n"))
    return 0;
  const std::optional<std::string> parameterFile = takeOption(args, "--parameters");
  const std::optional<std::string> metricList = takeOption(args, "--metrics");
  const std::optional<std::string> out = takeOption(args, "--out");
  const std::optional<std::string> validate = takeOption(args, "--validate");
  const std::optional<std::string> validationStep = takeOption(args, "--validation-step");
  const std::optional<std::string> validationTol = takeOption(args, "--validation-tol");
  const bool list = takeFlag(args, "--list-parameters");
  requireArguments(args, {"RESULT_DIR"}, usage);
  int validateCount = 0;
  if (validate) validateCount = *validate == "all" ? -1 : parsePositiveInt(*validate, "--validate");
  const double step = validationStep ? parsePositiveDouble(*validationStep, "--validation-step") : 0.02;
  const double tolerance = validationTol ? parsePositiveDouble(*validationTol, "--validation-tol") : 0.0;  // 0: the problem's

  const std::string folder = out ? *out : (std::filesystem::path(args[0]) / "sensitivity").string();
  if (!list) sensitivity::checkSensitivityDestination(folder);  // before any work
  sensitivity::SensitivityAnalysis analysis(args[0], &std::cerr);
  if (list) {
    for (const sensitivity::ModelParameter& p : analysis.catalog())
      std::cout << p.name << "  " << p.nominal[0] << " " << p.unit << (p.alias.empty() ? "" : "  (and " + p.alias + ")")
                << "\n";
    return 0;
  }
  sensitivity::SensitivityOptions options;
  std::vector<sensitivity::ModelParameter> parameters;
  if (parameterFile) {
    sensitivity::ParameterSelection selection = sensitivity::readParameterFile(*parameterFile, analysis.catalog());
    parameters = std::move(selection.parameters);
    options.metrics = selection.metrics;
  } else {
    parameters = analysis.defaultParameters();
  }
  if (metricList) options.metrics = commaSeparated(*metricList);
  std::cerr << "predgait: " << parameters.size() << " parameters\n";
  const sensitivity::SensitivityReport report = analysis.analyse(parameters, options);
  std::vector<sensitivity::ValidationRun> validation;
  if (validateCount != 0) {
    const std::vector<int> order = sensitivity::rankedByObjective(report);
    const int count = validateCount < 0 ? static_cast<int>(order.size()) : std::min<int>(validateCount, order.size());
    for (int k = 0; k < count; ++k) {
      const sensitivity::ModelParameter& p = parameters[order[k]];
      std::cerr << "predgait: validating " << p.name << " (re-solves at +-" << step << ")\n";
      validation.push_back(analysis.validate(p, report, step, tolerance));
    }
  }
  sensitivity::writeSensitivityReport(report, validation, folder);
  int untrusted = 0;
  for (const sensitivity::ParameterSensitivity& p : report.parameters) untrusted += !p.untrusted.empty();
  std::cout << report.parameters.size() << " parameters in " << report.seconds << " s (" << untrusted
            << " flagged untrusted); KKT inertia " << (report.kkt.inertiaAsExpected ? "as expected" : "NOT as expected")
            << "; wrote " << folder << "/sensitivity.json, sensitivity.md and sensitivity.svg\n";
  int holding = 0, explained = 0, objectiveHolds = 0;
  for (const sensitivity::ValidationRun& v : validation) {
    const sensitivity::ValidationVerdict verdict = sensitivity::judge(v, report);
    holding += verdict.allHold();
    explained += !verdict.allHold() && verdict.accountedFor();
    objectiveHolds += verdict.objectiveHolds;
  }
  if (!validation.empty())
    std::cout << "validation: " << objectiveHolds << " of " << validation.size()
              << " objective derivatives within 5 %; " << holding << " parameters with every metric within 20 %, "
              << explained << " more with the reason stated, " << validation.size() - holding - explained
              << " unexplained (sensitivity.md)\n";
  return 0;
}

}  // namespace predgait::cli
