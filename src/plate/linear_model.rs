//! Linear models for control design about a steady hub motion (docs/LINEAR_MODELS.md), and the second-order
//! parts they are built from, so that the model at any other steady motion follows without the
//! plate (the LPV form LFTs are built from). docs/LINEAR_MODELS.md has the same formulas.
//!
//! The input u = (ω, dω, a0) is the FMU's, hub components at O, in the order omega_1..3,
//! domega_1..3, accel_1..3. Every operator of the plate is a polynomial in u of the one form
//!
//!   X(u) = X0 + Σ_i ω_i Xω_i + Σ_ij ω_i ω_j Xωω_ij + Σ_i dω_i Xdω_i + Σ_i a0_i Xa_i,
//!
//! (Xωω_ij = Xωω_ji; mixed terms ω·dω, ω·a0, dω·a0 do not occur, and the mount adds none:
//! ω_b = Cᵀω, dω_b = Cᵀdω, a0_b = Cᵀ(a0 + dω × r + ω × (ω × r))). The nonlinear model is
//!
//!   M q̈ + c(u) q̇ + k(u) q = f(u),      y = y0(u) + Cq(u) q + Cv(u) q̇ + Ca q̈,
//!
//! exactly (the root loads are affine in q, q̇, q̈ at a given u, the deflections and the tip
//! position affine in q). c(u) = C + Σ ω_i G_i (C the Rayleigh and modal damping, G_i the
//! gyroscopic matrices);
//! k(u) = K0 + Σ ω_iω_j Kωω_ij + Σ dω_i Kdω_i + Σ a0_i Ka_i; f, y0 and Cq have the form of k,
//! Cv that of c, Ca is constant. [`Parts::of`] reads every coefficient off the plate's own
//! functions by polarization (evaluations at u = ±e_k and ±e_i ± e_j, exact for a quadratic
//! up to round-off: no step size, no truncation error).
//!
//! About a steady motion u0 = (ω, 0, a0) the quasi-static deflection solves k(u0) q_s = f(u0).
//! With x = [q − q_s; q̇], δu = u − u0, δy = y − y_s, y_s = y0(u0) + Cq(u0) q_s,
//!
//!   A = [[0, I], [−M⁻¹k, −M⁻¹c]],   B = [0; M⁻¹(∂f/∂u_k − ∂k/∂u_k q_s)]  (q̇_s = 0),
//!   C = [Cq − Ca M⁻¹k, Cv − Ca M⁻¹c],
//!   D_k = ∂y0/∂u_k + ∂Cq/∂u_k q_s + Ca B_k  (q̈ eliminated with the equation of motion),
//!
//! all at u0, with ∂X/∂ω_i = Xω_i + Σ_j ω_j (Xωω_ij + Xωω_ji), ∂X/∂dω_i = Xdω_i,
//! ∂X/∂a0_i = Xa_i. D is the feedthrough: the directional derivatives of the FMU at the steady
//! state. [`Parts::linearize`] evaluates exactly these formulas from the parts.

use crate::error::{Error, Result};
use crate::plate::hub::HubMotion;
use crate::plate::integrator::State;
use crate::plate::model::Plate;
use crate::plate::system::Combination;
use nalgebra::DMatrix;

/// The inputs, in the order of u and of the columns of B and D.
pub const INPUTS: [&str; 9] = [
    "omega_1", "omega_2", "omega_3", "domega_1", "domega_2", "domega_3", "accel_1", "accel_2",
    "accel_3",
];

/// The outputs, in the order of y and of the rows of C and D.
pub const OUTPUTS: [&str; 12] = [
    "tip_u3",
    "tip_u3_corner_pos",
    "tip_u3_corner_neg",
    "root_force_1",
    "root_force_2",
    "root_force_3",
    "root_moment_1",
    "root_moment_2",
    "root_moment_3",
    "tip_position_1",
    "tip_position_2",
    "tip_position_3",
];

/// X(u) = X0 + Σ ω_i Xω_i + Σ ω_iω_j Xωω_ij + Σ dω_i Xdω_i + Σ a0_i Xa_i (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct InputPolynomial {
    pub constant: DMatrix<f64>,
    pub omega: [DMatrix<f64>; 3],
    pub omega_omega: [[DMatrix<f64>; 3]; 3],
    pub domega: [DMatrix<f64>; 3],
    pub accel: [DMatrix<f64>; 3],
}

fn unit(k: usize, s: f64) -> HubMotion {
    let mut a = [0.0; 9];
    a[k] = s;
    HubMotion::from_array(&a)
}

impl InputPolynomial {
    /// The coefficients of `g`, which must have the form above, by polarization:
    /// X0 = g(0), Xω_i = (g(e_i) − g(−e_i))/2, Xωω_ii = (g(e_i) + g(−e_i))/2 − g(0),
    /// Xωω_ij = [g(e_i + e_j) − g(e_i − e_j) − g(−e_i + e_j) + g(−e_i − e_j)]/8 (i ≠ j),
    /// Xdω_i, Xa_i as Xω_i (their quadratic parts are zero).
    pub fn extract(g: impl Fn(&HubMotion) -> DMatrix<f64>) -> Self {
        let constant = g(&HubMotion::default());
        let odd = |k: usize| (g(&unit(k, 1.0)) - g(&unit(k, -1.0))) * 0.5;
        let even = |k: usize| (g(&unit(k, 1.0)) + g(&unit(k, -1.0))) * 0.5 - &constant;
        let pair = |i: usize, j: usize| {
            let at = |si: f64, sj: f64| {
                let mut a = [0.0; 9];
                (a[i], a[j]) = (si, sj);
                g(&HubMotion::from_array(&a))
            };
            (at(1.0, 1.0) - at(1.0, -1.0) - at(-1.0, 1.0) + at(-1.0, -1.0)) * 0.125
        };
        let mut omega_omega: [[DMatrix<f64>; 3]; 3] =
            std::array::from_fn(|_| std::array::from_fn(|_| constant.clone()));
        for i in 0..3 {
            omega_omega[i][i] = even(i);
            for j in i + 1..3 {
                omega_omega[i][j] = pair(i, j);
                omega_omega[j][i] = omega_omega[i][j].clone();
            }
        }
        InputPolynomial {
            omega: std::array::from_fn(odd),
            omega_omega,
            domega: std::array::from_fn(|i| odd(3 + i)),
            accel: std::array::from_fn(|i| odd(6 + i)),
            constant,
        }
    }

    /// X(u).
    pub fn at(&self, u: &HubMotion) -> DMatrix<f64> {
        let mut x = self.constant.clone();
        for i in 0..3 {
            x += &self.omega[i] * u.omega[i]
                + &self.domega[i] * u.domega[i]
                + &self.accel[i] * u.accel[i];
            for j in 0..3 {
                x += &self.omega_omega[i][j] * (u.omega[i] * u.omega[j]);
            }
        }
        x
    }

    /// ∂X/∂u_k at u (k in the order of [`INPUTS`]).
    pub fn derivative(&self, u: &HubMotion, k: usize) -> DMatrix<f64> {
        match k {
            0..3 => {
                let mut x = self.omega[k].clone();
                for j in 0..3 {
                    x += (&self.omega_omega[k][j] + &self.omega_omega[j][k]) * u.omega[j];
                }
                x
            }
            3..6 => self.domega[k - 3].clone(),
            _ => self.accel[k - 6].clone(),
        }
    }
}

/// The second-order model and its output maps as polynomials in u (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Parts {
    /// M (n × n), constant.
    pub mass: DMatrix<f64>,
    /// c(u) (n × n): the Rayleigh and modal damping plus Σ ω_i G_i.
    pub damping: InputPolynomial,
    /// k(u) (n × n).
    pub stiffness: InputPolynomial,
    /// f(u) (n × 1).
    pub load: InputPolynomial,
    /// y0(u) (p × 1): the outputs of the undeformed plate (the rigid loads, the tip position).
    pub output: InputPolynomial,
    /// Cq(u), Cv(u) (p × n).
    pub output_q: InputPolynomial,
    pub output_v: InputPolynomial,
    /// Ca (p × n), constant.
    pub output_a: DMatrix<f64>,
}

/// A linear model about a steady motion.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearModel {
    /// The steady input u0 = (ω, 0, a0).
    pub input: HubMotion,
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
    /// q_s and y_s.
    pub q_steady: DMatrix<f64>,
    pub y_steady: DMatrix<f64>,
}

fn column(values: &[f64]) -> DMatrix<f64> {
    DMatrix::from_column_slice(values.len(), 1, values)
}

/// y of `plate` at input u (hub components) and (q, q̇, q̈), as a column in [`OUTPUTS`] order.
fn outputs_at(plate: &Plate, u: &HubMotion, q: &[f64], v: &[f64], a: &[f64]) -> DMatrix<f64> {
    let st = State {
        t: 0.0,
        d: q.to_vec(),
        v: v.to_vec(),
        a: a.to_vec(),
        a_alpha: a.to_vec(),
        hub: plate.mount().to_plate(u),
        d_prev: q.to_vec(),
        h_prev: 0.0,
    };
    let o = plate.outputs_of(&st);
    let (f, m, p) = (o.root.force, o.root.moment, o.tip_position);
    column(&[
        o.tip_u3,
        o.tip_u3_corner_pos,
        o.tip_u3_corner_neg,
        f[0],
        f[1],
        f[2],
        m[0],
        m[1],
        m[2],
        p[0],
        p[1],
        p[2],
    ])
}

/// Which of q, q̇, q̈ an output map multiplies.
#[derive(Clone, Copy)]
enum Field {
    Displacement,
    Velocity,
    Acceleration,
}

/// The map of one field at input u: column j is y(field = e_j) − y(0) (y is affine in it).
fn output_map(plate: &Plate, u: &HubMotion, field: Field) -> DMatrix<f64> {
    let n = plate.system().n();
    let zero = vec![0.0; n];
    let base = outputs_at(plate, u, &zero, &zero, &zero);
    let mut map = DMatrix::zeros(OUTPUTS.len(), n);
    let mut e = vec![0.0; n];
    for j in 0..n {
        e[j] = 1.0;
        let y = match field {
            Field::Displacement => outputs_at(plate, u, &e, &zero, &zero),
            Field::Velocity => outputs_at(plate, u, &zero, &e, &zero),
            Field::Acceleration => outputs_at(plate, u, &zero, &zero, &e),
        };
        e[j] = 0.0;
        map.set_column(j, &(y - &base).column(0));
    }
    map
}

impl Parts {
    /// Reads the parts off `plate` (its discretization, model variant, damping and mount).
    pub fn of(plate: &Plate) -> Parts {
        let sys = plate.system();
        let n = sys.n();
        let to_plate = |u: &HubMotion| plate.mount().to_plate(u);
        let operator = |op: Combination| {
            // The modal damping's low-rank part included.
            move |u: &HubMotion| sys.dense_operator(&to_plate(u), op)
        };
        let load = |u: &HubMotion| {
            let mut f = vec![0.0; n];
            sys.load_into(&to_plate(u), &mut f);
            column(&f)
        };
        let zero = vec![0.0; n];
        Parts {
            mass: operator(Combination::MASS)(&HubMotion::default()),
            damping: InputPolynomial::extract(operator(Combination::DAMPING)),
            stiffness: InputPolynomial::extract(operator(Combination::STIFFNESS)),
            load: InputPolynomial::extract(load),
            output: InputPolynomial::extract(|u| outputs_at(plate, u, &zero, &zero, &zero)),
            output_q: InputPolynomial::extract(|u| output_map(plate, u, Field::Displacement)),
            output_v: InputPolynomial::extract(|u| output_map(plate, u, Field::Velocity)),
            output_a: output_map(plate, &HubMotion::default(), Field::Acceleration),
        }
    }

    pub fn n(&self) -> usize {
        self.mass.nrows()
    }

    /// The linear model about the steady motion ω, dω = 0, a0 (hub components), from the
    /// parts alone (module docs).
    pub fn linearize(&self, omega: [f64; 3], accel: [f64; 3]) -> Result<LinearModel> {
        let u0 = HubMotion {
            omega,
            domega: [0.0; 3],
            accel,
        };
        u0.validate()?;
        let n = self.n();
        let (c, k) = (self.damping.at(&u0), self.stiffness.at(&u0));
        let q_s = k.clone().lu().solve(&self.load.at(&u0)).ok_or_else(|| {
            Error::Singular(format!(
                "linear model: k(u) is singular at omega = {omega:?}, accel = {accel:?} \
                     (no quasi-static deflection: a divergence speed)"
            ))
        })?;
        let mass_lu = self.mass.clone().lu();
        let minv = |x: &DMatrix<f64>| {
            mass_lu
                .solve(x)
                .ok_or_else(|| Error::Singular("linear model: the mass matrix is singular".into()))
        };
        let (minv_k, minv_c) = (minv(&k)?, minv(&c)?);
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n)).copy_from(&(-&minv_k));
        a.view_mut((n, n), (n, n)).copy_from(&(-&minv_c));

        let mut rhs = DMatrix::zeros(n, INPUTS.len());
        for kk in 0..INPUTS.len() {
            let col = self.load.derivative(&u0, kk) - self.stiffness.derivative(&u0, kk) * &q_s;
            rhs.set_column(kk, &col.column(0));
        }
        let b2 = minv(&rhs)?;
        let mut b = DMatrix::zeros(2 * n, INPUTS.len());
        b.view_mut((n, 0), (n, INPUTS.len())).copy_from(&b2);

        let (cq, cv, ca) = (self.output_q.at(&u0), self.output_v.at(&u0), &self.output_a);
        let p = OUTPUTS.len();
        let mut cm = DMatrix::zeros(p, 2 * n);
        cm.view_mut((0, 0), (p, n)).copy_from(&(&cq - ca * &minv_k));
        cm.view_mut((0, n), (p, n)).copy_from(&(&cv - ca * &minv_c));
        let mut d = DMatrix::zeros(p, INPUTS.len());
        for kk in 0..INPUTS.len() {
            let col = self.output.derivative(&u0, kk)
                + self.output_q.derivative(&u0, kk) * &q_s
                + ca * b2.column(kk);
            d.set_column(kk, &col.column(0));
        }
        let y_steady = self.output.at(&u0) + &cq * &q_s;
        Ok(LinearModel {
            input: u0,
            a,
            b,
            c: cm,
            d,
            q_steady: q_s,
            y_steady,
        })
    }
}

/// The formulas of the JSON's `parts`, as its `docs` entry says them.
pub const JSON_DOCS: &str = "\
Linear model of FlexPlate about a steady hub motion u0 = (omega, domega = 0, accel), hub \
components at O. x = [q - q_s; qdot] (deviation from the quasi-static deflection), u = the nine \
inputs' deviations (order of `inputs`), y = the outputs' deviations from `y_steady` (order of \
`outputs`): dx/dt = A x + B u, y = C x + D u. Matrices are row-major nested lists. \
`parts` rebuild the model at any steady motion without the plate. Every operator X of the parts \
is X(u) = X.constant + sum_i omega_i X.omega[i] + sum_ij omega_i omega_j X.omega_omega[i][j] + \
sum_i domega_i X.domega[i] + sum_i accel_i X.accel[i] (vectors are flat lists). The nonlinear \
model is M qddot + damping(u) qdot + stiffness(u) q = load(u), y = output(u) + output_q(u) q + \
output_v(u) qdot + output_a qddot. At u0: k = stiffness(u0), c = damping(u0), \
q_s = k^-1 load(u0), A = [[0, I], [-M^-1 k, -M^-1 c]], B = [0; M^-1 (dload/du_k - \
dstiffness/du_k q_s)], C = [output_q(u0) - output_a M^-1 k, output_v(u0) - output_a M^-1 c], \
D_k = doutput/du_k + doutput_q/du_k q_s + output_a B_k (lower block), y_steady = output(u0) + \
output_q(u0) q_s, with dX/domega_i = X.omega[i] + sum_j omega_j (X.omega_omega[i][j] + \
X.omega_omega[j][i]), dX/ddomega_i = X.domega[i], dX/daccel_i = X.accel[i]. damping.omega[i] \
are the gyroscopic matrices G_i, damping.constant the Rayleigh and modal damping, stiffness.constant K0. \
See docs/LINEAR_MODELS.md.";

fn rows(m: &DMatrix<f64>) -> serde_json::Value {
    if m.ncols() == 1 {
        return m.column(0).iter().copied().collect::<Vec<f64>>().into();
    }
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect::<Vec<f64>>())
        .collect::<Vec<_>>()
        .into()
}

fn polynomial_json(x: &InputPolynomial) -> serde_json::Value {
    serde_json::json!({
        "constant": rows(&x.constant),
        "omega": x.omega.iter().map(rows).collect::<Vec<_>>(),
        "omega_omega": x.omega_omega.iter()
            .map(|r| r.iter().map(rows).collect::<Vec<_>>())
            .collect::<Vec<_>>(),
        "domega": x.domega.iter().map(rows).collect::<Vec<_>>(),
        "accel": x.accel.iter().map(rows).collect::<Vec<_>>(),
    })
}

/// The JSON document of `model` and the `parts` it was built from; `about` describes the plate
/// (parameters, discretization).
pub fn to_json(parts: &Parts, model: &LinearModel, about: serde_json::Value) -> serde_json::Value {
    let n = parts.n();
    let states: Vec<String> = (1..=n)
        .map(|i| format!("q_{i}"))
        .chain((1..=n).map(|i| format!("qdot_{i}")))
        .collect();
    serde_json::json!({
        "docs": JSON_DOCS,
        "plate": about,
        "omega": model.input.omega,
        "accel": model.input.accel,
        "inputs": INPUTS,
        "outputs": OUTPUTS,
        "states": states,
        "A": rows(&model.a),
        "B": rows(&model.b),
        "C": rows(&model.c),
        "D": rows(&model.d),
        "q_steady": rows(&model.q_steady),
        "y_steady": rows(&model.y_steady),
        "parts": {
            "M": rows(&parts.mass),
            "damping": polynomial_json(&parts.damping),
            "stiffness": polynomial_json(&parts.stiffness),
            "load": polynomial_json(&parts.load),
            "output": polynomial_json(&parts.output),
            "output_q": polynomial_json(&parts.output_q),
            "output_v": polynomial_json(&parts.output_v),
            "output_a": rows(&parts.output_a),
        },
    })
}
