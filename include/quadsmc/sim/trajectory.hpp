// quadsmc: analytic reference trajectories for x, y, z and yaw, with the derivatives the
// controller uses (position, velocity, acceleration; yaw, rate, acceleration).
// Allocation-free.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadsmc/control/setpoint.hpp"
#include "quadsmc/core/trig.hpp"

namespace quadsmc {

enum class PathKind : std::uint8_t {
  hover,    ///< stay at `center`
  step,     ///< `center` until step_time, then center + step_offset (a jump: no derivatives)
  circle,   ///< radius in the horizontal plane around `center`, angular rate `rate`
  helix,    ///< circle while climbing at climb_rate (the paper's Fig. 3)
  figure8,  ///< Lissajous x = r sin(w t), y = (r/2) sin(2 w t): a figure eight
};

/// Horizontal paths start at their phase 0: circle and helix at center + (radius, 0, 0),
/// figure8 at center.
template <class Scalar>
struct PathParams {
  PathKind kind = PathKind::circle;
  Vector3<Scalar> center = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(1));  ///< (m)
  Scalar radius = Scalar(1);        ///< circle/helix radius, figure8 half-width (m)
  Scalar rate = Scalar(0.5);        ///< angular rate along the path (rad/s)
  Scalar climb_rate = Scalar(0.1);  ///< helix vertical speed (m/s)
  Vector3<Scalar> step_offset = Vector3<Scalar>(Scalar(1), Scalar(1), Scalar(0));  ///< step size (m)
  Scalar step_time = Scalar(1);                                                    ///< step instant (s)
};

enum class YawKind : std::uint8_t {
  constant,  ///< psi_d = yaw0
  ramp,      ///< psi_d = yaw0 + yaw_rate t (any number of turns)
  sinusoid,  ///< psi_d = yaw0 + amplitude sin(frequency t)
};

template <class Scalar>
struct YawParams {
  YawKind kind = YawKind::constant;
  Scalar yaw0 = Scalar(0);         ///< (rad)
  Scalar rate = Scalar(0.1);       ///< ramp rate (rad/s)
  Scalar amplitude = Scalar(0.5);  ///< sinusoid amplitude (rad)
  Scalar frequency = Scalar(0.5);  ///< sinusoid angular frequency (rad/s)
};

template <class Scalar>
Setpoint<Scalar> evaluate_path(const PathParams<Scalar>& p, Scalar t) {
  Setpoint<Scalar> s;
  s.position = p.center;
  switch (p.kind) {
    case PathKind::hover: break;
    case PathKind::step:
      if (t >= p.step_time) s.position += p.step_offset;
      break;
    case PathKind::helix:
      s.position[2] += p.climb_rate * t;
      s.velocity[2] = p.climb_rate;
      [[fallthrough]];
    case PathKind::circle: {
      const SinCos<Scalar> phase = sin_cos(p.rate * t);
      const Scalar c = phase.cos, sn = phase.sin;
      const Scalar r = p.radius, w = p.rate;
      s.position[0] += r * c;
      s.position[1] += r * sn;
      s.velocity[0] = -r * w * sn;
      s.velocity[1] = r * w * c;
      s.acceleration[0] = -r * w * w * c;
      s.acceleration[1] = -r * w * w * sn;
      break;
    }
    case PathKind::figure8: {
      const Scalar r = p.radius, w = p.rate;
      const Scalar half = r / Scalar(2);
      const SinCos<Scalar> phase = sin_cos(p.rate * t), double_phase = sin_cos(Scalar(2) * p.rate * t);
      s.position[0] += r * phase.sin;
      s.position[1] += half * double_phase.sin;
      s.velocity[0] = r * w * phase.cos;
      s.velocity[1] = Scalar(2) * half * w * double_phase.cos;
      s.acceleration[0] = -r * w * w * phase.sin;
      s.acceleration[1] = -Scalar(4) * half * w * w * double_phase.sin;
      break;
    }
  }
  return s;
}

template <class Scalar>
void evaluate_yaw(const YawParams<Scalar>& y, Scalar t, Setpoint<Scalar>& s) {
  s.yaw = y.yaw0;
  s.yaw_rate = Scalar(0);
  s.yaw_accel = Scalar(0);
  switch (y.kind) {
    case YawKind::constant: break;
    case YawKind::ramp:
      s.yaw += y.rate * t;
      s.yaw_rate = y.rate;
      break;
    case YawKind::sinusoid: {
      const SinCos<Scalar> phase = sin_cos(y.frequency * t);
      s.yaw += y.amplitude * phase.sin;
      s.yaw_rate = y.amplitude * y.frequency * phase.cos;
      s.yaw_accel = -y.amplitude * y.frequency * y.frequency * phase.sin;
      break;
    }
  }
}

/// A path and a yaw reference together: reference(t) gives the full setpoint.
template <class Scalar>
struct Reference {
  PathParams<Scalar> path;
  YawParams<Scalar> yaw;
  Setpoint<Scalar> operator()(Scalar t) const {
    Setpoint<Scalar> s = evaluate_path(path, t);
    evaluate_yaw(yaw, t, s);
    return s;
  }
};

}  // namespace quadsmc
