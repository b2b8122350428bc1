// The MTU models by name. A model added to predgait is one line in the list
// below (its class under gait/mtu_models/); a program's or a test's own
// model is added with registerMtuModel before a problem names it.
#include <algorithm>
#include <mutex>

#include "predgait/core/error.hpp"
#include "predgait/gait/mtu_models/hill_mtu_model.hpp"
#include "predgait/gait/mtu_models/simple_mtu_model.hpp"

namespace predgait::gait {

namespace {

struct Registry {
  std::mutex mutex;
  std::vector<MtuModelType> types = {
      mtuModelType<HillMtuModel>(),
      mtuModelType<SimpleMtuModel>(),
  };
};
Registry& registry() {
  static Registry r;
  return r;
}

const MtuModelType* find(const Registry& r, const std::string& name) {
  for (const MtuModelType& t : r.types)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace

void registerMtuModel(const MtuModelType& type) {
  if (type.name.empty() || !type.make) throw Error("registerMtuModel: an MTU model needs a name and a factory");
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (const MtuModelType* known = find(r, type.name)) {
    if (known->make == type.make) return;
    throw Error("registerMtuModel: another MTU model is registered as \"" + type.name + "\"");
  }
  r.types.push_back(type);
}

std::vector<std::string> mtuModelNames() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> out;
  for (const MtuModelType& t : r.types) out.push_back(t.name);
  return out;
}

std::string mtuModelChoices(const std::string& quote) {
  const std::vector<std::string> names = mtuModelNames();
  std::string s;
  for (size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + quote + names[i] + quote;
  return s;
}

bool isMtuModel(const std::string& name) {
  const std::vector<std::string> names = mtuModelNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::shared_ptr<const MtuModel> makeMtuModel(const MtuModelSetup& setup) {
  const std::string& name = setup.settings.model;
  MtuModelFactory make = nullptr;
  {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    if (const MtuModelType* t = find(r, name)) make = t->make;
  }
  if (!make) throw Error("gait problem: unknown MTU model \"" + name + "\" (the models: " + mtuModelChoices("\"") + ")");
  std::shared_ptr<const MtuModel> model = make(setup);
  if (!model || model->name() != name)
    throw Error("gait problem: the MTU model registered as \"" + name + "\" calls itself \"" +
                (model ? model->name() : std::string()) + "\"");
  return model;
}

}  // namespace predgait::gait
