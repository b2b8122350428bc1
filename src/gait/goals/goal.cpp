#include "predgait/gait/goals/goal.hpp"

#include <algorithm>

namespace predgait::gait {

const char* toString(DivideBy d) {
  switch (d) {
    case DivideBy::Distance: return "distance";
    case DivideBy::Duration: return "duration";
    case DivideBy::None: break;
  }
  return "none";
}

std::string Goal::label() const {
  std::string s = kind_;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

}  // namespace predgait::gait
