#include "io/plot.hpp"

#include "io/output_file.hpp"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace quadsmc::sim {

namespace {

// The figures of one run: script name (in data/plots) and the PNG it writes.
const char* const kFigures[][2] = {
    {"fig3_path.gp", "fig3_path.png"},     {"fig4_tracking.gp", "fig4_tracking.png"},
    {"fig5_errors.gp", "fig5_errors.png"}, {"fig6_attitude.gp", "fig6_attitude.png"},
    {"rotors.gp", "rotors.png"},           {"surfaces.gp", "surfaces.png"},
};

void make_directories(const std::string& path, const std::string& option = "--plot") {
  std::string partial;
  for (std::size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      if (!partial.empty() && ::mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST) {
        throw OutputError(option + ": cannot create directory " + partial + ": " + std::strerror(errno));
      }
    }
    if (i < path.size()) partial += path[i];
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw OutputError(option + ": " + path + " is not a directory");
  }
}

// gnuplot string literal in single quotes: a quote is doubled.
std::string gnuplot_string(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("''") : std::string(1, c);
  return q + "'";
}

int run_gnuplot(const std::string& definitions, const std::string& script) {
  std::string e_flag = "-e", def = definitions, scr = script, prog = "gnuplot";
  char* argv[] = {prog.data(), e_flag.data(), def.data(), scr.data(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, environ);
  if (rc != 0)
    throw OutputError(std::string("--plot: cannot run gnuplot: ") + std::strerror(rc) +
                      " (install it: apt-get install gnuplot-nox)");
  end_child_on_signal(long(pid));  // a signal to quad_sim ends gnuplot too
  int status = 0;
  const pid_t waited = ::waitpid(pid, &status, 0);
  end_child_on_signal(0);
  if (waited < 0) throw OutputError("--plot: waitpid failed");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string plot_script_dir() {
  if (const char* env = std::getenv("QUADSMC_PLOT_DIR"); env != nullptr && *env != '\0') return env;
  // installed: <prefix>/bin/quad_sim next to <prefix>/share/quadsmc/plots
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string dir(exe, std::size_t(n));
    dir = dir.substr(0, dir.rfind('/'));
    const std::string installed = dir + "/../share/quadsmc/plots";
    struct stat st {};
    if (::stat((installed + "/fig3_path.gp").c_str(), &st) == 0) return installed;
  }
  return QUADSMC_PLOT_SCRIPTS_SOURCE;  // the build tree: the scripts in the source's data/plots
}

std::vector<std::string> render_plots(const std::string& csv, const std::string& out_dir,
                                      const RunFigureLabels& labels) {
  make_directories(out_dir);
  const std::string scripts = plot_script_dir();
  std::vector<std::string> written;
  for (const auto& figure : kFigures) {
    const std::string script = scripts + "/" + figure[0];
    const std::string png = out_dir + "/" + figure[1];
    struct stat st {};
    if (::stat(script.c_str(), &st) != 0) {
      throw OutputError("--plot: missing gnuplot script " + script + " (set QUADSMC_PLOT_DIR)");
    }
    char numbers[128];
    std::snprintf(numbers, sizeof numbers, "; speed_max=%.17g; thrust_coeff=%.17g", labels.rotor_speed_max,
                  labels.thrust_coeff);
    const std::string definitions = "csv=" + gnuplot_string(csv) + "; png=" + gnuplot_string(png) +
                                    "; dir=" + gnuplot_string(scripts) + "; label=" + gnuplot_string(labels.title) +
                                    "; voltages=" + (labels.voltages ? "1" : "0") + numbers;
    if (run_gnuplot(definitions, script) != 0) throw OutputError("--plot: gnuplot failed on " + script);
    written.push_back(png);
  }
  return written;
}

void make_plot_directory(const std::string& dir, const std::string& option) { make_directories(dir, option); }

void run_plot_script(const std::string& name, const std::vector<std::pair<std::string, std::string>>& variables) {
  const std::string scripts = plot_script_dir();
  const std::string script = scripts + "/" + name;
  struct stat st {};
  if (::stat(script.c_str(), &st) != 0)
    throw OutputError("missing gnuplot script " + script + " (set QUADSMC_PLOT_DIR)");
  std::string definitions = "dir=" + gnuplot_string(scripts);
  for (const auto& [key, value] : variables) definitions += "; " + key + "=" + gnuplot_string(value);
  if (run_gnuplot(definitions, script) != 0) throw OutputError("gnuplot failed on " + script);
}

}  // namespace quadsmc::sim
