//! Products of vectors: dense and sparse dot products, the cross product in 3-D.

/// A row vector by its non-zeros (index, value).
pub type SparseRow = Vec<(u32, f64)>;

/// row · q.
pub fn sparse_dot(row: &[(u32, f64)], q: &[f64]) -> f64 {
    row.iter().map(|&(k, v)| v * q[k as usize]).sum()
}

/// The dense row of `values` by its non-zeros.
pub fn sparse_row(values: &[f64]) -> SparseRow {
    values
        .iter()
        .enumerate()
        .filter(|(_, v)| **v != 0.0)
        .map(|(k, &v)| (k as u32, v))
        .collect()
}

/// a · b.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// skew(v) x = v × x.
pub fn skew(v: &[f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]]
}

/// a × b.
pub fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
