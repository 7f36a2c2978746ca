//! A linear model of FlexSpacecraft about a steady spin, for attitude control design
//! (docs/LINEAR_MODELS.md, "FlexSpacecraft").
//!
//! The model is written as one implicit residual R(z, ż, u) = 0 of the continuous-time
//! equations, built from the same pieces as the time stepping but not from it: the plates'
//! operators (`System`), their second-order loads on the hub (`kinetics`), the mounts and the
//! hub's Newton-Euler equations. The state is
//!
//!   z = [θ, v, ω, q_1, q̇_1, …, q_n, q̇_n],
//!
//! θ the small rotation vector of the hub relative to the steady-spin reference frame
//! (R = R_ref exp(θ×), R_ref = exp(t ω_s×)), v and ω the hub's velocity of O and angular
//! velocity (a components), q_k plate k's coordinates. Its rows:
//!
//!   θ̇ − (ω − ω_s) + ω_s × θ = 0                      (attitude error kinematics)
//!   m_h (v̇ + ω × v) − F − Σ F_k = 0                   (hub force balance)
//!   J_h ω̇ + ω × (J_h ω + h_w) − τ − Σ M_k = 0        (hub moment balance)
//!   q̇_k − (q̇_k) = 0,   M q̈_k + c(u_k) q̇_k + k(u_k) q_k − f(u_k) = 0
//!
//! with u_k plate k's hub motion (ω, ω̇, a0 = v̇ + ω × v) in its frame and h_w the wheels'
//! momentum. About the steady spin z_s = [0, 0, ω_s, q_s, 0, …] (k(u_s) q_s = f(u_s), ż = 0)
//! with the wheels' steady momentum h_s (u = (0, 0, h_s); its gyroscopic term ω × h_w
//! linearizes to δω × h_s in A and ω_s × δh_w in B):
//!
//!   E δż + R_z δz + R_u δu = 0,   E = ∂R/∂ż,   A = −E⁻¹ R_z,   B = −E⁻¹ R_u,
//!
//! and for outputs y(z, ż): C = Y_z + Y_ż A, D = Y_u + Y_ż B (the accelerations and the plate
//! loads feed through). R and y are polynomials of degree at most 4 in every coordinate (ω² q
//! in k(u) q, ω × (J'(q) ω) in the hub's moment, J' quadratic in q), so the five-point
//! central difference [f(−2h) − 8 f(−h) + 8 f(h) − f(2h)]/(12h) gives their derivatives with
//! no truncation error (its error term is h⁴ f⁽⁵⁾/30 = 0): only round-off remains, which the
//! tests measure by changing h tenfold. The spin must be a steady motion of the whole: the
//! hub rows' residual at z_s is checked (a non-principal axis, or a centre of mass off the
//! spin axis, is refused).

use super::ExternalLoads;
use super::kinetics::{FrameMotion, PlateInertia, mat_vec};
use super::params::SpacecraftParams;
use crate::error::{Error, Result};
use crate::linalg::cross;
use crate::plate::hub::HubMotion;
use crate::plate::integrator::Scheme;
use crate::plate::plate_core::PlateCore;
use crate::plate::system::Combination;
use nalgebra::DMatrix;

/// The inputs, in the order of u and of the columns of B and D.
pub const INPUTS: [&str; 9] = ExternalLoads::NAMES;

/// The hub's outputs, in the order of the first rows of C and D; `tip_u3_1..n` (one per
/// plate) follow, then [`LOAD_OUTPUTS`].
pub const HUB_OUTPUTS: [&str; 12] = [
    "omega_1",
    "omega_2",
    "omega_3",
    "attitude_1",
    "attitude_2",
    "attitude_3",
    "domega_1",
    "domega_2",
    "domega_3",
    "accel_1",
    "accel_2",
    "accel_3",
];

/// The plates' loads on the hub, the last outputs.
pub const LOAD_OUTPUTS: [&str; 6] = [
    "plates_force_1",
    "plates_force_2",
    "plates_force_3",
    "plates_moment_1",
    "plates_moment_2",
    "plates_moment_3",
];

/// The relative size of the hub rows' residual at the steady state above which the spin is
/// not a steady motion (far above the round-off of the loads, ~1e-15).
const STEADY_TOLERANCE: f64 = 1e-9;

/// Base steps of the differences (m, rad, m/s, rad/s; N·m, N for the inputs). The
/// differences are exact for any step; these keep round-off low.
const STEP: f64 = 1e-3;
const INPUT_STEP: f64 = 1.0;

/// A linear model of the spacecraft about a steady spin.
#[derive(Clone, Debug)]
pub struct SpacecraftLinearModel {
    /// The steady spin ω_s [rad/s], a components.
    pub omega: [f64; 3],
    /// The wheels' steady momentum h_s [N·m·s], a components.
    pub wheel_momentum: [f64; 3],
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
    pub states: Vec<String>,
    pub outputs: Vec<String>,
    /// Each plate's steady deflection q_s.
    pub q_steady: Vec<Vec<f64>>,
    /// The outputs at the steady state (attitude 0: the reference).
    pub y_steady: Vec<f64>,
    /// The hub rows' residual at the steady state relative to their terms (the check that
    /// ω_s is a steady motion).
    pub steady_residual: f64,
}

struct Wing {
    core: PlateCore,
    inertia: PlateInertia,
}

/// The hub's part of a point (z, ż): attitude, velocity, angular velocity and their rates.
#[derive(Clone, Copy, Debug, Default)]
struct HubPoint {
    theta: [f64; 3],
    velocity: [f64; 3],
    omega: [f64; 3],
    dtheta: [f64; 3],
    dvelocity: [f64; 3],
    domega: [f64; 3],
}

impl HubPoint {
    fn of(z: &[f64], zd: &[f64]) -> Self {
        let three = |x: &[f64], k: usize| [x[k], x[k + 1], x[k + 2]];
        HubPoint {
            theta: three(z, 0),
            velocity: three(z, 3),
            omega: three(z, 6),
            dtheta: three(zd, 0),
            dvelocity: three(zd, 3),
            domega: three(zd, 6),
        }
    }

    fn accel(&self) -> [f64; 3] {
        let w_v = cross(&self.omega, &self.velocity);
        std::array::from_fn(|i| self.dvelocity[i] + w_v[i])
    }

    fn motion(&self) -> HubMotion {
        HubMotion {
            omega: self.omega,
            domega: self.domega,
            accel: self.accel(),
        }
    }
}

/// One plate's contribution at a point: its equation's residual and its loads on the hub
/// (a components, about O).
#[derive(Clone, Debug)]
struct WingTerms {
    rows: Vec<f64>,
    force: [f64; 3],
    moment: [f64; 3],
    tip_u3: f64,
}

/// Number of hub coordinates in z.
const HUB: usize = 9;

/// The residual and outputs of the spacecraft as functions of (z, ż, u).
struct Equations {
    params: SpacecraftParams,
    wings: Vec<Wing>,
    /// Coordinates per plate.
    n: usize,
}

impl Equations {
    fn new(params: &SpacecraftParams) -> Result<Self> {
        params.validate()?;
        // The integrator is not used: the core is the plate's equations and pose.
        let scheme = Scheme::new(params.plate.spectral_radius);
        let mut wings = Vec::new();
        for k in 0..params.n_plates as usize {
            let core = PlateCore::new(&params.plate_k(k), scheme)?;
            let inertia = PlateInertia::new(core.system());
            wings.push(Wing { core, inertia });
        }
        let n = wings[0].core.system().n();
        Ok(Equations {
            params: params.clone(),
            wings,
            n,
        })
    }

    fn size(&self) -> usize {
        HUB + 2 * self.n * self.wings.len()
    }

    fn n_outputs(&self) -> usize {
        HUB_OUTPUTS.len() + self.wings.len() + LOAD_OUTPUTS.len()
    }

    /// Where plate k's q starts in z (its q̇ follows).
    fn offset(&self, k: usize) -> usize {
        HUB + 2 * self.n * k
    }

    /// The plate owning coordinate j of z (None: a hub coordinate).
    fn owner(&self, j: usize) -> Option<usize> {
        (j >= HUB).then(|| (j - HUB) / (2 * self.n))
    }

    fn wing_terms(&self, k: usize, hub: &HubPoint, z: &[f64], zd: &[f64]) -> WingTerms {
        let (w, n, o) = (&self.wings[k], self.n, self.offset(k));
        let sys = w.core.system();
        let (q, qd, qdd) = (&z[o..o + n], &z[o + n..o + 2 * n], &zd[o + n..o + 2 * n]);
        let motion_b = w.core.mount().to_plate(&hub.motion());
        // M q̈ + c q̇ + k q − f
        let mut rows = vec![0.0; n];
        sys.load_into(&motion_b, &mut rows);
        rows.iter_mut().for_each(|r| *r = -*r);
        sys.mul_add_into(&motion_b, Combination::MASS, qdd, &mut rows);
        sys.mul_add_into(&motion_b, Combination::DAMPING, qd, &mut rows);
        sys.mul_add_into(&motion_b, Combination::STIFFNESS, q, &mut rows);
        let frame = FrameMotion {
            velocity: w.core.mount().velocity_to_plate(&hub.omega, &hub.velocity),
            omega: motion_b.omega,
            domega: motion_b.domega,
            accel: motion_b.accel,
        };
        // (Fresh scratch: the kinetics' factors are of this (q, q̇).)
        let mut scratch = w.inertia.scratch(n);
        let kinetics = w.inertia.kinetics(sys, &mut scratch, [q, qd, qdd], false);
        let (f, m) = kinetics.loads(&frame);
        let (force, moment) = w.core.mount().wrench_to_hub(&f, &m);
        WingTerms {
            rows,
            force,
            moment,
            tip_u3: w.core.tip_u3_of(q),
        }
    }

    /// [R; y] at (z, ż, u) from the plates' terms `terms`; also the size of the hub rows'
    /// terms (for the steady check).
    fn combine(
        &self,
        z: &[f64],
        zd: &[f64],
        u: &ExternalLoads,
        terms: &[WingTerms],
    ) -> (Vec<f64>, f64) {
        let hub = HubPoint::of(z, zd);
        let ws = self.params.omega_start;
        let (mut force, mut moment) = ([0.0; 3], [0.0; 3]);
        // The terms' size includes each plate's loads: they may cancel in the sum.
        let mut scale: f64 = 0.0;
        for t in terms {
            for i in 0..3 {
                force[i] += t.force[i];
                moment[i] += t.moment[i];
                scale = scale.max(t.force[i].abs()).max(t.moment[i].abs());
            }
        }
        let j = &self.params.hub_inertia;
        let (a0, j_dw) = (hub.accel(), mat_vec(j, &hub.domega));
        let w_jw = cross(&hub.omega, &mat_vec(j, &hub.omega));
        let w_hw = cross(&hub.omega, &u.wheel_momentum);
        let ws_theta = cross(&ws, &hub.theta);
        let mut out = vec![0.0; self.size() + self.n_outputs()];
        for i in 0..3 {
            out[i] = hub.dtheta[i] - (hub.omega[i] - ws[i]) + ws_theta[i];
            let forces = [self.params.hub_mass * a0[i], u.force[i], force[i]];
            out[3 + i] = forces[0] - forces[1] - forces[2];
            let moments = [j_dw[i], w_jw[i], w_hw[i], u.torque[i], moment[i]];
            out[6 + i] = moments[0] + moments[1] + moments[2] - moments[3] - moments[4];
            let size = |t: &[f64]| t.iter().map(|v| v.abs()).sum::<f64>();
            scale = scale.max(size(&forces)).max(size(&moments));
        }
        for (k, t) in terms.iter().enumerate() {
            let o = self.offset(k);
            for i in 0..self.n {
                out[o + i] = zd[o + i] - z[o + self.n + i];
            }
            out[o + self.n..o + 2 * self.n].copy_from_slice(&t.rows);
        }
        let y = &mut out[self.size()..];
        y[0..3].copy_from_slice(&hub.omega);
        y[3..6].copy_from_slice(&hub.theta);
        y[6..9].copy_from_slice(&hub.domega);
        y[9..12].copy_from_slice(&a0);
        let p = HUB_OUTPUTS.len();
        for (k, t) in terms.iter().enumerate() {
            y[p + k] = t.tip_u3;
        }
        let l = p + terms.len();
        y[l..l + 3].copy_from_slice(&force);
        y[l + 3..l + 6].copy_from_slice(&moment);
        (out, scale)
    }

    /// [R; y] at (z, ż, u); the plates' terms are recomputed only for `changed` (None: all)
    /// and taken from `base` otherwise.
    fn evaluate(
        &self,
        z: &[f64],
        zd: &[f64],
        u: &ExternalLoads,
        base: &[WingTerms],
        changed: Option<usize>,
    ) -> Vec<f64> {
        let hub = HubPoint::of(z, zd);
        let terms: Vec<WingTerms> = (0..self.wings.len())
            .map(|k| match changed {
                Some(c) if c != k => base[k].clone(),
                _ => self.wing_terms(k, &hub, z, zd),
            })
            .collect();
        self.combine(z, zd, u, &terms).0
    }

    fn all_terms(&self, z: &[f64], zd: &[f64]) -> Vec<WingTerms> {
        let hub = HubPoint::of(z, zd);
        (0..self.wings.len())
            .map(|k| self.wing_terms(k, &hub, z, zd))
            .collect()
    }

    /// The steady state z_s: hub at ω_s, every plate in its steady deflection.
    fn steady(&self) -> Result<(Vec<f64>, Vec<Vec<f64>>)> {
        let ws = self.params.omega_start;
        let motion = HubMotion {
            omega: ws,
            ..Default::default()
        };
        let mut z = vec![0.0; self.size()];
        z[6..9].copy_from_slice(&ws);
        let mut q_steady = Vec::new();
        for (k, w) in self.wings.iter().enumerate() {
            let mut q = vec![0.0; self.n];
            w.core
                .steady_deflection_into(&w.core.mount().to_plate(&motion), &mut q)?;
            let o = self.offset(k);
            z[o..o + self.n].copy_from_slice(&q);
            q_steady.push(q);
        }
        Ok((z, q_steady))
    }
}

/// The five-point central difference of `f` at 0 with step h: exact for polynomials of degree
/// at most 4.
fn derivative(f: impl Fn(f64) -> Vec<f64>, h: f64) -> Vec<f64> {
    let (m2, m1, p1, p2) = (f(-2.0 * h), f(-h), f(h), f(2.0 * h));
    (0..m2.len())
        .map(|i| (m2[i] - 8.0 * m1[i] + 8.0 * p1[i] - p2[i]) / (12.0 * h))
        .collect()
}

impl SpacecraftLinearModel {
    /// The linear model of the spacecraft `params` about its steady spin `omega_start`
    /// (module docs).
    pub fn about_start_spin(params: &SpacecraftParams) -> Result<Self> {
        Self::with_step(params, 1.0)
    }

    /// The linear model about the steady spin `omega_start` with the reaction wheels' momentum
    /// held at `wheel_momentum` (a components; a steady motion needs it along the spin, or
    /// any at rest).
    pub fn about_spin_with_wheels(
        params: &SpacecraftParams,
        wheel_momentum: [f64; 3],
    ) -> Result<Self> {
        Self::build(params, wheel_momentum, 1.0)
    }

    /// [`SpacecraftLinearModel::about_start_spin`] with the differences' steps scaled by
    /// `step_scale` (the result must not change beyond round-off: the differences are exact).
    pub fn with_step(params: &SpacecraftParams, step_scale: f64) -> Result<Self> {
        Self::build(params, [0.0; 3], step_scale)
    }

    fn build(params: &SpacecraftParams, wheel_momentum: [f64; 3], step_scale: f64) -> Result<Self> {
        let eq = Equations::new(params)?;
        let (z_s, q_steady) = eq.steady()?;
        let (size, p) = (eq.size(), eq.n_outputs());
        let zd_s = vec![0.0; size];
        let steady_inputs = ExternalLoads {
            wheel_momentum,
            ..Default::default()
        };
        let base = eq.all_terms(&z_s, &zd_s);
        let (at_steady, scale) = eq.combine(&z_s, &zd_s, &steady_inputs, &base);
        let steady_residual = at_steady[3..HUB].iter().fold(0.0f64, |m, r| m.max(r.abs()))
            / scale.max(f64::MIN_POSITIVE);
        if steady_residual > STEADY_TOLERANCE {
            return Err(Error::Singular(format!(
                "linear model: the spin omega_start = {:?} rad/s is not a steady motion of the \
                 spacecraft (the hub's equations leave {steady_residual:.2e} of their terms: \
                 not a principal axis through the centre of mass, or wheels' momentum not along \
                 it)",
                params.omega_start
            )));
        }
        let ws_size = params
            .omega_start
            .iter()
            .fold(1.0f64, |m, w| m.max(w.abs()));
        let h = STEP * step_scale;
        // Jacobians of [R; y] by columns.
        let column = |j: usize, rates: bool| {
            let step = if (6..9).contains(&j) { h * ws_size } else { h };
            derivative(
                |s| {
                    let (mut z, mut zd) = (z_s.clone(), zd_s.clone());
                    if rates {
                        zd[j] += s;
                    } else {
                        z[j] += s;
                    }
                    eq.evaluate(&z, &zd, &steady_inputs, &base, eq.owner(j))
                },
                step,
            )
        };
        let jz = DMatrix::from_fn(size + p, size, |_, _| 0.0);
        let mut jz = jz;
        let mut jzd = jz.clone();
        for j in 0..size {
            jz.set_column(j, &nalgebra::DVector::from_vec(column(j, false)));
            jzd.set_column(j, &nalgebra::DVector::from_vec(column(j, true)));
        }
        let mut ju = DMatrix::zeros(size + p, INPUTS.len());
        for k in 0..INPUTS.len() {
            let col = derivative(
                |s| {
                    let mut u = steady_inputs.as_array();
                    u[k] += s;
                    eq.evaluate(
                        &z_s,
                        &zd_s,
                        &ExternalLoads::from_array(&u),
                        &base,
                        Some(usize::MAX),
                    )
                },
                INPUT_STEP * step_scale,
            );
            ju.set_column(k, &nalgebra::DVector::from_vec(col));
        }
        let e = jzd.rows(0, size).into_owned();
        let lu = e.lu();
        let singular =
            || Error::Singular("linear model: the system's mass matrix is singular".into());
        let a = -lu
            .solve(&jz.rows(0, size).into_owned())
            .ok_or_else(singular)?;
        let b = -lu
            .solve(&ju.rows(0, size).into_owned())
            .ok_or_else(singular)?;
        let y_zd = jzd.rows(size, p).into_owned();
        let c = jz.rows(size, p) + &y_zd * &a;
        let d = ju.rows(size, p) + &y_zd * &b;
        Ok(SpacecraftLinearModel {
            omega: params.omega_start,
            wheel_momentum,
            a,
            b,
            c,
            d,
            states: state_names(eq.wings.len(), eq.n),
            outputs: output_names(eq.wings.len()),
            q_steady,
            y_steady: at_steady[size..].to_vec(),
            steady_residual,
        })
    }

    /// The index of a named output or input.
    pub fn output(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|o| o == name)
    }

    pub fn input(name: &str) -> Option<usize> {
        INPUTS.iter().position(|i| *i == name)
    }
}

fn state_names(plates: usize, n: usize) -> Vec<String> {
    let mut names: Vec<String> = ["attitude", "velocity", "omega"]
        .iter()
        .flat_map(|s| (1..=3).map(move |i| format!("{s}_{i}")))
        .collect();
    for k in 1..=plates {
        names.extend((1..=n).map(|i| format!("plate{k}_q_{i}")));
        names.extend((1..=n).map(|i| format!("plate{k}_qdot_{i}")));
    }
    names
}

fn output_names(plates: usize) -> Vec<String> {
    HUB_OUTPUTS
        .iter()
        .map(|s| s.to_string())
        .chain((1..=plates).map(|k| format!("tip_u3_{k}")))
        .chain(LOAD_OUTPUTS.iter().map(|s| s.to_string()))
        .collect()
}

/// What the JSON's `docs` entry says.
pub const JSON_DOCS: &str = "\
Linear model of FlexSpacecraft about the steady spin omega (= omega_start, a components, \
rad/s), the plates in their steady deflection q_steady. dx/dt = A x + B u, y = C x + D u, \
row-major nested lists. x (order of `states`): attitude_1..3 = the hub's small rotation vector \
theta relative to the steady-spin reference frame R_ref(t) = exp(t [omega x]) (R = R_ref \
exp([theta x]), quaternion q = q_ref (1, theta/2)), velocity_1..3 = the deviation of the \
velocity of O (a components), omega_1..3 = the deviation of the hub's angular velocity, then \
per plate q - q_s and qdot (plate frame). u = torque_1..3, force_1..3 (a components, at O), \
wheel_momentum_1..3 (the deviation from the wheels' steady momentum spacecraft.wheel_momentum). \
y = the deviations of the outputs from y_steady (names as the FMU's; attitude_1..3 = theta; \
domega, accel and the plates' loads feed through, D). Built from the implicit residual \
R(x, xdot, u) = 0 of the continuous-time equations: A = -E^-1 R_x, B = -E^-1 R_u, \
E = dR/dxdot, by five-point central differences (exact: R is a polynomial of degree <= 4). \
No `parts`: re-run the tool at another spin. See docs/LINEAR_MODELS.md.";

fn rows(m: &DMatrix<f64>) -> serde_json::Value {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect::<Vec<f64>>())
        .collect::<Vec<_>>()
        .into()
}

/// The JSON document of `model` (the keys of FlexPlate's linear model files).
pub fn to_json(model: &SpacecraftLinearModel, params: &SpacecraftParams) -> serde_json::Value {
    serde_json::json!({
        "docs": JSON_DOCS,
        "plate": params.plate,
        "spacecraft": {
            "hub_mass": params.hub_mass,
            "hub_inertia": params.hub_inertia,
            "n_plates": params.n_plates,
            "omega_start": params.omega_start,
            "wheel_momentum": model.wheel_momentum,
        },
        "omega": model.omega,
        "accel": [0.0, 0.0, 0.0],
        "inputs": INPUTS,
        "outputs": model.outputs,
        "states": model.states,
        "A": rows(&model.a),
        "B": rows(&model.b),
        "C": rows(&model.c),
        "D": rows(&model.d),
        "q_steady": model.q_steady,
        "y_steady": model.y_steady,
        "steady_residual": model.steady_residual,
        "parts": serde_json::Value::Null,
    })
}
