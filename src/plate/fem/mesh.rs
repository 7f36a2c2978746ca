//! Structured nx × ny mesh of the plate [R, R+L] × [-W/2, W/2].
//!
//! Nodes are numbered across the width first, node(i, j) = i (ny + 1) + j with i along the
//! length (i = 0 is the clamped root) and j across the width, which keeps the bandwidth at
//! 5 (ny + 2) - 1. The nodes on x = R are clamped, so free DOF numbering starts at i = 1.

use super::element::NODE_DOFS;
use crate::plate::params::Params;

#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    pub nx: usize,
    pub ny: usize,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

impl Mesh {
    pub fn new(p: &Params) -> Self {
        let (nx, ny) = (p.n_elements_length as usize, p.n_elements_width as usize);
        let x = (0..=nx)
            .map(|i| p.hub_radius + p.length * i as f64 / nx as f64)
            .collect();
        // Symmetric about y = 0, with y = 0 exactly on the centre line (ny even).
        let half = 0.5 * p.width;
        let y = (0..=ny)
            .map(|j| half * (2.0 * j as f64 - ny as f64) / ny as f64)
            .collect();
        Mesh { nx, ny, x, y }
    }

    pub fn node(&self, i: usize, j: usize) -> usize {
        i * (self.ny + 1) + j
    }

    /// Global (free) DOF of node (i, j), component k; `None` on the clamped root.
    pub fn free_dof(&self, i: usize, j: usize, k: usize) -> Option<usize> {
        (i > 0).then(|| NODE_DOFS * (self.node(i, j) - (self.ny + 1)) + k)
    }

    /// Number of free DOFs.
    pub fn n_free(&self) -> usize {
        NODE_DOFS * self.nx * (self.ny + 1)
    }

    /// Corner nodes (i, j) of element (ex, ey) in the element's local order
    /// (-,-), (+,-), (+,+), (-,+).
    pub fn element_nodes(&self, ex: usize, ey: usize) -> [(usize, usize); 4] {
        [(ex, ey), (ex + 1, ey), (ex + 1, ey + 1), (ex, ey + 1)]
    }
}
