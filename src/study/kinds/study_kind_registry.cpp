// The study kinds by name. A kind added to predgait is one line in the list
// below (its class under study/kinds/); a program's or a test's own kind is
// added with registerStudyKind before a study file names it.
#include "predgait/core/error.hpp"
#include "predgait/core/name_registry.hpp"
#include "predgait/study/kinds/bisection_study.hpp"
#include "predgait/study/kinds/grid_study.hpp"
#include "predgait/study/kinds/ladder_study.hpp"
#include "predgait/study/kinds/runs_study.hpp"
#include "predgait/study/kinds/starts_study.hpp"

namespace predgait::study {

namespace {

NameRegistry<StudyKindType>& registry() {
  static NameRegistry<StudyKindType> r({
      studyKindType<RunsStudy>(),
      studyKindType<GridStudy>(),
      studyKindType<LadderStudy>(),
      studyKindType<BisectionStudy>(),
      studyKindType<StartsStudy>(),
  });
  return r;
}

}  // namespace

void registerStudyKind(const StudyKindType& type) {
  if (type.name.empty() || !type.make) throw Error("registerStudyKind: a study kind needs a name and a factory");
  if (!registry().add(type))
    throw Error("registerStudyKind: another study kind is registered as \"" + type.name + "\"");
}

std::vector<std::string> studyKindNames() { return registry().names(); }

std::unique_ptr<StudyKind> makeStudyKind(const std::string& name) {
  const StudyKindFactory make = registry().find(name);
  if (!make) throw Error("study: unknown study kind \"" + name + "\"");
  std::unique_ptr<StudyKind> kind = make();
  if (!kind || kind->name() != name)
    throw Error("study: the study kind registered as \"" + name + "\" calls itself \"" +
                (kind ? kind->name() : std::string()) + "\"");
  return kind;
}

}  // namespace predgait::study
