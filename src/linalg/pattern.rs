//! The sparsity pattern every constant matrix of a plate shares.

/// Column-compressed sparsity pattern of an n × n matrix with sorted row indices per column.
/// All constant matrices share it, so combining them is a sum of value arrays.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    pub n: usize,
    pub col_ptr: Vec<usize>,
    pub row_idx: Vec<usize>,
}

impl Pattern {
    /// The pattern of all couplings inside each group of DOFs (an element's free DOFs).
    pub fn from_groups(n: usize, groups: &[Vec<usize>]) -> Self {
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
        for g in groups {
            for &c in g {
                cols[c].extend_from_slice(g);
            }
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for mut c in cols {
            c.sort_unstable();
            c.dedup();
            row_idx.extend_from_slice(&c);
            col_ptr.push(row_idx.len());
        }
        Pattern {
            n,
            col_ptr,
            row_idx,
        }
    }

    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Position of entry (row, col) in the value arrays; `None` outside the pattern.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let (a, b) = (self.col_ptr[col], self.col_ptr[col + 1]);
        self.row_idx[a..b].binary_search(&row).ok().map(|p| a + p)
    }

    /// y += A x for the matrix with values `val` on this pattern.
    pub fn mul_add_into(&self, val: &[f64], x: &[f64], y: &mut [f64]) {
        for (j, &xj) in x.iter().enumerate() {
            if xj == 0.0 {
                continue;
            }
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                y[self.row_idx[p]] += val[p] * xj;
            }
        }
    }

    /// Dense copy (tests, modal analysis).
    pub fn to_dense(&self, val: &[f64]) -> nalgebra::DMatrix<f64> {
        let mut a = nalgebra::DMatrix::zeros(self.n, self.n);
        for j in 0..self.n {
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                a[(self.row_idx[p], j)] = val[p];
            }
        }
        a
    }
}
