#pragma once
// A toy study kind, added from outside the library to show what a new kind
// takes (tests/study/test_study_kind.cpp registers and tests it): this file
// and one registration line, nothing else.
//
//   "first_converging": {"key": K, "values": [v0, v1, ...]}
//
// One chain: run k sets K = v_k, in order, until one converges; the answer
// is that value. Every run is known in advance (and checked when read).
#include <ostream>

#include "predgait/study/study_kind.hpp"

namespace predgait::testing {

class FirstConvergingStudy final : public study::StudyKind {
public:
  static constexpr const char* kName = "first_converging";

  std::string name() const override { return kName; }
  void read(const JsonValue& section, study::Study& s) override {
    if (!section.isObject()) section.fail("must be an object {\"key\", \"values\"}");
    section.allowOnly({"key", "values"});
    key_ = section.required("key").text();
    const JsonValue values = section.required("values");
    if (!values.isArray() || values.size() == 0) values.fail("must be a non-empty list");
    const std::string shortKey = key_.substr(key_.rfind('.') + 1);  // npos + 1 = 0
    for (const nlohmann::json& v : values.raw()) s.runs.push_back({shortKey + "_" + v.dump(), {{key_, v.dump()}}, ""});
    s.sweptKeys.push_back(key_);
  }
  int chainCount(const study::Study&) const override { return 1; }
  int maxRuns(const study::Study& s, int) const override { return static_cast<int>(s.runs.size()); }
  bool runCountExact() const override { return false; }
  study::StudyChainState next(const study::Study& s, int, const std::vector<study::StudyStep>& history) const override {
    study::StudyChainState st;
    if (!history.empty() && history.back().outcome.converged()) {
      st.answer = std::stod(history.back().run.settings.front().value);
      st.reason = "converged at " + history.back().run.name;
    } else if (history.size() < s.runs.size()) {
      st.next = s.runs[history.size()];
    } else {
      st.reason = "none converged";
    }
    return st;
  }
  nlohmann::json answer(const study::Study& s, const std::vector<std::vector<study::StudyStep>>& chains,
                        std::ostream& said) const override {
    const study::StudyChainState st = study::chainState(s, 0, chains.at(0));
    said << "first converging " << key_ << ": " << (st.answer ? std::to_string(*st.answer) : std::string("none"));
    return {{"key", key_}, {"answer", st.answer ? nlohmann::json(*st.answer) : nlohmann::json()}, {"note", st.reason}};
  }

private:
  std::string key_;
};

}  // namespace predgait::testing
