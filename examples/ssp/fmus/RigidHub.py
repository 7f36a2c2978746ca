"""RigidHub: a rigid hub (rotation only) for the coupling study, an FMI 2.0 Co-Simulation FMU
built by pythonfmu (examples/ssp/build_ssp.py). It carries FlexPlate instances that a master
couples to it: their root moments come in (plate1_moment_*, plate2_moment_*), the hub motion
goes out to them (omega_*, domega_*), under the external torque torque_* (the controller's).
Its outputs use FlexSpacecraft's names (omega, domega, attitude_q0..q3).

    J dω/dt = torque + Σ plate moments − ω × J ω,   J = diag(hub_inertia_11, _22, _33),
    dq/dt = ½ q ⊗ (0, ω)    (scalar first, a -> e).

doStep(t, h) holds the inputs set before it (the plates' moments at t, from their own steps
up to t) and takes dω = J⁻¹(…) at t for the whole step: ω(t+h) = ω + h dω, and the attitude
turns by h (ω + ω(t+h))/2 (exact for a fixed axis). After the step it outputs ω(t+h) and the
dω it held; a Jacobi master hands both to the plates for their next step. This is the plain
explicit coupling a user gets with a hub FMU in a fixed-step master: the plates' moment
depends on dω at the same instant (feedthrough), and this hub sees it one step late.
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class RigidHub(Fmi2Slave):
    author = "FlexPlate project"
    description = "Rigid hub (rotation) driven by an external torque and the moments of two plates"

    PARAMETERS = {"hub_inertia_11": 1.0, "hub_inertia_22": 1.0, "hub_inertia_33": 1.0,
                  "omega_start_1": 0.0, "omega_start_2": 0.0, "omega_start_3": 0.0}
    INPUTS = ["torque_1", "torque_2", "torque_3", "plate1_moment_1", "plate1_moment_2",
              "plate1_moment_3", "plate2_moment_1", "plate2_moment_2", "plate2_moment_3"]
    OUTPUTS = ["omega_1", "omega_2", "omega_3", "domega_1", "domega_2", "domega_3",
               "attitude_q0", "attitude_q1", "attitude_q2", "attitude_q3"]

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        for name, value in self.PARAMETERS.items():
            setattr(self, name, value)
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.fixed))
        for name in self.INPUTS:
            setattr(self, name, 0.0)
            self.register_variable(Real(name, causality=Fmi2Causality.input))
        for name in self.OUTPUTS:
            setattr(self, name, 1.0 if name == "attitude_q0" else 0.0)
            self.register_variable(Real(name, causality=Fmi2Causality.output))

    def exit_initialization_mode(self):
        self.omega_1, self.omega_2, self.omega_3 = (
            self.omega_start_1, self.omega_start_2, self.omega_start_3)
        self.attitude_q0, self.attitude_q1, self.attitude_q2, self.attitude_q3 = 1.0, 0.0, 0.0, 0.0

    def do_step(self, current_time, step_size):
        h = step_size
        j = (self.hub_inertia_11, self.hub_inertia_22, self.hub_inertia_33)
        w = (self.omega_1, self.omega_2, self.omega_3)
        jw = (j[0] * w[0], j[1] * w[1], j[2] * w[2])
        gyro = (w[1] * jw[2] - w[2] * jw[1], w[2] * jw[0] - w[0] * jw[2], w[0] * jw[1] - w[1] * jw[0])
        dw = []
        for i in range(3):
            m = (getattr(self, f"torque_{i + 1}") + getattr(self, f"plate1_moment_{i + 1}")
                 + getattr(self, f"plate2_moment_{i + 1}"))
            dw.append((m - gyro[i]) / j[i])
        w_new = [w[i] + h * dw[i] for i in range(3)]
        phi = [0.5 * h * (w[i] + w_new[i]) for i in range(3)]
        angle = math.sqrt(phi[0] ** 2 + phi[1] ** 2 + phi[2] ** 2)
        c = math.cos(0.5 * angle)
        s = 0.5 if angle == 0.0 else math.sin(0.5 * angle) / angle
        r = (c, s * phi[0], s * phi[1], s * phi[2])
        q = (self.attitude_q0, self.attitude_q1, self.attitude_q2, self.attitude_q3)
        q = (q[0] * r[0] - q[1] * r[1] - q[2] * r[2] - q[3] * r[3],
             q[0] * r[1] + q[1] * r[0] + q[2] * r[3] - q[3] * r[2],
             q[0] * r[2] - q[1] * r[3] + q[2] * r[0] + q[3] * r[1],
             q[0] * r[3] + q[1] * r[2] - q[2] * r[1] + q[3] * r[0])
        norm = math.sqrt(sum(x * x for x in q))
        self.attitude_q0, self.attitude_q1, self.attitude_q2, self.attitude_q3 = (x / norm for x in q)
        self.omega_1, self.omega_2, self.omega_3 = w_new
        self.domega_1, self.domega_2, self.domega_3 = dw
        return True
