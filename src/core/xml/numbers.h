// Strict, locale-independent number parsing for scene files: a value is accepted only when the
// whole string (surrounding blanks aside) is one number.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lp::xml {

// A finite number that a 32-bit float can hold (|v| <= 3.4e38): "inf", "nan", "1e39" are not.
std::optional<double> parseDouble(std::string_view text);
std::optional<int64_t> parseInteger(std::string_view text);
// Splits "1, 2, 3" or "1 2 3" (or a mix); nullopt when any item is not a number or empty.
std::optional<std::vector<double>> parseNumberList(std::string_view text);
std::string_view trim(std::string_view text);

}  // namespace lp::xml
