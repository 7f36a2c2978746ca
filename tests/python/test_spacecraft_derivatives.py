"""FlexSpacecraft's directional derivatives through fmpy (FMI 2 and FMI 3), and a master's
linear correction from them.

At a state, the outputs are affine in the inputs (the hub's and the plates' accelerations
solve a linear system at the instant), so central differences of setReal/getReal from the same
FMU state have no truncation error. The loop: a reaction wheel commanded by its motor torque
T_m has h_w = I_s Omega_rel a, and dh_w/dt = (T_m - I_s a.domega) a, so the torque on the hub,
-dh_w/dt, depends on the hub's angular acceleration at once: an algebraic loop through domega,
solved at every communication point by one Newton step on the torque with
d(domega)/d(torque), with only calls FMI 2.0 allows."""

import numpy as np
from fmpy import extract, read_model_description

INPUTS = [f"{g}_{i}" for g in ("torque", "force", "wheel_momentum") for i in (1, 2, 3)]
# A state where no term vanishes: products of inertia, a spin about no principal axis, plates
# pitched and off O.
GENERAL = {"hub_inertia_12": -0.3, "hub_inertia_13": 0.2, "hub_inertia_23": 0.1,
           "omega_start_1": 0.3, "omega_start_2": -0.5, "omega_start_3": 1.2,
           "hub_radius": 0.2, "mount_position_1": 0.4, "mount_pitch": 0.2}
SMALL = {"n_elements_length": 4, "n_elements_width": 2}


def varied(s):
    """All nine inputs at "time" s: non-zero and changing."""
    return [0.5 * np.cos(s), -1.0 + s, 2.0 * np.sin(s), 3.0 - s, 1.0, -2.0 * np.cos(s),
            0.4 + 0.3 * s, -0.8 * np.cos(s), 1.5 * np.sin(s) - 0.2]


class Model:
    """An FMU (FMI 2 or 3) of FlexSpacecraft instantiated through fmpy, with its names."""

    def __init__(self, path, name="sc"):
        self.md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmi3 = self.md.fmiVersion.startswith("3")
        if self.fmi3:
            from fmpy.fmi3 import FMU3Slave as Slave
        else:
            from fmpy.fmi2 import FMU2Slave as Slave
        self.dir = extract(path)
        self.s = Slave(guid=self.md.guid, unzipDirectory=self.dir,
                       modelIdentifier="FlexSpacecraft", instanceName=name)
        self.s.instantiate()
        self.outputs = [v.name for v in self.md.modelVariables if v.causality == "output"]

    def initialize(self, reals):
        s = self.s
        if self.fmi3:
            s.enterInitializationMode(startTime=0.0)
            s.setInt32([self.vr[k] for k in SMALL], list(SMALL.values()))
        else:
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.setInteger([self.vr[k] for k in SMALL], list(SMALL.values()))
        self.set(reals)
        s.exitInitializationMode()

    def set(self, values):
        vrs = [self.vr[k] for k in values]
        (self.s.setFloat64 if self.fmi3 else self.s.setReal)(vrs, list(values.values()))

    def get(self, names):
        vrs = [self.vr[k] for k in names]
        return np.array((self.s.getFloat64 if self.fmi3 else self.s.getReal)(vrs))

    def derivative(self, unknowns, known):
        """d(unknowns)/d(known), by fmi{2,3}GetDirectionalDerivative."""
        return np.array(self.s.getDirectionalDerivative([self.vr[o] for o in unknowns],
                                                        [self.vr[known]], [1.0]))

    def step(self, t, h):
        self.s.doStep(t, h)

    def free(self):
        self.s.terminate()
        self.s.freeInstance()


def general_state(m):
    """Through initialization at GENERAL, 20 steps of 10 ms with all nine inputs changing,
    then an operating point with all nine non-zero; its inputs."""
    m.initialize(GENERAL)
    for k in range(20):
        m.set(dict(zip(INPUTS, varied(0.2 * k))))
        m.step(0.01 * k, 0.01)
    u0 = varied(7.3)
    m.set(dict(zip(INPUTS, u0)))
    return u0


def jacobian(m):
    """d(outputs)/d(inputs): column k along input k."""
    return np.array([m.derivative(m.outputs, i) for i in INPUTS]).T


def declared(md):
    """{output name: set of input names} from <ModelStructure><Outputs>."""
    return {u.variable.name: {d.name for d in (u.dependencies or [])} for u in md.outputs}


def test_directional_derivatives_equal_central_differences(spacecraft_fmu_path):
    m = Model(spacecraft_fmu_path)
    assert m.md.coSimulation.providesDirectionalDerivative
    try:
        u0 = general_state(m)
        exact = jacobian(m)
        # The state after the derivative: its exact jump Jacobian is kept, so each probe's
        # input jump ends after one Newton correction, at round-off.
        state = m.s.getFMUstate()
        fd = np.zeros_like(exact)
        for k, name in enumerate(INPUTS):
            step = 0.1 * max(1.0, abs(u0[k]))
            ys = []
            for sign in (1.0, -1.0):
                m.s.setFMUstate(state)
                m.set({name: u0[k] + sign * step})
                ys.append(m.get(m.outputs))
            fd[:, k] = (ys[0] - ys[1]) / (2.0 * step)
        m.s.setFMUstate(state)
        m.s.freeFMUstate(state)
    finally:
        m.free()
    # Where the ModelStructure lists no dependence both are exactly zero
    # (test_model_structure.py checks that it lists every non-zero one).
    deps = declared(m.md)
    for o, out in enumerate(m.outputs):
        for k, name in enumerate(INPUTS):
            if name not in deps[out]:
                assert exact[o, k] == 0.0 and fd[o, k] == 0.0, (out, name)
    scale = np.max(np.abs(exact), axis=1)
    rows = scale > 0.0
    err = np.max(np.abs(exact[rows] - fd[rows]) / scale[rows, None])
    print(f"FlexSpacecraft through fmpy: directional derivatives against central differences "
          f"{err:.2e} of each output's largest derivative")
    assert err < 1e-8, err


def test_fmi3_derivatives_are_fmi2_s_and_the_adjoint_is_their_transpose(
        spacecraft_fmu_path, spacecraft_fmu3_path):
    # The same run through both APIs: one core, so the same Jacobian bit for bit; FMI 3's
    # adjoint with seed e_o is its row o.
    m2, m3 = Model(spacecraft_fmu_path, "two"), Model(spacecraft_fmu3_path, "three")
    try:
        for m in (m2, m3):
            general_state(m)
        j2, j3 = jacobian(m2), jacobian(m3)
        np.testing.assert_array_equal(j3, j2)
        for o, out in enumerate(m3.outputs):
            row = m3.s.getAdjointDerivative([m3.vr[out]], [m3.vr[i] for i in INPUTS], [1.0],
                                            nSensitivity=len(INPUTS))
            np.testing.assert_array_equal(row, j3[o])
    finally:
        m2.free()
        m3.free()
    # (fmpy 0.3 reads FMI 3's providesDirectionalDerivatives into no attribute it keeps;
    # tests/fmi/model_description.rs checks both attributes of the XML.)
    assert m3.md.coSimulation.providesAdjointDerivatives


AXIS = np.array([0.0, 1.0, 0.0])  # the wheel's spin axis a (hub components)
I_S = 0.5                         # its axial inertia [kg m^2] (J_hub includes it, locked)
DOMEGA = ["domega_1", "domega_2", "domega_3"]
TORQUE = ["torque_1", "torque_2", "torque_3"]
WHEELS = ["wheel_momentum_1", "wheel_momentum_2", "wheel_momentum_3"]


def motor(t):
    """The wheel's motor torque command T_m [N m]: steps (where the loop matters most)."""
    return [1.0, -0.5, 0.8, 0.0][min(int(t / 0.25), 3)]


def loop_residual(tau, t_m, domega):
    """tau + dh_w/dt: zero when the torque on the hub is the wheel's reaction."""
    return tau + (t_m - I_S * AXIS @ domega) * AXIS


def test_a_wheel_motor_loop_closes_in_one_newton_step_with_the_exact_derivative(
        spacecraft_fmu_path):
    # The master (instance `a`) at each communication point, after doStep: reads domega_held
    # (at the torque held over the step), G = d(domega)/d(torque), and solves the loop
    # tau = -(T_m - I_s a.domega(tau)) a with domega(tau) = domega_held + G (tau - tau_held),
    # exact because domega is affine in the torque: one Newton step. It sets tau, the wheels'
    # momentum h_w and its rate dh_w/dt = -tau (held over the step), and steps. Its twin `b`
    # makes the same calls and also reads domega right after the set (a get after a set: a
    # measurement here, not a master's call): the loop holds there to what the held outputs
    # carry, the step's Newton tolerance (1e-7 of the accelerations' change over the step;
    # the input jump itself is solved to round-off): measured 5.2e-10 N m for motor torques
    # of 1 N m. The same step with the rigid hub's G (J_hub^-1, the plates left out) misses
    # by 2.0e-5 N m. The wheels being internal, the system's angular momentum stays zero
    # (2.6e-9 N m s: the scheme's error under torque steps).
    a, b = Model(spacecraft_fmu_path, "master"), Model(spacecraft_fmu_path, "twin")
    j_hub = np.diag([5.0, 5.0, 5.0])
    h, steps = 0.01, 100
    tau, h_w = np.zeros(3), np.zeros(3)
    exact_residual, rigid_residual, momentum = 0.0, 0.0, 0.0
    try:
        for m in (a, b):
            m.initialize({})
        for k in range(steps):
            t = k * h
            t_m = motor(t)
            news = []
            for m in (a, b):
                held = m.get(DOMEGA)
                g = np.array([m.derivative(DOMEGA, n) for n in TORQUE]).T
                # (I - I_s a a^T G) tau = -T_m a + I_s a a^T (domega_held - G tau_held)
                aat = I_S * np.outer(AXIS, AXIS)
                new = np.linalg.solve(np.eye(3) - aat @ g,
                                      -t_m * AXIS + aat @ (held - g @ tau))
                news.append(new)
                if m is b and k % 25 == 0:
                    # The rigid hub's G from the same state, measured (and undone).
                    state = b.s.getFMUstate()
                    g_rigid = np.linalg.inv(j_hub)
                    rigid = np.linalg.solve(np.eye(3) - aat @ g_rigid,
                                            -t_m * AXIS + aat @ (held - g_rigid @ tau))
                    b.set(dict(zip(TORQUE, rigid)))
                    r = loop_residual(rigid, t_m, b.get(DOMEGA))
                    rigid_residual = max(rigid_residual, np.max(np.abs(r)))
                    b.s.setFMUstate(state)
                    b.s.freeFMUstate(state)
                m.set(dict(zip(TORQUE + WHEELS, list(new) + list(h_w))))
                m.s.setRealInputDerivatives([m.vr[n] for n in WHEELS], [1, 1, 1],
                                            list(-new))
                if m is b:
                    r = loop_residual(new, t_m, b.get(DOMEGA))
                    exact_residual = max(exact_residual, np.max(np.abs(r)))
                m.step(t, h)
            np.testing.assert_array_equal(news[0], news[1])
            tau = news[0]
            h_w = h_w - tau * h
            np.testing.assert_array_equal(a.get(a.outputs), b.get(b.outputs))
            momentum = max(momentum, np.max(np.abs(a.get(
                ["angular_momentum_1", "angular_momentum_2", "angular_momentum_3"]))))
        spin = a.get(["omega_2"])[0]
    finally:
        a.free()
        b.free()
    print(f"wheel loop: one Newton step with the exact derivative leaves {exact_residual:.1e} "
          f"N m, with the rigid hub's {rigid_residual:.1e} N m; wheels at {h_w[1]:.3f} N m s, "
          f"hub at {spin:.4f} rad/s, |angular momentum| <= {momentum:.1e} N m s")
    assert exact_residual < 3e-9, exact_residual
    assert rigid_residual > 1e3 * exact_residual, rigid_residual
    assert abs(h_w[1]) > 0.1 and abs(spin) > 0.01
    assert momentum < 1e-8, momentum
