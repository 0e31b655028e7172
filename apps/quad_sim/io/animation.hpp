// One flight as an animated GIF (quad_sim --animate): the vehicle's arms and rotors in 3-D with
// its trail and the reference, drawn by gnuplot's gif terminal (data/plots/animate.gp).
#pragma once

#include <string>
#include <vector>

#include "io/errors.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc::sim {

/// GIF frame delays are counted in 1/100 s: 4 per frame.
constexpr int kAnimationFramesPerSecond = 25;

/// What the animation draws of the vehicle: its hubs in the body frame (m), x forward.
struct AnimationVehicle {
  std::vector<double> hub_x, hub_y;
  std::string title;  ///< e.g. "Crazyflie 2.x, circle, rigid body, 500 Hz"
};

/// What the animation draws of `vehicle`: its hubs as the plant flies them, titled `title`.
AnimationVehicle animation_vehicle(const VehicleParams<double>& vehicle, const std::string& title);

/// The frames of a flight of `duration_s` played `speed` times faster than real time: one at
/// t0 and one every speed / 25 s of flight after it.
long long animation_frame_count(double duration_s, double speed);

/// Reads the flight back from `csv` (columns t, x, y, z, psi, theta, phi, x_ref, y_ref, z_ref),
/// and writes `gif`: the frames to a temporary beside it, renamed to `gif` once gnuplot has
/// drawn them all. Returns the number of frames; throws OutputError naming what failed (the
/// temporaries are removed then).
long long render_animation(const std::string& csv, const std::string& gif, double speed,
                           const AnimationVehicle& vehicle);

/// Several flights of one reference in one GIF (quad_sim compare --animate): each vehicle with
/// its trail in its own colour (`names` label them, in order), the first flight's reference, the
/// frames of the first flight's duration. Written as render_animation writes one flight.
long long render_comparison_animation(const std::vector<std::string>& csvs, const std::vector<std::string>& names,
                                      const std::string& gif, double speed, const AnimationVehicle& vehicle);

}  // namespace quadsmc::sim
