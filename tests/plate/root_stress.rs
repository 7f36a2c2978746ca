//! Root strain and stress against independent numbers: beam theory (ν = 0), the plate's
//! centreline moment (ν = 0.3) converged with the mesh, the edge's equilibrium with the root
//! loads, the mean membrane force of a spinning plate, and the spin-up of the paper (the
//! traditional model's stress growing without bound).
#![allow(clippy::needless_range_loop)]

use crate::common;

use common::*;
use flexplate::{Discretization, Error, HubMotion, Params, Plate};

/// A held transverse hub acceleration a0_3 [m/s²].
const A3: f64 = 2.0;

fn held_a3() -> HubMotion {
    HubMotion {
        accel: [0.0, 0.0, A3],
        ..Default::default()
    }
}

/// The plate settled under `hub`: its root moments at the nodes (one per node, from y = −W/2)
/// and its outputs.
fn settled(p: &Params, hub: HubMotion) -> (Vec<f64>, flexplate::Outputs) {
    let mut plate = Plate::try_new(p).unwrap();
    plate.start_steady_at(0.0, hub).unwrap();
    (root_nodes(&plate), plate.outputs())
}

/// m_x at the root nodes from the array output (two per element, shared nodes repeated).
fn root_nodes(plate: &Plate) -> Vec<f64> {
    let mut pairs = Vec::new();
    plate.root_edge_moment_into(&mut pairs);
    let mut nodes: Vec<f64> = pairs.iter().step_by(2).copied().collect();
    nodes.push(*pairs.last().unwrap());
    for k in 1..pairs.len() / 2 {
        assert_eq!(pairs[2 * k - 1], pairs[2 * k], "a shared node differs");
    }
    nodes
}

/// Beam theory: the cantilever's root moment per unit width under ρ a0 [N·m/m].
fn beam_moment(p: &Params) -> f64 {
    p.areal_density * A3 * p.length.powi(2) / 2.0
}

fn beam(nx: i32, ny: i32) -> Params {
    Params {
        poisson_ratio: 0.0,
        n_elements_length: nx,
        n_elements_width: ny,
        ..Default::default()
    }
}

#[test]
fn beam_limit_root_moment_strain_and_stress() {
    // With ν = 0 a held a0_3 bends the plate as a beam, m_x = ρ a L²/2 at every y.
    // Measured worst node: 2.7e-3 (8×4, the corners), 1.2e-3 (16×8), 4.6e-4 (32×16), the
    // nodes inside converging at second order (1.6e-3, 3.8e-4, 1.0e-4 at the centreline).
    for (nx, ny, tol) in [(8, 4, 0.01), (16, 8, 0.002)] {
        let p = beam(nx, ny);
        let (nodes, o) = settled(&p, held_a3());
        let expected = beam_moment(&p);
        let worst = nodes.iter().fold(0.0f64, |m, v| m.max(rel(*v, expected)));
        println!("{nx}x{ny}: m_x / (ρ a L²/2) = {:?}, worst {worst:.2e}", {
            nodes.iter().map(|v| v / expected).collect::<Vec<_>>()
        });
        assert!(worst < tol, "{nx}x{ny}: {worst:.2e}");
        let s = o.root_stress;
        let largest = nodes.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert_eq!(s.edge_moment_max, largest);
        // No in-plane load: no membrane force.
        assert!(
            s.edge_force_mean.abs() < 1e-12 * expected,
            "{}",
            s.edge_force_mean
        );
        // ν = 0: ε = 6 m / (E h²), σ = E ε (a beam's outer fibre).
        let (e, h) = (p.youngs_modulus, p.thickness);
        let strain = 6.0 * s.edge_moment_max / (e * h * h);
        assert!(
            rel(s.strain_max, strain) < 1e-14,
            "{} vs {strain}",
            s.strain_max
        );
        assert!(rel(s.stress_max, e * strain) < 1e-14);
    }
}

#[test]
fn beam_limit_of_the_reduced_and_assumed_modes_variants() {
    let p = beam(8, 4);
    let (fe, _) = settled(&p, held_a3());
    // fe_modes: the static correction holds the steady deflection under a0_3, so the
    // reduced plate's root is the full one's (measured 1.2e-10).
    let reduced = Params {
        discretization: Discretization::FeModes,
        ..p.clone()
    };
    let (nodes, _) = settled(&reduced, held_a3());
    let worst = nodes
        .iter()
        .zip(&fe)
        .fold(0.0f64, |m, (a, b)| m.max(rel(*a, *b)));
    println!("fe_modes vs finite elements: {worst:.1e}");
    assert!(worst < 1e-8, "{worst:.1e}");
    // Assumed modes: −D w,xx of n beam functions, the static series 4 Σ σ_k / β_k³ of the
    // root moment cut after n terms (measured -7.9e-3 with 4, -3.6e-3 with 6 functions).
    for (n, tol) in [(4, 0.01), (6, 0.005)] {
        let am = Params {
            poisson_ratio: 0.0,
            ..Params::assumed_modes(n, 3)
        };
        let (nodes, o) = settled(&am, held_a3());
        let expected = beam_moment(&am);
        let worst = nodes.iter().fold(0.0f64, |m, v| m.max(rel(*v, expected)));
        println!("assumed modes {n}x3: m_x / (ρ a L²/2) - 1 = {worst:.2e}");
        assert!(worst < tol, "{worst:.2e}");
        let strain =
            6.0 * o.root_stress.edge_moment_max / (am.youngs_modulus * am.thickness.powi(2));
        assert!(rel(o.root_stress.strain_max, strain) < 1e-14);
    }
}

#[test]
fn plate_root_moment_across_the_width_converges_to_its_centreline_maximum() {
    // ν = 0.3: the clamp stops the anticlastic curvature, so m_x rises towards the centreline
    // and falls to zero at the free corners. An independent computation gives
    // 1.11 ρ a L²/2 at the centreline.
    let mut centre = Vec::new();
    let mut corner = Vec::new();
    for (nx, ny) in [(8, 4), (16, 8), (32, 16)] {
        let p = Params {
            n_elements_length: nx,
            n_elements_width: ny,
            ..Default::default()
        };
        let (nodes, o) = settled(&p, held_a3());
        let unit = beam_moment(&p);
        let ratios: Vec<f64> = nodes.iter().map(|v| v / unit).collect();
        println!("{nx}x{ny}: m_x / (ρ a L²/2) from y = -W/2: {ratios:.4?}");
        let mid = ny as usize / 2;
        // Symmetric, largest at the centreline, falling towards the edges.
        for j in 0..mid {
            assert!(rel(ratios[j], ratios[ny as usize - j]) < 1e-9);
            assert!(
                ratios[j] < ratios[j + 1],
                "{nx}x{ny}: not rising to the centre"
            );
        }
        assert_eq!(o.root_stress.edge_moment_max, nodes[mid]);
        // The edge carries the rigid plate's moment about the root line: ∫ m_x dy = ρ W a L²/2.
        let dy = p.width / ny as f64;
        let integral: f64 = nodes.windows(2).map(|w| 0.5 * (w[0] + w[1]) * dy).sum();
        assert!(rel(integral, unit * p.width) < 1e-9, "{integral}");
        centre.push(ratios[mid]);
        corner.push(ratios[0]);
    }
    let (d1, d2) = (centre[1] - centre[0], centre[2] - centre[1]);
    println!(
        "centreline: {centre:.5?}, changes {d1:.2e}, {d2:.2e} (ratio {:.1}); corner node: \
         {corner:.3?}",
        d1 / d2
    );
    // Measured 1.11334, 1.11046, 1.11028: changes -2.9e-3 then -1.8e-4.
    assert!(d2.abs() < 0.1 * d1.abs(), "not converging: {centre:?}");
    // The reference is given to three digits: within half a unit of its last one.
    assert!((centre[2] - 1.11).abs() < 0.005, "{}", centre[2]);
    // The corner node's value (the average over the half element next to the corner) falls
    // with the element: 0.80, 0.61, 0.39 (m_x → 0 at the corner).
    assert!(corner[0] > corner[1] && corner[1] > corner[2] && corner[2] < 0.5);
}

/// ∫ m_x dy by the trapezoidal rule on the root nodes (the nodes' trace widths are theirs).
fn edge_integral(p: &Params, nodes: &[f64]) -> f64 {
    let dy = p.width / (nodes.len() - 1) as f64;
    nodes.windows(2).map(|w| 0.5 * (w[0] + w[1]) * dy).sum()
}

#[test]
fn the_edge_carries_the_root_loads_in_motion() {
    // The clamped edge transmits all of the plate's load on the hub: ∫ m_x dy is its moment
    // about the root line, M_2 + R F_3 (M about O, the edge at x = R), and W n̄_x its force
    // along b1, F_1 — rigid part included: the elastic part alone is zero under a held a0_3,
    // whose whole moment the deformation carries. Checked over a spin-up about a2 with a
    // transverse acceleration and hub radius.
    let p = Params {
        hub_radius: 0.3,
        ..paper(8, 4, 0.005)
    };
    let mut plate = Plate::try_new(&p).unwrap();
    let hub = |t: f64| {
        let mut h = spin_up(t, 5.0, 8.0);
        h.accel[2] = 3.0 * (1.5 * t).sin();
        h
    };
    plate.start_at(0.0, hub(0.0)).unwrap();
    let (mut worst_m, mut worst_f, mut scale_m, mut scale_f) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in 0..600 {
        plate.set_hub(hub(k as f64 * 0.01)).unwrap();
        plate.do_step(0.01).unwrap();
        let o = plate.outputs();
        let about_root = o.root.moment[1] + p.hub_radius * o.root.force[2];
        let integral = edge_integral(&p, &root_nodes(&plate));
        worst_m = worst_m.max((integral - about_root).abs());
        scale_m = scale_m.max(about_root.abs());
        let force = p.width * o.root_stress.edge_force_mean;
        worst_f = worst_f.max((force - o.root.force[0]).abs());
        scale_f = scale_f.max(o.root.force[0].abs());
    }
    println!(
        "∫ m_x dy vs M_2 + R F_3: {:.2e} of {scale_m:.3} N·m; W n̄_x vs F_1: {:.2e} of \
         {scale_f:.3} N",
        worst_m / scale_m,
        worst_f / scale_f
    );
    assert!(worst_m < 1e-3 * scale_m && worst_f < 1e-5 * scale_f);
}

#[test]
fn mean_membrane_force_of_a_spinning_plate() {
    // A steady spin Ω about a3 (in the plate's plane): the centrifugal load ρ Ω² x is carried
    // by n_x alone at the root, n̄_x = ρ Ω² ((R+L)² − R²)/2 (the rigid plate's; the stretch
    // adds its ratio to the membrane frequencies squared).
    let omega = 10.0;
    for p in [
        Params {
            hub_radius: 0.3,
            ..Default::default()
        },
        Params {
            hub_radius: 0.3,
            discretization: Discretization::FeModes,
            ..Default::default()
        },
        Params {
            hub_radius: 0.3,
            ..Params::assumed_modes(4, 3)
        },
    ] {
        let (_, o) = settled(&p, HubMotion::spin(2, omega));
        let (r, xt) = (p.hub_radius, p.free_edge_x());
        let expected = p.areal_density * omega * omega * (xt * xt - r * r) / 2.0;
        let s = o.root_stress;
        println!(
            "{:?}: n̄_x {:.6} vs {expected:.6} N/m ({:.1e}), F_1 / W {:.6}",
            p.discretization,
            s.edge_force_mean,
            rel(s.edge_force_mean, expected),
            o.root.force[0] / p.width
        );
        // Measured: 1.6e-6 (finite elements, fe_modes: the stretch); the assumed modes' s,x at
        // the root, a series of four axial functions, 1.1e-2.
        let tol = match p.discretization {
            Discretization::AssumedModes => 0.02,
            _ => 1e-5,
        };
        assert!(rel(s.edge_force_mean, expected) < tol);
        let strain = s.edge_force_mean / (p.youngs_modulus * p.thickness)
            * (1.0 - p.poisson_ratio.powi(2))
            + 0.5 * p.thickness * s.edge_moment_max / p.bending_stiffness();
        assert!(rel(s.strain_max, strain) < 1e-12);
    }
}

/// The paper's spin-up to Ω about a2 (T = 5 s), held inputs over 0.01 s steps as the main job
/// runs it: (t, root_stress_max) after each step, and the error that ended it early.
fn spin_up_stress(dynamic_stiffening: bool, omega: f64) -> (Vec<(f64, f64)>, Option<Error>) {
    let p = Params {
        dynamic_stiffening,
        ..Default::default()
    };
    let mut plate = Plate::try_new(&p).unwrap();
    plate.start_at(0.0, spin_up(0.0, 5.0, omega)).unwrap();
    let mut out = Vec::new();
    for k in 0..1000 {
        let t = k as f64 * 0.01;
        if let Err(e) = plate
            .set_hub(spin_up(t, 5.0, omega))
            .and_then(|_| plate.do_step(0.01))
        {
            return (out, Some(e));
        }
        out.push((t + 0.01, plate.outputs().root_stress.stress_max));
    }
    (out, None)
}

#[test]
fn spin_up_root_stress_present_bounded_traditional_diverging() {
    // The paper's case: the present model's root stress follows the spin-up's angular
    // acceleration and settles; the traditional one's grows without bound once ω2 passes the
    // first natural frequency (12.57 rad/s) at Ω = 20 and the run is refused as diverged.
    let peak = |run: &[(f64, f64)]| {
        run.iter()
            .fold((0.0, 0.0), |m, &(t, s)| if s > m.1 { (t, s) } else { m })
    };
    let p = Params::default();
    for omega in [10.0, 20.0] {
        let (present, failed) = spin_up_stress(true, omega);
        assert!(failed.is_none(), "{failed:?}");
        let (traditional, diverged) = spin_up_stress(false, omega);
        let (tp, sp) = peak(&present);
        let (tt, st) = peak(&traditional);
        let last = present.last().unwrap().1;
        println!(
            "Ω = {omega}: present peak {sp:.4e} Pa at {tp:.2} s, at 10 s {last:.4e} Pa; \
             traditional peak {st:.4e} Pa at {tt:.2} s, {} at {:.2} s",
            if diverged.is_some() {
                "diverged"
            } else {
                "ran to the end"
            },
            traditional.last().unwrap().0
        );
        // Quasi-statically, the peak (at t = T/2, dω2 = 2Ω/T) is the rigid plate's moment
        // about the root line ρ W dω2 L³/3 spread over the width with the clamped plate's
        // centreline factor (1.11 under a uniform load), σ = 6 m/h²: within 5 % (measured
        // +1.8 % at Ω = 20, the centrifugal membrane stress and the load's linear variation
        // along x making the rest).
        let dw = 2.0 * omega / 5.0;
        let quasi_static =
            6.0 * 1.11 * p.areal_density * dw * p.length.powi(3) / (3.0 * p.thickness.powi(2));
        assert!(rel(sp, quasi_static) < 0.05, "{sp} vs {quasi_static}");
        assert!((tp - 2.5).abs() < 0.1, "{tp}");
        // After the spin-up only the vibration left and the centrifugal tension.
        assert!(last < 0.1 * sp);
        if omega == 10.0 {
            assert!(diverged.is_none() && st < 2.0 * sp, "{st}");
        } else {
            assert!(
                matches!(diverged, Some(Error::Diverged { .. })),
                "{diverged:?}"
            );
            // Growing: the last 0.3 s before the refusal rise every step, past 10× the
            // present model's peak.
            let tail = &traditional[traditional.len() - 30..];
            assert!(tail.windows(2).all(|w| w[1].1 > w[0].1));
            assert!(tail.last().unwrap().1 > 10.0 * sp);
        }
    }
}

#[test]
fn an_input_step_moves_the_root_moment_by_the_clamp_s_share_of_the_mass() {
    // The recovery reads q̈, so it feeds through; but the deformation has not changed at the
    // instant of a step in a0_3, and neither has the physical stress: the jump is what the
    // consistent mass of the root elements attaches to the clamped rows, a share that shrinks
    // with the elements (h_x² / L² per node: the ratio of the jump to the settled moment
    // falls about 4× per refinement).
    let mut jumps = Vec::new();
    for (nx, ny) in [(8, 4), (16, 8), (32, 16)] {
        let p = beam(nx, ny);
        let mut plate = Plate::try_new(&p).unwrap();
        plate.start_at(0.0, HubMotion::default()).unwrap();
        plate.set_hub(held_a3()).unwrap();
        let jump = plate.outputs().root_stress.edge_moment_max / beam_moment(&p);
        println!("{nx}x{ny}: the step's jump {jump:.3e} of the settled moment");
        jumps.push(jump);
    }
    assert!(jumps[0] < 0.01);
    assert!(
        jumps[1] < 0.35 * jumps[0] && jumps[2] < 0.35 * jumps[1],
        "{jumps:?}"
    );
}
