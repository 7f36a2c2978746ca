//! The orthotropic layer (`material` = orthotropic), each check against an independent number:
//! today's isotropic integrand written out here, the isotropic plate entered as orthotropic,
//! the cantilever beam and the rotating-beam table with D11, and a Rayleigh-Ritz computation
//! of a strongly orthotropic plate written here (Legendre polynomials, its own quadrature and
//! eigensolver).
#![allow(clippy::needless_range_loop)]

use crate::common::{self, rel};
use flexplate::plate::assumed_modes::AssumedModes;
use flexplate::plate::basis::{Basis, Integrals, Material, ShapeValues};
use flexplate::plate::fem::element::AcmElement;
use flexplate::plate::modal;
use flexplate::reference::{CANTILEVER_BETA1, ROTATING_BEAM};
use flexplate::{Discretization, MaterialKind, Params, Plate};
use nalgebra::DMatrix;

/// `base` with an orthotropic layer E1, E2, G12, ν12.
fn orthotropic(base: Params, e1: f64, e2: f64, g12: f64, nu12: f64) -> Params {
    Params {
        material: MaterialKind::Orthotropic,
        modulus_1: e1,
        modulus_2: e2,
        shear_modulus_12: g12,
        poisson_ratio_12: nu12,
        ..base
    }
}

/// The isotropic plate of `p` entered as orthotropic: E1 = E2 = E, G12 = E/(2(1+ν)), ν12 = ν.
fn isotropic_as_orthotropic(p: &Params) -> Params {
    let (e, nu) = (p.youngs_modulus, p.poisson_ratio);
    orthotropic(p.clone(), e, e, e / (2.0 * (1.0 + nu)), nu)
}

fn frequencies(p: &Params, omega: [f64; 3], count: usize) -> Vec<f64> {
    let plate = Plate::try_new(p).unwrap();
    modal::frequencies(plate.system(), omega, false, count).unwrap()
}

/// Largest entry of |a - b| over the largest |b|.
fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// Today's (before the orthotropic layer) isotropic stiffness integrand at one point, written
/// out from its closed form: β1 (s,x² + r,y² + 2ν s,x r,y) + β2 (s,y + r,x)² + D (u3,xx² +
/// u3,yy² + 2ν u3,xx u3,yy + 2(1 − ν) u3,xy²), β1 = Eh/(1 − ν²), β2 = Eh/(2(1 + ν)),
/// D = Eh³/(12(1 − ν²)).
fn todays_isotropic_stiffness(p: &Params, s: &ShapeValues, component: &[usize]) -> DMatrix<f64> {
    let (e, nu, h) = (p.youngs_modulus, p.poisson_ratio, p.thickness);
    let b1 = e * h / (1.0 - nu * nu);
    let b2 = e * h / (2.0 * (1.0 + nu));
    let d = e * h.powi(3) / (12.0 * (1.0 - nu * nu));
    let n = s.len();
    DMatrix::from_fn(n, n, |a, b| match (component[a], component[b]) {
        (2, 2) => {
            d * (s.n3xx[a] * s.n3xx[b]
                + s.n3yy[a] * s.n3yy[b]
                + nu * (s.n3xx[a] * s.n3yy[b] + s.n3yy[a] * s.n3xx[b])
                + 2.0 * (1.0 - nu) * s.n3xy[a] * s.n3xy[b])
        }
        (ca, cb) if ca != 2 && cb != 2 => {
            b1 * (s.n1x[a] * s.n1x[b]
                + s.n2y[a] * s.n2y[b]
                + nu * (s.n1x[a] * s.n2y[b] + s.n2y[a] * s.n1x[b]))
                + b2 * (s.n1y[a] + s.n2x[a]) * (s.n1y[b] + s.n2x[b])
        }
        _ => 0.0,
    })
}

#[test]
fn isotropic_layer_gives_todays_integrand_for_both_bases() {
    // A plate off the defaults (E, ν, h), so that the check is not of one set of numbers.
    let p = Params {
        youngs_modulus: 4.1e10,
        poisson_ratio: 0.22,
        thickness: 0.004,
        ..Params::default()
    };
    let element = AcmElement::new([0.25, 0.5], [-0.125, 0.0]);
    let modes = AssumedModes::new(&Params::assumed_modes(4, 3));
    type Sample<'a> = (&'a str, &'a dyn Basis, [(f64, f64); 3]);
    let bases: [Sample; 2] = [
        (
            "ACM element",
            &element,
            [(0.3, -0.1), (0.47, -0.01), (0.26, -0.12)],
        ),
        (
            "assumed modes",
            &modes,
            [(0.1, 0.2), (0.55, -0.07), (0.93, 0.24)],
        ),
    ];
    for (layer, material) in [
        ("isotropic", Material::from_params(&p)),
        (
            "entered as orthotropic",
            Material::from_params(&isotropic_as_orthotropic(&p)),
        ),
    ] {
        for (name, basis, points) in &bases {
            let component: Vec<usize> = (0..basis.len()).map(|a| basis.component(a)).collect();
            let mut s = ShapeValues::zeros(basis.len());
            for &(x, y) in points {
                basis.eval(x, y, &mut s);
                let mut got = Integrals::zeros(basis.len());
                got.add_point(&material, x, y, 1.0, &s, &component);
                let want = todays_isotropic_stiffness(&p, &s, &component);
                let err = max_rel(got.k.as_slice(), want.as_slice());
                println!("{layer}, {name} at ({x}, {y}): {err:.1e}");
                // Measured ≤ 3.4e-16 (round-off); bound 1e-12.
                assert!(err < 1e-12, "{layer}, {name} at ({x}, {y}): {err:e}");
            }
        }
    }
    // Bending: D66 = D (1 − ν)/2, so 4 D66 u3,xy² is today's 2 (1 − ν) D u3,xy².
    let m = Material::from_params(&p);
    let d = m.d11();
    assert!(rel(4.0 * m.d.c66, 2.0 * (1.0 - p.poisson_ratio) * d) < 1e-15);
    assert!(rel(m.d.c12, p.poisson_ratio * d) < 1e-15);
    assert!(rel(m.q11() * p.thickness, m.a11()) < 1e-15);
}

#[test]
fn isotropic_entered_as_orthotropic_gives_the_same_matrices_in_every_variant() {
    let base = Params {
        youngs_modulus: 4.1e10,
        poisson_ratio: 0.22,
        hub_radius: 0.2,
        ..Params::default()
    };
    for discretization in [
        Discretization::FiniteElements,
        Discretization::AssumedModes,
        Discretization::FeModes,
    ] {
        let iso = Params {
            discretization,
            ..base.clone()
        };
        let a = Plate::try_new(&iso).unwrap();
        let b = Plate::try_new(&isotropic_as_orthotropic(&iso)).unwrap();
        let (da, db) = (&a.system().disc, &b.system().disc);
        let err = max_rel(&db.k, &da.k);
        println!("{discretization:?}: K differs by {err:.1e}");
        // Measured 0 (the same Q to the last bit); bound 1e-12.
        assert!(err < 1e-12, "{discretization:?}: K differs by {err:e}");
        // The inertial matrices do not depend on the material at all.
        assert_eq!(da.m, db.m, "{discretization:?}");
        assert_eq!(da.kd, db.kd, "{discretization:?}");
    }
}

#[test]
fn isotropic_entered_as_orthotropic_gives_the_paper_spin_up() {
    let p = common::paper(8, 4, 0.01);
    let histories = [p.clone(), isotropic_as_orthotropic(&p)].map(|q| {
        let mut plate = Plate::try_new(&q).unwrap();
        common::run(&mut plate, 0.01, 10.0, |t| common::spin_up(t, 5.0, 20.0)).unwrap()
    });
    let tip = |h: &[(f64, flexplate::Outputs)]| h.iter().map(|(_, o)| o.tip_u3).collect();
    let (a, b): (Vec<f64>, Vec<f64>) = (tip(&histories[0]), tip(&histories[1]));
    let err = max_rel(&b, &a);
    let peak = a.iter().fold(0.0f64, |m, v| m.max(*v));
    println!("spin-up to 20 rad/s: peak tip_u3 {peak:.6e}, histories differ by {err:.1e}");
    // Measured 0; bound 1e-12 of the peak.
    assert!(err < 1e-12, "{err:e}");
    let moment =
        |h: &[(f64, flexplate::Outputs)]| h.iter().map(|(_, o)| o.root.moment[1]).collect();
    let (ma, mb): (Vec<f64>, Vec<f64>) = (moment(&histories[0]), moment(&histories[1]));
    assert!(max_rel(&mb, &ma) < 1e-12);
}

/// E1 = 70 GPa, E2 = E1/10, ν12 = 0 (the beam limit: D12 = 0), G12 = 10 GPa: along the length
/// the default aluminium, across it ten times softer.
fn orthotropic_beam(base: Params) -> Params {
    orthotropic(base, 7.0e10, 7.0e9, 1.0e10, 0.0)
}

/// sqrt(D11 / (ρ L⁴)), D11 = E1 h³ / 12 (ν12 = 0), from the parameters.
fn d11_unit(p: &Params) -> f64 {
    assert_eq!(p.poisson_ratio_12, 0.0);
    let d11 = p.modulus_1 * p.thickness.powi(3) / 12.0;
    (d11 / (p.areal_density * p.length.powi(4))).sqrt()
}

/// Both discretizations of the orthotropic beam: (name, parameters).
fn beam_variants() -> [(&'static str, Params); 2] {
    [
        ("FE 16x4", orthotropic_beam(common::paper(16, 4, 0.01))),
        ("AM 6x3", orthotropic_beam(Params::assumed_modes(6, 3))),
    ]
}

#[test]
fn orthotropic_beam_limit_follows_d11() {
    // With ν12 = 0 the cylindrical mode u3(x) satisfies the plate equation and the free-edge
    // conditions whatever D22 and D66 are: ω1 = 1.87510² sqrt(D11/(ρL⁴)).
    for (name, p) in beam_variants() {
        let unit = d11_unit(&p);
        let expected = CANTILEVER_BETA1.powi(2) * unit;
        let f = frequencies(&p, [0.0; 3], 1)[0];
        // D22 = D11/10: a beam of D22 would be sqrt(10) lower.
        let d22_beam = expected / 10f64.sqrt();
        println!(
            "{name}: ω1 = {f:.6} rad/s, D11 beam {expected:.6} ({:.1e}), a D22 beam {d22_beam:.4}",
            rel(f, expected)
        );
        // The beam-limit bound 0.1 % (docs/VERIFICATION.md). Measured 7.7e-5 (FE 16x4) and 3.4e-13
        // (AM: the beam function itself).
        assert!(rel(f, expected) < 1e-3, "{name}: {f} vs {expected}");
    }
}

#[test]
fn orthotropic_beam_rotating_about_a3_follows_the_rotating_beam_table() {
    // γ = Ω sqrt(ρL⁴/D11), λ = ω sqrt(ρL⁴/D11), hub radius 0 (the rotating-beam table of
    // docs/VERIFICATION.md), bound 0.1 %; measured largest errors (at γ = 10) 2.3e-4 (FE 16x4) and
    // 1.2e-4 (AM 6x3).
    for (name, p) in beam_variants() {
        let unit = d11_unit(&p);
        let plate = Plate::try_new(&p).unwrap();
        for (gamma, lambda) in ROTATING_BEAM {
            let f =
                modal::frequencies(plate.system(), [0.0, 0.0, gamma * unit], false, 1).unwrap()[0];
            let got = f / unit;
            println!("{name}: γ = {gamma}: λ = {got:.5} (table {lambda})");
            assert!(
                rel(got, lambda) < 1e-3,
                "{name}: γ = {gamma}: λ = {got}, table {lambda}"
            );
        }
    }
}

/// The strongly orthotropic plate of the Rayleigh-Ritz check: the default 1 × 0.5 m plate with
/// E2 = E1/10, ν12 = 0.3 and a small G12 (a tenth of aluminium's), so that D22, D12 and D66 all
/// enter its first modes (the second is torsion).
fn strongly_orthotropic(base: Params) -> Params {
    orthotropic(base, 7.0e10, 7.0e9, 2.7e9, 0.3)
}

/// Gauss-Legendre nodes and weights on [-1, 1], n points (Newton on P_n).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut t = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..100 {
                let [p, dp, _] = legendre(n, t);
                let step = p / dp;
                t -= step;
                if step.abs() < 1e-16 {
                    break;
                }
            }
            let dp = legendre(n, t)[1];
            (t, 2.0 / ((1.0 - t * t) * dp * dp))
        })
        .collect()
}

/// P_n(t), P_n'(t), P_n''(t) by the three-term recurrence.
fn legendre(n: usize, t: f64) -> [f64; 3] {
    let (mut p0, mut p1) = ([1.0, 0.0, 0.0], [t, 1.0, 0.0]);
    if n == 0 {
        return p0;
    }
    for k in 1..n {
        let k = k as f64;
        let p = ((2.0 * k + 1.0) * t * p1[0] - k * p0[0]) / (k + 1.0);
        // P'_{k+1} = P'_{k-1} + (2k+1) P_k, and its derivative.
        let dp = p0[1] + (2.0 * k + 1.0) * p1[0];
        let ddp = p0[2] + (2.0 * k + 1.0) * p1[1];
        (p0, p1) = (p1, [p, dp, ddp]);
    }
    p1
}

/// The lowest `count` frequencies of the orthotropic cantilever plate of `p` (clamped at
/// x = 0, free elsewhere) by Rayleigh-Ritz: u3 = Σ a_ij φ_i(ξ) ψ_j(η), ξ = x/L ∈ [0, 1],
/// η = y/c ∈ [-1, 1], φ_i = ξ² P_i(2ξ − 1) (clamped: φ = φ' = 0 at ξ = 0), ψ_j = P_j(η);
/// U = ½ ∫ D11 u,xx² + D22 u,yy² + 2 D12 u,xx u,yy + 4 D66 u,xy² dA, T = ½ ∫ ρ u̇² dA with
/// D = Q h³/12 from the orthotropic layer's formulas (docs/DERIVATION.md, Elements), every integral
/// by 40-point Gauss (exact: the integrands are polynomials of degree < 80), K a = ω² M a by
/// Cholesky and a symmetric eigensolver.
fn rayleigh_ritz(p: &Params, nx: usize, ny: usize, count: usize) -> Vec<f64> {
    let (e1, e2, g12, nu12) = (
        p.modulus_1,
        p.modulus_2,
        p.shear_modulus_12,
        p.poisson_ratio_12,
    );
    let nu21 = nu12 * e2 / e1;
    let h3 = p.thickness.powi(3) / 12.0;
    let d11 = e1 / (1.0 - nu12 * nu21) * h3;
    let d22 = e2 / (1.0 - nu12 * nu21) * h3;
    let d12 = nu12 * d22;
    let d66 = g12 * h3;
    let (l, c, rho) = (p.length, 0.5 * p.width, p.areal_density);
    let rule = gauss_legendre(40);
    // 1D integrals G[p][q][i][k] = ∫ f_i^(p) f_k^(q) of the functions' derivatives 0..2.
    let along = |xi: f64, i: usize| -> [f64; 3] {
        let [q, dq, ddq] = legendre(i, 2.0 * xi - 1.0);
        [
            xi * xi * q,
            2.0 * xi * q + 2.0 * xi * xi * dq,
            2.0 * q + 8.0 * xi * dq + 4.0 * xi * xi * ddq,
        ]
    };
    let gram = |n: usize, f: &dyn Fn(f64, usize) -> [f64; 3], map: &dyn Fn(f64) -> (f64, f64)| {
        let mut g = vec![vec![DMatrix::<f64>::zeros(n, n); 3]; 3];
        for &(t, w) in &rule {
            let (s, jac) = map(t);
            let v: Vec<[f64; 3]> = (0..n).map(|i| f(s, i)).collect();
            for a in 0..3 {
                for b in 0..3 {
                    for i in 0..n {
                        for k in 0..n {
                            g[a][b][(i, k)] += w * jac * v[i][a] * v[k][b];
                        }
                    }
                }
            }
        }
        g
    };
    let gx = gram(nx, &along, &|t| (0.5 * (t + 1.0), 0.5));
    let gy = gram(ny, &|eta, j| legendre(j, eta), &|t| (t, 1.0));
    let n = nx * ny;
    let idx = |i: usize, j: usize| i * ny + j;
    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut m = DMatrix::<f64>::zeros(n, n);
    // dA = L c dξ dη; ∂/∂x = (1/L) ∂/∂ξ, ∂/∂y = (1/c) ∂/∂η.
    let area = l * c;
    for i in 0..nx {
        for j in 0..ny {
            for a in 0..nx {
                for b in 0..ny {
                    let v = d11 / l.powi(4) * gx[2][2][(i, a)] * gy[0][0][(j, b)]
                        + d22 / c.powi(4) * gx[0][0][(i, a)] * gy[2][2][(j, b)]
                        + d12 / (l * l * c * c)
                            * (gx[2][0][(i, a)] * gy[0][2][(j, b)]
                                + gx[0][2][(i, a)] * gy[2][0][(j, b)])
                        + 4.0 * d66 / (l * l * c * c) * gx[1][1][(i, a)] * gy[1][1][(j, b)];
                    k[(idx(i, j), idx(a, b))] = area * v;
                    m[(idx(i, j), idx(a, b))] = area * rho * gx[0][0][(i, a)] * gy[0][0][(j, b)];
                }
            }
        }
    }
    let chol = nalgebra::Cholesky::new(m).expect("the Ritz mass matrix is positive definite");
    let linv = chol
        .l()
        .try_inverse()
        .expect("a Cholesky factor is regular");
    let a = &linv * k * linv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let mut w: Vec<f64> = a.symmetric_eigenvalues().iter().map(|l| l.sqrt()).collect();
    w.sort_by(f64::total_cmp);
    w.truncate(count);
    w
}

#[test]
fn strongly_orthotropic_plate_against_rayleigh_ritz() {
    let p = strongly_orthotropic(Params::default());
    // The Ritz reference and its convergence. The clamped-free corners are singular, so the
    // polynomials converge algebraically, from above (nested spaces): measured changes 1.1e-5
    // (12x10 to 16x12) and 3.3e-6 (16x12 to 20x16) of the largest of the four.
    let ladder = [(12, 10), (16, 12), (20, 16)].map(|(a, b)| rayleigh_ritz(&p, a, b, 4));
    let reference = ladder[2].clone();
    for step in ladder.windows(2) {
        let change = max_rel(&step[0], &step[1]);
        println!(
            "Rayleigh-Ritz: {:.7?} -> {:.7?} ({change:.1e})",
            step[0], step[1]
        );
        assert!(
            step[0].iter().zip(&step[1]).all(|(a, b)| b <= a),
            "not from above"
        );
    }
    let ritz_change = max_rel(&ladder[1], &reference);
    assert!(ritz_change < 1e-5, "Ritz not converged: {ritz_change:e}");
    // Not the isotropic plate's frequencies (12.57, ...): the layer matters.
    let iso = frequencies(&Params::default(), [0.0; 3], 1)[0];
    assert!(rel(reference[0], iso) > 0.01, "{} vs {iso}", reference[0]);
    // Finite elements: converging on it with the mesh.
    let mut last = f64::INFINITY;
    for (nx, ny) in [(8, 4), (16, 8), (24, 12)] {
        let f = frequencies(
            &strongly_orthotropic(common::paper(nx, ny, 0.01)),
            [0.0; 3],
            4,
        );
        let err = max_rel(&f, &reference);
        println!("FE {nx}x{ny}: {f:.6?} (largest difference {err:.1e})");
        assert!(err < last, "FE {nx}x{ny}: {err:e} after {last:e}");
        last = err;
    }
    // Measured 4.4e-3 (8x4), 6.6e-4 (16x8), 3.3e-4 (24x12); bound 5e-4.
    assert!(last < 5e-4, "FE 24x12: {last:e}");
    // Assumed modes: the beam functions are a conforming Ritz basis, so above the converged
    // values. Measured largest differences 7.9e-3 (4x3) and 1.1e-3 (6x6).
    for (nl, nw, bound) in [(4, 3, 1e-2), (6, 6, 2e-3)] {
        let f = frequencies(
            &strongly_orthotropic(Params::assumed_modes(nl, nw)),
            [0.0; 3],
            4,
        );
        let errors: Vec<f64> = f.iter().zip(&reference).map(|(a, b)| a / b - 1.0).collect();
        let shown: Vec<String> = errors.iter().map(|e| format!("{e:+.1e}")).collect();
        println!("AM {nl}x{nw}: {f:.6?} (relative differences {shown:?})");
        for (e, want) in errors.iter().zip(&reference) {
            assert!(
                *e > -1e-9,
                "AM {nl}x{nw}: below the converged {want}: {e:e}"
            );
            assert!(*e < bound, "AM {nl}x{nw}: {e:e} above {want}");
        }
    }
}
