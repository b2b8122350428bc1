// The MTU models by name. A model added to predgait is one line in the list
// below (its class under gait/mtu_models/); a program's or a test's own
// model is added with registerMtuModel before a problem names it.
#include <algorithm>

#include "predgait/core/error.hpp"
#include "predgait/core/name_registry.hpp"
#include "predgait/gait/mtu_models/hill_mtu_model.hpp"
#include "predgait/gait/mtu_models/simple_mtu_model.hpp"

namespace predgait::gait {

namespace {

NameRegistry<MtuModelType>& registry() {
  static NameRegistry<MtuModelType> r({
      mtuModelType<HillMtuModel>(),
      mtuModelType<SimpleMtuModel>(),
  });
  return r;
}

}  // namespace

void registerMtuModel(const MtuModelType& type) {
  if (type.name.empty() || !type.make) throw Error("registerMtuModel: an MTU model needs a name and a factory");
  if (!registry().add(type))
    throw Error("registerMtuModel: another MTU model is registered as \"" + type.name + "\"");
}

std::vector<std::string> mtuModelNames() { return registry().names(); }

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
  const MtuModelFactory make = registry().find(name);
  if (!make) throw Error("gait problem: unknown MTU model \"" + name + "\" (the models: " + mtuModelChoices("\"") + ")");
  std::shared_ptr<const MtuModel> model = make(setup);
  if (!model || model->name() != name)
    throw Error("gait problem: the MTU model registered as \"" + name + "\" calls itself \"" +
                (model ? model->name() : std::string()) + "\"");
  return model;
}

}  // namespace predgait::gait
