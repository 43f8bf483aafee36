// Numbers as each output format writes them (docs/architecture.md, "The formats kit"): one
// function per format, with one rule for NaN and infinity per format: CSV leaves the cell
// empty, JSON writes null, message text writes "nan", "inf" and "-inf".
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace iwdsim::io {

/// Rounds to `digits` significant digits so the JSON stays small and readable (0, NaN and ±inf
/// are returned as they are).
double significant(double x, int digits = 6);

/// A CSV cell: the shortest text that reads back as the same double ("0.1", "1e+300"); empty for
/// NaN and ±inf.
std::string csv_number(double x);

/// Appends a CSV cell to `line`: `digits` significant digits (as "{:.Ng}") or, with digits 0,
/// the shortest round-trip text; nothing (an empty cell) for NaN and ±inf. For the writers of
/// long files (timeseries.csv, requirements.csv), which keep their digits.
void append_csv_number(std::string& line, double x, int digits = 0);

/// A JSON number: the value, null for NaN and ±inf.
nlohmann::json json_number(double x);
nlohmann::ordered_json ordered_json_number(double x);
/// A JSON number rounded to `digits` significant digits (significant()), null for NaN and ±inf.
nlohmann::json json_significant(double x, int digits = 6);

/// A number in a message or a YAML value: the shortest round-trip text; "nan", "inf", "-inf".
std::string text_number(double x);

}  // namespace iwdsim::io
