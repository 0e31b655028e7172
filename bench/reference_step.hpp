// Straightforward implementations of the full closed-loop step, written the plain way (double,
// glibc trig once per function, fixed-size Eigen): the yardsticks the benchmark divides
// quadsmc's step by. Two ways to write the rotation, both taken from docs/model.md:
//  - Rotation::euler_lagrange, the equations as docs/model.md states them: J = T^T I T inverted,
//    C from the Christoffel symbols of J, tau_b = T^-T (J tau~ + C etadot);
//  - Rotation::newton_euler, docs/model.md's equivalent form: wdot = I^-1 (tau_b - w x I w),
//    etadd = T^-1 (wdot - Tdot etadot), and tau_b = I wdot + w x I w with wdot = T tau~ + Tdot etadot.
// Same laws and gains as presets::paper_gains(), DC rotors, paper or rigid-body plant.
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Dense>

namespace quadsmc_bench {

enum class Rotation { euler_lagrange, newton_euler };

class ReferenceStep {
 public:
  using V3 = Eigen::Vector3d;
  using M3 = Eigen::Matrix3d;
  using State = Eigen::Matrix<double, 16, 1>;  // eq. (22) order + four rotor speeds

  ReferenceStep(bool paper, Rotation rotation) : paper_(paper), lagrange_(rotation == Rotation::euler_lagrange) {
    x.setZero();
    x[0] = 0.9;
    x[2] = 0.1;
    x[4] = 1.0;
    x[8] = 0.02;
    x[10] = -0.03;
    x[7] = 0.1;
    for (int i = 0; i < 4; ++i) x[12 + i] = std::sqrt(m * g / (4 * kf));
    lambda << 3, 3, 3, 5, 8, 8;
    k << 2, 2, 2, 4, 16, 16;
    phi_b << 0.5, 0.5, 0.5, 0.5, 1, 1;
  }

  void step(std::int64_t n) {
    const double t = double(n % 20000) * dt;
    control(t);
    const State k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2), k4 = f(x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    for (int i = 0; i < 4; ++i) x[12 + i] = std::max(0.0, x[12 + i]);
  }

  State x;

 private:
  struct Trig {
    double st, ct, sp, cp;
    Trig(double th, double ph) : st(std::sin(th)), ct(std::cos(th)), sp(std::sin(ph)), cp(std::cos(ph)) {}
  };
  static M3 T(const Trig& a) {
    M3 t;
    t << -a.st, 0, 1, a.ct * a.sp, a.cp, 0, a.ct * a.cp, -a.sp, 0;
    return t;
  }
  M3 J(const Trig& a) const { return T(a).transpose() * inertia.asDiagonal() * T(a); }
  static void dT(const Trig& a, M3& d1, M3& d2) {
    d1 << -a.ct, 0, 0, -a.st * a.sp, 0, 0, -a.st * a.cp, 0, 0;
    d2 << 0, 0, 0, a.ct * a.cp, -a.sp, 0, -a.ct * a.sp, -a.cp, 0;
  }
  static M3 Tdot(const Trig& a, const V3& etad) {
    M3 d1, d2;
    dT(a, d1, d2);
    return d1 * etad[1] + d2 * etad[2];
  }
  M3 C(const Trig& a, const V3& etad) const {
    M3 dT_[3];
    dT_[0].setZero();
    dT(a, dT_[1], dT_[2]);
    M3 dJ[3];
    for (int q = 0; q < 3; ++q) {
      dJ[q] = dT_[q].transpose() * inertia.asDiagonal() * T(a) + T(a).transpose() * inertia.asDiagonal() * dT_[q];
    }
    M3 c;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double s = 0;
        for (int q = 0; q < 3; ++q) s += 0.5 * (dJ[q](i, j) + dJ[j](i, q) - dJ[i](j, q)) * etad[q];
        c(i, j) = s;
      }
    return c;
  }

  State f(const State& s) const {
    const double psi = s[6], th = s[8], ph = s[10];
    const Trig a(th, ph);
    const V3 etad(s[7], s[9], s[11]);
    double F[4], u = 0;
    for (int i = 0; i < 4; ++i) {
      F[i] = kf * s[12 + i] * s[12 + i];
      u += F[i];
    }
    const V3 tau(l * (F[1] - F[3]), l * (F[2] - F[0]),
                 kd * (s[12] * s[12] - s[13] * s[13] + s[14] * s[14] - s[15] * s[15]));
    V3 acc, etadd;
    if (paper_) {
      acc = V3(-u * a.st / m, u * a.ct * a.sp / m, u * a.ct * a.cp / m - g);
      if (lagrange_) {
        etadd = J(a).inverse() * (T(a).transpose() * tau - C(a, etad) * etad);
      } else {
        const V3 w = T(a) * etad;
        const V3 wdot = inertia.cwiseInverse().cwiseProduct(tau - w.cross(inertia.cwiseProduct(w)));
        etadd = T(a).inverse() * (wdot - Tdot(a, etad) * etad);
      }
    } else {
      const Eigen::Matrix3d R = (Eigen::AngleAxisd(psi, V3::UnitZ()) * Eigen::AngleAxisd(th, V3::UnitY()) *
                                 Eigen::AngleAxisd(ph, V3::UnitX()))
                                    .toRotationMatrix();
      const V3 v(s[1], s[3], s[5]);
      acc = (u * R.col(2) - kft.cwiseProduct(v)) / m - V3(0, 0, g);
      const V3 w = T(a) * etad;
      const double omega_r = -s[12] + s[13] - s[14] + s[15];
      const V3 gyro = -jr * omega_r * w.cross(V3::UnitZ());
      const V3 wdot = inertia.cwiseInverse().cwiseProduct(tau + gyro - w.cross(inertia.cwiseProduct(w)) -
                                                          kfa.cwiseProduct(w.cwiseProduct(w.cwiseAbs())));
      etadd = T(a).inverse() * (wdot - Tdot(a, etad) * etad);
    }
    State d;
    d << s[1], acc[0], s[3], acc[1], s[5], acc[2], s[7], etadd[0], s[9], etadd[1], s[11], etadd[2], 0, 0, 0, 0;
    for (int i = 0; i < 4; ++i) {
      const double V = std::min(std::max(volts[i], 0.0), vmax);
      double accel = b * V - beta0 - beta1 * s[12 + i] - beta2 * s[12 + i] * s[12 + i];
      if (s[12 + i] <= 0 && accel < 0) accel = 0;
      d[12 + i] = accel;
    }
    return d;
  }

  double sat(double s, int c) const { return std::min(1.0, std::max(-1.0, s / phi_b[c])); }

  void control(double t) {
    // circle of radius 1 m at 0.5 rad/s around (0, 0, 1), sinusoidal yaw
    const double w = 0.5;
    const V3 pd(std::cos(w * t), std::sin(w * t), 1), vd(-w * std::sin(w * t), w * std::cos(w * t), 0),
        ad(-w * w * std::cos(w * t), -w * w * std::sin(w * t), 0);
    const double psid = 0.5 * std::sin(0.5 * t), psid_d = 0.25 * std::cos(0.5 * t),
                 psid_dd = -0.125 * std::sin(0.5 * t);
    const V3 p(x[0], x[2], x[4]), v(x[1], x[3], x[5]);
    V3 a;
    for (int i = 0; i < 3; ++i) {
      const double e = pd[i] - p[i], ed = vd[i] - v[i];
      a[i] = ad[i] + lambda[i] * ed + k[i] * sat(ed + lambda[i] * e, i);
    }
    a[2] = std::max(a[2] + g, 2.0);
    const double h = std::hypot(a[0], a[1]), hmax = a[2] * std::tan(0.6);
    if (h > hmax) {
      a[0] *= hmax / h;
      a[1] *= hmax / h;
    }
    double th_d, ph_d;
    if (paper_) {
      ph_d = std::atan(a[1] / a[2]);
      th_d = std::atan(-a[0] * std::cos(x[10]) / a[2]);  // (a cosine the Trig below computes again)
    } else {
      const double fw = std::cos(x[6]) * a[0] + std::sin(x[6]) * a[1],
                   lf = -std::sin(x[6]) * a[0] + std::cos(x[6]) * a[1];
      th_d = std::atan(fw / a[2]);
      ph_d = std::atan2(-lf, std::sqrt(fw * fw + a[2] * a[2]));
    }
    th_d = std::min(0.6, std::max(-0.6, th_d));
    ph_d = std::min(0.6, std::max(-0.6, ph_d));
    const double wn = 50, target[2] = {th_d, ph_d};
    double ref[2], refd[2], refdd[2];
    for (int i = 0; i < 2; ++i) {
      ref[i] = fa[i];
      refd[i] = fr[i];
      refdd[i] = wn * wn * (target[i] - fa[i]) - 2 * wn * fr[i];
      const double off = fa[i] - target[i], mode = fr[i] + wn * off;
      fa[i] = target[i] + (off + mode * dt) * std::exp(-wn * dt);
      fr[i] = (fr[i] - wn * mode * dt) * std::exp(-wn * dt);
    }
    const V3 etad(x[7], x[9], x[11]);
    double ey = std::remainder(psid - x[6], 2 * M_PI);
    const double e3[3] = {ey, ref[0] - x[8], ref[1] - x[10]},
                 ed3[3] = {psid_d - etad[0], refd[0] - etad[1], refd[1] - etad[2]};
    const double dd3[3] = {psid_dd, refdd[0], refdd[1]};
    V3 tt;
    for (int i = 0; i < 3; ++i)
      tt[i] = dd3[i] + lambda[3 + i] * ed3[i] + k[3 + i] * sat(ed3[i] + lambda[3 + i] * e3[i], 3 + i);
    const Trig at(x[8], x[10]);
    const double u = m * a[2] / std::max(0.5, at.ct * at.cp);
    V3 tau;
    if (lagrange_) {  // tau_b = T^-T (J tau~ + C etadot), docs/model.md
      tau = T(at).transpose().inverse() * (J(at) * tt + C(at, etad) * etad);
    } else {  // tau_b = I wdot + w x I w, wdot = T tau~ + Tdot etadot, docs/model.md
      const V3 rates = T(at) * etad;
      tau = inertia.cwiseProduct(T(at) * tt + Tdot(at, etad) * etad) + rates.cross(inertia.cwiseProduct(rates));
    }
    // mixer: plain inverse, clamped
    const double fmax = kf * 318.8 * 318.8, c = kd / kf;
    const double F[4] = {u / 4 - tau[1] / (2 * l) + tau[2] / (4 * c), u / 4 + tau[0] / (2 * l) - tau[2] / (4 * c),
                         u / 4 + tau[1] / (2 * l) + tau[2] / (4 * c), u / 4 - tau[0] / (2 * l) - tau[2] / (4 * c)};
    for (int i = 0; i < 4; ++i) {
      const double wcmd = std::sqrt(std::min(std::max(F[i], 0.0), fmax) / kf), wm = x[12 + i];
      volts[i] = std::min(std::max((40 * (wcmd - wm) + beta0 + beta1 * wm + beta2 * wm * wm) / b, 0.0), vmax);
    }
  }

  bool paper_, lagrange_;
  const double m = 0.52, g = 9.81, l = 0.205, kf = 2.9842e-5, kd = 3.2320e-7, jr = 2.8385e-5;
  const double b = 280.19, beta0 = 189.63, beta1 = 6.0612, beta2 = 0.0122, vmax = 12, dt = 1e-3;
  const V3 inertia = V3(0.52 * 0.205 * 0.205, 0.52 * 0.205 * 0.205, 2 * 0.52 * 0.205 * 0.205);
  const V3 kfa = V3(5.567e-4, 5.567e-4, 6.354e-4), kft = V3(0.032, 0.032, 0.048);
  Eigen::Matrix<double, 6, 1> lambda, k, phi_b;
  double volts[4] = {7, 7, 7, 7}, fa[2] = {0, 0}, fr[2] = {0, 0};
};

}  // namespace quadsmc_bench
