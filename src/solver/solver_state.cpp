#include "predgait/solver/solver_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "predgait/core/atomic_file.hpp"
#include "predgait/core/error.hpp"

namespace predgait::solver {

namespace {

constexpr const char* kMagic = "predgait solver state 1";
constexpr const char* kLayout = "float64-le x lambda z_lower z_upper";

bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

void mix(std::uint64_t& h, std::uint64_t value) {
  for (int b = 0; b < 8; ++b) {
    h ^= (value >> (8 * b)) & 0xffu;
    h *= 1099511628211ull;  // FNV-1a's 64-bit prime
  }
}

void appendDoubles(std::string& out, const Eigen::VectorXd& v) {
  const size_t at = out.size();
  out.resize(at + sizeof(double) * static_cast<size_t>(v.size()));
  if (v.size() > 0) std::memcpy(&out[at], v.data(), sizeof(double) * static_cast<size_t>(v.size()));
}

}  // namespace

std::uint64_t structureFingerprint(const Nlp& nlp) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a's 64-bit offset basis
  mix(h, static_cast<std::uint64_t>(nlp.numVariables()));
  mix(h, static_cast<std::uint64_t>(nlp.numConstraints()));
  const std::vector<int>& rows = nlp.jacobianRows();
  const std::vector<int>& cols = nlp.jacobianCols();
  mix(h, rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    mix(h, static_cast<std::uint64_t>(rows[k]));
    mix(h, static_cast<std::uint64_t>(cols[k]));
  }
  return h;
}

bool holdsMultipliersOf(const SolveResult& result, const Nlp& nlp) {
  const Eigen::Index n = nlp.numVariables(), m = nlp.numConstraints();
  return result.x.size() == n && result.lambda.size() == m && result.zLower.size() == n && result.zUpper.size() == n;
}

SolverState solverStateOf(const Nlp& nlp, const SolveResult& result) {
  if (!holdsMultipliersOf(result, nlp))
    throw Error("solver state: the solve result carries no multipliers for this NLP (" +
                std::to_string(nlp.numVariables()) + " variables, " + std::to_string(nlp.numConstraints()) +
                " constraints)");
  SolverState s;
  s.fingerprint = structureFingerprint(nlp);
  s.x = result.x;
  s.lambda = result.lambda;
  s.zLower = result.zLower;
  s.zUpper = result.zUpper;
  return s;
}

void writeSolverState(const std::string& path, const SolverState& state) {
  if (!hostIsLittleEndian()) throw Error(path + ": solver states are written on little-endian machines only");
  if (state.zLower.size() != state.x.size() || state.zUpper.size() != state.x.size())
    throw Error(path + ": solver state with bound multipliers of the wrong size");
  std::ostringstream header;
  header << kMagic << "\nfingerprint " << std::hex << std::setw(16) << std::setfill('0') << state.fingerprint
         << std::dec << "\nvariables " << state.x.size() << "\nconstraints " << state.lambda.size() << "\n"
         << kLayout << "\n";
  std::string out = header.str();
  for (const Eigen::VectorXd* v : {&state.x, &state.lambda, &state.zLower, &state.zUpper}) appendDoubles(out, *v);
  writeFileAtomically(path, out);
}

SolverState readSolverState(const std::string& path) {
  if (!hostIsLittleEndian()) throw Error(path + ": solver states are read on little-endian machines only");
  const std::string text = readBinaryInputFile(path, "solver state");
  size_t pos = 0;
  int line = 0;
  auto nextLine = [&](const char* what) {
    const size_t end = text.find('\n', pos);
    ++line;
    if (end == std::string::npos) throw InputError({path, line}, "solver state", std::string("truncated: no ") + what);
    std::string l = text.substr(pos, end - pos);
    pos = end + 1;
    return l;
  };
  auto field = [&](const std::string& name) -> long long {
    const std::string l = nextLine(name.c_str());
    const std::string prefix = name + " ";
    if (l.compare(0, prefix.size(), prefix) != 0)
      throw InputError({path, line}, "solver state", "expected \"" + name + " VALUE\", found \"" + l + "\"");
    const std::string value = l.substr(prefix.size());
    std::size_t used = 0;
    long long v = -1;
    try {
      v = name == "fingerprint" ? static_cast<long long>(std::stoull(value, &used, 16)) : std::stoll(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size() || (name != "fingerprint" && v < 0))
      throw InputError({path, line}, "solver state", "bad " + name + " \"" + value + "\"");
    return v;
  };
  if (nextLine("header") != kMagic)
    throw InputError({path, 1}, "solver state", std::string("not a solver state file (its first line is not \"") + kMagic + "\")");
  SolverState s;
  s.fingerprint = static_cast<std::uint64_t>(field("fingerprint"));
  const long long n = field("variables");
  const long long m = field("constraints");
  if (nextLine("layout") != kLayout)
    throw InputError({path, line}, "solver state", std::string("unknown data layout (expected \"") + kLayout + "\")");
  const unsigned long long expected = 8ull * (3ull * static_cast<unsigned long long>(n) + static_cast<unsigned long long>(m));
  if (text.size() - pos != expected)
    throw InputError({path, line + 1}, "solver state",
                     "holds " + std::to_string(text.size() - pos) + " data bytes, not the " + std::to_string(expected) +
                         " that " + std::to_string(n) + " variables and " + std::to_string(m) + " constraints need");
  auto take = [&](Eigen::VectorXd& v, long long count) {
    v.resize(count);
    if (count > 0) std::memcpy(v.data(), text.data() + pos, 8 * static_cast<size_t>(count));
    pos += 8 * static_cast<size_t>(count);
  };
  take(s.x, n);
  take(s.lambda, m);
  take(s.zLower, n);
  take(s.zUpper, n);
  return s;
}

SolveResult warmStartFrom(const Nlp& nlp, const SolverState& previous, const Eigen::VectorXd& x,
                          const std::string& source) {
  if (previous.fingerprint != structureFingerprint(nlp) || previous.x.size() != nlp.numVariables() ||
      previous.lambda.size() != nlp.numConstraints())
    throw Error(source + ": its multipliers belong to another NLP structure (" + std::to_string(previous.x.size()) +
                " variables, " + std::to_string(previous.lambda.size()) + " constraints; this problem has " +
                std::to_string(nlp.numVariables()) + " and " + std::to_string(nlp.numConstraints()) +
                ", or another Jacobian pattern)");
  if (x.size() != nlp.numVariables()) throw Error(source + ": warm-start point of the wrong size");
  SolveResult r;
  r.x = x;
  r.lambda = previous.lambda;
  r.zLower = previous.zLower;
  r.zUpper = previous.zUpper;
  return r;
}

std::vector<DualResidual> largestDualResiduals(Nlp& nlp, const SolverState& state, int count) {
  const int n = nlp.numVariables();
  if (state.x.size() != n || state.lambda.size() != nlp.numConstraints() || state.zLower.size() != n ||
      state.zUpper.size() != n)
    throw Error("dual residuals: the state does not match the NLP's sizes");
  Eigen::VectorXd r(n);
  nlp.gradient(state.x.data(), r.data());
  std::vector<double> values(nlp.jacobianRows().size());
  nlp.jacobian(state.x.data(), values.data());
  addJacobianTransposeTimes(nlp, values.data(), state.lambda.data(), r.data());
  r += state.zUpper - state.zLower;
  // Fixed variables are parameters to Ipopt (fixed_variable_treatment
  // make_parameter): they have no stationarity condition.
  std::vector<double> lower(n), upper(n);
  nlp.variableBounds(lower.data(), upper.data());
  std::vector<DualResidual> all;
  all.reserve(n);
  for (int j = 0; j < n; ++j)
    if (lower[j] != upper[j]) all.push_back({j, r[j]});
  const auto larger = [](const DualResidual& a, const DualResidual& b) {
    return std::abs(a.value) != std::abs(b.value) ? std::abs(a.value) > std::abs(b.value) : a.variable < b.variable;
  };
  const int keep = std::max(0, std::min<int>(count, static_cast<int>(all.size())));
  std::partial_sort(all.begin(), all.begin() + keep, all.end(), larger);
  all.resize(keep);
  return all;
}

}  // namespace predgait::solver
