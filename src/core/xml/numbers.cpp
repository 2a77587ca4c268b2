#include "core/xml/numbers.h"
#include <charconv>
#include <cfloat>
#include <cmath>

namespace lp::xml {

namespace {
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
}  // namespace

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

std::optional<double> parseDouble(std::string_view text) {
  std::string_view s = trim(text);
  // from_chars does not take a leading '+', which people do write ("+1e-3").
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return std::nullopt;
  double value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  // Everything downstream is a 32-bit float: NaN, inf and magnitudes beyond the largest float
  // (which would become inf on conversion) are refused here, once for every scene number.
  if (ec != std::errc() || end != s.data() + s.size() || !(std::abs(value) <= double(FLT_MAX))) return std::nullopt;
  return value;
}

std::optional<int64_t> parseInteger(std::string_view text) {
  std::string_view s = trim(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return std::nullopt;
  int64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

std::optional<std::vector<double>> parseNumberList(std::string_view text) {
  std::vector<double> out;
  std::string_view s = trim(text);
  if (s.empty()) return std::nullopt;
  std::size_t i = 0;
  while (i <= s.size()) {
    // One item runs to the next comma or blank; a comma may be surrounded by blanks.
    std::size_t j = i;
    while (j < s.size() && s[j] != ',' && !isBlank(s[j])) ++j;
    const auto value = parseDouble(s.substr(i, j - i));
    if (!value) return std::nullopt;
    out.push_back(*value);
    while (j < s.size() && isBlank(s[j])) ++j;
    if (j < s.size() && s[j] == ',') {
      ++j;
      while (j < s.size() && isBlank(s[j])) ++j;
      if (j == s.size()) return std::nullopt;  // trailing comma
    }
    if (j >= s.size()) break;
    i = j;
  }
  return out;
}

}  // namespace lp::xml
