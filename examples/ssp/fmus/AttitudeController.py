"""AttitudeController: a PD slew controller with rigid-body feedforward and reaction-wheel
torque saturation, as an FMI 2.0 Co-Simulation FMU built by pythonfmu
(examples/ssp/build_ssp.py builds it; the FMU runs this file in the importer's Python).

Measured: the hub attitude quaternion attitude_q0..q3 (scalar first, hub a -> inertial e
components, FlexSpacecraft's outputs) and the hub rates omega_1..3 (a components).
Reference: a cycloidal slew by slew_angle about the fixed axis slew_axis (e = a at t = 0) in
slew_time, θr(t) = (Θ/T)(t − T/2π sin 2πt/T); q_ref = (cos θr/2, n sin θr/2), ω_ref = n θ̇r,
α_ref = n θ̈r (body components, since the rotation is about n).
Law, per hub axis i (a components):

    e = 2 sgn(qe0) vec(qe),  qe = conj(q_ref) ⊗ q      (attitude error, ≈ θ − θr)
    wheel_i = clip(inertia_i α_ref,i − kp_i e_i − kd_i (ω_i − ω_ref,i), ±wheel_torque_max)
    torque_i = wheel_i + pulse_torque_i [t < pulse_duration]

Sampling. This is a sampled-data controller for a fixed-step master. doStep(t, h) reads the
measurement set before it (the plant's outputs at t) and outputs the torque the plant holds
over the NEXT step [t+h, t+2h], as a Jacobi master (libcosim, fmpy's SSP master) hands it on:
the feedback part uses the measurement at t against the reference at t (one step of
computational delay, which no master can remove without feedthrough), the open-loop parts
(feedforward, pulse) are evaluated at t+h, where they will be applied. After
exitInitializationMode the output is the torque for the first step [t0, t0+h].
With kp = kd = inertia = slew_angle = 0 it is a pure torque-pulse source (coupling study).
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


def qmul(a, b):
    """Hamilton product of quaternions (scalar first)."""
    return (a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0])


class AttitudeController(Fmi2Slave):
    author = "FlexPlate project"
    description = "PD slew controller with rigid-body feedforward and wheel torque saturation"

    PARAMETERS = {
        "kp_1": ("N.m/rad", 0.0), "kp_2": ("N.m/rad", 0.0), "kp_3": ("N.m/rad", 0.0),
        "kd_1": ("N.m.s/rad", 0.0), "kd_2": ("N.m.s/rad", 0.0), "kd_3": ("N.m.s/rad", 0.0),
        "inertia_1": ("kg.m2", 0.0), "inertia_2": ("kg.m2", 0.0), "inertia_3": ("kg.m2", 0.0),
        "slew_angle": ("rad", 0.0), "slew_time": ("s", 1.0),
        "slew_axis_1": ("1", 0.0), "slew_axis_2": ("1", 1.0), "slew_axis_3": ("1", 0.0),
        "wheel_torque_max": ("N.m", 1.0e30),
        "pulse_torque_1": ("N.m", 0.0), "pulse_torque_2": ("N.m", 0.0),
        "pulse_torque_3": ("N.m", 0.0), "pulse_duration": ("s", 0.0),
    }
    INPUTS = {"attitude_q0": 1.0, "attitude_q1": 0.0, "attitude_q2": 0.0, "attitude_q3": 0.0,
              "omega_1": 0.0, "omega_2": 0.0, "omega_3": 0.0}
    OUTPUTS = ["torque_1", "torque_2", "torque_3", "wheel_torque_1", "wheel_torque_2",
               "wheel_torque_3", "attitude_error_1", "attitude_error_2", "attitude_error_3",
               "slew_reference"]

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        for name, (unit, value) in self.PARAMETERS.items():
            setattr(self, name, value)
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.fixed,
                                        description=f"[{unit}]"))
        for name, value in self.INPUTS.items():
            setattr(self, name, value)
            self.register_variable(Real(name, causality=Fmi2Causality.input))
        for name in self.OUTPUTS:
            setattr(self, name, 0.0)
            self.register_variable(Real(name, causality=Fmi2Causality.output))
        self.start_time = 0.0

    def reference(self, t):
        """(θr, θ̇r, θ̈r) of the cycloidal slew at time t."""
        big_t, angle = self.slew_time, self.slew_angle
        t -= self.start_time
        if t >= big_t:
            return angle, 0.0, 0.0
        a = 2.0 * math.pi / big_t
        return (angle / big_t * (t - math.sin(a * t) / a), angle / big_t * (1.0 - math.cos(a * t)),
                angle / big_t * a * math.sin(a * t))

    def update(self, t_measured, t_applied):
        """The torque held from t_applied on, from the measurement taken at t_measured."""
        n = (self.slew_axis_1, self.slew_axis_2, self.slew_axis_3)
        th, dth, _ = self.reference(t_measured)
        _, _, ddth_next = self.reference(t_applied)
        s = math.sin(0.5 * th)
        q_ref_conj = (math.cos(0.5 * th), -n[0] * s, -n[1] * s, -n[2] * s)
        q = (self.attitude_q0, self.attitude_q1, self.attitude_q2, self.attitude_q3)
        qe = qmul(q_ref_conj, q)
        sign = -2.0 if qe[0] < 0.0 else 2.0
        err = [sign * qe[1], sign * qe[2], sign * qe[3]]
        omega = (self.omega_1, self.omega_2, self.omega_3)
        kp = (self.kp_1, self.kp_2, self.kp_3)
        kd = (self.kd_1, self.kd_2, self.kd_3)
        inertia = (self.inertia_1, self.inertia_2, self.inertia_3)
        pulse = (self.pulse_torque_1, self.pulse_torque_2, self.pulse_torque_3)
        pulse_on = t_applied - self.start_time < self.pulse_duration - 1e-9 * max(1.0, abs(t_applied))
        limit = self.wheel_torque_max
        for i in range(3):
            wheel = inertia[i] * n[i] * ddth_next - kp[i] * err[i] - kd[i] * (omega[i] - n[i] * dth)
            wheel = min(limit, max(-limit, wheel))
            setattr(self, f"wheel_torque_{i + 1}", wheel)
            setattr(self, f"torque_{i + 1}", wheel + (pulse[i] if pulse_on else 0.0))
            setattr(self, f"attitude_error_{i + 1}", err[i])
        self.slew_reference = th

    def setup_experiment(self, start_time, stop_time, tolerance):
        self.start_time = start_time

    def exit_initialization_mode(self):
        self.update(self.start_time, self.start_time)

    def do_step(self, current_time, step_size):
        self.update(current_time, current_time + step_size)
        return True
