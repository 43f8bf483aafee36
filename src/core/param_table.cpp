// Parameter tables: ranges, their words in the error lines, and the problem lines themselves.
#include "core/param_table.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace iwdsim::core {

namespace {
constexpr double kUnbounded = 1e299;  // |bound| beyond this: no bound
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string join_key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

bool Range::contains(double x) const {
  if (std::isnan(x)) return false;
  if (min_open ? !(x > min) : !(x >= min)) return false;
  if (max_open ? !(x < max) : !(x <= max)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_min = min > -kUnbounded, has_max = max < kUnbounded;
  if (!has_min && !has_max) return "a finite number";
  if (has_min && !has_max)
    return std::string("a number ") + (min_open ? ">" : ">=") + " " + format_number(min);
  if (!has_min)
    return std::string("a number ") + (max_open ? "<" : "<=") + " " + format_number(max);
  return std::string("a number in ") + (min_open ? "(" : "[") + format_number(min) + ", " +
         format_number(max) + (max_open ? ")" : "]");
}

std::string Range::describe_whole() const {
  return "a whole number in [" + std::to_string(static_cast<long long>(min)) + ", " +
         std::to_string(static_cast<long long>(max)) + "]";
}

std::string ParamProblem::to_string() const {
  std::string s;
  if (!key_path.empty()) s += key_path + ": ";
  s += "found " + found;
  if (!allowed.empty()) s += "; allowed " + allowed;
  return s;
}

std::vector<std::string> to_strings(const std::vector<ParamProblem>& problems) {
  std::vector<std::string> out;
  for (const auto& p : problems) out.push_back(p.to_string());
  return out;
}

void require_valid(const std::string& what, const std::vector<std::string>& problems) {
  if (problems.empty()) return;
  std::string msg = "invalid " + what + ":";
  for (const auto& p : problems) msg += " " + p + ";";
  throw std::invalid_argument(msg);
}

namespace detail {

bool in_range_si(const Range& r, const Scale& s, double si) {
  Range q = r;
  if (q.min > -kUnbounded) q.min = s.to_si(q.min);
  if (q.max < kUnbounded) q.max = s.to_si(q.max);
  return q.contains(si) && std::isfinite(si);
}

}  // namespace detail

}  // namespace iwdsim::core
