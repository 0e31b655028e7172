// The rows of a batch or a campaign shard, written in flight order as the workers hand them over
// (engine/ordered_pool.hpp): flushed every half second, so that a kill loses at most that much;
// a write error (a full disk) is caught on whichever worker wrote, stops the others, and is
// raised once they have stopped, the rows written so far kept for --resume; progress goes to
// standard error at most every quarter second.
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <string>

#include "io/output_file.hpp"

namespace quadsmc::sim {

class RowStream {
 public:
  /// `output` without a file (--no-output) writes nothing; `show` shows progress.
  RowStream(OutputFile& output, bool show);
  /// What the workers poll to stop early, once a write has failed.
  std::atomic<bool>* cancel() { return &stop_; }
  /// Writes `row` (nothing once a write has failed); false once one has.
  bool write(const std::string& row);
  /// Shows `text()` as the progress line when a quarter second has passed, or when `last`.
  template <class Text>
  void progress(bool last, Text&& text) {
    if (!show_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!last && now - last_shown_ < std::chrono::milliseconds(250)) return;
    last_shown_ = now;
    show_line(text());
  }
  /// After the workers: ends the progress line, raises a failed write, and completes the output
  /// with "# complete: ROWS rows". Throws OutputError.
  void finish(std::int64_t rows);
  /// Seconds since the stream began.
  double seconds() const;

 private:
  void show_line(const std::string& text) const;
  OutputFile& output_;
  const bool show_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_flush_ = start_, last_shown_ = start_;
  std::atomic<bool> stop_{false};
  std::exception_ptr write_error_;
};

}  // namespace quadsmc::sim
