//! One constant matrix of the plate as the products and combinations use it ([`Term`]): its
//! entries by rows with their positions in the shared pattern, or, when they nearly fill a
//! small block (the reduced model's projected matrices), that dense block by padded columns
//! with an AVX2 build of its product.

use crate::linalg::Pattern;
#[cfg(target_arch = "x86_64")]
use crate::linalg::has_avx2;

/// One constant matrix: its non-zero entries by rows (products gather along a row and write
/// each output once), with their positions in the shared pattern (for combining values).
#[derive(Clone, Debug)]
pub struct Term {
    /// Rows with at least one entry, and where each starts in `col`/`val`/`pos`.
    pub(super) rows: Vec<u32>,
    pub(super) start: Vec<u32>,
    pub(super) col: Vec<u32>,
    pub(super) val: Vec<f64>,
    pub(super) pos: Vec<u32>,
    /// One more than the largest column: the length an input must have.
    pub(super) cols_bound: usize,
    /// The same entries as a dense block, when they nearly fill one or it is small (the
    /// projected matrices of the reduced-order variant): products then run with no index per
    /// entry, where the short sparse rows cost more in loop overhead than in arithmetic.
    pub(super) block: Option<Block>,
}

/// A dense block of a matrix: its values at the rows `rows` and the columns `cols`.
#[derive(Clone, Debug)]
pub(super) struct Block {
    pub(super) rows: Vec<u32>,
    pub(super) cols: Vec<u32>,
    pub(super) values: BlockValues,
}

#[derive(Clone, Debug)]
pub(super) enum BlockValues {
    /// Row-major, `rows.len()` × `cols.len()`: a product is a dot product a row.
    Rows(Vec<f64>),
    /// Column by column, each padded with zeros to [`COLUMN_ROWS`], for a block of at most
    /// that many rows and columns (the projected matrices of a basis of the default size,
    /// 15): a product adds whole columns into sixteen running sums held in registers, with no
    /// sum across a row.
    Columns(Vec<[f64; COLUMN_ROWS]>),
}

/// Largest block column count (the gathered input lives on the stack).
pub(super) const BLOCK_MAX_COLS: usize = 64;
/// Blocks up to this many columns gather into a smaller buffer.
pub(super) const BLOCK_SMALL_COLS: usize = 16;
/// A term is stored as a block when its entries fill at least this fraction of it.
pub(super) const BLOCK_MIN_FILL: f64 = 0.5;
/// Blocks of at most this many rows and columns are kept by columns.
pub(super) const COLUMN_ROWS: usize = 16;

impl Block {
    /// The block of the entries (row, col, value), if they fill enough of it or it fits the
    /// column form.
    pub(super) fn of(rows: &[u32], entries: &[(u32, u32, f64)]) -> Option<Block> {
        let mut cols: Vec<u32> = entries.iter().map(|e| e.1).collect();
        cols.sort_unstable();
        cols.dedup();
        let size = rows.len() * cols.len();
        // A block that fits the column form is taken however sparse: its products cost
        // less than the sparse rows' loop overhead.
        let by_columns = rows.len() <= COLUMN_ROWS && cols.len() <= COLUMN_ROWS;
        if cols.is_empty()
            || cols.len() > BLOCK_MAX_COLS
            || (!by_columns && (entries.len() as f64) < BLOCK_MIN_FILL * size as f64)
        {
            return None;
        }
        let mut val = vec![0.0; size];
        for &(r, c, v) in entries {
            let i = rows.binary_search(&r).expect("a row of the term");
            let j = cols.binary_search(&c).expect("a column of the term");
            val[i * cols.len() + j] = v;
        }
        let values = if by_columns {
            let n = cols.len();
            let column =
                |j| std::array::from_fn(|i| if i < rows.len() { val[i * n + j] } else { 0.0 });
            BlockValues::Columns((0..n).map(column).collect())
        } else {
            BlockValues::Rows(val)
        };
        Some(Block {
            rows: rows.to_vec(),
            cols,
            values,
        })
    }

    #[inline(always)]
    pub(super) fn row_dots(&self, g: impl Fn(usize) -> f64, mut f: impl FnMut(usize, f64)) {
        let val = match &self.values {
            BlockValues::Columns(columns) => {
                // The same gather as row_dots_in's, written out: a shared helper returning
                // the array keeps a copy of it (docs/DECISIONS.md).
                let mut x = [0.0; COLUMN_ROWS];
                for (xj, &c) in x.iter_mut().zip(&self.cols) {
                    *xj = g(c as usize);
                }
                for (&r, s) in self.rows.iter().zip(columns_times(columns, &x)) {
                    f(r as usize, s);
                }
                return;
            }
            BlockValues::Rows(val) => val,
        };
        // The gathered input no longer than needed: zeroing 64 entries is a memset call,
        // a large part of a small block's product.
        if self.cols.len() <= BLOCK_SMALL_COLS {
            self.row_dots_in::<BLOCK_SMALL_COLS>(val, g, f)
        } else {
            self.row_dots_in::<BLOCK_MAX_COLS>(val, g, f)
        }
    }

    #[inline(always)]
    pub(super) fn row_dots_in<const N: usize>(
        &self,
        val: &[f64],
        g: impl Fn(usize) -> f64,
        mut f: impl FnMut(usize, f64),
    ) {
        let n = self.cols.len();
        let mut x = [0.0; N];
        for (xj, &c) in x.iter_mut().zip(&self.cols) {
            *xj = g(c as usize);
        }
        let x = &x[..n];
        for (row, &r) in val.chunks_exact(n).zip(&self.rows) {
            let mut acc = [0.0; 2];
            let (v2, x2) = (row.chunks_exact(2), x.chunks_exact(2));
            let tail = v2
                .remainder()
                .iter()
                .zip(x2.remainder())
                .map(|(v, x)| v * x)
                .sum::<f64>();
            for (v, x) in v2.zip(x2) {
                acc[0] += v[0] * x[0];
                acc[1] += v[1] * x[1];
            }
            f(r as usize, acc[0] + acc[1] + tail);
        }
    }
}

/// Σⱼ xⱼ columnⱼ over the columns given (x's further entries unused).
fn columns_times(columns: &[[f64; COLUMN_ROWS]], x: &[f64; COLUMN_ROWS]) -> [f64; COLUMN_ROWS] {
    #[cfg(target_arch = "x86_64")]
    if has_avx2() {
        // SAFETY: the CPU has AVX2.
        #[allow(unsafe_code)]
        return unsafe { columns_times_avx2(columns, x) };
    }
    columns_times_in(columns, x)
}

/// [`columns_times`] compiled for AVX2: four lanes an operation instead of two, the same
/// multiplications and additions in the same order, so the same bits (see
/// `solver::linear::has_avx2`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn columns_times_avx2(
    columns: &[[f64; COLUMN_ROWS]],
    x: &[f64; COLUMN_ROWS],
) -> [f64; COLUMN_ROWS] {
    columns_times_in(columns, x)
}

#[inline(always)]
fn columns_times_in(columns: &[[f64; COLUMN_ROWS]], x: &[f64; COLUMN_ROWS]) -> [f64; COLUMN_ROWS] {
    let mut sums = [0.0; COLUMN_ROWS];
    for (column, &xj) in columns.iter().zip(x) {
        for (s, a) in sums.iter_mut().zip(column) {
            *s += a * xj;
        }
    }
    sums
}

impl Term {
    pub(super) fn new(pattern: &Pattern, values: &[f64]) -> Self {
        let mut entries: Vec<(u32, u32, u32)> = Vec::new(); // (row, col, position)
        for j in 0..pattern.n {
            for p in pattern.col_ptr[j]..pattern.col_ptr[j + 1] {
                if values[p] != 0.0 {
                    entries.push((pattern.row_idx[p] as u32, j as u32, p as u32));
                }
            }
        }
        entries.sort_unstable();
        let mut t = Term {
            rows: Vec::new(),
            start: Vec::new(),
            col: Vec::with_capacity(entries.len()),
            val: Vec::with_capacity(entries.len()),
            pos: Vec::with_capacity(entries.len()),
            cols_bound: entries.iter().map(|e| e.1 as usize + 1).max().unwrap_or(0),
            block: None,
        };
        for (k, &(r, c, p)) in entries.iter().enumerate() {
            if t.rows.last() != Some(&r) {
                t.rows.push(r);
                t.start.push(k as u32);
            }
            t.col.push(c);
            t.val.push(values[p as usize]);
            t.pos.push(p);
        }
        t.start.push(entries.len() as u32);
        let by_row: Vec<(u32, u32, f64)> = entries
            .iter()
            .map(|&(r, c, p)| (r, c, values[p as usize]))
            .collect();
        t.block = Block::of(&t.rows, &by_row);
        t
    }

    /// out[pattern position] += s · value.
    pub(super) fn add_scaled_into(&self, s: f64, out: &mut [f64]) {
        for (&p, &v) in self.pos.iter().zip(&self.val) {
            out[p as usize] += s * v;
        }
    }

    /// For each row r: f(r, Σ value · x[col]). Four partial sums per row, so the additions
    /// do not wait on each other.
    #[inline(always)]
    pub(super) fn row_dots(&self, x: &[f64], mut f: impl FnMut(usize, f64)) {
        if let Some(block) = &self.block {
            return block.row_dots(|c| x[c], f);
        }
        assert!(x.len() >= self.cols_bound, "a product's input is too short");
        // The gather without a bounds check an entry (the checks are a large share of a
        // product's instructions).
        // SAFETY: every column is below `cols_bound`, so within x (asserted above).
        #[allow(unsafe_code)]
        let g = |c: u32| unsafe { *x.get_unchecked(c as usize) };
        let (mut col, mut val) = (&self.col[..], &self.val[..]);
        for (w, &r) in self.start.windows(2).zip(&self.rows) {
            let len = (w[1] - w[0]) as usize;
            let (cols, rest) = col.split_at(len);
            col = rest;
            let (vals, rest) = val.split_at(len);
            val = rest;
            let mut acc = [0.0; 4];
            let (c4, v4) = (cols.chunks_exact(4), vals.chunks_exact(4));
            let (cr, vr) = (c4.remainder(), v4.remainder());
            for (c, v) in c4.zip(v4) {
                for l in 0..4 {
                    acc[l] += v[l] * g(c[l]);
                }
            }
            for (l, (&c, &v)) in cr.iter().zip(vr).enumerate() {
                acc[l] += v * g(c);
            }
            f(r as usize, (acc[0] + acc[1]) + (acc[2] + acc[3]));
        }
    }

    /// xᵀ A x.
    pub(super) fn quadratic_form(&self, x: &[f64]) -> f64 {
        let mut sum = 0.0;
        self.row_dots(x, |r, ax| sum += x[r] * ax);
        sum
    }

    /// y += s · A x.
    pub(super) fn mul_add_into(&self, s: f64, x: &[f64], y: &mut [f64]) {
        self.row_dots(x, |r, ax| y[r] += s * ax);
    }

    /// y += A (Σₖ sₖ xₖ): the combination z = Σₖ sₖ xₖ first (K n products, into `z`), then
    /// one product with A, so each entry costs one multiply-add however many operators share
    /// the term (combining per entry would cost K).
    pub(super) fn mul_add_sum_into<const K: usize>(
        &self,
        s: [f64; K],
        x: [&[f64]; K],
        y: &mut [f64],
        z: &mut [f64],
    ) {
        let combined = |c: usize| (0..K).map(|k| s[k] * x[k][c]).sum::<f64>();
        if let Some(block) = &self.block {
            // The block gathers its columns once: combine there.
            return block.row_dots(combined, |r, ax| y[r] += ax);
        }
        for (c, zc) in z.iter_mut().enumerate() {
            *zc = combined(c);
        }
        self.row_dots(z, |r, ax| y[r] += ax);
    }
}
