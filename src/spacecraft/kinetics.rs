//! One plate's contribution to the spacecraft's momenta, kinetic energy and hub loads, from
//! the kinetic energy kept to second order in the deformation (docs/SPACECRAFT.md).
//!
//! Plate frame b, origin O_p (velocity v_p, acceleration α, angular velocity ω). The
//! displacement is u = ũ − G with ũ = (s, r, u3) = N q linear in q and the foreshortening
//! G = (G1, G2, 0) quadratic, whose integrals are the Kd quadratic forms:
//!
//!   ∫ρ G1 = ½ qᵀKd1 q,  ∫ρ x G1 = ½ qᵀKd1X q,  ∫ρ y G1 = ½ qᵀKd1Y q   (and Kd2, Kd2X, Kd2Y)
//!
//! To second order, with U = ∫ρ u, J' = ∫ρ (|p+u|² I − (p+u)(p+u)ᵀ) and
//! h = ∫ρ (p + u) × u̇ (the relative angular momentum about O_p):
//!
//!   J' = J + [2 (p·u) I − p uᵀ − u pᵀ] + [tr Π I − Π],  Π_ij = ∫ρ ũ_i ũ_j = qᵀ M_ij q
//!   h  = ∫ρ p × u̇ + ∫ρ ũ × ũ̇
//!   P  = m v_p + ω × (S + U) + U̇                      (= ∂T/∂v_p)
//!   H  = J' ω + (S + U) × v_p + h                       (= ∂T/∂ω, about O_p)
//!   T  = ½ m |v_p|² + v_p·(ω × (S + U)) + v_p·U̇ + ½ ωᵀJ'ω + ω·h + ½ q̇ᵀ m q̇
//!
//! and the loads of the plate on the hub follow from the momentum balance of the plate,
//! F = −(Ṗ + ω × P), M_Op = −(Ḣ + ω × H + v_p × P):
//!
//!   F = −[m α + dω × (S + U) + ω × (ω × (S + U)) + 2 ω × U̇ + Ü]
//!   M = −[(S + U) × α + J̇' ω + J' dω + ω × (J' ω) + ḣ + ω × h]
//!
//! (v_p drops out of M by the Jacobi identity.) To first order these are FlexPlate's root
//! loads ([`crate::plate::loads::inertial`]); the second-order terms are what make the system's
//! momenta exact invariants. The traditional model drops G from T altogether (its plate
//! equations have no Kd terms), so the Kd forms are left out here too.

use crate::linalg::cross;
#[cfg(target_arch = "x86_64")]
use crate::linalg::has_avx2;
use crate::linalg::{Pattern, dot};
use crate::plate::system::System;
use crate::plate::tip_body::Rotor;

/// Several constant matrices on the union of their non-zeros, so that their products take one
/// pass, by columns (only the columns with entries: each M_ij block of a finite-element plate
/// touches its own DOF types). The six Kd share the bending DOFs' pattern; the nine M_ij of a
/// modal discretization are all dense.
#[derive(Clone, Debug)]
struct Merged<const K: usize> {
    /// Each non-empty column: its index and the end of its entries in `rows` and `values`.
    columns: Vec<(u32, u32)>,
    rows: Vec<u32>,
    values: Vec<[f64; K]>,
}

impl<const K: usize> Merged<K> {
    fn of(pattern: &Pattern, matrices: [&[f64]; K]) -> Self {
        let mut e = Merged {
            columns: Vec::new(),
            rows: Vec::new(),
            values: Vec::new(),
        };
        for j in 0..pattern.n {
            let before = e.rows.len();
            for p in pattern.col_ptr[j]..pattern.col_ptr[j + 1] {
                let values: [f64; K] = std::array::from_fn(|l| matrices[l][p]);
                if values != [0.0; K] {
                    e.rows.push(pattern.row_idx[p] as u32);
                    e.values.push(values);
                }
            }
            if e.rows.len() > before {
                e.columns.push((j as u32, e.rows.len() as u32));
            }
        }
        e
    }

    /// Each non-empty column's index with its rows and values.
    fn by_column(&self) -> impl Iterator<Item = (usize, &[u32], &[[f64; K]])> {
        let mut start = 0;
        self.columns.iter().map(move |&(j, end)| {
            let range = start..end as usize;
            start = end as usize;
            (j as usize, &self.rows[range.clone()], &self.values[range])
        })
    }

    /// Aᵀx for each of the K matrices A, into the K consecutive length-n parts of `out`
    /// (overwritten): the left factors of the forms xᵀA y = (Aᵀx)·y.
    fn transposed_products(&self, x: &[f64], out: &mut [f64]) {
        self.transposed_products_of([x], [out]);
    }

    /// [`Merged::transposed_products`] of each of the N vectors `xs` into `outs`, in one pass
    /// over the entries. The K sums of an entry take four-wide operations where the CPU has
    /// AVX2 (LLVM leaves them scalar): the same multiplications and additions in the same
    /// order, so the same bits (see `solver::linear::has_avx2`).
    fn transposed_products_of<const N: usize>(&self, xs: [&[f64]; N], outs: [&mut [f64]; N]) {
        #[cfg(target_arch = "x86_64")]
        if K >= 2 && has_avx2() {
            // SAFETY: the CPU has AVX2.
            #[allow(unsafe_code)]
            return unsafe { self.products_avx2(xs, outs) };
        }
        self.products(xs, outs)
    }

    fn products<const N: usize>(&self, xs: [&[f64]; N], mut outs: [&mut [f64]; N]) {
        let n = outs[0].len() / K;
        for out in outs.iter_mut() {
            out.fill(0.0);
        }
        for (j, rows, values) in self.by_column() {
            let mut sums = [[0.0; K]; N];
            for (&i, entry) in rows.iter().zip(values) {
                for (sums, x) in sums.iter_mut().zip(&xs) {
                    let xi = x[i as usize];
                    for (s, value) in sums.iter_mut().zip(entry) {
                        *s += value * xi;
                    }
                }
            }
            for (out, sums) in outs.iter_mut().zip(&sums) {
                for (l, s) in sums.iter().enumerate() {
                    out[l * n + j] = *s;
                }
            }
        }
    }

    /// [`Merged::products`] with the K sums of an entry in 256-bit registers (four lanes),
    /// then a 128-bit one (two), then a scalar.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn products_avx2<const N: usize>(&self, xs: [&[f64]; N], mut outs: [&mut [f64]; N]) {
        use std::arch::x86_64::*;
        const MAX_CHUNKS: usize = 3;
        let chunks = K / 4;
        let pair = K % 4 >= 2;
        let single = K % 2 == 1;
        assert!(
            chunks <= MAX_CHUNKS,
            "at most {MAX_CHUNKS} four-wide chunks"
        );
        let n = outs[0].len() / K;
        for out in outs.iter_mut() {
            out.fill(0.0);
        }
        for (j, rows, values) in self.by_column() {
            let mut wide = [[_mm256_setzero_pd(); MAX_CHUNKS]; N];
            let mut two = [_mm_setzero_pd(); N];
            let mut one = [0.0; N];
            for (&i, entry) in rows.iter().zip(values) {
                for (k, x) in xs.iter().enumerate() {
                    let xi = x[i as usize];
                    let x4 = _mm256_set1_pd(xi);
                    for (c, w) in wide[k].iter_mut().enumerate().take(chunks) {
                        // SAFETY: 4c + 3 < K, the entry's length.
                        #[allow(unsafe_code)]
                        let v = unsafe { _mm256_loadu_pd(entry.as_ptr().add(4 * c)) };
                        *w = _mm256_add_pd(*w, _mm256_mul_pd(v, x4));
                    }
                    if pair {
                        // SAFETY: 4 chunks + 1 < K.
                        #[allow(unsafe_code)]
                        let v = unsafe { _mm_loadu_pd(entry.as_ptr().add(4 * chunks)) };
                        two[k] = _mm_add_pd(two[k], _mm_mul_pd(v, _mm_set1_pd(xi)));
                    }
                    if single {
                        one[k] += entry[K - 1] * xi;
                    }
                }
            }
            for (k, out) in outs.iter_mut().enumerate() {
                let mut lanes = [0.0; K];
                for (c, w) in wide[k].iter().enumerate().take(chunks) {
                    // SAFETY: four f64 into lanes 4c..4c + 4 of K.
                    #[allow(unsafe_code)]
                    unsafe {
                        _mm256_storeu_pd(lanes.as_mut_ptr().add(4 * c), *w)
                    };
                }
                if pair {
                    // SAFETY: two f64 into lanes 4 chunks, + 1 of K.
                    #[allow(unsafe_code)]
                    unsafe {
                        _mm_storeu_pd(lanes.as_mut_ptr().add(4 * chunks), two[k])
                    };
                }
                if single {
                    lanes[K - 1] = one[k];
                }
                for (l, lane) in lanes.into_iter().enumerate() {
                    out[l * n + j] = lane;
                }
            }
        }
    }

    /// xᵀA x for each of the K matrices A.
    fn quadratic(&self, x: &[f64]) -> [f64; K] {
        let mut sums = [0.0; K];
        for (j, rows, values) in self.by_column() {
            for (&i, entry) in rows.iter().zip(values) {
                let p = x[i as usize] * x[j];
                for (s, value) in sums.iter_mut().zip(entry) {
                    *s += value * p;
                }
            }
        }
        sums
    }
}

/// The nine M_ij: one merged pass where they share their non-zeros (modal discretizations),
/// else one pass each (finite elements, where each block couples its own DOF types).
#[derive(Clone, Debug)]
enum MassBlocks {
    Merged(Merged<9>),
    Separate(Box<[Merged<1>; 9]>),
}

/// What one plate's kinetics needs of its discretization, extracted once.
#[derive(Clone, Debug)]
pub struct PlateInertia {
    /// M_ij in row-major order (3i + j).
    m: MassBlocks,
    /// Kd1, Kd1X, Kd1Y, Kd2, Kd2X, Kd2Y (`basis::KD_NAMES`); none for the traditional model.
    kd: Option<Merged<6>>,
    mass: f64,
    first_moment: [f64; 3],
    inertia: [[f64; 3]; 3],
    /// The tip body's rotary inertia, if it has one.
    rotor: Option<Rotor>,
}

/// One plate's second-order kinetic quantities at an instant, plate frame, about O_p.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Kinetics {
    pub mass: f64,
    /// S + U, U̇, Ü.
    pub first_moment: [f64; 3],
    pub first_moment_rate: [f64; 3],
    pub first_moment_accel: [f64; 3],
    /// J' and dJ'/dt.
    pub inertia: [[f64; 3]; 3],
    pub inertia_rate: [[f64; 3]; 3],
    /// h and dh/dt.
    pub relative_momentum: [f64; 3],
    pub relative_momentum_rate: [f64; 3],
    /// ½ q̇ᵀ m q̇: left 0 by [`PlateInertia::kinetics`] (the loads do not need it), set from
    /// [`PlateInertia::relative_energy`] where the energy is wanted.
    pub relative_energy: f64,
}

/// Scratch of the forms' left factors M_ijᵀ q, Kd q and Kd q̇ (one allocation).
#[derive(Clone, Debug)]
pub struct Factors {
    n: usize,
    values: Vec<f64>,
}

/// wₗ · (q, q̇, q̈) for each of the K factors wₗ (the K consecutive parts of `w`, of q's length):
/// the three sums of a factor side by side in one pass, where three dot products would each be
/// a chain of dependent additions (the same additions in the same order as those).
fn forms<const K: usize>(w: &[f64], [d, v, a]: [&[f64]; 3]) -> [[f64; K]; 3] {
    let n = d.len();
    let mut sums = [[0.0; K]; 3];
    for (l, wl) in w.chunks_exact(n).take(K).enumerate() {
        let mut s = [0.0; 3];
        for (((w, d), v), a) in wl.iter().zip(d).zip(v).zip(a) {
            s[0] += w * d;
            s[1] += w * v;
            s[2] += w * a;
        }
        (sums[0][l], sums[1][l], sums[2][l]) = (s[0], s[1], s[2]);
    }
    sums
}

pub fn mat_vec(a: &[[f64; 3]; 3], x: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|j| a[i][j] * x[j]).sum())
}

fn add3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| a[i] + b[i])
}

/// 2 (p·u) I − p uᵀ − u pᵀ from the moments ∫ρ x u and ∫ρ y u (p = (x, y, 0)).
fn first_order_inertia(xu: &[f64; 3], yu: &[f64; 3]) -> [[f64; 3]; 3] {
    let pu = xu[0] + yu[1];
    let rows = [*xu, *yu, [0.0; 3]];
    std::array::from_fn(|k| {
        std::array::from_fn(|l| if k == l { 2.0 * pu } else { 0.0 } - rows[k][l] - rows[l][k])
    })
}

/// tr Π I − Π.
fn second_order_inertia(pi: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let tr = pi[0][0] + pi[1][1] + pi[2][2];
    std::array::from_fn(|k| std::array::from_fn(|l| if k == l { tr } else { 0.0 } - pi[k][l]))
}

/// ∫ρ p × w from the moments ∫ρ x w, ∫ρ y w.
fn p_cross(xw: &[f64; 3], yw: &[f64; 3]) -> [f64; 3] {
    [yw[2], -xw[2], xw[1] - yw[0]]
}

/// ∫ρ a × b from the bilinear moments c_ij = ∫ρ a_i b_j.
fn cross_moment(c: &[[f64; 3]; 3]) -> [f64; 3] {
    [c[1][2] - c[2][1], c[2][0] - c[0][2], c[0][1] - c[1][0]]
}

impl PlateInertia {
    pub fn new(sys: &System) -> Self {
        let disc = &sys.disc;
        let pattern = &disc.pattern;
        let blocks: [&[f64]; 9] = std::array::from_fn(|k| disc.m[k / 3][k % 3].as_slice());
        let merged = Merged::of(pattern, blocks);
        let separate: Box<[Merged<1>; 9]> =
            Box::new(std::array::from_fn(|k| Merged::of(pattern, [blocks[k]])));
        // A merged pass costs 9 products per entry of the union, separate passes one per
        // entry of each block: merge where the blocks share their non-zeros.
        let total: usize = separate.iter().map(|e| e.values.len()).sum();
        let m = if merged.values.len() * 9 <= 2 * total {
            MassBlocks::Merged(merged)
        } else {
            MassBlocks::Separate(separate)
        };
        let kd = sys
            .dynamic_stiffening
            .then(|| Merged::of(pattern, std::array::from_fn(|l| disc.kd[l].as_slice())));
        PlateInertia {
            m,
            kd,
            mass: disc.rigid.mass,
            first_moment: disc.rigid.first_moment,
            inertia: disc.rigid.inertia,
            rotor: (!disc.rotor.is_empty()).then(|| disc.rotor.clone()),
        }
    }

    /// Scratch for [`PlateInertia::kinetics`] of a plate with `n` coordinates.
    pub fn scratch(&self, n: usize) -> Factors {
        Factors {
            n,
            values: vec![0.0; (9 + 12) * n],
        }
    }

    /// The kinetic quantities at (q, q̇, q̈) = (`d`, `v`, `a`), with the scratch `f` from
    /// [`PlateInertia::scratch`], ½ q̇ᵀ m q̇ left 0.
    /// `reuse`: `f` already holds the factors of this (q, q̇) (an input jump changes q̈ only),
    /// so only the dot products are formed.
    pub fn kinetics(
        &self,
        sys: &System,
        f: &mut Factors,
        [d, v, a]: [&[f64]; 3],
        reuse: bool,
    ) -> Kinetics {
        let [[u, xu, yu], [ud, xud, yud], [udd, xudd, yudd]] = sys.moments.of([d, v, a]);
        let (mut u, mut xu, mut yu) = (u, xu, yu);
        let (mut ud, mut xud, mut yud) = (ud, xud, yud);
        let (mut udd, mut xudd, mut yudd) = (udd, xudd, yudd);
        let n = f.n;
        let (m_q, kd_part) = f.values.split_at_mut(9 * n);
        // Foreshortening: ∫ρ w G_c for the weight w ∈ {1, x, y} and c ∈ {1, 2}, with its first
        // and second time derivatives, from the left factors Kd q and Kd q̇ (the Kd are
        // symmetric: q̇ᵀKd q = qᵀKd q̇).
        if let Some(kd) = &self.kd {
            let (kd_q, kd_v) = kd_part.split_at_mut(6 * n);
            if !reuse {
                kd.transposed_products_of([d, v], [kd_q, kd_v]);
            }
            let [q_d, q_v, q_a] = forms::<6>(kd_q, [d, v, a]);
            for l in 0..6 {
                let (g, g_rate) = (0.5 * q_d[l], q_v[l]);
                let g_accel = q_a[l] + dot(&kd_v[l * n..(l + 1) * n], v);
                let component = l / 3; // Kd1* act on u1, Kd2* on u2
                let (m0, m1, m2) = match l % 3 {
                    0 => (&mut u, &mut ud, &mut udd),
                    1 => (&mut xu, &mut xud, &mut xudd),
                    _ => (&mut yu, &mut yud, &mut yudd),
                };
                m0[component] -= g;
                m1[component] -= g_rate;
                m2[component] -= g_accel;
            }
        }
        // Π_ij = qᵀM_ij q, Π̇_ij = ∫ρ ũ_i ũ̇_j = qᵀ M_ij q̇ and ∫ρ ũ_i ũ̈_j = qᵀ M_ij q̈, from the
        // left factors M_ijᵀ q.
        match &self.m {
            _ if reuse => {}
            MassBlocks::Merged(m) => m.transposed_products(d, m_q),
            MassBlocks::Separate(blocks) => {
                for (block, out) in blocks.iter().zip(m_q.chunks_exact_mut(n)) {
                    block.transposed_products(d, out);
                }
            }
        }
        let by_pair = |forms: [f64; 9]| -> [[f64; 3]; 3] {
            std::array::from_fn(|i| std::array::from_fn(|j| forms[3 * i + j]))
        };
        let [pi, pi_d, pi_dd] = forms::<9>(m_q, [d, v, a]).map(by_pair);
        let pi_rate: [[f64; 3]; 3] =
            std::array::from_fn(|i| std::array::from_fn(|j| pi_d[i][j] + pi_d[j][i]));

        let j1 = first_order_inertia(&xu, &yu);
        let j2 = second_order_inertia(&pi);
        let inertia = std::array::from_fn(|k| {
            std::array::from_fn(|l| self.inertia[k][l] + j1[k][l] + j2[k][l])
        });
        let j1d = first_order_inertia(&xud, &yud);
        let j2d = second_order_inertia(&pi_rate);
        let inertia_rate = std::array::from_fn(|k| std::array::from_fn(|l| j1d[k][l] + j2d[k][l]));
        let mut out = Kinetics {
            mass: self.mass,
            first_moment: add3(self.first_moment, u),
            first_moment_rate: ud,
            first_moment_accel: udd,
            inertia,
            inertia_rate,
            relative_momentum: add3(p_cross(&xud, &yud), cross_moment(&pi_d)),
            relative_momentum_rate: add3(p_cross(&xudd, &yudd), cross_moment(&pi_dd)),
            relative_energy: 0.0,
        };
        if let Some(rotor) = &self.rotor {
            // The tip body's B ω + B ω_r beyond its rigid A ω: J' += B − A, h += B ω_r.
            let angles = [d, v, a].map(|q| rotor.angle(q));
            let r = rotor.momentum([&angles[0], &angles[1], &angles[2]]);
            for k in 0..3 {
                for l in 0..3 {
                    out.inertia[k][l] += r.inertia[k][l];
                    out.inertia_rate[k][l] += r.inertia_rate[k][l];
                }
            }
            out.relative_momentum = add3(out.relative_momentum, r.relative);
            out.relative_momentum_rate = add3(out.relative_momentum_rate, r.relative_rate);
        }
        out
    }

    /// ½ q̇ᵀ m q̇ = ½ Σ_i q̇ᵀ M_ii q̇ at q̇ = `v`.
    pub fn relative_energy(&self, v: &[f64]) -> f64 {
        let diagonal = match &self.m {
            MassBlocks::Merged(m) => {
                let forms = m.quadratic(v);
                [forms[0], forms[4], forms[8]]
            }
            MassBlocks::Separate(blocks) => std::array::from_fn(|i| blocks[4 * i].quadratic(v)[0]),
        };
        let rotary = self
            .rotor
            .as_ref()
            .map_or(0.0, |rotor| rotor.energy(&rotor.angle(v)));
        0.5 * diagonal.iter().sum::<f64>() + rotary
    }
}

/// The plate's motion relative to the hub frame's: velocity and acceleration of O_p and the
/// angular velocity and acceleration, plate components.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameMotion {
    pub velocity: [f64; 3],
    pub omega: [f64; 3],
    pub domega: [f64; 3],
    pub accel: [f64; 3],
}

impl Kinetics {
    /// P = m v_p + ω × (S + U) + U̇.
    pub fn linear_momentum(&self, f: &FrameMotion) -> [f64; 3] {
        let w_s = cross(&f.omega, &self.first_moment);
        std::array::from_fn(|i| self.mass * f.velocity[i] + w_s[i] + self.first_moment_rate[i])
    }

    /// H = J' ω + (S + U) × v_p + h, about O_p.
    pub fn angular_momentum(&self, f: &FrameMotion) -> [f64; 3] {
        let jw = mat_vec(&self.inertia, &f.omega);
        let s_v = cross(&self.first_moment, &f.velocity);
        std::array::from_fn(|i| jw[i] + s_v[i] + self.relative_momentum[i])
    }

    /// T = ½ m |v_p|² + v_p·(ω × (S + U)) + v_p·U̇ + ½ ωᵀJ'ω + ω·h + ½ q̇ᵀ m q̇ (from
    /// kinetics evaluated with the energy).
    pub fn kinetic_energy(&self, f: &FrameMotion) -> f64 {
        let v = &f.velocity;
        let w = &f.omega;
        let w_s = cross(w, &self.first_moment);
        0.5 * self.mass * v.iter().map(|x| x * x).sum::<f64>()
            + (0..3)
                .map(|i| v[i] * (w_s[i] + self.first_moment_rate[i]))
                .sum::<f64>()
            + 0.5
                * (0..3)
                    .map(|i| w[i] * mat_vec(&self.inertia, w)[i])
                    .sum::<f64>()
            + (0..3)
                .map(|i| w[i] * self.relative_momentum[i])
                .sum::<f64>()
            + self.relative_energy
    }

    /// The force and the moment about O_p that the plate exerts on the hub.
    pub fn loads(&self, f: &FrameMotion) -> ([f64; 3], [f64; 3]) {
        let (w, dw, al) = (&f.omega, &f.domega, &f.accel);
        let s = &self.first_moment;
        let dw_s = cross(dw, s);
        let w_w_s = cross(w, &cross(w, s));
        let w_ud = cross(w, &self.first_moment_rate);
        let force = std::array::from_fn(|i| {
            -(self.mass * al[i] + dw_s[i] + w_w_s[i] + 2.0 * w_ud[i] + self.first_moment_accel[i])
        });
        let s_a = cross(s, al);
        let jd_w = mat_vec(&self.inertia_rate, w);
        let j_dw = mat_vec(&self.inertia, dw);
        let w_jw = cross(w, &mat_vec(&self.inertia, w));
        let w_h = cross(w, &self.relative_momentum);
        let moment = std::array::from_fn(|i| {
            -(s_a[i] + jd_w[i] + j_dw[i] + w_jw[i] + self.relative_momentum_rate[i] + w_h[i])
        });
        (force, moment)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plate::params::Params;

    /// A deformed, moving plate state (q, q̇) of a 4×2 FE plate, reproducible.
    fn state(n: usize) -> (Vec<f64>, Vec<f64>) {
        let f = |k: usize, a: usize, b: usize| 1e-3 * (((k * a) % b) as f64 - 0.5 * b as f64);
        (
            (0..n).map(|k| f(k, 7, 11)).collect(),
            (0..n).map(|k| f(k, 5, 13) * 10.0).collect(),
        )
    }

    #[test]
    fn the_wide_products_are_the_scalar_ones_bit_for_bit() {
        // The six Kd and the nine M_ij of a 4×2 plate (K = 6: a four-wide chunk and a
        // two-wide one; K = 9: two four-wide chunks and a scalar), against the scalar pass and
        // a plain sum.
        let p = Params {
            n_elements_length: 4,
            n_elements_width: 2,
            ..Default::default()
        };
        let sys = System::new(crate::plate::fem::assemble(&p), true, (0.0, 0.0));
        let disc = &sys.disc;
        let n = sys.n();
        let (d, v) = state(n);
        fn check<const K: usize>(
            merged: &Merged<K>,
            matrices: [&[f64]; K],
            p: &Pattern,
            x: [&[f64]; 2],
        ) {
            let n = p.n;
            let (mut a, mut b) = (vec![0.0; K * n], vec![0.0; K * n]);
            merged.products(x, [&mut a[..], &mut b[..]]);
            let (mut wa, mut wb) = (vec![0.0; K * n], vec![0.0; K * n]);
            merged.transposed_products_of(x, [&mut wa[..], &mut wb[..]]);
            assert!(
                a.iter()
                    .chain(&b)
                    .zip(wa.iter().chain(&wb))
                    .all(|(s, w)| s.to_bits() == w.to_bits())
            );
            for (l, m) in matrices.iter().enumerate() {
                for j in 0..n {
                    let plain: f64 = (p.col_ptr[j]..p.col_ptr[j + 1])
                        .map(|q| m[q] * x[0][p.row_idx[q]])
                        .sum();
                    let got = a[l * n + j];
                    assert!(
                        (got - plain).abs() <= 1e-12 * (1.0 + plain.abs()),
                        "{got} {plain}"
                    );
                }
            }
        }
        let kd: [&[f64]; 6] = std::array::from_fn(|l| disc.kd[l].as_slice());
        check(&Merged::of(&disc.pattern, kd), kd, &disc.pattern, [&d, &v]);
        let m: [&[f64]; 9] = std::array::from_fn(|k| disc.m[k / 3][k % 3].as_slice());
        check(&Merged::of(&disc.pattern, m), m, &disc.pattern, [&d, &v]);
    }

    #[test]
    fn the_momenta_are_the_gradients_of_the_kinetic_energy() {
        // P = ∂T/∂v_p and H = ∂T/∂ω by central differences of T (T is quadratic in the
        // velocities, so the differences are exact to round-off), for the present and the
        // traditional model. (Flipping the sign of (S + U) × v_p in H fails it.) A
        // consistency check: T, P and H are built from the same fields here, so a wrong
        // inertia, first moment or relative momentum passes; tests/spacecraft.rs compares
        // them with the quadrature of the displacement field.
        for stiffening in [true, false] {
            let p = Params {
                n_elements_length: 4,
                n_elements_width: 2,
                hub_radius: 0.3,
                dynamic_stiffening: stiffening,
                ..Default::default()
            };
            let sys = System::new(crate::plate::fem::assemble(&p), stiffening, (0.0, 0.0));
            let inertia = PlateInertia::new(&sys);
            let (d, v) = state(sys.n());
            let a = vec![0.0; sys.n()];
            let frame = FrameMotion {
                velocity: [0.4, -0.7, 0.2],
                omega: [0.3, 1.1, -0.6],
                ..Default::default()
            };
            let mut scratch = inertia.scratch(sys.n());
            let mut kin = inertia.kinetics(&sys, &mut scratch, [&d, &v, &a], false);
            kin.relative_energy = inertia.relative_energy(&v);
            let t = |f: &FrameMotion| kin.kinetic_energy(f);
            let e = 1e-3;
            let gradient = |field: fn(&mut FrameMotion) -> &mut [f64; 3]| -> [f64; 3] {
                std::array::from_fn(|i| {
                    let (mut plus, mut minus) = (frame, frame);
                    field(&mut plus)[i] += e;
                    field(&mut minus)[i] -= e;
                    (t(&plus) - t(&minus)) / (2.0 * e)
                })
            };
            let dp = gradient(|f| &mut f.velocity);
            let dh = gradient(|f| &mut f.omega);
            let (pm, hm) = (kin.linear_momentum(&frame), kin.angular_momentum(&frame));
            for i in 0..3 {
                assert!(
                    (dp[i] - pm[i]).abs() < 1e-10 * (1.0 + pm[i].abs()),
                    "P {dp:?} {pm:?}"
                );
                assert!(
                    (dh[i] - hm[i]).abs() < 1e-10 * (1.0 + hm[i].abs()),
                    "H {dh:?} {hm:?}"
                );
            }
            // The deformation's share is visible: J' differs from J at second order too.
            assert!((kin.inertia[1][1] - sys.disc.rigid.inertia[1][1]).abs() > 1e-8);
        }
    }
}
