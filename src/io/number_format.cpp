// Numbers as each output format writes them (io/number_format.hpp).
#include "io/number_format.hpp"

#include <fmt/format.h>

#include <cmath>

namespace iwdsim::io {

double significant(double x, int digits) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  const double p =
      std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(std::fabs(x)))));
  return std::round(x * p) / p;
}

std::string csv_number(double x) {
  return std::isfinite(x) ? fmt::format("{}", x) : std::string();
}

void append_csv_number(std::string& line, double x, int digits) {
  if (!std::isfinite(x)) return;
  if (digits > 0)
    fmt::format_to(std::back_inserter(line), "{:.{}g}", x, digits);
  else
    fmt::format_to(std::back_inserter(line), "{}", x);
}

nlohmann::json json_number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
}

nlohmann::ordered_json ordered_json_number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
}

nlohmann::json json_significant(double x, int digits) {
  return json_number(significant(x, digits));
}

std::string text_number(double x) {
  return fmt::format("{}", x);
}

}  // namespace iwdsim::io
