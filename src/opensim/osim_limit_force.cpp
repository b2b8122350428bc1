#include "osim_limit_force.hpp"

#include <regex>

#include "predgait/core/text_numbers.hpp"

namespace predgait {

namespace {
std::string n(double v) { return "(" + text::formatNumber(v) + ")"; }
}  // namespace

std::string passiveTorqueExpression(double damping, const std::optional<LimitTorqueSpec>& limit) {
  std::string e = "-" + n(damping) + "*qdot";
  if (limit)
    e += "+" + n(limit->lowerGain) + "*exp(-" + n(limit->lowerRate) + "*(q-" + n(limit->lowerAngle) + "))-" +
         n(limit->upperGain) + "*exp(" + n(limit->upperRate) + "*(q-" + n(limit->upperAngle) + "))";
  return e;
}

std::optional<PassiveTorque> parsePassiveTorqueExpression(const std::string& expression) {
  std::string e;
  for (char c : expression)
    if (!text::isSpace(c)) e += c;
  const std::string N = R"(\(([^()]*)\))";
  static const std::regex damping("-" + N + R"(\*qdot)");
  static const std::regex full("-" + N + R"(\*qdot\+)" + N + R"(\*exp\(-)" + N + R"(\*\(q-)" + N + R"(\)\)-)" + N +
                               R"(\*exp\()" + N + R"(\*\(q-)" + N + R"(\)\))");
  std::smatch m;
  std::vector<double> v;
  auto numbers = [&]() {
    for (size_t i = 1; i < m.size(); ++i) {
      double x = 0.0;
      if (text::parseNumber(m[i].str(), x) != text::NumberStatus::Ok) return false;
      v.push_back(x);
    }
    return true;
  };
  PassiveTorque out;
  if (std::regex_match(e, m, damping)) {
    if (!numbers()) return std::nullopt;
    out.damping = v[0];
    return out;
  }
  if (!std::regex_match(e, m, full) || !numbers()) return std::nullopt;
  out.damping = v[0];
  LimitTorqueSpec t;
  t.lowerGain = v[1];
  t.lowerRate = v[2];
  t.lowerAngle = v[3];
  t.upperGain = v[4];
  t.upperRate = v[5];
  t.upperAngle = v[6];
  out.limit = t;
  return out;
}

}  // namespace predgait
