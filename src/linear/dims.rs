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
/// in squarings, and a vehicle's A·h, balanced ([`balance`]), is far below this.
const MAX_EXP_NORM: f64 = 1e12;

/// Most sweeps of [`balance`]: it settles in a few; past this it stops where it is.
const MAX_BALANCE_SWEEPS: usize = 100;

/// A diagonal similarity D⁻¹·a·D that evens each row's and column's norm (Parlett & Reinsch
/// 1969, LAPACK's `gebal`), with D of powers of 2 so that it is exact in floating point: the
/// balanced matrix and D's diagonal. The state matrix mixes units (1/s² beside 1/s, inputs in
/// m beside m/s), so its norm can be far above its fastest rate: a 1 mg body on 1e9 N/m
/// springs at a 1 s step has ‖A·h‖ ~ 1e15 (k·h/m) but a rate·h of ~3e7 (√(k/m)·h).
fn balance<const A: usize>(mut a: SMatrix<f64, A, A>) -> (SMatrix<f64, A, A>, [f64; A]) {
    let mut d = [1.0; A];
    for _ in 0..MAX_BALANCE_SWEEPS {
        let mut changed = false;
        for i in 0..A {
            let (mut c, mut r) = (0.0, 0.0);
            for j in (0..A).filter(|&j| j != i) {
                c += a[(j, i)].abs();
                r += a[(i, j)].abs();
            }
            if c == 0.0 || r == 0.0 || !(c + r).is_finite() {
                continue;
            }
            let (mut f, mut c2, mut r2) = (1.0, c, r);
            while c2 < r2 / 2.0 {
                (f, c2, r2) = (f * 2.0, c2 * 2.0, r2 / 2.0);
            }
            while c2 >= r2 * 2.0 {
                (f, c2, r2) = (f / 2.0, c2 / 2.0, r2 * 2.0);
            }
            if c2 + r2 < 0.95 * (c + r) {
                changed = true;
                d[i] *= f;
                for j in 0..A {
                    a[(i, j)] /= f;
                    a[(j, i)] *= f;
                }
            }
        }
        if !changed {
            break;
        }
    }
    (a, d)
}

/// D·e·D⁻¹: exp(a) from e = exp(D⁻¹·a·D), the exponential of its balanced form ([`balance`]).
fn unbalance<const A: usize>(e: SMatrix<f64, A, A>, d: &[f64; A]) -> SMatrix<f64, A, A> {
    SMatrix::from_fn(|i, j| d[i] * e[(i, j)] / d[j])
}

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
                // Balanced where that lowers the norm (eigenvalues are unchanged by it): the
                // solver's error is a fraction of the norm, so a 1 mg wheel's 1e15 /s² once
                // put the body's damped modes 0.14 % off.
                let (b, _) = balance(a);
                let a = if b.norm() < a.norm() { b } else { a };
                let schur = a.try_schur(f64::EPSILON, MAX_EIGEN_ITERATIONS)?;
                Some(schur.complex_eigenvalues().iter().copied().collect())
            }
        }
        impl Exponential<$a> for Size {
            fn exp(a: SMatrix<f64, $a, $a>) -> Option<SMatrix<f64, $a, $a>> {
                if !a.iter().all(|v| v.is_finite()) {
                    return None;
                }
                // Balanced where that lowers the norm, with which the squarings' rounding
                // grows: a body of 3e-5 kg·m² pitch inertia came out 1 % off unbalanced.
                let (b, d) = balance(a);
                let (plain, balanced) = (a.norm(), b.norm());
                let e = if balanced < plain {
                    (balanced <= MAX_EXP_NORM).then(|| unbalance(b.exp(), &d))
                } else {
                    (plain <= MAX_EXP_NORM).then(|| a.exp())
                };
                e.filter(|e| e.iter().all(|v| v.is_finite()))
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A free oscillator, x'' = −ω²x, at ω² = 1e16 /s² and h = 1 ms: ‖A·h‖ = 1e13 is over
    /// [`MAX_EXP_NORM`], its balanced form (ω·h = 1e5) is not, and exp(A·h) is the rotation
    /// [[cos ωh, sin ωh / ω], [−ω sin ωh, cos ωh]].
    #[test]
    fn a_stiff_oscillator_is_exponentiated_through_its_balanced_form() {
        let (w, h) = (1e8, 1e-3);
        let mut a = SMatrix::<f64, 8, 8>::zeros();
        a[(0, 1)] = h;
        a[(1, 0)] = -w * w * h;
        assert!(a.norm() > MAX_EXP_NORM);
        let e = <Size as Exponential<8>>::exp(a).expect("the balanced form is exponentiated");
        let (c, s) = ((w * h).cos(), (w * h).sin());
        // The squarings (17 for ω·h = 1e5) lose about ω·h·ε of the phase.
        let close = |got: f64, want: f64, scale: f64| (got - want).abs() <= 1e-8 * scale;
        assert!(close(e[(0, 0)], c, 1.0), "{} vs {c}", e[(0, 0)]);
        assert!(
            close(e[(0, 1)], s / w, 1.0 / w),
            "{} vs {}",
            e[(0, 1)],
            s / w
        );
        assert!(close(e[(1, 0)], -w * s, w), "{} vs {}", e[(1, 0)], -w * s);
        assert!(close(e[(1, 1)], c, 1.0));
        assert_eq!(e[(2, 2)], 1.0, "the rest is exp(0) = I");
    }
}
