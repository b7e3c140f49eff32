//! nalgebra's decompositions need concrete dimensions, and the half car comes in two sizes:
//! 2 degrees of freedom (a state of 4, an augmented matrix of 8) and 4 (8, 12). These traits
//! give the generic model code the decompositions it uses, for those sizes.

use nalgebra::{Complex, SMatrix, SVector};

/// The sizes the half car comes in.
pub struct Size;

/// Most iterations of an eigenvalue solver: it converges in tens for a half car; past this it
/// has failed (a matrix no vehicle has), and says so instead of spinning.
pub(super) const MAX_EIGEN_ITERATIONS: usize = 10_000;

/// Largest norm of a matrix handed to the exponential: scaling and squaring takes log2 of it
/// in squarings, and a vehicle's A·h is far below this.
const MAX_EXP_NORM: f64 = 1e12;

/// The symmetric eigendecomposition of an N×N matrix: (eigenvalues, eigenvectors as columns),
/// `None` if the solver does not converge.
pub trait SymmetricEigen<const N: usize> {
    /// Eigenvalues and eigenvectors of the symmetric `m`.
    fn symmetric_eigen(m: SMatrix<f64, N, N>) -> Option<(SVector<f64, N>, SMatrix<f64, N, N>)>;
}

/// The eigenvalues of a real S×S matrix, `None` if the solver does not converge.
pub trait Eigenvalues<const S: usize> {
    /// The complex eigenvalues of `a`.
    fn eigenvalues(a: SMatrix<f64, S, S>) -> Option<Vec<Complex<f64>>>;
}

/// The exponential of an A×A matrix, `None` for a matrix that is not finite or too large.
pub trait Exponential<const A: usize> {
    /// exp(`a`).
    fn exp(a: SMatrix<f64, A, A>) -> Option<SMatrix<f64, A, A>>;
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
            ) -> Option<(SVector<f64, $n>, SMatrix<f64, $n, $n>)> {
                if !m.iter().all(|v| v.is_finite()) {
                    return None;
                }
                let e = m.try_symmetric_eigen(f64::EPSILON, MAX_EIGEN_ITERATIONS)?;
                Some((e.eigenvalues, e.eigenvectors))
            }
        }
        impl Eigenvalues<$s> for Size {
            fn eigenvalues(a: SMatrix<f64, $s, $s>) -> Option<Vec<Complex<f64>>> {
                if !a.iter().all(|v| v.is_finite()) {
                    return None;
                }
                let schur = a.try_schur(f64::EPSILON, MAX_EIGEN_ITERATIONS)?;
                Some(schur.complex_eigenvalues().iter().copied().collect())
            }
        }
        impl Exponential<$a> for Size {
            fn exp(a: SMatrix<f64, $a, $a>) -> Option<SMatrix<f64, $a, $a>> {
                let norm = a.norm();
                (norm.is_finite() && norm <= MAX_EXP_NORM)
                    .then(|| a.exp())
                    .filter(|e| e.iter().all(|v| v.is_finite()))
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
