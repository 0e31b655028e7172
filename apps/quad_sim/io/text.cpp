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

namespace {
bool starts_with(const std::string& text, const std::string& start) {
  return text.compare(0, start.size(), start) == 0;
}
}  // namespace

bool is_cut_header(const std::string& content, const std::string& header, const std::string& free_prefix) {
  std::size_t at = 0, header_at = 0;
  while (at < content.size()) {
    if (header_at >= header.size()) return false;  // more lines than the header has
    const std::size_t header_end = header.find('\n', header_at);
    if (header_end == std::string::npos) return false;  // not a header of whole lines
    const std::string expected = header.substr(header_at, header_end - header_at);
    const bool free = !free_prefix.empty() && starts_with(expected, free_prefix);
    const std::size_t end = content.find('\n', at);
    const std::string line = content.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (end == std::string::npos) {  // the unfinished last line
      return free ? starts_with(line, free_prefix) || starts_with(free_prefix, line) : starts_with(expected, line);
    }
    if (free ? !starts_with(line, free_prefix) : line != expected) return false;
    at = end + 1;
    header_at = header_end + 1;
  }
  return header_at < header.size();  // whole lines of it, but not all of them
}

std::string echo(const std::string& text) {
  if (text.size() <= 80) return "'" + text + "'";
  return "'" + text.substr(0, 72) + "...' (" + std::to_string(text.size()) + " characters)";
}

}  // namespace quadsmc::sim
