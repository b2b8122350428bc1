#pragma once
// "ladder": one chain raising one key by a step, each run warm-started from
// the last, until a run does not converge, a stop rule over its
// summary.json trips, `until` or `max_runs` (docs/studies.md). The answer:
// the last value accepted.
#include <limits>

#include "predgait/study/study_kind.hpp"

namespace predgait::study {

/// A stop rule of a ladder: stop once a converged run's summary metric
/// compares so (`op` one of > >= < <=) with `value`.
struct StudyStopRule {
  std::string metric, op;
  double value = 0.0;
  bool trips(double x) const;
};

class LadderStudy final : public StudyKind {
public:
  static constexpr const char* kName = "ladder";

  std::string key;
  double start = 0.0, step = 0.0;
  double until = std::numeric_limits<double>::infinity();
  int runLimit = 100;  ///< "max_runs"
  std::vector<StudyStopRule> stopIf;

  std::string name() const override { return kName; }
  void read(const JsonValue& section, Study& study) override;
  std::vector<StudyRun> plannedRuns(const Study& study) const override;
  int chainCount(const Study&) const override { return 1; }
  int maxRuns(const Study& study, int chain) const override;
  bool runCountExact() const override { return false; }
  StudyChainState next(const Study& study, int chain, const std::vector<StudyStep>& history) const override;
  nlohmann::json answer(const Study& study, const std::vector<std::vector<StudyStep>>& chains,
                        std::ostream& said) const override;
  std::vector<svg::LinePlot> plot(const Study& study, const std::vector<std::vector<StudyStep>>& chains,
                                  const nlohmann::json& answer) const override;
};

}  // namespace predgait::study
