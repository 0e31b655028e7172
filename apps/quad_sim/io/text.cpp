#include "io/text.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace quadsmc::sim {

double parse_number(const std::string& text) {
  double value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars refuses a leading '+'
  const auto [ptr, ec] = std::from_chars(begin, end, value, std::chars_format::general);
  if (begin == end || ec != std::errc() || ptr != end) throw std::invalid_argument("not a number");
  if (!std::isfinite(value)) throw std::invalid_argument("not finite");
  return value;
}

std::string format_number(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, ptr) : std::string("nan");
}

bool written_number(const std::string& text, double low, double high, double& value) {
  try {
    value = parse_number(text);
  } catch (const std::invalid_argument&) {
    return false;
  }
  return value >= low && value <= high && format_number(value) == text;
}

bool written_whole(const std::string& text, std::int64_t low, std::int64_t high, std::int64_t& value) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size() && std::to_string(value) == text && value >= low &&
         value <= high;
}

std::vector<std::string> split_fields(const std::string& row) {
  std::vector<std::string> fields;
  for (std::size_t at = 0;;) {
    const std::size_t comma = row.find(',', at);
    fields.push_back(row.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (comma == std::string::npos) return fields;
    at = comma + 1;
  }
}

std::string echo(const std::string& text) {
  if (text.size() <= 80) return "'" + text + "'";
  return "'" + text.substr(0, 72) + "...' (" + std::to_string(text.size()) + " characters)";
}

}  // namespace quadsmc::sim
