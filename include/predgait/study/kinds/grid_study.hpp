#pragma once
// "grid": every combination of the listed values of some keys, each run
// its own chain (docs/studies.md).
#include "predgait/study/study_kind.hpp"

namespace predgait::study {

class GridStudy final : public StudyKind {
public:
  static constexpr const char* kName = "grid";
  std::string name() const override { return kName; }
  void read(const JsonValue& section, Study& study) override;
};

}  // namespace predgait::study
