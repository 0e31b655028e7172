"""quadsmc's plants from Python: hover is an equilibrium, free fall is g, and quadsmc's controller
flies the plant from Python as quad_sim's loop does."""
import numpy as np

import quadsmc


def test_hover_is_an_equilibrium_and_free_fall_is_g():
    v = quadsmc.Vehicle.preset("crazyflie")
    plant = quadsmc.Plant(v)
    x = plant.hover_state([0.5, -0.5, 1.0], yaw=0.3)
    speeds = x[12:16]
    np.testing.assert_allclose(plant.derivative(x, rotor_speed=speeds), np.zeros(16), atol=1e-12)
    falling = plant.step(x, rotor_speed=np.zeros(4), dt=0.001)
    ideal = quadsmc.Plant(v, rotors=quadsmc.RotorModel.ideal)
    d = ideal.derivative(x, rotor_speed=np.zeros(4))
    assert abs(d[5] + v.gravity) < 1e-12  # zdd = -g without thrust
    assert falling[4] < 1.0


def test_the_controller_holds_a_hover_on_the_plant_from_python():
    v = quadsmc.Vehicle.preset("crazyflie")
    plant = quadsmc.Plant(v)
    controller = quadsmc.Controller(v, quadsmc.design_config(v, 100.0))
    x = plant.hover_state([0.0, 0.0, 1.0])
    x[0] = 0.1  # 10 cm off
    sp = quadsmc.Setpoint(position=[0, 0, 1])
    for _ in range(500):  # 5 s at 100 Hz, 10 physics steps a tick
        out = controller.update_state(x[:12], sp, 0.01)
        for _ in range(10):
            x = plant.step(x, rotor_speed=out.rotor_speed, dt=0.001)
    assert abs(x[0]) < 2e-3 and abs(x[4] - 1.0) < 2e-3
