#pragma once
// "bisection": for each value of one key (a chain each), the smallest or
// largest value of another key that still converges, to a resolution, by
// bisecting a grid between two bracket ends (docs/studies.md).
#include "predgait/study/study_kind.hpp"

namespace predgait::study {

class BisectionStudy final : public StudyKind {
public:
  static constexpr const char* kName = "bisection";

  std::string overKey;                  ///< the key whose values are searched one by one
  std::vector<std::string> overValues;  ///< JSON texts
  std::string key;                      ///< the key searched
  double lower = 0.0, upper = 0.0, resolution = 0.0;
  bool smallest = true;  ///< the smallest converging value (else the largest)
  int steps() const;     ///< grid points above lower: ceil((upper - lower) / resolution)

  std::string name() const override { return kName; }
  void read(const JsonValue& section, Study& study) override;
  std::vector<StudyRun> plannedRuns(const Study& study) const override;
  bool distinctPlannedNames() const override { return false; }
  int chainCount(const Study&) const override { return static_cast<int>(overValues.size()); }
  int maxRuns(const Study& study, int chain) const override;
  bool runCountExact() const override { return false; }
  StudyChainState next(const Study& study, int chain, const std::vector<StudyStep>& history) const override;
  nlohmann::json answer(const Study& study, const std::vector<std::vector<StudyStep>>& chains,
                        std::ostream& said) const override;
  std::vector<svg::LinePlot> plot(const Study& study, const std::vector<std::vector<StudyStep>>& chains,
                                  const nlohmann::json& answer) const override;

private:
  double value(int i) const;             ///< grid point i: lower + i resolution (upper exactly)
  StudyRun run(int chain, int i) const;  ///< chain's run at grid point i
};

}  // namespace predgait::study
