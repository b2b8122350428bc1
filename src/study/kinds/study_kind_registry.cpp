// The study kinds by name. A kind added to predgait is one line in the list
// below (its class under study/kinds/); a program's or a test's own kind is
// added with registerStudyKind before a study file names it.
#include <mutex>

#include "predgait/core/error.hpp"
#include "predgait/study/kinds/bisection_study.hpp"
#include "predgait/study/kinds/grid_study.hpp"
#include "predgait/study/kinds/ladder_study.hpp"
#include "predgait/study/kinds/runs_study.hpp"

namespace predgait::study {

namespace {

struct Registry {
  std::mutex mutex;
  std::vector<StudyKindType> types = {
      studyKindType<RunsStudy>(),
      studyKindType<GridStudy>(),
      studyKindType<LadderStudy>(),
      studyKindType<BisectionStudy>(),
  };
};
Registry& registry() {
  static Registry r;
  return r;
}

const StudyKindType* find(const Registry& r, const std::string& name) {
  for (const StudyKindType& t : r.types)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace

StudyChainState StudyKind::next(const Study& study, int chain, const std::vector<StudyStep>& history) const {
  StudyChainState st;
  if (history.empty()) st.next = study.runs[static_cast<size_t>(chain)];
  return st;
}

void registerStudyKind(const StudyKindType& type) {
  if (type.name.empty() || !type.make) throw Error("registerStudyKind: a study kind needs a name and a factory");
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (const StudyKindType* known = find(r, type.name)) {
    if (known->make == type.make) return;
    throw Error("registerStudyKind: another study kind is registered as \"" + type.name + "\"");
  }
  r.types.push_back(type);
}

std::vector<std::string> studyKindNames() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> out;
  for (const StudyKindType& t : r.types) out.push_back(t.name);
  return out;
}

std::unique_ptr<StudyKind> makeStudyKind(const std::string& name) {
  StudyKindFactory make = nullptr;
  {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    if (const StudyKindType* t = find(r, name)) make = t->make;
  }
  if (!make) throw Error("study: unknown study kind \"" + name + "\"");
  std::unique_ptr<StudyKind> kind = make();
  if (!kind || kind->name() != name)
    throw Error("study: the study kind registered as \"" + name + "\" calls itself \"" +
                (kind ? kind->name() : std::string()) + "\"");
  return kind;
}

}  // namespace predgait::study
