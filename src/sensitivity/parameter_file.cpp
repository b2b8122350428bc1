#include "predgait/sensitivity/parameter_file.hpp"

#include <set>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"
#include "predgait/core/strict_json.hpp"

namespace predgait::sensitivity {

ParameterSelection readParameterFile(const std::string& path, const std::vector<ModelParameter>& catalog) {
  const JsonDocument doc(path, readInputFile(path, "parameter file"), "parameter file");
  const JsonValue root = doc.root();
  root.requireObject("{\"parameters\": [...], \"groups\": [...], \"metrics\": [...]}");
  root.allowOnly({"parameters", "groups", "metrics"});
  ParameterSelection out;
  std::set<std::string> names;
  auto matches = [&](const JsonValue& entry) {
    const std::string pattern = entry.name();
    try {
      return matchParameters(catalog, pattern);
    } catch (const Error& e) {
      entry.fail(e.what());
    }
  };
  const JsonValue list = root["parameters"];
  if (list.exists()) {
    list.requireList("[\"link.trunk.mass\", ...]");
    for (size_t i = 0; i < list.size(); ++i)
      for (const ModelParameter* p : matches(list[i]))
        if (names.insert(p->name).second) out.parameters.push_back(*p);
  }
  const JsonValue groups = root["groups"];
  if (groups.exists()) {
    groups.requireList("[{\"name\": N, \"parameters\": [...]}, ...]");
    for (size_t g = 0; g < groups.size(); ++g) {
      const JsonValue group = groups[g];
      group.requireObject("{\"name\": N, \"parameters\": [...]}");
      group.allowOnly({"name", "parameters"});
      const std::string name = group.required("name").name();
      if (!names.insert(name).second) group.fail("name", "\"" + name + "\" names a parameter or group already");
      const JsonValue members = group.required("parameters");
      members.requireList("[\"link.tail*.mass\", ...]");
      std::vector<const ModelParameter*> all;
      for (size_t i = 0; i < members.size(); ++i)
        for (const ModelParameter* p : matches(members[i])) all.push_back(p);
      try {
        out.parameters.push_back(groupOf(name, all));
      } catch (const Error& e) {
        group.fail(e.what());
      }
    }
  }
  if (root["metrics"].exists()) out.metrics = root["metrics"].names();
  if (out.parameters.empty()) root.fail("names no parameters (\"parameters\" or \"groups\")");
  return out;
}

}  // namespace predgait::sensitivity
