#include "io/animation.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "io/plot.hpp"
#include "io/text.hpp"

namespace quadsmc::sim {

namespace {

// The columns the animation reads, in this order.
const char* const kColumns[] = {"t", "x", "y", "z", "psi", "theta", "phi", "x_ref", "y_ref", "z_ref"};
constexpr int kColumnCount = 10;

struct FlightRow {
  double value[kColumnCount];  // kColumns' values
};

// The flight's rows from quad_sim's CSV: '#' lines skipped, columns found by name in the header.
std::vector<FlightRow> read_flight(const std::string& csv) {
  std::ifstream in(csv);
  if (!in) throw OutputError("--animate: cannot read " + csv + ": " + std::strerror(errno));
  std::string line;
  long long line_number = 0;
  while (std::getline(in, line) && ++line_number && !line.empty() && line[0] == '#') {
  }
  const std::vector<std::string> header = split_fields(line);
  int index[kColumnCount];
  for (int c = 0; c < kColumnCount; ++c) {
    const auto found = std::find(header.begin(), header.end(), kColumns[c]);
    if (found == header.end()) throw OutputError("--animate: " + csv + " has no column " + kColumns[c]);
    index[c] = int(found - header.begin());
  }
  std::vector<FlightRow> rows;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;  // the provenance and the completion note
    const std::vector<std::string> fields = split_fields(line);
    FlightRow row{};
    for (int c = 0; c < kColumnCount; ++c) {
      try {  // quad_sim's own reading of a number: locale-independent, whole field, finite
        row.value[c] = parse_number(std::size_t(index[c]) < fields.size() ? fields[std::size_t(index[c])] : "");
      } catch (const std::invalid_argument&) {
        throw OutputError("--animate: " + csv + ": line " + std::to_string(line_number) + " has no number in column " +
                          kColumns[c]);
      }
    }
    rows.push_back(row);
  }
  if (rows.empty()) throw OutputError("--animate: " + csv + " holds no rows");
  return rows;
}

// The last row at or before time t (rows are in time order).
std::size_t row_at(const std::vector<FlightRow>& rows, double t) {
  const double tolerance = 1e-9 * std::max(1.0, std::fabs(t));
  std::size_t lo = 0, hi = rows.size();
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (rows[mid].value[0] <= t + tolerance ? lo : hi) = mid;
  }
  return lo;
}

struct Scene {
  double low[3], high[3];  // the drawn box (m)
  double scale;            // the vehicle is drawn this many times its size
  double disc_radius;      // of each rotor as drawn (m): 0.45 of the longest arm drawn
};

// A cube around the paths and the reference, and a scale that draws the arms 8 % of its side.
Scene scene_of(const std::vector<std::vector<FlightRow>>& flights, const AnimationVehicle& v) {
  const std::vector<FlightRow>& rows = flights.front();
  Scene s{};
  for (int a = 0; a < 3; ++a) {
    s.low[a] = s.high[a] = rows[0].value[1 + a];
    for (const std::vector<FlightRow>& flight : flights) {
      for (const FlightRow& r : flight) {
        for (double p : {r.value[1 + a], r.value[7 + a]}) {
          s.low[a] = std::min(s.low[a], p);
          s.high[a] = std::max(s.high[a], p);
        }
      }
    }
  }
  double side = 0.5;
  for (int a = 0; a < 3; ++a) side = std::max(side, s.high[a] - s.low[a]);
  side *= 1.2;
  for (int a = 0; a < 3; ++a) {
    const double mid = (s.low[a] + s.high[a]) / 2;
    s.low[a] = mid - side / 2;
    s.high[a] = mid + side / 2;
  }
  double arm = 0;
  for (std::size_t i = 0; i < v.hub_x.size(); ++i) arm = std::max(arm, std::hypot(v.hub_x[i], v.hub_y[i]));
  s.scale = arm > 0 ? std::max(1.0, 0.08 * side / arm) : 1.0;
  s.disc_radius = 0.45 * s.scale * arm;
  return s;
}

// World position of body point (bx, by, 0) of `row`: p + Rz(psi) Ry(theta) Rx(phi) b (docs/frames.md).
void body_to_world(const FlightRow& row, double bx, double by, double out[3]) {
  const double cps = std::cos(row.value[4]), sps = std::sin(row.value[4]);
  const double cth = std::cos(row.value[5]), sth = std::sin(row.value[5]);
  const double cph = std::cos(row.value[6]), sph = std::sin(row.value[6]);
  out[0] = row.value[1] + cps * cth * bx + (cps * sth * sph - sps * cph) * by;
  out[1] = row.value[2] + sps * cth * bx + (sps * sth * sph + cps * cph) * by;
  out[2] = row.value[3] - sth * bx + cth * sph * by;
}

// One frame's vehicle: an arm to each hub, a disc at each (front rotors red, rear blue; or all
// in `colour` when it is not negative), as gnuplot blocks "x y z colour"; with `end_frame` the
// frame ends with two blank lines (gnuplot's index).
void write_vehicle(std::FILE* f, const FlightRow& row, const AnimationVehicle& v, const Scene& scene,
                   long colour_of_all = -1, bool end_frame = true) {
  double centre[3], p[3];
  body_to_world(row, 0, 0, centre);
  const double radius = scene.disc_radius;
  for (std::size_t i = 0; i < v.hub_x.size(); ++i) {
    const double hx = scene.scale * v.hub_x[i], hy = scene.scale * v.hub_y[i];
    body_to_world(row, hx, hy, p);
    const long arm_colour = colour_of_all >= 0 ? colour_of_all : 0;
    std::fprintf(f, "%.6g %.6g %.6g %ld\n%.6g %.6g %.6g %ld\n\n", centre[0], centre[1], centre[2], arm_colour, p[0],
                 p[1], p[2], arm_colour);
    const long colour = colour_of_all >= 0 ? colour_of_all : v.hub_x[i] > 0 ? 0xd62728 : 0x1f77b4;
    for (int k = 0; k <= 16; ++k) {
      const double a = 2 * 3.14159265358979323846 * k / 16;
      body_to_world(row, hx + radius * std::cos(a), hy + radius * std::sin(a), p);
      std::fprintf(f, "%.6g %.6g %.6g %ld\n", p[0], p[1], p[2], colour);
    }
    std::fprintf(f, "\n");
  }
  if (end_frame) std::fprintf(f, "\n");
}

struct Temporaries {
  std::vector<std::string> paths;
  ~Temporaries() {
    for (const std::string& p : paths) std::remove(p.c_str());
  }
};

std::FILE* open_temporary(const std::string& path, Temporaries& t) {
  std::FILE* f = std::fopen(path.c_str(), "w");  // the name is this run's (GIF.*.partial)
  if (f == nullptr) throw OutputError("--animate: cannot write " + path + ": " + std::strerror(errno));
  t.paths.push_back(path);
  return f;
}

void close_temporary(std::FILE* f, const std::string& path) {
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw OutputError("--animate: cannot write " + path + ": " + std::strerror(errno));
}

// An animation's three frame files beside its GIF: gnuplot's settings, the drawn vehicles, the paths.
struct FrameFiles {
  std::string scene_path, vehicle_path, path_path, partial;
  std::FILE *settings, *drawn, *path;
  FrameFiles(const std::string& gif, Temporaries& t)
      : scene_path(gif + ".scene.partial"),
        vehicle_path(gif + ".vehicle.partial"),
        path_path(gif + ".path.partial"),
        partial(gif + ".partial"),
        settings(nullptr),
        drawn(open_temporary(vehicle_path, t)),
        path(open_temporary(path_path, t)) {
    settings = open_temporary(scene_path, t);
  }
};

// The scene's ranges into the settings, the frame files closed, then gnuplot draws `script` into
// GIF.partial, renamed to `gif` once complete.
void draw_frames(FrameFiles& files, const Scene& scene, Temporaries& temporaries, const std::string& script,
                 const std::string& gif, const std::string& label) {
  const char axis[] = {'x', 'y', 'z'};
  for (int a = 0; a < 3; ++a)
    std::fprintf(files.settings, "set %crange [%.6g:%.6g]\n", axis[a], scene.low[a], scene.high[a]);
  close_temporary(files.drawn, files.vehicle_path);
  close_temporary(files.path, files.path_path);
  close_temporary(files.settings, files.scene_path);
  temporaries.paths.push_back(files.partial);
  std::remove(files.partial.c_str());  // gnuplot's own temporary of an earlier, killed run
  run_plot_script(script, {{"gif", files.partial},
                           {"scene", files.scene_path},
                           {"vehicle", files.vehicle_path},
                           {"path", files.path_path},
                           {"label", label}});
  if (std::rename(files.partial.c_str(), gif.c_str()) != 0) {
    throw OutputError("--animate: cannot write " + gif + ": " + std::strerror(errno));
  }
}

}  // namespace

AnimationVehicle animation_vehicle(const VehicleParams<double>& vehicle, const std::string& title) {
  const auto g = RotorGeometry<double>::from(vehicle.airframe, vehicle.arm_length, vehicle.rotor);
  AnimationVehicle v;
  for (int i = 0; i < 4; ++i) {
    v.hub_x.push_back(g.x[i]);
    v.hub_y.push_back(g.y[i]);
  }
  v.title = title;
  return v;
}

long long animation_frame_count(double duration_s, double speed) {
  return static_cast<long long>(std::floor(duration_s * kAnimationFramesPerSecond / speed + 1e-9)) + 1;
}

long long render_animation(const std::string& csv, const std::string& gif, double speed,
                           const AnimationVehicle& vehicle) {
  const std::vector<FlightRow> rows = read_flight(csv);
  const double t0 = rows.front().value[0];
  const long long frames = animation_frame_count(rows.back().value[0] - t0, speed);
  const Scene scene = scene_of({rows}, vehicle);
  Temporaries temporaries;
  FrameFiles files(gif, temporaries);
  std::FILE *const drawn = files.drawn, *const path = files.path, *const settings = files.settings;
  std::fprintf(settings, "n_frames = %lld\nscale = %.3g\narray frame_time[%lld]\n", frames, scene.scale, frames);
  for (long long k = 0; k < frames; ++k) {
    const FlightRow& row = rows[row_at(rows, t0 + double(k) * speed / kAnimationFramesPerSecond)];
    write_vehicle(drawn, row, vehicle, scene);
    std::fprintf(path, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", row.value[0], row.value[1], row.value[2], row.value[3],
                 row.value[7], row.value[8], row.value[9]);
    std::fprintf(settings, "frame_time[%lld] = %.9g\n", k + 1, row.value[0]);  // the row drawn, gnuplot counts from 1
  }
  draw_frames(files, scene, temporaries, "animate.gp", gif, vehicle.title);
  return frames;
}

long long render_comparison_animation(const std::vector<std::string>& csvs, const std::vector<std::string>& names,
                                      const std::string& gif, double speed, const AnimationVehicle& vehicle) {
  // one colour per flight, as data/plots/compare_*.gp's line types
  static const long kColours[] = {0x1f77b4, 0x2ca02c, 0xff7f0e, 0x9467bd, 0x8c564b, 0xe377c2};
  if (csvs.empty() || csvs.size() != names.size() || csvs.size() > sizeof kColours / sizeof kColours[0])
    throw OutputError("--animate: between 1 and 6 flights, each with a name");
  std::vector<std::vector<FlightRow>> flights;
  for (const std::string& csv : csvs) flights.push_back(read_flight(csv));
  const std::vector<FlightRow>& first = flights.front();
  const double t0 = first.front().value[0];
  const long long frames = animation_frame_count(first.back().value[0] - t0, speed);
  const Scene scene = scene_of(flights, vehicle);
  Temporaries temporaries;
  FrameFiles files(gif, temporaries);
  std::FILE *const drawn = files.drawn, *const path = files.path, *const settings = files.settings;
  std::string name_list;
  for (const std::string& n : names) name_list += (name_list.empty() ? "" : " ") + n;
  std::fprintf(settings, "n_frames = %lld\nn_flights = %zu\nscale = %.3g\nnames = \"%s\"\narray frame_time[%lld]\n",
               frames, flights.size(), scene.scale, name_list.c_str(), frames);
  // path: index 0 the first flight's reference, index f its flight f (frame k on line k)
  for (std::size_t f = 0; f <= flights.size(); ++f) {
    const std::vector<FlightRow>& rows = flights[f == 0 ? 0 : f - 1];
    for (long long k = 0; k < frames; ++k) {
      const FlightRow& row = rows[row_at(rows, t0 + double(k) * speed / kAnimationFramesPerSecond)];
      const int at = f == 0 ? 7 : 1;
      std::fprintf(path, "%.9g %.9g %.9g %.9g\n", row.value[0], row.value[at], row.value[at + 1], row.value[at + 2]);
    }
    std::fprintf(path, "\n\n");
  }
  for (long long k = 0; k < frames; ++k) {
    const double t = t0 + double(k) * speed / kAnimationFramesPerSecond;
    for (std::size_t f = 0; f < flights.size(); ++f) {
      write_vehicle(drawn, flights[f][row_at(flights[f], t)], vehicle, scene, kColours[f], f + 1 == flights.size());
    }
    std::fprintf(settings, "frame_time[%lld] = %.9g\n", k + 1, first[row_at(first, t)].value[0]);
  }
  draw_frames(files, scene, temporaries, "compare_animate.gp", gif, vehicle.title);
  return frames;
}

}  // namespace quadsmc::sim
