//! nalgebra's decompositions need concrete dimensions, and the half car comes in two sizes:
//! 2 degrees of freedom (a state of 4, an augmented matrix of 8) and 4 (8, 12). These traits
//! give the generic model code the decompositions it uses, for those sizes.

use nalgebra::{Complex, SMatrix, SVector};

/// The sizes the half car comes in.
pub struct Size;

/// The symmetric eigendecomposition of an N×N matrix: (eigenvalues, eigenvectors as columns).
pub trait SymmetricEigen<const N: usize> {
    /// Eigenvalues and eigenvectors of the symmetric `m`.
    fn symmetric_eigen(m: SMatrix<f64, N, N>) -> (SVector<f64, N>, SMatrix<f64, N, N>);
}

/// The eigenvalues of a real S×S matrix.
pub trait Eigenvalues<const S: usize> {
    /// The complex eigenvalues of `a`.
    fn eigenvalues(a: SMatrix<f64, S, S>) -> Vec<Complex<f64>>;
}

/// The exponential of an A×A matrix.
pub trait Exponential<const A: usize> {
    /// exp(`a`).
    fn exp(a: SMatrix<f64, A, A>) -> SMatrix<f64, A, A>;
}

/// A complex N×N linear solve.
pub trait ComplexSolve<const N: usize> {
    /// x with `a` x = `b`, `None` when `a` is singular.
    fn solve(
        a: SMatrix<Complex<f64>, N, N>,
        b: SVector<Complex<f64>, N>,
    ) -> Option<SVector<Complex<f64>, N>>;
}

macro_rules! sizes {
    ($n:literal, $s:literal, $a:literal) => {
        impl SymmetricEigen<$n> for Size {
            fn symmetric_eigen(
                m: SMatrix<f64, $n, $n>,
            ) -> (SVector<f64, $n>, SMatrix<f64, $n, $n>) {
                let e = m.symmetric_eigen();
                (e.eigenvalues, e.eigenvectors)
            }
        }
        impl Eigenvalues<$s> for Size {
            fn eigenvalues(a: SMatrix<f64, $s, $s>) -> Vec<Complex<f64>> {
                a.complex_eigenvalues().iter().copied().collect()
            }
        }
        impl Exponential<$a> for Size {
            fn exp(a: SMatrix<f64, $a, $a>) -> SMatrix<f64, $a, $a> {
                a.exp()
            }
        }
        impl ComplexSolve<$n> for Size {
            fn solve(
                a: SMatrix<Complex<f64>, $n, $n>,
                b: SVector<Complex<f64>, $n>,
            ) -> Option<SVector<Complex<f64>, $n>> {
                a.lu().solve(&b)
            }
        }
    };
}

sizes!(2, 4, 8);
sizes!(4, 8, 12);
