//! Global assembly of the finite-element plate: every constant matrix once, on one pattern.

use super::element::{AcmElement, ELEMENT_DOFS, NODE_DOFS};
use super::mesh::Mesh;
use crate::linalg::Pattern;
use crate::plate::basis::{Integrals, Material, ShapeValues};
use crate::plate::discrete::{ClampProjections, Discrete, RigidBody};
use crate::plate::params::Params;
use crate::plate::root_stress::FiniteElementRoot;
use crate::plate::tip_body::{Rotor, TipBody};

/// Rigid motion k of a node at (x, y) as its five DOF values [s, r, u3, θx, θy]:
/// translations e1, e2, e3, then rotations e_m × p about a1, a2, a3.
pub fn rigid_motion(k: usize, x: f64, y: f64) -> [f64; 5] {
    match k {
        0 => [1.0, 0.0, 0.0, 0.0, 0.0],
        1 => [0.0, 1.0, 0.0, 0.0, 0.0],
        2 => [0.0, 0.0, 1.0, 0.0, 0.0],
        3 => [0.0, 0.0, y, 1.0, 0.0],
        4 => [0.0, 0.0, -x, 0.0, 1.0],
        _ => [-y, x, 0.0, 0.0, 0.0],
    }
}

/// Assembles the plate of `p` (validated) on its mesh.
pub fn assemble(p: &Params) -> Discrete {
    let mesh = Mesh::new(p);
    let mat = Material::from_params(p);
    let n = mesh.n_free();
    let elements: Vec<(usize, usize)> = (0..mesh.nx)
        .flat_map(|ex| (0..mesh.ny).map(move |ey| (ex, ey)))
        .collect();
    let mesh_ref = &mesh;
    let dofs_of = |ex: usize, ey: usize| -> Vec<Option<usize>> {
        mesh_ref
            .element_nodes(ex, ey)
            .iter()
            .flat_map(|&(i, j)| (0..NODE_DOFS).map(move |k| mesh_ref.free_dof(i, j, k)))
            .collect()
    };
    let groups: Vec<Vec<usize>> = elements
        .iter()
        .map(|&(ex, ey)| dofs_of(ex, ey).into_iter().flatten().collect())
        .collect();
    let mut sys = Discrete::zeros(Pattern::from_groups(n, &groups), RigidBody::of_plate(p));
    let mut clamp = ClampProjections {
        k: vec![vec![0.0; n]; 6],
        m: vec![vec![vec![vec![0.0; n]; 6]; 3]; 3],
        kd: vec![vec![vec![0.0; n]; 6]; 6],
        ..Default::default()
    };
    let tip = TipBody::of_params(p);
    let mut scratch = ShapeValues::zeros(ELEMENT_DOFS);
    let mut root = FiniteElementRoot::new(&mesh, &mat);
    for &(ex, ey) in &elements {
        let (xs, ys) = ([mesh.x[ex], mesh.x[ex + 1]], [mesh.y[ey], mesh.y[ey + 1]]);
        let element = AcmElement::new(xs, ys);
        let mut local = element.integrals(&mat);
        let dofs = dofs_of(ex, ey);
        if let Some(tip) = &tip {
            tip.add_cell(&mut local, &element, xs, ys, &mut scratch);
            if tip.inertia != [0.0; 3] && tip.in_x(xs) && tip.in_y(ys) {
                let mut rows = [vec![0.0; n], vec![0.0; n]];
                for (row, local_row) in rows
                    .iter_mut()
                    .zip(tip.rotation_rows(&element, &mut scratch))
                {
                    for (dof, v) in dofs.iter().zip(local_row) {
                        if let Some(g) = dof {
                            row[*g] += v;
                        }
                    }
                }
                sys.rotor = Rotor::new(tip.inertia, rows);
            }
        }
        sys.scatter(&local, &dofs);
        if ex == 0 {
            project_clamped_rows(&mesh, ey, &local, &dofs, &mut clamp);
            root.add_element(&mesh, ey, &element, &local, &dofs);
        }
    }
    let (nx, ny) = (mesh.nx, mesh.ny);
    for (row, j) in sys.tip_rows.iter_mut().zip([ny / 2, ny, 0]) {
        row[mesh.free_dof(nx, j, 2).expect("tip is free")] = 1.0;
    }
    for (row, k) in sys.tip_in_plane_rows.iter_mut().zip([0, 1]) {
        row[mesh.free_dof(nx, ny / 2, k).expect("tip is free")] = 1.0;
    }
    sys.node_rows = (0..=nx)
        .flat_map(|i| (0..=ny).map(move |j| (i, j)))
        .map(|(i, j)| {
            let dof = mesh.free_dof(i, j, 2); // u3; none on the clamped root
            dof.map(|k| (k as u32, 1.0)).into_iter().collect()
        })
        .collect();
    sys.clamp = Some(clamp);
    sys.root = root.finish();
    sys
}

/// Adds Tₖᵀ A_cf (and Tₖᵀ b_c for the load vectors) of one root element to the projections.
fn project_clamped_rows(
    mesh: &Mesh,
    ey: usize,
    local: &Integrals,
    dofs: &[Option<usize>],
    out: &mut ClampProjections,
) {
    let nodes = mesh.element_nodes(0, ey);
    for a in 0..ELEMENT_DOFS {
        let (i, j) = nodes[a / NODE_DOFS];
        if dofs[a].is_some() {
            continue; // a free row: not a reaction
        }
        for k in 0..6 {
            let t = rigid_motion(k, mesh.x[i], mesh.y[j])[a % NODE_DOFS];
            if t == 0.0 {
                continue;
            }
            for c in 0..3 {
                out.z[c][k] += t * local.z[c][a];
                out.x[c][k] += t * local.x[c][a];
                out.y[c][k] += t * local.y[c][a];
            }
            for (b, gb) in dofs.iter().enumerate() {
                let Some(gb) = *gb else { continue };
                out.k[k][gb] += t * local.k[(a, b)];
                for c in 0..3 {
                    for d in 0..3 {
                        out.m[c][d][k][gb] += t * local.m[c][d][(a, b)];
                    }
                }
                for l in 0..6 {
                    out.kd[l][k][gb] += t * local.kd[l][(a, b)];
                }
            }
        }
    }
}
