#pragma once
// The study-kind seam: everything that differs between kinds of study
// (docs/studies.md), so that a new kind is one class (a header and a source
// under study/kinds/) and one registration line in
// src/study/kinds/study_kind_registry.cpp. The study reader, the runner and
// the results tables ask the kind; they hold no list of kinds.
//
//  name      the study file's key of the kind's section ("ladder")
//  read      that section, strictly (JsonValue): the kind's parameters,
//            the runs known in advance, the keys that vary
//  chains    how many, and an upper bound of each one's runs
//  next      a chain's next run from its finished runs, or its answer
//  results   the answer in results.json (and the line said), plot.svg,
//            files of its own (starts.json)
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "predgait/core/strict_json.hpp"
#include "predgait/io/svg_plot.hpp"
#include "predgait/study/study.hpp"

namespace predgait::study {

class StudyKind {
public:
  virtual ~StudyKind() = default;

  /// The study file's key of the kind's section, as registered.
  virtual std::string name() const = 0;

  // ---------------------------------------------------------------- reading
  /// Reads the kind's section (the study file's value under name()) into
  /// this kind and `study`: every run known in advance into study.runs, the
  /// keys that vary into study.sweptKeys (any order, repeats allowed).
  /// Errors through the section's fail(), naming the file and key.
  virtual void read(const JsonValue& section, Study& study) = 0;
  /// The runs composed and read as problems when the study is read, so a
  /// bad setting is an error before any solve (default: study.runs).
  virtual std::vector<StudyRun> plannedRuns(const Study& study) const { return study.runs; }
  /// Whether two planned runs of one name are refused (they would share a
  /// folder); a bisection's names differ by construction and are not checked.
  virtual bool distinctPlannedNames() const { return true; }
  /// Checks the runs a read "report" section names (runs: they must exist).
  virtual void checkReport(const Study& /*study*/, const JsonValue& /*report*/) const {}

  // ---------------------------------------------------------------- chains
  /// Default: one chain per run of study.runs.
  virtual int chainCount(const Study& study) const { return static_cast<int>(study.runs.size()); }
  /// An upper bound of chain `chain`'s runs (progress, ETA).
  virtual int maxRuns(const Study& /*study*/, int /*chain*/) const { return 1; }
  /// Whether maxRuns is the count itself, not only a bound ("at most").
  virtual bool runCountExact() const { return true; }
  /// Whether a run's warm start may be another chain's run, of other
  /// settings (a model variant): it waits for it, takes the columns it has,
  /// and starts cold if it did not converge.
  virtual bool warmStartsAcrossChains() const { return false; }
  /// Where chain `chain` stands after `history`, every run of which
  /// finished: its next run, or none (then it is complete), and its answer
  /// so far. Default: the chain's run of study.runs, once.
  virtual StudyChainState next(const Study& study, int chain, const std::vector<StudyStep>& history) const;

  // ---------------------------------------------------------------- results
  /// results.json's "answer" (null: none), and its account into `said`.
  virtual nlohmann::json answer(const Study& /*study*/, const std::vector<std::vector<StudyStep>>& /*chains*/,
                                std::ostream& /*said*/) const {
    return nullptr;
  }
  /// Files of the kind's own, written into the study folder `dir` after
  /// results.json (each atomically); returns what to say of them ("": nothing).
  virtual std::string writeFiles(const Study& /*study*/, const std::string& /*dir*/,
                                 const std::vector<std::vector<StudyStep>>& /*chains*/) const {
    return "";
  }
  /// The panels of plot.svg, given the answer (none: no plot.svg).
  virtual std::vector<svg::LinePlot> plot(const Study& /*study*/, const std::vector<std::vector<StudyStep>>& /*chains*/,
                                          const nlohmann::json& /*answer*/) const {
    return {};
  }
};

// ------------------------------------------------------------------ registry
// The kinds by name: the built-in ones, listed in
// src/study/kinds/study_kind_registry.cpp, and any a program or a test
// registers before it reads a study file naming them.

using StudyKindFactory = std::unique_ptr<StudyKind> (*)();
struct StudyKindType {
  std::string name;
  StudyKindFactory make = nullptr;
};
template <class T>
std::unique_ptr<StudyKind> makeStudyKindOf() {
  return std::make_unique<T>();
}
/// The registry entry of kind class T (T::kName, default-constructible).
template <class T>
StudyKindType studyKindType() {
  return {T::kName, &makeStudyKindOf<T>};
}

/// Adds a kind. The same entry again is a no-op; another factory under a
/// registered name is an Error.
void registerStudyKind(const StudyKindType& type);
/// The registered names, built-in first.
std::vector<std::string> studyKindNames();
/// A fresh kind of that name, to read; an Error for an unknown name.
std::unique_ptr<StudyKind> makeStudyKind(const std::string& name);

}  // namespace predgait::study
