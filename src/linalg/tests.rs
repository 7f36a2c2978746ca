//! Tests of the factorizations against known solutions.

use super::*;

/// An n × n tridiagonal matrix with `diagonal`, `upper` (i < j) and `lower` entries, and
/// the right-hand side of the solution x_true.
fn tridiagonal(
    n: usize,
    [lower, diagonal, upper]: [f64; 3],
    x_true: &[f64],
) -> (Pattern, Vec<f64>, Vec<f64>) {
    let groups: Vec<Vec<usize>> = (0..n - 1).map(|i| vec![i, i + 1]).collect();
    let p = Pattern::from_groups(n, &groups);
    let mut vals = vec![0.0; p.nnz()];
    for j in 0..n {
        for q in p.col_ptr[j]..p.col_ptr[j + 1] {
            let i = p.row_idx[q];
            vals[q] = match i.cmp(&j) {
                std::cmp::Ordering::Less => upper,
                std::cmp::Ordering::Equal => diagonal,
                std::cmp::Ordering::Greater => lower,
            };
        }
    }
    let mut b = vec![0.0; n];
    p.mul_add_into(&vals, x_true, &mut b);
    (p, vals, b)
}

#[test]
fn solves_a_nonsymmetric_system() {
    // Unequal off-diagonals.
    let x_true: Vec<f64> = (0..6).map(|i| i as f64 - 2.5).collect();
    let (p, vals, b) = tridiagonal(6, [-2.0, 4.0, 1.0], &x_true);
    let mut sparse = EffectiveLu::Sparse(Box::new(SparseLu::new(&p).unwrap()));
    let mut dense = EffectiveLu::Dense(DenseLu::new(&p));
    let mut banded = EffectiveLu::Banded(BandedLu::new(&p));
    for lu in [&mut sparse, &mut dense, &mut banded] {
        let mut x = b.clone();
        lu.refactor(&vals).unwrap();
        lu.solve_in_place(&mut x);
        for (a, e) in x.iter().zip(&x_true) {
            assert!((a - e).abs() < 1e-13, "{lu:?}: {a} vs {e}");
        }
    }
}

#[test]
fn the_mass_factor_follows_the_structure_and_solves() {
    let x_true = [1.0, -2.0, 3.0, 0.5];
    let (p, vals, b) = tridiagonal(4, [0.0, 2.0, 0.0], &x_true);
    let diagonal = Pattern {
        n: 4,
        col_ptr: (0..=4).collect(),
        row_idx: (0..4).collect(),
    };
    let diagonal_values: Vec<f64> = (0..4)
        .map(|j| {
            vals[(p.col_ptr[j]..p.col_ptr[j + 1])
                .find(|&q| p.row_idx[q] == j)
                .unwrap()]
        })
        .collect();
    let mut mass = MassFactor::new(&diagonal, &diagonal_values).unwrap();
    assert!(matches!(mass, MassFactor::Diagonal(_)));
    let mut x = b.clone();
    mass.solve_in_place(&mut x);
    assert_eq!(x, x_true);
    assert!(MassFactor::new(&diagonal, &[1.0, 0.0, 1.0, 1.0]).is_err());
    let (p, vals, b) = tridiagonal(4, [-1.0, 3.0, -1.0], &x_true);
    let mut mass = MassFactor::new(&p, &vals).unwrap();
    assert!(matches!(mass, MassFactor::Dense(_)));
    let mut x = b;
    mass.solve_in_place(&mut x);
    for (a, e) in x.iter().zip(&x_true) {
        assert!((a - e).abs() < 1e-13, "{a} vs {e}");
    }
}

#[test]
fn dense_and_banded_lu_pivot_and_refuse_a_singular_matrix() {
    // A zero diagonal needs row exchanges (and the band their fill).
    let x_true = [1.0, -2.0, 3.0, 0.5, -1.5, 2.0, 0.25, -0.75]; // even n: not singular
    let (p, mut vals, b) = tridiagonal(8, [1.0, 0.0, 2.0], &x_true);
    let mut banded = EffectiveLu::Banded(BandedLu::new(&p));
    let mut dense = EffectiveLu::Dense(DenseLu::new(&p));
    for lu in [&mut dense, &mut banded] {
        let mut x = b.clone();
        lu.refactor(&vals).unwrap();
        lu.solve_in_place(&mut x);
        for (a, e) in x.iter().zip(&x_true) {
            assert!((a - e).abs() < 1e-13, "{lu:?}: {a} vs {e}");
        }
    }
    vals.iter_mut().for_each(|v| *v = 0.0);
    assert!(dense.refactor(&vals).is_err() && banded.refactor(&vals).is_err());
}

#[test]
fn envelope_cholesky_solves_a_system_of_interleaved_components_and_refuses_an_indefinite_one() {
    // Two tridiagonal systems with their unknowns interleaved (even, odd): grouped by
    // component, each is a band of width one.
    let n = 10;
    let groups: Vec<Vec<usize>> = (0..n - 2).map(|i| vec![i, i + 2]).collect();
    let p = Pattern::from_groups(n, &groups);
    let mut vals = vec![0.0; p.nnz()];
    for j in 0..n {
        for q in p.col_ptr[j]..p.col_ptr[j + 1] {
            vals[q] = if p.row_idx[q] == j {
                3.0 + j as f64
            } else {
                -1.0
            };
        }
    }
    let x_true: Vec<f64> = (0..n).map(|i| (i as f64).cos()).collect();
    let mut b = vec![0.0; n];
    p.mul_add_into(&vals, &x_true, &mut b);
    let mut llt = EnvelopeLlt::new(&p, &vals).unwrap();
    assert_eq!(
        llt.factor.len(),
        2 * n - 2,
        "the envelope of the grouped order"
    );
    llt.solve_in_place(&mut b);
    for (a, e) in b.iter().zip(&x_true) {
        assert!((a - e).abs() < 1e-14, "{a} vs {e}");
    }
    vals.iter_mut().for_each(|v| *v = -*v);
    assert!(EnvelopeLlt::new(&p, &vals).is_err());
}

#[test]
fn cholesky_solves_a_symmetric_positive_definite_system_and_its_clone_does_too() {
    // The 1D Laplacian plus identity: (-1, 3, -1).
    let x_true: Vec<f64> = (0..7).map(|i| (i as f64).sin()).collect();
    let (p, vals, b) = tridiagonal(7, [-1.0, 3.0, -1.0], &x_true);
    let llt = SparseLlt::new(&p, &vals).unwrap();
    for mut solver in [llt.clone(), llt] {
        let mut x = b.clone();
        solver.solve_in_place(&mut x);
        for (a, e) in x.iter().zip(&x_true) {
            assert!((a - e).abs() < 1e-14, "{a} vs {e}");
        }
    }
}
