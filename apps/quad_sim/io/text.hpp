// Numbers and fields as quad_sim writes and reads them: locale-independent, shortest round-trip
// form, comma-separated rows without quoting (its fields hold no commas).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace quadsmc::sim {

/// Locale-independent number parsing: the whole string, finite. Throws std::invalid_argument.
double parse_number(const std::string& text);
/// Shortest text that reads back to the same double.
std::string format_number(double value);
/// Whether `text` is a number as quad_sim writes it (format_number's form) in [low, high]; sets value.
bool written_number(const std::string& text, double low, double high, double& value);
/// Whether `text` is a whole number as quad_sim writes it (no sign '+', no leading zero) in
/// [low, high]; sets value.
bool written_whole(const std::string& text, std::int64_t low, std::int64_t high, std::int64_t& value);
/// The comma-separated fields of a CSV row quad_sim wrote.
std::vector<std::string> split_fields(const std::string& row);
/// Whether `content` is the start of `header` (whole lines, each ending in '\n') that a failed
/// write cut short, such as a full disk while the header was written: every complete line is
/// header's, but for the one starting with `free_prefix`, which may differ (a resume given from
/// another command line or path), and an unfinished last line is the start of header's. Such a
/// file holds no row: a resume writes the header afresh. Empty content is such a start.
bool is_cut_header(const std::string& content, const std::string& header, const std::string& free_prefix);
/// A value as messages quote it: 'text', cut to about 80 characters.
std::string echo(const std::string& text);

}  // namespace quadsmc::sim
