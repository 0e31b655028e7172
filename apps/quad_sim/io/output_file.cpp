#include "io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "io/text.hpp"

namespace quadsmc::sim {

std::string partial_path(const std::string& path) { return path + ".partial"; }

namespace {

std::string reason() { return std::strerror(errno); }

// A path as messages show it: whole unless absurdly long.
std::string shown(const std::string& path) { return path.size() <= 200 ? path : echo(path); }

// Where a regular file named by `path` is: a symbolic link's target (its own links resolved),
// or the path itself. A dangling link is refused.
std::string resolve_links(const std::string& path, const std::string& option) {
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return path;
  char resolved[PATH_MAX];
  if (::realpath(path.c_str(), resolved) == nullptr) {
    throw UsageError(option + ": " + shown(path) + " is a symbolic link to a missing or unreachable file (" + reason() +
                     ")");
  }
  return resolved;
}

// The handlers' state: the temporary to remove and the writer's note, in storage a signal
// handler may read.
char g_temporary[PATH_MAX + 16];
char g_writer_note[PATH_MAX + 16];
std::atomic<bool> g_remove{false};
std::atomic<bool> g_keep{false};
std::atomic<long> g_child{0};

void write_all(const char* text) {
  const std::size_t n = std::strlen(text);
  ssize_t ignored = ::write(2, text, n);
  static_cast<void>(ignored);
}

extern "C" void on_signal(int signal) {
  if (const long child = g_child.load(); child > 0) ::kill(static_cast<pid_t>(child), SIGTERM);
  if (g_writer_note[0] != '\0') ::unlink(g_writer_note);
  if (g_remove.load()) {
    if (g_keep.load()) {
      write_all("\nquad_sim: interrupted; the finished flights are kept in ");
      write_all(g_temporary);
      write_all(" (run the same command with --resume to complete it)\n");
    } else {
      ::unlink(g_temporary);
      write_all("\nquad_sim: interrupted; removed ");
      write_all(g_temporary);
      write_all("\n");
    }
  } else {
    write_all("\nquad_sim: interrupted\n");
  }
  ::_exit(128 + signal);
}

// The process holding a write lock on the open file `fd`, or 0 when none does. POSIX record
// locks (fcntl) are what NFS (its lock manager) and the cluster file systems also honour.
long lock_holder(int fd) {
  struct flock probe {};
  probe.l_type = F_WRLCK;
  probe.l_whence = SEEK_SET;
  if (::fcntl(fd, F_GETLK, &probe) != 0 || probe.l_type == F_UNLCK) return 0;
  return static_cast<long>(probe.l_pid);
}

// Takes the one-writer lock on `fd` for the whole run; returns false when another run holds it.
bool lock_for_writing(int fd) {
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  return ::fcntl(fd, F_SETLK, &lock) == 0;
}

// The writer's note beside a temporary, PATH.partial.writer: "host NAME process PID", which the
// lock itself cannot say (a lock names a process, not its host).
std::string writer_note_path(const std::string& written) { return written + ".writer"; }

void write_writer_note(const std::string& written) {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) return;  // the host is named where known
  const std::string note = "host " + std::string(host) + " process " + std::to_string(::getpid()) + "\n";
  const std::string path = writer_note_path(written);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return;
  const bool whole = ::write(fd, note.data(), note.size()) == static_cast<ssize_t>(note.size());
  ::close(fd);
  if (!whole || path.size() >= sizeof g_writer_note) {
    ::unlink(path.c_str());
    return;
  }
  std::memcpy(g_writer_note, path.c_str(), path.size() + 1);
}

void remove_writer_note() {
  if (g_writer_note[0] == '\0') return;
  ::unlink(g_writer_note);
  g_writer_note[0] = '\0';
}

// The host the note names for the lock's process `pid`, or "" (no note, another process's, or
// not a note this program writes: it is untrusted input).
std::string noted_host(const std::string& written, long pid) {
  std::FILE* f = std::fopen(writer_note_path(written).c_str(), "re");
  if (f == nullptr) return "";
  char line[320] = {};
  const bool read = std::fgets(line, sizeof line, f) != nullptr;
  std::fclose(f);
  char host[256] = {};
  long noted_pid = 0;
  if (!read || std::sscanf(line, "host %255s process %ld", host, &noted_pid) != 2) return "";
  for (const char* c = host; *c != '\0'; ++c) {
    if (!(std::isalnum(static_cast<unsigned char>(*c)) || *c == '.' || *c == '-' || *c == '_')) return "";
  }
  return pid <= 0 || noted_pid == pid ? host : "";
}

std::string other_writer(const std::string& written, long pid) {
  const std::string host = noted_host(written, pid);
  std::string who = pid > 0 ? "process " + std::to_string(pid) : "a process";
  who += host.empty() ? (pid > 0 ? "" : ", on another host") : " on host " + host;
  return shown(written) + " is being written by another run (" + who + "): one writer at a time; wait for it to end";
}

}  // namespace

void remove_on_signal(const std::string& temporary, bool keep) {
  g_remove.store(false);
  std::strncpy(g_temporary, temporary.c_str(), sizeof g_temporary - 1);
  g_keep.store(keep);
  g_remove.store(!temporary.empty());
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) ::sigaction(s, &action, nullptr);
}

void forget_on_signal() { g_remove.store(false); }

void end_child_on_signal(long pid) { g_child.store(pid); }

OutputFile::~OutputFile() {
  if (atomic_) remove_writer_note();
  if (file_ != nullptr && file_ != stdout) std::fclose(file_);
  if (file_ != nullptr && owned_ && !keep_) {
    forget_on_signal();
    ::unlink(written_.c_str());
  }
}

namespace {
// A device, a FIFO, a socket or /dev/stdout (through its links): opened to be written as it is,
// never replaced. A FIFO is opened without blocking: one nobody reads is waited for 10 s, not
// forever. Returns the descriptor; throws UsageError.
int open_in_place(const std::string& path, const std::string& option, bool fifo) {
  int fd = -1;
  if (fifo) {
    for (int tries = 0; tries < 1000 && fd < 0; ++tries) {
      fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
      if (fd < 0 && errno != ENXIO) break;
      if (fd < 0) ::usleep(10000);
    }
    if (fd < 0 && errno == ENXIO) {
      throw UsageError(option + ": no process reads the FIFO " + shown(path) +
                       " (waited 10 s): start its reader first");
    }
    if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  } else {
    fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  }
  if (fd < 0) throw UsageError(option + ": cannot write " + shown(path) + ": " + reason());
  return fd;
}
}  // namespace

void OutputFile::open(const std::string& path, const std::string& option, bool resume) {
  option_ = option;
  if (path == "-") {
    file_ = stdout;
    target_ = written_ = "standard output";
    return;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    const int fd = open_in_place(path, option, S_ISFIFO(st.st_mode));
    file_ = ::fdopen(fd, "w");
    target_ = written_ = path;
    return;
  }
  target_ = resolve_links(path, option);
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (exists && (::access(target_.c_str(), W_OK) != 0 || (st.st_mode & 0222) == 0)) {
    throw UsageError(option + ": " + shown(path) + " exists and is read-only: it is left as it is");
  }
  written_ = partial_path(target_);
  const int flags = resume ? (O_RDWR | O_APPEND | O_CLOEXEC) : (O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC);
  const int fd = ::open(written_.c_str(), flags, 0666);  // the umask gives the mode
  if (fd < 0 && errno == EEXIST) {
    const int existing = ::open(written_.c_str(), O_RDONLY | O_CLOEXEC);
    const long pid = existing >= 0 ? lock_holder(existing) : 0;
    if (existing >= 0) ::close(existing);
    if (pid != 0) throw UsageError(option + ": " + other_writer(written_, pid));
    throw UsageError(option + ": " + shown(written_) + " is there: a run writing " + shown(path) +
                     " was killed; remove it (a killed --batch or campaign shard continues with --resume)");
  }
  if (fd < 0 && resume && errno == ENOENT) {
    throw UsageError("--resume: no " + shown(written_) + " to resume (the run is complete, or never started)");
  }
  if (fd < 0) throw UsageError(option + ": cannot write " + shown(path) + ": " + reason());
  if (!lock_for_writing(fd)) {  // held until the file is renamed and closed (commit) or the run ends
    const long pid = lock_holder(fd);
    ::close(fd);
    throw UsageError((resume ? std::string("--resume") : option) + ": " + other_writer(written_, pid));
  }
  write_writer_note(written_);
  file_ = ::fdopen(fd, resume ? "a+" : "w");
  atomic_ = true;
  owned_ = !resume;
  remove_on_signal(written_, resume);
}

void OutputFile::fail(const std::string& what) {
  std::string message = option_ + ": " + what + " " + written_ + " failed: " + reason();
  if (atomic_) remove_writer_note();
  if (file_ != nullptr && file_ != stdout) std::fclose(file_);
  if (owned_ && !keep_) {
    forget_on_signal();
    ::unlink(written_.c_str());
  } else if (atomic_ && keep_) {
    forget_on_signal();
    message += "; the finished flights are kept in " + shown(written_) +
               ": make room, then run the same command with --resume";
  }
  file_ = nullptr;
  throw OutputError(message);
}

void OutputFile::write(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("writing");
}

void OutputFile::flush() {
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail("writing");
}

void OutputFile::commit(const std::string& final_path) {
  flush();
  if (file_ == stdout) {
    file_ = nullptr;
    return;
  }
  errno = 0;
  if (atomic_ && ::fsync(::fileno(file_)) != 0) fail("writing");
  if (!atomic_) {
    if (std::fclose(file_) != 0) {
      file_ = nullptr;
      fail("writing");
    }
    file_ = nullptr;
    return;
  }
  // a sibling the run did not open (PATH.FAILED.csv) is replaced only where the user could write it
  struct stat existing {};
  if (final_path != target_ && ::stat(final_path.c_str(), &existing) == 0 &&
      (::access(final_path.c_str(), W_OK) != 0 || (existing.st_mode & 0222) == 0 || !S_ISREG(existing.st_mode))) {
    std::fclose(file_);
    file_ = nullptr;
    forget_on_signal();
    owned_ = false;  // the rows stay where they are
    throw OutputError(option_ + ": " + shown(final_path) +
                      " exists and is read-only (or not a regular file): it is "
                      "left as it is; the rows are kept in " +
                      shown(written_));
  }
  // renamed while this run still holds the lock: no second writer can open the temporary and
  // append to the complete file after it
  if (std::rename(written_.c_str(), final_path.c_str()) != 0) {
    const std::string message = option_ + ": renaming " + written_ + " to " + final_path + " failed: " + reason();
    std::fclose(file_);
    file_ = nullptr;
    forget_on_signal();
    if (owned_) ::unlink(written_.c_str());
    throw OutputError(message);
  }
  forget_on_signal();
  remove_writer_note();
  atomic_ = owned_ = false;
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) throw OutputError(option_ + ": writing " + final_path + " failed: " + reason());
}

bool rewrite_cut_header(std::FILE* file, const std::string& path, const std::string& content, const std::string& header,
                        const std::string& free_prefix) {
  if (!is_cut_header(content, header, free_prefix)) return false;
  std::rewind(file);
  if (std::fflush(file) != 0 || ::ftruncate(::fileno(file), 0) != 0 ||
      std::fwrite(header.data(), 1, header.size(), file) != header.size() || std::fflush(file) != 0) {
    throw UsageError("--resume: cannot write the header of " + path + " again: " + std::strerror(errno));
  }
  return true;
}

void write_whole_file(const std::string& path, const std::string& text, const std::string& option) {
  OutputFile f;
  f.open(path, option);
  f.write(text);
  f.commit(f.target());
}

}  // namespace quadsmc::sim
