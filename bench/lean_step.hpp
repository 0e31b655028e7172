// The leanest plain implementation of the benchmark's full step that we could write: the same
// physics and laws as reference_step.hpp's Newton-Euler form (12 body states and 4 DC rotors,
// six sliding surfaces with the sat boundary layer, atan for the desired angles, classical RK4),
// without guards, status or limits beyond the paper's, as direct scalar formulas on plain arrays:
// one sine and cosine per angle and derivative evaluation, the libm's own trig, reciprocals and
// the filter's decay worked out once. The yardstick quadsmc's step is divided by.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace quadsmc_bench {

template <class T>
class LeanStep {
 public:
  explicit LeanStep(bool paper) : paper_(paper) {
    for (int i = 0; i < 16; ++i) x[i] = T(0);
    x[0] = T(0.9);
    x[2] = T(0.1);
    x[4] = T(1);
    x[8] = T(0.02);
    x[10] = T(-0.03);
    x[7] = T(0.1);
    for (int i = 0; i < 4; ++i) x[12 + i] = std::sqrt(m * g / (T(4) * kf));
    for (int i = 0; i < 3; ++i) inv_inertia[i] = T(1) / inertia[i];
  }

  void step(std::int64_t n) {
    const T t = T(n % 20000) * dt;
    control(t);
    T k1[16], k2[16], k3[16], k4[16], s[16];
    f(x, k1);
    for (int i = 0; i < 16; ++i) s[i] = x[i] + half_dt * k1[i];
    f(s, k2);
    for (int i = 0; i < 16; ++i) s[i] = x[i] + half_dt * k2[i];
    f(s, k3);
    for (int i = 0; i < 16; ++i) s[i] = x[i] + dt * k3[i];
    f(s, k4);
    for (int i = 0; i < 16; ++i) x[i] += sixth_dt * (k1[i] + T(2) * (k2[i] + k3[i]) + k4[i]);
    for (int i = 12; i < 16; ++i) x[i] = std::max(T(0), x[i]);
  }

  T x[16];  // eq. (22) order, then the four rotor speeds

 private:
  void f(const T* s, T* d) const {
    const T st = std::sin(s[8]), ct = std::cos(s[8]), sp = std::sin(s[10]), cp = std::cos(s[10]);
    const T psid = s[7], thd = s[9], phd = s[11];
    T F[4], u = T(0);
    for (int i = 0; i < 4; ++i) {
      F[i] = kf * s[12 + i] * s[12 + i];
      u += F[i];
    }
    const T tau[3] = {l * (F[1] - F[3]), l * (F[2] - F[0]),
                      kd * (s[12] * s[12] - s[13] * s[13] + s[14] * s[14] - s[15] * s[15])};
    // body rates w = T(eta) etadot and Tdot etadot (eq. (3))
    const T w[3] = {phd - st * psid, ct * sp * psid + cp * thd, ct * cp * psid - sp * thd};
    const T td[3] = {-ct * thd * psid, -st * sp * thd * psid + ct * cp * phd * psid - sp * phd * thd,
                     -st * cp * thd * psid - ct * sp * phd * psid - cp * phd * thd};
    const T iw[3] = {inertia[0] * w[0], inertia[1] * w[1], inertia[2] * w[2]};
    const T gyro[3] = {w[1] * iw[2] - w[2] * iw[1], w[2] * iw[0] - w[0] * iw[2], w[0] * iw[1] - w[1] * iw[0]};
    T torque[3] = {tau[0] - gyro[0], tau[1] - gyro[1], tau[2] - gyro[2]};
    T acc[3];
    const T inv_m = T(1) / m;
    if (paper_) {
      acc[0] = -u * st * inv_m;
      acc[1] = u * ct * sp * inv_m;
      acc[2] = u * ct * cp * inv_m - g;
    } else {
      const T sy = std::sin(s[6]), cy = std::cos(s[6]);
      const T omega_r = -s[12] + s[13] - s[14] + s[15];
      torque[0] += -jr * omega_r * w[1] - kfa[0] * w[0] * std::abs(w[0]);
      torque[1] += jr * omega_r * w[0] - kfa[1] * w[1] * std::abs(w[1]);
      torque[2] += -kfa[2] * w[2] * std::abs(w[2]);
      acc[0] = (u * (cy * st * cp + sy * sp) - kft[0] * s[1]) * inv_m;
      acc[1] = (u * (sy * st * cp - cy * sp) - kft[1] * s[3]) * inv_m;
      acc[2] = (u * ct * cp - kft[2] * s[5]) * inv_m - g;
    }
    // etadd = T^-1 (wdot - Tdot etadot), T^-1 written out
    const T v0 = torque[0] * inv_inertia[0] - td[0], v1 = torque[1] * inv_inertia[1] - td[1],
            v2 = torque[2] * inv_inertia[2] - td[2];
    const T psidd = (sp * v1 + cp * v2) / ct;
    d[0] = s[1];
    d[1] = acc[0];
    d[2] = s[3];
    d[3] = acc[1];
    d[4] = s[5];
    d[5] = acc[2];
    d[6] = psid;
    d[7] = psidd;
    d[8] = thd;
    d[9] = cp * v1 - sp * v2;
    d[10] = phd;
    d[11] = v0 + st * psidd;
    for (int i = 0; i < 4; ++i) {
      const T V = std::min(std::max(volts[i], T(0)), vmax);
      T a = b * V - beta0 - beta1 * s[12 + i] - beta2 * s[12 + i] * s[12 + i];
      if (s[12 + i] <= T(0) && a < T(0)) a = T(0);
      d[12 + i] = a;
    }
  }

  T sat(T s, int c) const { return std::min(T(1), std::max(T(-1), s * inv_phi[c])); }

  void control(T t) {
    const T c = std::cos(w_path * t), sn = std::sin(w_path * t);
    const T pd[3] = {c, sn, T(1)}, vd[3] = {-w_path * sn, w_path * c, T(0)},
            ad[3] = {-w_path * w_path * c, -w_path * w_path * sn, T(0)};
    const T sy = std::sin(T(0.5) * t), cy = std::cos(T(0.5) * t);
    const T psid = T(0.5) * sy, psid_d = T(0.25) * cy, psid_dd = T(-0.125) * sy;
    T a[3];
    for (int i = 0; i < 3; ++i) {
      const T e = pd[i] - x[2 * i], ed = vd[i] - x[2 * i + 1];
      a[i] = ad[i] + lambda[i] * ed + k[i] * sat(ed + lambda[i] * e, i);
    }
    a[2] = std::max(a[2] + g, T(2));
    const T h = std::sqrt(a[0] * a[0] + a[1] * a[1]), hmax = a[2] * tan_tilt;
    if (h > hmax) {
      a[0] *= hmax / h;
      a[1] *= hmax / h;
    }
    const T st = std::sin(x[8]), ct = std::cos(x[8]), sp = std::sin(x[10]), cp = std::cos(x[10]);
    T th_d, ph_d;
    if (paper_) {
      ph_d = std::atan(a[1] / a[2]);
      th_d = std::atan(-a[0] * cp / a[2]);
    } else {
      const T sx = std::sin(x[6]), cx = std::cos(x[6]);
      const T fw = cx * a[0] + sx * a[1], lf = -sx * a[0] + cx * a[1];
      th_d = std::atan(fw / a[2]);
      ph_d = std::atan(-lf / std::sqrt(fw * fw + a[2] * a[2]));
    }
    th_d = std::min(T(0.6), std::max(T(-0.6), th_d));
    ph_d = std::min(T(0.6), std::max(T(-0.6), ph_d));
    const T target[2] = {th_d, ph_d};
    T ref[2], refd[2], refdd[2];
    for (int i = 0; i < 2; ++i) {
      ref[i] = fa[i];
      refd[i] = fr[i];
      refdd[i] = wn * wn * (target[i] - fa[i]) - T(2) * wn * fr[i];
      const T off = fa[i] - target[i], mode = fr[i] + wn * off;
      fa[i] = target[i] + (off + mode * dt) * decay;
      fr[i] = (fr[i] - wn * mode * dt) * decay;
    }
    const T psid_x = x[7], thd = x[9], phd = x[11];
    const T ey = std::remainder(psid - x[6], T(2 * M_PI));
    const T e3[3] = {ey, ref[0] - x[8], ref[1] - x[10]};
    const T ed3[3] = {psid_d - psid_x, refd[0] - thd, refd[1] - phd};
    const T dd3[3] = {psid_dd, refdd[0], refdd[1]};
    T tt[3];
    for (int i = 0; i < 3; ++i)
      tt[i] = dd3[i] + lambda[3 + i] * ed3[i] + k[3 + i] * sat(ed3[i] + lambda[3 + i] * e3[i], 3 + i);
    const T u = m * a[2] / std::max(T(0.5), ct * cp);
    // tau_b = I (T tau~ + Tdot etadot) + w x I w
    const T w[3] = {phd - st * psid_x, ct * sp * psid_x + cp * thd, ct * cp * psid_x - sp * thd};
    const T wd[3] = {tt[2] - st * tt[0] - ct * thd * psid_x,
                     ct * sp * tt[0] + cp * tt[1] - st * sp * thd * psid_x + ct * cp * phd * psid_x - sp * phd * thd,
                     ct * cp * tt[0] - sp * tt[1] - st * cp * thd * psid_x - ct * sp * phd * psid_x - cp * phd * thd};
    const T iw[3] = {inertia[0] * w[0], inertia[1] * w[1], inertia[2] * w[2]};
    const T tau[3] = {inertia[0] * wd[0] + w[1] * iw[2] - w[2] * iw[1],
                      inertia[1] * wd[1] + w[2] * iw[0] - w[0] * iw[2],
                      inertia[2] * wd[2] + w[0] * iw[1] - w[1] * iw[0]};
    // plain inverse of eqs. (9)-(12), clamped; voltages by eq. (14) with the speed loop
    const T quarter_u = T(0.25) * u, pitch = tau[1] * half_inv_l, roll = tau[0] * half_inv_l, yaw = tau[2] * inv_yaw;
    const T F[4] = {quarter_u - pitch + yaw, quarter_u + roll - yaw, quarter_u + pitch + yaw, quarter_u - roll - yaw};
    for (int i = 0; i < 4; ++i) {
      const T wcmd = std::sqrt(std::min(std::max(F[i], T(0)), fmax) * inv_kf), wm = x[12 + i];
      volts[i] = std::min(std::max((T(40) * (wcmd - wm) + beta0 + beta1 * wm + beta2 * wm * wm) * inv_b, T(0)), vmax);
    }
  }

  bool paper_;
  const T m = T(0.52), g = T(9.81), l = T(0.205), kf = T(2.9842e-5), kd = T(3.2320e-7), jr = T(2.8385e-5);
  const T b = T(280.19), beta0 = T(189.63), beta1 = T(6.0612), beta2 = T(0.0122), vmax = T(12), dt = T(1e-3);
  const T half_dt = T(0.5e-3), sixth_dt = T(1e-3) / T(6);
  const T inertia[3] = {T(0.52 * 0.205 * 0.205), T(0.52 * 0.205 * 0.205), T(2 * 0.52 * 0.205 * 0.205)};
  T inv_inertia[3] = {};
  const T kfa[3] = {T(5.567e-4), T(5.567e-4), T(6.354e-4)}, kft[3] = {T(0.032), T(0.032), T(0.048)};
  const T lambda[6] = {T(3), T(3), T(3), T(5), T(8), T(8)}, k[6] = {T(2), T(2), T(2), T(4), T(16), T(16)};
  const T inv_phi[6] = {T(2), T(2), T(2), T(2), T(1), T(1)};
  const T w_path = T(0.5), wn = T(50), decay = std::exp(-T(50) * T(1e-3)), tan_tilt = std::tan(T(0.6));
  const T fmax = T(2.9842e-5 * 318.8 * 318.8), inv_kf = T(1) / T(2.9842e-5), inv_b = T(1) / T(280.19);
  const T half_inv_l = T(0.5) / T(0.205), inv_yaw = T(1) / (T(4) * T(3.2320e-7 / 2.9842e-5));
  T volts[4] = {T(7), T(7), T(7), T(7)}, fa[2] = {T(0), T(0)}, fr[2] = {T(0), T(0)};
};

}  // namespace quadsmc_bench
