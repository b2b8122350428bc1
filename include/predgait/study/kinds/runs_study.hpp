#pragma once
// "runs": a list of named runs, each its own chain; a run may be
// warm-started from one listed before it (docs/studies.md).
#include "predgait/study/study_kind.hpp"

namespace predgait::study {

class RunsStudy final : public StudyKind {
public:
  static constexpr const char* kName = "runs";
  std::string name() const override { return kName; }
  void read(const JsonValue& section, Study& study) override;
  void checkReport(const Study& study, const JsonValue& report) const override;
  bool warmStartsAcrossChains() const override { return true; }
};

}  // namespace predgait::study
