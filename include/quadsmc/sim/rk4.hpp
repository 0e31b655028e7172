// quadsmc: classical fourth-order Runge-Kutta step over any callable. No allocation for
// fixed-size states.
#pragma once

namespace quadsmc {

/// One RK4 step of xdot = f(t, x): returns x(t + dt). State is any type with
/// + and scalar *, e.g. a fixed-size Eigen vector or a plain float.
///   c | a              Butcher tableau
///   0 |
///  1/2| 1/2
///  1/2|  0   1/2
///   1 |  0    0   1
///     | 1/6  1/3 1/3 1/6
template <class State, class Scalar, class System>
State rk4_step(System&& f, Scalar t, const State& x, Scalar dt) {
  const Scalar half_dt = dt / Scalar(2);
  const State k1 = f(t, x);
  const State k2 = f(t + half_dt, State(x + half_dt * k1));
  const State k3 = f(t + half_dt, State(x + half_dt * k2));
  const State k4 = f(t + dt, State(x + dt * k3));
  return State(x + (dt / Scalar(6)) * (k1 + Scalar(2) * k2 + Scalar(2) * k3 + k4));
}

}  // namespace quadsmc
