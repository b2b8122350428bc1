#include "predgait/sensitivity/model_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "predgait/core/error.hpp"
#include "predgait/model/model.hpp"

namespace predgait::sensitivity {

namespace {

// A COM coordinate's scale: the COM's distance from the link origin (what
// a fraction of it means for the reconstruction), at least a millimetre.
constexpr double kMinimumComScale = 1e-3;  // m

template <class T>
int indexOf(const std::vector<T>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

// The value of one target as the spec and settings hold it.
double valueOf(const ParameterTarget& t, const ModelSpec& s, const gait::GaitProblemSettings& g) {
  const int e = t.element;
  switch (t.field) {
    case ParameterField::LinkMass: return s.links[e].mass;
    case ParameterField::LinkInertia: return 1.0;
    case ParameterField::LinkComX: return s.links[e].centerOfMass.x();
    case ParameterField::LinkComY: return s.links[e].centerOfMass.y();
    case ParameterField::LinkComZ: return s.links[e].centerOfMass.z();
    case ParameterField::MuscleMaxForce: return s.muscles[e].maxForceScale;
    case ParameterField::MusclePassiveStiffness:
      return s.muscles[e].passiveStiffness.value_or(g.muscles.simplePassiveStiffness);
    case ParameterField::MuscleTendonSlackLength: return s.muscles[e].tendonSlackLength;
    case ParameterField::MuscleOptimalFiberLength: return s.muscles[e].optimalFiberLength;
    case ParameterField::MuscleTendonStiffness: return s.muscles[e].tendonStiffness;
    case ParameterField::MotorOptimalTorque: return s.motors[e].optimalTorque;
    case ParameterField::CoordinateStiffness: return s.coordinates[e].stiffness;
    case ParameterField::CoordinateDamping: return s.coordinates[e].damping;
    case ParameterField::CoordinateLimitTorque: return 1.0;
    case ParameterField::ContactStiffness: return s.contacts[e].stiffness;
    case ParameterField::ContactDissipation: return s.contacts[e].dissipation;
    case ParameterField::ContactRadius: return s.contacts[e].radius;
    case ParameterField::ProblemSpeed: return g.targetSpeed;
    case ParameterField::ProblemSimpleMaxForce: return g.muscles.simpleMaxForceBodyWeights;
    case ParameterField::ProblemSimplePassiveStiffness: return g.muscles.simplePassiveStiffness;
  }
  return 0.0;
}

// Sets one element's number (factors multiply what the element has).
void setValue(ParameterField field, int e, double v, bool mirrored, ModelSpec& s, gait::GaitProblemSettings& g) {
  switch (field) {
    case ParameterField::LinkMass: {
      LinkSpec& l = s.links[e];
      l.inertia *= v / l.mass;
      l.mass = v;
      return;
    }
    case ParameterField::LinkInertia: s.links[e].inertia *= v; return;
    case ParameterField::LinkComX: s.links[e].centerOfMass.x() = v; return;
    case ParameterField::LinkComY: s.links[e].centerOfMass.y() = v; return;
    case ParameterField::LinkComZ: s.links[e].centerOfMass.z() = mirrored ? -v : v; return;
    case ParameterField::MuscleMaxForce: s.muscles[e].maxForceScale = v; return;
    case ParameterField::MusclePassiveStiffness: s.muscles[e].passiveStiffness = v; return;
    case ParameterField::MuscleTendonSlackLength: s.muscles[e].tendonSlackLength = v; return;
    case ParameterField::MuscleOptimalFiberLength: s.muscles[e].optimalFiberLength = v; return;
    case ParameterField::MuscleTendonStiffness: s.muscles[e].tendonStiffness = v; return;
    case ParameterField::MotorOptimalTorque: s.motors[e].optimalTorque = v; return;
    case ParameterField::CoordinateStiffness: s.coordinates[e].stiffness = v; return;
    case ParameterField::CoordinateDamping: s.coordinates[e].damping = v; return;
    case ParameterField::CoordinateLimitTorque: {
      LimitTorqueSpec& t = *s.coordinates[e].limitTorque;
      t.lowerGain *= v;
      t.upperGain *= v;
      return;
    }
    case ParameterField::ContactStiffness: s.contacts[e].stiffness = v; return;
    case ParameterField::ContactDissipation: s.contacts[e].dissipation = v; return;
    case ParameterField::ContactRadius: s.contacts[e].radius = v; return;
    case ParameterField::ProblemSpeed: g.targetSpeed = v; return;
    case ParameterField::ProblemSimpleMaxForce: g.muscles.simpleMaxForceBodyWeights = v; return;
    case ParameterField::ProblemSimplePassiveStiffness: g.muscles.simplePassiveStiffness = v; return;
  }
}

class CatalogBuilder {
public:
  CatalogBuilder(const ModelSpec& s, const gait::GaitProblemSettings& g) : s_(s), g_(g) {}

  // One parameter per element pair of `items` (the first-listed side names it).
  template <class T, class Fields>
  void elements(const std::vector<T>& items, const std::string& kind, const Fields& fields) {
    std::set<int> done;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (done.count(static_cast<int>(i))) continue;
      const int partner = indexOf(items, partnerName(items[i]));
      const int p = partner >= 0 ? partner : static_cast<int>(i);
      done.insert(static_cast<int>(i));
      done.insert(p);
      for (const auto& [field, suffix, unit] : fields(items[i], p != static_cast<int>(i)))
        add(kind + "." + items[i].name + "." + suffix,
            p != static_cast<int>(i) ? kind + "." + items[p].name + "." + suffix : "", unit,
            {field, static_cast<int>(i), p});
    }
  }
  void problem(ParameterField field, const std::string& name, const std::string& unit) {
    add("problem." + name, "", unit, {field, -1, -1});
  }
  std::vector<ModelParameter> take() { return std::move(out_); }

private:
  void add(const std::string& name, const std::string& alias, const std::string& unit, ParameterTarget t) {
    const double v = valueOf(t, s_, g_);
    double scale = std::abs(v);
    const bool com = t.field == ParameterField::LinkComX || t.field == ParameterField::LinkComY ||
                     t.field == ParameterField::LinkComZ;
    if (com) scale = std::max(kMinimumComScale, s_.links[t.element].centerOfMass.norm());
    if (!(scale > 0.0) || !std::isfinite(v)) return;  // nothing to scale
    ModelParameter p;
    p.name = name;
    p.alias = alias;
    p.unit = unit;
    p.targets = {t};
    p.nominal = {v};
    p.scale = {scale};
    out_.push_back(std::move(p));
  }
  const ModelSpec& s_;
  const gait::GaitProblemSettings& g_;
  std::vector<ModelParameter> out_;
};

using Field = std::tuple<ParameterField, std::string, std::string>;

}  // namespace

std::vector<ModelParameter> parameterCatalog(const ModelSpec& spec, const gait::GaitProblemSettings& settings) {
  const bool simple = settings.muscles.model == "simple";
  const bool hill = settings.muscles.model == "hill";
  CatalogBuilder b(spec, settings);
  b.elements(spec.links, "link", [](const LinkSpec& l, bool sided) {
    std::vector<Field> f;
    if (l.mass <= 0.0) return f;
    f = {{ParameterField::LinkMass, "mass", "kg"}, {ParameterField::LinkInertia, "inertia", "1 (factor)"},
         {ParameterField::LinkComX, "com_x", "m"}, {ParameterField::LinkComY, "com_y", "m"}};
    if (sided) f.push_back({ParameterField::LinkComZ, "com_z", "m"});
    return f;
  });
  b.elements(spec.muscles, "muscle", [&](const MuscleSpec& m, bool) {
    std::vector<Field> f = {{ParameterField::MuscleMaxForce, "max_isometric_force", "1 (factor of F_max)"}};
    if (simple) f.push_back({ParameterField::MusclePassiveStiffness, "passive_stiffness", "1 (k_MTU)"});
    if (hill) {
      f.push_back({ParameterField::MuscleTendonSlackLength, "tendon_slack_length", "m"});
      f.push_back({ParameterField::MuscleOptimalFiberLength, "optimal_fiber_length", "m"});
      if (!m.rigidTendon) f.push_back({ParameterField::MuscleTendonStiffness, "tendon_stiffness", "1 (k_T)"});
    }
    return f;
  });
  b.elements(spec.motors, "motor", [](const MotorSpec&, bool) {
    return std::vector<Field>{{ParameterField::MotorOptimalTorque, "optimal_torque", "N m (N)"}};
  });
  b.elements(spec.coordinates, "coordinate", [](const CoordinateSpec& c, bool) {
    std::vector<Field> f = {{ParameterField::CoordinateStiffness, "stiffness", "N m/rad (N/m)"},
                            {ParameterField::CoordinateDamping, "damping", "N m s/rad (N s/m)"}};
    if (c.limitTorque && (c.limitTorque->lowerGain > 0.0 || c.limitTorque->upperGain > 0.0))
      f.push_back({ParameterField::CoordinateLimitTorque, "limit_torque", "1 (factor of both gains)"});
    return f;
  });
  b.elements(spec.contacts, "contact", [](const ContactSpec&, bool) {
    return std::vector<Field>{{ParameterField::ContactStiffness, "stiffness", "N/m"},
                              {ParameterField::ContactDissipation, "dissipation", "s/m"},
                              {ParameterField::ContactRadius, "radius", "m"}};
  });
  b.problem(ParameterField::ProblemSpeed, "speed", "m/s");
  if (simple) {
    b.problem(ParameterField::ProblemSimpleMaxForce, "simple_muscle.max_force_body_weights", "body weights");
    const bool anyDefault = std::any_of(spec.muscles.begin(), spec.muscles.end(),
                                        [](const MuscleSpec& m) { return !m.passiveStiffness; });
    if (anyDefault) b.problem(ParameterField::ProblemSimplePassiveStiffness, "simple_muscle.passive_stiffness", "1 (k_MTU)");
  }
  return b.take();
}

namespace {
bool globMatch(const char* p, const char* s) {
  if (*p == '\0') return *s == '\0';
  if (*p == '*') return globMatch(p + 1, s) || (*s != '\0' && globMatch(p, s + 1));
  return *s != '\0' && *p == *s && globMatch(p + 1, s + 1);
}
}  // namespace

std::vector<const ModelParameter*> matchParameters(const std::vector<ModelParameter>& catalog,
                                                   const std::string& pattern) {
  std::vector<const ModelParameter*> out;
  for (const ModelParameter& p : catalog)
    if (globMatch(pattern.c_str(), p.name.c_str()) || (!p.alias.empty() && globMatch(pattern.c_str(), p.alias.c_str())))
      out.push_back(&p);
  if (!out.empty()) return out;
  // The names sharing the pattern's first two parts, as a hint.
  const std::string head = pattern.substr(0, pattern.find('.', pattern.find('.') + 1));
  std::string hint;
  int shown = 0;
  for (const ModelParameter& p : catalog)
    if (p.name.rfind(head, 0) == 0 && shown < 8) hint += (shown++ ? ", " : "") + p.name;
  throw Error("unknown parameter \"" + pattern + "\"" +
              (hint.empty() ? std::string(" (predgait sensitivity --list-parameters DIR lists them)")
                            : "; parameters named like it: " + hint));
}

ModelParameter groupOf(const std::string& name, const std::vector<const ModelParameter*>& members) {
  ModelParameter g;
  g.name = name;
  g.unit = "1 (one step moves every member by the same fraction)";
  g.isGroup = true;
  std::set<std::pair<int, int>> seen;
  for (const ModelParameter* m : members) {
    for (std::size_t k = 0; k < m->targets.size(); ++k) {
      const ParameterTarget& t = m->targets[k];
      if (!seen.insert({static_cast<int>(t.field), t.element}).second)
        throw Error("group \"" + name + "\": parameter " + m->name + " is in it twice");
      g.targets.push_back(t);
      g.nominal.push_back(m->nominal[k]);
      g.scale.push_back(m->scale[k]);
    }
    g.members.push_back(m->name);
  }
  if (g.targets.empty()) throw Error("group \"" + name + "\" has no members");
  return g;
}

void applyParameter(const ModelParameter& p, double step, ModelSpec& spec, gait::GaitProblemSettings& settings) {
  for (std::size_t k = 0; k < p.targets.size(); ++k) {
    const ParameterTarget& t = p.targets[k];
    const double v = p.nominal[k] + step * p.scale[k];
    setValue(t.field, t.element, v, false, spec, settings);
    // The partner gets the same number, mirrored (a factor: of its own value).
    if (t.partner >= 0 && t.partner != t.element) setValue(t.field, t.partner, v, true, spec, settings);
  }
}

}  // namespace predgait::sensitivity
