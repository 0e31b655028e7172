#include "cli/row_stream.hpp"

#include <cstdio>

namespace quadsmc::sim {

RowStream::RowStream(OutputFile& output, bool show) : output_(output), show_(show) {}

bool RowStream::write(const std::string& row) {
  if (write_error_) return false;
  if (output_.file() == nullptr) return true;
  try {
    output_.write(row);
    const auto now = std::chrono::steady_clock::now();
    if (now - last_flush_ > std::chrono::milliseconds(500)) {
      output_.flush();
      last_flush_ = now;
    }
  } catch (const OutputError&) {
    write_error_ = std::current_exception();
    stop_ = true;
    return false;
  }
  return true;
}

void RowStream::finish(std::int64_t rows) {
  if (show_) std::fputc('\n', stderr);
  if (write_error_) std::rethrow_exception(write_error_);
  if (output_.file() == nullptr) return;
  output_.write("# complete: " + std::to_string(rows) + " rows\n");
  output_.commit(output_.target());
}

double RowStream::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RowStream::show_line(const std::string& text) const { std::fprintf(stderr, "\r  %s", text.c_str()); }

}  // namespace quadsmc::sim
