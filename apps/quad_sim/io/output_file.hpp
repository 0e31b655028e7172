// Where quad_sim's output goes, written so that a file that looks complete is complete and
// nothing quad_sim did not create is replaced:
//  - "-" is standard output; a path that is not a regular file (a device, a FIFO, a socket,
//    /dev/stdout) is written directly and never replaced; a FIFO is waited for a reader for at
//    most 10 s, then refused;
//  - a regular file (new, or an existing writable one the user named) is written as PATH.partial
//    beside it, created exclusively with the umask's mode, and renamed over PATH once complete;
//  - a symbolic link is followed: its target is the path, by the same rules;
//  - an existing file without write permission is refused before the run.
// Every write error, standard output's too, is an OutputError naming the path and the reason.
// SIGINT, SIGTERM, SIGHUP and SIGPIPE remove the temporary (a batch's is kept, to be resumed)
// and exit with 128 + the signal's number.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

#include "io/errors.hpp"

namespace quadsmc::sim {

/// The temporary beside `path`: a later run finds it and says that a run was killed.
std::string partial_path(const std::string& path);

/// For --resume: when `content`, what the temporary `file` holds, is only the start of `header`
/// (a full disk while the header was written: no row finished; is_cut_header in io/text.hpp,
/// `free_prefix` its line that may differ), empties the file and writes `header` afresh.
/// Returns whether it did. Throws UsageError naming --resume and `path` when it cannot.
bool rewrite_cut_header(std::FILE* file, const std::string& path, const std::string& content, const std::string& header,
                        const std::string& free_prefix);

class OutputFile {
 public:
  OutputFile() = default;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// Removes an uncommitted temporary.
  ~OutputFile();

  /// Opens the output named by `option` (for messages), before the run. With `resume` the
  /// temporary of an earlier, killed run is opened for appending instead of a new one (its
  /// content is the caller's to check); it holds that run's finished flights, so it is never
  /// removed, only renamed by commit(). Throws UsageError (exit 2) when it cannot.
  void open(const std::string& path, const std::string& option, bool resume = false);

  std::FILE* file() const { return file_; }
  /// The file being written: PATH.partial for a regular file, else the path itself.
  const std::string& written_path() const { return written_; }
  bool is_replaced_atomically() const { return atomic_; }
  bool to_stdout() const { return file_ == stdout; }

  /// Flushes, and moves the temporary to `final_path` (PATH, or a sibling such as
  /// PATH.FAILED.csv). Throws OutputError; the temporary is removed then.
  void commit(const std::string& final_path);
  /// Flushes what is written so far (a batch's finished rows); throws OutputError.
  void flush();
  /// Writes `text`; throws OutputError naming the file and the reason.
  void write(const std::string& text);
  /// A failed write (a full disk) or an exception keeps the temporary: it holds finished flights
  /// that --resume continues from (batches and campaign shards).
  void keep_when_failed() { keep_ = true; }

  /// Where a regular-file output ends up: `path` with its symbolic links resolved.
  const std::string& target() const { return target_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  std::string option_, target_, written_;
  std::FILE* file_ = nullptr;
  bool atomic_ = false;
  bool owned_ = false;  // the temporary is this run's: removed when the run fails
  bool keep_ = false;   // ... unless it holds finished flights (keep_when_failed)
};

/// Installs the handlers of SIGINT, SIGTERM, SIGHUP and SIGPIPE: they remove `temporary`
/// (unless `keep`, for a batch that can be resumed), say so on standard error, and exit with
/// 128 + the signal's number. An empty path: nothing to remove.
void remove_on_signal(const std::string& temporary, bool keep);
/// After a commit: the signals have nothing left to remove.
void forget_on_signal();
/// A child process (gnuplot) the signals end with quad_sim (SIGTERM); 0: none.
void end_child_on_signal(long pid);

/// Writes `text` as the whole of `path` by OutputFile's rules (a report's tables); `option`
/// names it in messages. Throws UsageError or OutputError.
void write_whole_file(const std::string& path, const std::string& text, const std::string& option);

}  // namespace quadsmc::sim
