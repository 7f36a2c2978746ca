//! Root strain and stress against independent numbers: beam theory (ν = 0), the plate's
//! centreline moment (ν = 0.3) converged with the mesh, the edge's equilibrium with the root
//! loads, the mean membrane force of a spinning plate, and the spin-up of the paper (the
//! traditional model's stress growing without bound).
#![allow(clippy::needless_range_loop)]

use crate::common;

use common::*;
use flexplate::{Discretization, HubMotion, Params, Plate};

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
    // SPEC §7: with ν = 0 a held a0_3 bends the plate as a beam, m_x = ρ a L²/2 at every y.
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
        assert!(s.edge_force_mean.abs() < 1e-12 * expected, "{}", s.edge_force_mean);
        // ν = 0: ε = 6 m / (E h²), σ = E ε (a beam's outer fibre).
        let (e, h) = (p.youngs_modulus, p.thickness);
        let strain = 6.0 * s.edge_moment_max / (e * h * h);
        assert!(rel(s.strain_max, strain) < 1e-14, "{} vs {strain}", s.strain_max);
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
        let strain = 6.0 * o.root_stress.edge_moment_max / (am.youngs_modulus * am.thickness.powi(2));
        assert!(rel(o.root_stress.strain_max, strain) < 1e-14);
    }
}

#[test]
fn plate_root_moment_across_the_width_converges_to_its_centreline_maximum() {
    // ν = 0.3: the clamp stops the anticlastic curvature, so m_x rises towards the centreline
    // and falls to zero at the free corners. SPEC §7 quotes an independent computation of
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
            assert!(ratios[j] < ratios[j + 1], "{nx}x{ny}: not rising to the centre");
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
