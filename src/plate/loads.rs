//! The loads the plate exerts on the hub, about O, in body components, to first order in the
//! deformation (docs/DERIVATION.md, "Root loads"):
//!
//!   F = -[m α + Q (S + U) + 2 ω × U' + U'']
//!   M = -[(S + U) × α + J' dω + ω × (J' ω) + ∫ρ p × ü + 2 ∫ρ p × (ω × u̇)]
//!
//! with U = ∫ρ u = (Z_i · q), J' = J + ∫ρ (2 p·u I - p uᵀ - u pᵀ), and u ≈ (s, r, u3) (the
//! foreshortening is second order). Every integral is a dot product of the load vectors
//! X_i, Y_i, Z_i with q, q̇ or q̈.
//!
//! [`clamp_reactions`] computes the same loads a second, independent way: from the reactions
//! of the clamped DOFs, projected onto the six rigid motions of the clamp.

use crate::linalg::cross;
use crate::linalg::dot;
use crate::plate::hub::HubMotion;
use crate::plate::integrator::State;
use crate::plate::system::System;

/// Force [N] and moment about O [N·m] of the plate on the hub, and their rigid-plate parts.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RootLoads {
    pub force: [f64; 3],
    pub moment: [f64; 3],
    pub force_rigid: [f64; 3],
    pub moment_rigid: [f64; 3],
}

impl RootLoads {
    pub fn force_elastic(&self) -> [f64; 3] {
        std::array::from_fn(|i| self.force[i] - self.force_rigid[i])
    }

    pub fn moment_elastic(&self) -> [f64; 3] {
        std::array::from_fn(|i| self.moment[i] - self.moment_rigid[i])
    }
}

fn mat_vec(a: &[[f64; 3]; 3], x: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|j| a[i][j] * x[j]).sum())
}

/// The rigid-plate loads: F = -(m α + Q S), M = -(S × α + J dω + ω × (J ω)).
pub fn rigid(sys: &System, hub: &HubMotion) -> ([f64; 3], [f64; 3]) {
    let rb = &sys.disc.rigid;
    let q = hub.q();
    let qs = mat_vec(&q, &rb.first_moment);
    let force = std::array::from_fn(|i| -(rb.mass * hub.accel[i] + qs[i]));
    let sa = cross(&rb.first_moment, &hub.accel);
    let jdw = mat_vec(&rb.inertia, &hub.domega);
    let wjw = cross(&hub.omega, &mat_vec(&rb.inertia, &hub.omega));
    let moment = std::array::from_fn(|i| -(sa[i] + jdw[i] + wjw[i]));
    (force, moment)
}

/// Root loads by the inertial integral of the plate's acceleration field.
pub fn inertial(sys: &System, st: &State) -> RootLoads {
    let disc = &sys.disc;
    let hub = &st.hub;
    let rb = &disc.rigid;
    // Moments of the displacement field and its rates: [Z | X | Y][component] · (q, q̇, q̈).
    let [[u, xu, yu], [ud, xud, yud], [udd, xudd, yudd]] = sys.moments.of([&st.d, &st.v, &st.a]);
    let (w, q) = (hub.omega, hub.q());

    let s_u: [f64; 3] = std::array::from_fn(|i| rb.first_moment[i] + u[i]);
    let qsu = mat_vec(&q, &s_u);
    let wud = cross(&w, &ud);
    let force = std::array::from_fn(|i| -(rb.mass * hub.accel[i] + qsu[i] + 2.0 * wud[i] + udd[i]));

    let jp = deformed_inertia(&rb.inertia, &xu, &yu);
    // ∫ρ p × ü = (∫ρ y ü3, -∫ρ x ü3, ∫ρ (x ü2 - y ü1)).
    let p_x_udd = [yudd[2], -xudd[2], xudd[1] - yudd[0]];
    // ∫ρ p × (ω × u̇) = ω ∫ρ p·u̇ - ∫ρ u̇ (p·ω).
    let p_dot_ud = xud[0] + yud[1];
    let p_x_w_x_ud: [f64; 3] =
        std::array::from_fn(|k| w[k] * p_dot_ud - (w[0] * xud[k] + w[1] * yud[k]));
    let sa = cross(&s_u, &hub.accel);
    let jdw = mat_vec(&jp, &hub.domega);
    let wjw = cross(&w, &mat_vec(&jp, &w));
    let rotary = rotary_moment(sys, st, hub);
    let moment = std::array::from_fn(|i| {
        -(sa[i] + jdw[i] + wjw[i] + p_x_udd[i] + 2.0 * p_x_w_x_ud[i]) + rotary[i]
    });

    let (force_rigid, moment_rigid) = rigid(sys, hub);
    RootLoads {
        force,
        moment,
        force_rigid,
        moment_rigid,
    }
}

/// J' = J + 2 (p·u) I - P - Pᵀ with P_kl = ∫ρ p_k u_l, p = (x, y, 0), from the moments
/// `xu` = ∫ρ x u and `yu` = ∫ρ y u.
fn deformed_inertia(inertia: &[[f64; 3]; 3], xu: &[f64; 3], yu: &[f64; 3]) -> [[f64; 3]; 3] {
    let pu = xu[0] + yu[1];
    let p_rows = [*xu, *yu, [0.0; 3]];
    std::array::from_fn(|k| {
        std::array::from_fn(|l| {
            inertia[k][l] + if k == l { 2.0 * pu } else { 0.0 } - p_rows[k][l] - p_rows[l][k]
        })
    })
}

/// The derivative of [`inertial`] at the state `st` (q, q̇ fixed) along the change
/// `direction` of its hub motion, `accel_tangent` being the derivative of q̈ along it
/// (`GeneralizedAlpha::acceleration_tangent_into`). F is linear in (α, Q, ω, q̈) and M in
/// (α, dω, q̈) and ω × (J'ω) is quadratic in ω, so
///
///   δF = -[m δα + δQ (S + U) + 2 δω × U' + δU'']
///   δM = -[(S + U) × δα + J' δdω + δω × (J' ω) + ω × (J' δω) + ∫ρ p × δü + 2 ∫ρ p × (δω × u̇)]
///
/// with δQ = skew(δdω) + skew(δω) skew(ω) + skew(ω) skew(δω); the rigid parts likewise with
/// U = 0, J' = J.
pub fn inertial_tangent(
    sys: &System,
    st: &State,
    direction: &HubMotion,
    accel_tangent: &[f64],
) -> RootLoads {
    let disc = &sys.disc;
    let rb = &disc.rigid;
    let (w, dw) = (st.hub.omega, direction.omega);
    let dq = st.hub.terms_tangent(direction).q;
    let [[u, xu, yu], [ud, xud, yud], [udd, xudd, yudd]] =
        sys.moments.of([&st.d, &st.v, accel_tangent]);

    let s_u: [f64; 3] = std::array::from_fn(|i| rb.first_moment[i] + u[i]);
    let dqsu = mat_vec(&dq, &s_u);
    let dw_ud = cross(&dw, &ud);
    let force = std::array::from_fn(|i| {
        -(rb.mass * direction.accel[i] + dqsu[i] + 2.0 * dw_ud[i] + udd[i])
    });

    let jp = deformed_inertia(&rb.inertia, &xu, &yu);
    let p_x_udd = [yudd[2], -xudd[2], xudd[1] - yudd[0]];
    let p_dot_ud = xud[0] + yud[1];
    let p_x_dw_x_ud: [f64; 3] =
        std::array::from_fn(|k| dw[k] * p_dot_ud - (dw[0] * xud[k] + dw[1] * yud[k]));
    let moment = {
        let sa = cross(&s_u, &direction.accel);
        let jdw = mat_vec(&jp, &direction.domega);
        let gyro = add(
            &cross(&dw, &mat_vec(&jp, &w)),
            &cross(&w, &mat_vec(&jp, &dw)),
        );
        let rotary = rotary_moment_tangent(sys, st, accel_tangent, direction);
        std::array::from_fn(|i| {
            -(sa[i] + jdw[i] + gyro[i] + p_x_udd[i] + 2.0 * p_x_dw_x_ud[i]) + rotary[i]
        })
    };

    let force_rigid = std::array::from_fn(|i| {
        -(rb.mass * direction.accel[i] + mat_vec(&dq, &rb.first_moment)[i])
    });
    let moment_rigid = {
        let sa = cross(&rb.first_moment, &direction.accel);
        let jdw = mat_vec(&rb.inertia, &direction.domega);
        let j = &rb.inertia;
        let gyro = add(&cross(&dw, &mat_vec(j, &w)), &cross(&w, &mat_vec(j, &dw)));
        std::array::from_fn(|i| -(sa[i] + jdw[i] + gyro[i]))
    };
    RootLoads {
        force,
        moment,
        force_rigid,
        moment_rigid,
    }
}

/// θ, θ̇ and Θ `accel` of the tip body's rotation, `None` without its rotary inertia.
fn rotor_angles(sys: &System, st: &State, accel: &[f64]) -> Option<[[f64; 3]; 3]> {
    let rotor = &sys.disc.rotor;
    if rotor.is_empty() {
        return None;
    }
    Some([&st.d, &st.v, accel].map(|q| rotor.angle(q)))
}

/// The tip body's rotary share of the moment beyond its rigid part, to first order:
/// −(Ḣ + ω × H) with H = ([θ]A − A[θ]) ω + A θ̇ (`crate::plate::tip_body`).
fn rotary_moment(sys: &System, st: &State, hub: &HubMotion) -> [f64; 3] {
    let Some([theta, rate, accel]) = rotor_angles(sys, st, &st.a) else {
        return [0.0; 3];
    };
    let rotor = &sys.disc.rotor;
    let (h, h_rate) = rotor.first_order_momentum([&theta, &rate, &accel], &hub.omega, &hub.domega);
    let w_h = cross(&hub.omega, &h);
    std::array::from_fn(|i| -(h_rate[i] + w_h[i]))
}

/// The derivative of [`rotary_moment`] along the change `direction` of the hub motion, q̈
/// changing by `accel_tangent`: H is linear in ω and Ḣ in (ω, ω̇, θ̈), so
/// δH = ([θ]A − A[θ]) δω, δḢ = ([θ̇]A − A[θ̇]) δω + ([θ]A − A[θ]) δω̇ + A δθ̈, and
/// δ(ω × H) = δω × H + ω × δH.
fn rotary_moment_tangent(
    sys: &System,
    st: &State,
    accel_tangent: &[f64],
    direction: &HubMotion,
) -> [f64; 3] {
    let Some([theta, rate, d_accel]) = rotor_angles(sys, st, accel_tangent) else {
        return [0.0; 3];
    };
    let rotor = &sys.disc.rotor;
    let hub = &st.hub;
    let (h, _) = rotor.first_order_momentum([&theta, &rate, &d_accel], &hub.omega, &hub.domega);
    let (dh_plus, dh_rate) = rotor.first_order_momentum(
        [&theta, &rate, &d_accel],
        &direction.omega,
        &direction.domega,
    );
    let dh: [f64; 3] = std::array::from_fn(|i| dh_plus[i] - rotor.inertia[i] * rate[i]);
    let (w_dh, dw_h) = (cross(&hub.omega, &dh), cross(&direction.omega, &h));
    std::array::from_fn(|i| -(dh_rate[i] + w_dh[i] + dw_h[i]))
}

fn add(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| a[i] + b[i])
}

/// Root loads from the clamp reactions: the hub's generalized force on the plate along rigid
/// motion k is Tₖᵀ r_c, r_c = m_cf q̈ + c_cf q̇ + k_cf q - f_c; the plate's load on the hub is
/// its negative. `None` for a discretization without clamped DOFs (assumed modes). Agrees with
/// [`inertial`] exactly for the forces and to first order for the moments (they differ by
/// terms of second order in the deformation).
pub fn clamp_reactions(sys: &System, st: &State) -> Option<([f64; 3], [f64; 3])> {
    let cp = sys.disc.clamp.as_ref()?;
    let hub = &st.hub;
    let (w, q) = (hub.w(), hub.q());
    let (alpha_r, beta_r) = sys.proportional_damping();
    let kdc = hub.kd_coefficients();
    // The low-rank part of the modal damping: internal, as the β K part.
    let modal = sys
        .low_rank_damping()
        .map_or([0.0; 6], |low| low.clamp_reaction(&st.v));
    let mut r = [0.0; 6];
    for (k, rk) in r.iter_mut().enumerate() {
        let mut sum = 0.0;
        for i in 0..3 {
            sum += dot(&cp.m[i][i][k], &st.a) + alpha_r * dot(&cp.m[i][i][k], &st.v);
            for j in 0..3 {
                sum += 2.0 * w[i][j] * dot(&cp.m[i][j][k], &st.v)
                    + q[i][j] * dot(&cp.m[i][j][k], &st.d);
            }
            // -f_c
            sum += hub.accel[i] * cp.z[i][k] + q[i][0] * cp.x[i][k] + q[i][1] * cp.y[i][k];
        }
        sum += dot(&cp.k[k], &st.d) + beta_r * dot(&cp.k[k], &st.v) + modal[k];
        if sys.dynamic_stiffening {
            for l in 0..6 {
                sum += kdc[l] * dot(&cp.kd[l][k], &st.d);
            }
        }
        *rk = -sum;
    }
    Some(([r[0], r[1], r[2]], [r[3], r[4], r[5]]))
}
