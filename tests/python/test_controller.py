"""The controller from Python: the same bits as the C API on recorded inputs (float and double,
ENU/FLU and NED/FRD), NaN as a status not an exception, conversions, gains changed in flight,
and no crash whatever is passed."""
import math
import subprocess

import numpy as np
import pytest

import quadsmc

RATE = 100.0


def recorded_inputs(n=300, seed=7):
    """States near a circle at 1 m with noise, quaternions of small random attitudes, and setpoints."""
    rng = np.random.default_rng(seed)
    rows = []
    for k in range(n):
        t = k / RATE
        yaw, pitch, roll = rng.normal(0, 0.2), rng.normal(0, 0.1), rng.normal(0, 0.1)
        cy, sy, cp, sp, cr, sr = (math.cos(yaw / 2), math.sin(yaw / 2), math.cos(pitch / 2), math.sin(pitch / 2),
                                  math.cos(roll / 2), math.sin(roll / 2))
        q = [cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
             cr * cp * sy - sr * sp * cy]
        p = [math.cos(t), math.sin(t), 1.0] + rng.normal(0, 0.02, 3)
        v = [-math.sin(t), math.cos(t), 0.0] + rng.normal(0, 0.05, 3)
        w = rng.normal(0, 0.3, 3)
        sp_p = [math.cos(t), math.sin(t), 1.0]
        sp_v = [-math.sin(t), math.cos(t), 0.0]
        sp_a = [-math.cos(t), -math.sin(t), 0.0]
        rows.append(list(p) + list(v) + q + list(w) + sp_p + sp_v + sp_a + [0.1 * t, 0.1, 0.0, 1 / RATE])
    if n > 150:
        rows[150][2] = float("nan")  # a sensor fault in the middle
    return rows


def python_outputs(rows, frame, precision):
    v = quadsmc.Vehicle.preset("crazyflie")
    c = quadsmc.Controller(v, quadsmc.design_config(v, RATE), frame=frame, precision=precision)
    out = []
    for r in rows:
        sp = quadsmc.Setpoint(position=r[13:16], velocity=r[16:19], acceleration=r[19:22], yaw=r[22],
                              yaw_rate=r[23], yaw_accel=r[24])
        o = c.update(np.array(r[0:3]), np.array(r[3:6]), np.array(r[6:10]), np.array(r[10:13]), sp, r[25])
        out.append([o.thrust, *o.torque, *o.rotor_speed, o.status_bits, o.conversion_status_bits])
    return out


def c_outputs(replay, rows, frame, precision):
    text = f"1 {RATE} {0 if frame == 'enu_flu' else 1} {precision[0]}\n" + "".join(
        " ".join(float(x).hex() for x in r) + "\n" for r in rows)
    result = subprocess.run([replay], input=text, capture_output=True, text=True, check=True)
    return [[float.fromhex(x) for x in line.split()[:8]] + [int(x) for x in line.split()[8:]]
            for line in result.stdout.splitlines()]


@pytest.mark.parametrize("frame", ["enu_flu", "ned_frd"])
@pytest.mark.parametrize("precision", ["float", "double"])
def test_same_bits_as_the_c_api_on_recorded_inputs(c_api_replay, frame, precision):
    rows = recorded_inputs()
    ours, theirs = python_outputs(rows, frame, precision), c_outputs(c_api_replay, rows, frame, precision)
    assert len(ours) == len(theirs) == len(rows)
    for k, (a, b) in enumerate(zip(ours, theirs)):
        assert [float(x).hex() for x in a[:8]] == [float(x).hex() for x in b[:8]], f"update {k}"
        assert a[8:] == b[8:], f"update {k} status"
    assert ours[150][8] & quadsmc.Status.STATE_NONFINITE  # the fault row is a status, not an exception
    assert ours[0][8] != ours[150][8]


def test_nan_state_gives_the_safe_finite_output_and_status():
    v = quadsmc.Vehicle.preset("crazyflie")
    c = quadsmc.Controller(v, quadsmc.design_config(v, RATE), precision="float")
    sp = quadsmc.Setpoint(position=[0, 0, 1])
    o = c.update([0, 0, math.nan], [0, 0, 0], [1, 0, 0, 0], [0, 0, 0], sp, 0.01)
    assert np.all(np.isfinite(o.rotor_speed)) and o.is_fallback
    assert quadsmc.Status.STATE_NONFINITE in o.status
    o = c.update([0, 0, 1], [0, 0, 0], [0, 0, 0, 0], [0, 0, 0], sp, 0.01)  # a zero quaternion
    assert quadsmc.ConversionStatus.QUATERNION_INVALID in o.conversion_status and o.is_fallback
    o = c.update([0, 0, 1], [0, 0, 0], [1, 0, 0, 0], [0, 0, 0], quadsmc.Setpoint(position=[math.inf, 0, 1]), 0.01)
    assert quadsmc.Status.SETPOINT_NONFINITE in o.status and np.all(np.isfinite(o.rotor_speed))


def test_float64_arrays_given_to_a_float_controller_are_converted():
    v = quadsmc.Vehicle.preset("crazyflie")
    config = quadsmc.design_config(v, RATE)
    sp = quadsmc.Setpoint(position=[0.1, 0, 1])
    a = quadsmc.Controller(v, config, precision="float")
    b = quadsmc.Controller(v, config, precision="float")
    x64 = np.array([0.0, 0.0, 1.0]), np.zeros(3), np.array([1.0, 0, 0, 0]), np.zeros(3)
    x32 = [np.asarray(x, dtype=np.float32) for x in x64]
    o64, o32 = a.update(*x64, sp, 0.01), b.update(*x32, sp, 0.01)
    assert list(o64.rotor_speed) == list(o32.rotor_speed)
    assert all(float(np.float32(s)) == s for s in o64.rotor_speed)  # computed in float


def test_ned_frd_is_the_enu_flu_vehicle_seen_from_ned():
    """The same flight in both conventions: NED position (y, x, -z), FRD rates (x, -y, -z), the
    quaternion of R_NED = T R_ENU T_b, yaw from north: the same rotor speeds to rounding."""
    v = quadsmc.Vehicle.preset("crazyflie")
    config = quadsmc.design_config(v, RATE)
    enu, ned = (quadsmc.Controller(v, config, frame=f) for f in ("enu_flu", "ned_frd"))
    rows = recorded_inputs(100, seed=3)
    for r in rows[:100]:
        w, x, y, z = r[6:10]
        # R_NED_FRD = Tw R Tb with Tw = [[0,1,0],[1,0,0],[0,0,-1]], Tb = diag(1,-1,-1): its quaternion
        r_enu = _rotation(w, x, y, z)
        tw = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1.0]])
        tb = np.diag([1, -1, -1.0])
        qn = _quaternion(tw @ r_enu @ tb)
        swap = lambda p: [p[1], p[0], -p[2]]
        sp_enu = quadsmc.Setpoint(position=r[13:16], velocity=r[16:19], acceleration=r[19:22], yaw=r[22],
                                  yaw_rate=r[23])
        sp_ned = quadsmc.Setpoint(position=swap(r[13:16]), velocity=swap(r[16:19]), acceleration=swap(r[19:22]),
                                  yaw=math.pi / 2 - r[22], yaw_rate=-r[23])
        a = enu.update(r[0:3], r[3:6], r[6:10], r[10:13], sp_enu, r[25])
        b = ned.update(swap(r[0:3]), swap(r[3:6]), qn, [r[10], -r[11], -r[12]], sp_ned, r[25])
        np.testing.assert_allclose(a.rotor_speed, b.rotor_speed, rtol=1e-9, atol=1e-6)
        np.testing.assert_allclose(b.torque, [a.torque[0], -a.torque[1], -a.torque[2]], rtol=1e-9, atol=1e-15)


def _rotation(w, x, y, z):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _quaternion(r):
    w = math.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    if w > 1e-3:
        return [w, (r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w)]
    x = math.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])) / 2
    return [(r[2, 1] - r[1, 2]) / (4 * x), x, (r[0, 1] + r[1, 0]) / (4 * x), (r[0, 2] + r[2, 0]) / (4 * x)]


def test_paper_state_update_matches_the_estimator_update_at_level_attitude():
    v = quadsmc.Vehicle.preset("crazyflie")
    config = quadsmc.design_config(v, RATE)
    a, b = quadsmc.Controller(v, config), quadsmc.Controller(v, config)
    sp = quadsmc.Setpoint(position=[0.2, -0.1, 1.1])
    x = [0.0, 0.1, 0.0, -0.2, 1.0, 0.0, 0, 0, 0, 0, 0, 0]
    oa = a.update_state(x, sp, 0.01)
    ob = b.update([0, 0, 1], [0.1, -0.2, 0], [1, 0, 0, 0], [0, 0, 0], sp, 0.01)
    assert list(oa.rotor_speed) == list(ob.rotor_speed)


def test_set_config_keeps_what_the_controller_built_up():
    v = quadsmc.Vehicle.preset("crazyflie")
    config = quadsmc.design_config(v, RATE)
    flown, retuned = quadsmc.Controller(v, config), quadsmc.Controller(v, config)
    sp = quadsmc.Setpoint(position=[0.3, 0, 1])
    state = ([0, 0, 1.0], [0, 0, 0], [1, 0, 0, 0], [0, 0, 0])
    for _ in range(200):  # integrals and the filter wind up against a 0.3 m offset
        flown.update(*state, sp, 0.01)
        retuned.update(*state, sp, 0.01)
    retuned.set_config(config)  # the same gains: nothing may change
    assert list(flown.update(*state, sp, 0.01).rotor_speed) == list(retuned.update(*state, sp, 0.01).rotor_speed)
    doubled = quadsmc.design_config(v, RATE)
    doubled.gains.integral_gain = 2 * np.array(doubled.gains.integral_gain)
    retuned.set_config(doubled)
    kept = retuned.update(*state, sp, 0.01).accel_command
    unchanged = flown.update(*state, sp, 0.01).accel_command
    restarted = quadsmc.Controller(v, doubled).update(*state, sp, 0.01).accel_command
    # the integral's acceleration is kept: the command moves only by the law's own new term,
    # (lambda_I,new - lambda_I,old) e_x with e_x = 0.3 m, where a restarted controller jumps
    expected = (doubled.gains.integral_gain[0] - config.gains.integral_gain[0]) * 0.3
    print("retune jump", kept - unchanged, "expected", expected, "restart jump", restarted - unchanged)
    assert abs((kept - unchanged)[0] - expected) < 0.05 * abs((restarted - unchanged)[0])
    assert abs(expected) > 0.2 * abs((restarted - unchanged)[0])  # the check is not vacuous
    bad = quadsmc.design_config(v, RATE)
    bad.limits.max_tilt = -1
    with pytest.raises(ValueError, match="limits.max_tilt"):
        retuned.set_config(bad)
    assert list(retuned.config.gains.integral_gain) == list(doubled.gains.integral_gain)


def test_super_twisting_is_designed_by_levants_rule_and_integrates_w():
    v = quadsmc.Vehicle.preset("crazyflie")
    first = quadsmc.design_config(v, RATE)
    sta = quadsmc.design_config(v, RATE, algorithm=quadsmc.SlidingAlgorithm.super_twisting)
    g = sta.gains
    assert g.algorithm == quadsmc.SlidingAlgorithm.super_twisting
    assert list(g.integral_gain) == [0.0] * 6
    k1, k2 = np.array(g.twisting_root_gain), np.array(g.twisting_sign_gain)
    # k1 = 1.5 sqrt(C), k2 = 1.1 C: k2 / k1^2 = 1.1 / 2.25 on every channel
    assert np.allclose(k2 / k1**2, 1.1 / 2.25, rtol=1e-12)
    # attitude: C = 0.7 k^2 / Phi of the first-order design, capped by the limit cycle behind the
    # rotors' lag and half a control period: 0.5 C tau^3 <= 1 mrad (the Crazyflie's rotors are slow)
    k, phi = np.array(first.gains.k), np.array(first.gains.boundary_layer)
    tau = v.rotor.time_constant + 0.5 / RATE
    cap = 1e-3 / (0.5 * tau**3)
    assert cap < 0.7 * k[3:].min() ** 2 / phi[3:].max()
    assert np.allclose(k2[3:], 1.1 * cap, rtol=1e-12)
    sta.reference_model.bandwidth = 0.0  # the laws on the setpoint itself: a constant error
    c = quadsmc.Controller(v, sta)
    sp = quadsmc.Setpoint(position=[0, 0, 1])
    low = ([0, 0, 0.98], [0, 0, 0], [1, 0, 0, 0], [0, 0, 0])  # 2 cm below, at rest
    thrusts = [c.update(*low, sp, 1 / RATE).thrust for _ in range(50)]
    # the root term is constant at rest; w adds k2 dt sign(S) per update
    steps = np.diff(thrusts)
    assert np.allclose(steps, v.mass * k2[2] / RATE, rtol=1e-9)
    with_integral = quadsmc.design_config(v, RATE, algorithm=quadsmc.SlidingAlgorithm.super_twisting)
    with_integral.gains.integral_gain = [0, 0, 1.0, 0, 0, 0]
    with pytest.raises(ValueError, match="gains.integral_gain"):
        c.set_config(with_integral)


def test_no_input_crashes_the_bindings():
    """Random objects, shapes, dtypes and values: each call returns a finite output or raises
    TypeError or ValueError."""
    rng = np.random.default_rng(11)
    v = quadsmc.Vehicle.preset("crazyflie")
    c = quadsmc.Controller(v, quadsmc.design_config(v, RATE), precision="float")
    specials = [math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324, 0.0, -0.0]
    def random_arg(n):
        kind = rng.integers(0, 9) if rng.random() < 0.4 else 0
        if kind == 0:
            return rng.normal(0, 10 ** rng.integers(0, 6), n)
        if kind == 1:
            return [specials[i] for i in rng.integers(0, len(specials), n)]
        if kind == 2:
            return rng.normal(0, 1, int(rng.integers(0, 6)))  # wrong length
        if kind == 3:
            return rng.normal(0, 1, (n, 1))  # wrong shape
        if kind == 4:
            return "abc"[: int(rng.integers(0, 4))]
        if kind == 5:
            return [object()] * n
        if kind == 6:
            return rng.integers(-5, 5, n).astype(np.int8)
        if kind == 7:
            return np.zeros(n, dtype=complex)
        return rng.normal(0, 1, 2 * n)[::2]  # strided
    outcomes = {"ok": 0, "TypeError": 0, "ValueError": 0}
    for _ in range(3000):
        args = [random_arg(3), random_arg(3), random_arg(4), random_arg(3)]
        dt = float(rng.choice([0.01, 0.0, -1.0, math.nan, 1e9]))
        try:
            sp = quadsmc.Setpoint(position=random_arg(3), yaw=float(rng.choice(specials)))
            o = c.update(*args, sp, dt)
        except (TypeError, ValueError) as e:
            outcomes[type(e).__name__] += 1
            continue
        assert np.all(np.isfinite(o.rotor_speed)) and np.all(np.isfinite(o.torque))
        outcomes["ok"] += 1
    assert min(outcomes.values()) > 50, outcomes  # every kind of outcome was reached
