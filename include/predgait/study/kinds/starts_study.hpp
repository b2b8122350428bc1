#pragma once
// "starts": one problem solved from several starts — its cold start (or
// initial guess) and perturbed ones (initial_guess_noise, seeds 1 ... N-1)
// — so that a prediction says from how many starts it is the best and how
// far apart the optima lie (docs/studies.md, "Multi-start").
#include "predgait/study/study_kind.hpp"

namespace predgait::study {

class StartsStudy final : public StudyKind {
public:
  static constexpr const char* kName = "starts";
  std::string name() const override { return kName; }
  void read(const JsonValue& section, Study& study) override;
  nlohmann::json answer(const Study& study, const std::vector<std::vector<StudyStep>>& chains,
                        std::ostream& said) const override;
  /// starts.json and starts.md: every start, and the distinct optima.
  std::string writeFiles(const Study& study, const std::string& dir,
                         const std::vector<std::vector<StudyStep>>& chains) const override;

  int count = 5;
  double amplitude = 0.05;  ///< initial_guess_noise.amplitude of the perturbed starts
  /// Two converged starts are one optimum when their objectives differ by at
  /// most this fraction and their coordinates by at most rmsdDegrees.
  double objectiveTolerance = 1e-3;
  double rmsdDegrees = 1.0;
};

}  // namespace predgait::study
