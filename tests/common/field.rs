//! The plate's displacement field evaluated from its shape functions, independently of the
//! assembled matrices: the global rows of N1, N2, N3 and the slopes N3,x, N3,y at any point
//! (finite elements: the element's local rows scattered to the free DOFs; assumed modes: the
//! basis itself), and Gauss points split at the lines where the field is only piecewise smooth.

use flexplate::plate::assumed_modes::AssumedModes;
use flexplate::plate::basis::{Basis, GAUSS_5, ShapeValues};
use flexplate::plate::fem::element::AcmElement;
use flexplate::plate::fem::mesh::Mesh;
use flexplate::{Discretization, Params};

enum Kind {
    Elements(Mesh),
    Modes(AssumedModes),
}

/// The interpolation of one plate, by the discretization of its parameters.
pub struct Field {
    kind: Kind,
    /// Lines x = const and y = const that quadrature must not straddle (element edges; cells
    /// of the smooth assumed-modes functions).
    pub x_cuts: Vec<f64>,
    pub y_cuts: Vec<f64>,
    pub n: usize,
    hub_radius: f64,
    tip_x: f64,
    half_width: f64,
}

impl Field {
    /// `cells` (along, across) only for assumed modes: uniform cells that quadrature takes
    /// piece by piece (the beam functions are smooth, not polynomial).
    pub fn of(p: &Params, cells: (usize, usize)) -> Field {
        let (r, xt, c) = (p.hub_radius, p.free_edge_x(), 0.5 * p.width);
        match p.discretization {
            Discretization::FiniteElements => {
                let mesh = Mesh::new(p);
                Field {
                    x_cuts: mesh.x.clone(),
                    y_cuts: mesh.y.clone(),
                    n: mesh.n_free(),
                    kind: Kind::Elements(mesh),
                    hub_radius: r,
                    tip_x: xt,
                    half_width: c,
                }
            }
            Discretization::AssumedModes => {
                let basis = AssumedModes::new(p);
                let (nx, ny) = cells;
                Field {
                    x_cuts: (0..=nx)
                        .map(|i| r + p.length * i as f64 / nx as f64)
                        .collect(),
                    y_cuts: (0..=ny)
                        .map(|j| c * (2.0 * j as f64 - ny as f64) / ny as f64)
                        .collect(),
                    n: basis.len(),
                    kind: Kind::Modes(basis),
                    hub_radius: r,
                    tip_x: xt,
                    half_width: c,
                }
            }
            Discretization::FeModes => panic!("fe_modes has no shape functions of its own"),
        }
    }

    /// The global rows at (x, y) (length `n`; the clamped DOFs of the elements are dropped).
    pub fn rows(&self, x: f64, y: f64) -> ShapeValues {
        match &self.kind {
            Kind::Modes(basis) => {
                let mut s = ShapeValues::zeros(self.n);
                basis.eval(x, y, &mut s);
                s
            }
            Kind::Elements(mesh) => {
                let cell =
                    |lines: &[f64], v: f64| lines[1..lines.len() - 1].partition_point(|&l| l <= v);
                let (ex, ey) = (cell(&mesh.x, x), cell(&mesh.y, y));
                let el =
                    AcmElement::new([mesh.x[ex], mesh.x[ex + 1]], [mesh.y[ey], mesh.y[ey + 1]]);
                let mut local = ShapeValues::zeros(el.len());
                el.eval(x, y, &mut local);
                let mut s = ShapeValues::zeros(self.n);
                for (a, &(i, j)) in mesh.element_nodes(ex, ey).iter().enumerate() {
                    for k in 0..5 {
                        if let Some(g) = mesh.free_dof(i, j, k) {
                            let l = 5 * a + k;
                            s.n1[g] += local.n1[l];
                            s.n2[g] += local.n2[l];
                            s.n3[g] += local.n3[l];
                            s.n3x[g] += local.n3x[l];
                            s.n3y[g] += local.n3y[l];
                        }
                    }
                }
                s
            }
        }
    }

    /// Gauss points and weights of the plate's area (5 × 5 a piece between the cuts).
    pub fn area_points(&self) -> Vec<(f64, f64, f64)> {
        let mut pts = Vec::new();
        for (x, wx) in gauss_points(self.hub_radius, self.tip_x, &self.x_cuts) {
            for (y, wy) in gauss_points(-self.half_width, self.half_width, &self.y_cuts) {
                pts.push((x, y, wx * wy));
            }
        }
        pts
    }

    /// Gauss points of [R, x] (the foreshortening's G1 integral from the root).
    pub fn along_from_root(&self, x: f64) -> Vec<(f64, f64)> {
        gauss_points(self.hub_radius, x, &self.x_cuts)
    }

    /// Gauss points of [0, y] with signed weights (G2's integral from the centreline).
    pub fn across_from_centreline(&self, y: f64) -> Vec<(f64, f64)> {
        gauss_points(0.0, y, &self.y_cuts)
    }
}

/// Gauss points of [a, b] split at the lines `cuts` (exact for the piecewise polynomials of
/// degree ≤ 9 between them); weights negative where b < a.
pub fn gauss_points(a: f64, b: f64, cuts: &[f64]) -> Vec<(f64, f64)> {
    let mut edges = vec![a];
    edges.extend(
        cuts.iter()
            .copied()
            .filter(|&c| c > a.min(b) && c < a.max(b)),
    );
    edges.push(b);
    edges.sort_by(f64::total_cmp);
    let sign = if b < a { -1.0 } else { 1.0 };
    let mut pts = Vec::new();
    for w in edges.windows(2) {
        let (h, c) = (0.5 * (w[1] - w[0]), 0.5 * (w[1] + w[0]));
        for (g, wg) in GAUSS_5 {
            pts.push((c + h * g, sign * wg * h));
        }
    }
    pts
}
