#include "predgait/study/kinds/grid_study.hpp"

#include "../study_text.hpp"

namespace predgait::study {

void GridStudy::read(const JsonValue& grid, Study& s) {
  if (!grid.isObject() || grid.size() == 0) grid.fail("must be an object {\"key\": [values], ...}");
  s.runs = {StudyRun{}};
  for (const std::string& key : grid.keys()) {
    const JsonValue values = grid[key];
    if (!values.isArray() || values.size() == 0) values.fail("must be a non-empty list of values");
    spell::checkSettingKey(values, key);
    s.sweptKeys.push_back(key);
    std::vector<StudyRun> product;
    for (const StudyRun& r : s.runs)
      for (const nlohmann::json& v : values.raw()) {
        StudyRun next = r;
        next.name += (next.name.empty() ? "" : "_") + spell::shortKey(key) + "_" + spell::valueLabel(v.dump());
        next.settings.push_back({key, v.dump()});
        product.push_back(next);
      }
    s.runs = product;
  }
}

}  // namespace predgait::study
