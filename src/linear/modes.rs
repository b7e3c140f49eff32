//! Natural frequencies, mode shapes, oscillation centres and damped modes.

use super::model::Matrices;
use crate::vehicle::Vehicle;
use nalgebra::{Complex, Matrix2, Vector2};
use serde::Serialize;
use std::f64::consts::TAU;

/// Bounce or pitch, by Gillespie's rule: a mode whose oscillation centre lies outside the
/// wheelbase is bounce, inside is pitch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ModeKind {
    /// Centre outside the wheelbase.
    Bounce,
    /// Centre inside the wheelbase.
    Pitch,
}

/// One vibration mode of the half car.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Mode {
    /// Bounce or pitch.
    pub kind: ModeKind,
    /// Undamped natural frequency, Hz.
    pub frequency_hz: f64,
    /// Damped natural frequency of the paired damped mode, Hz (0 when overdamped).
    pub damped_frequency_hz: f64,
    /// Modal damping ratio of the paired damped mode, −Re λ / |λ|.
    pub damping_ratio: f64,
    /// Y/Θ of the undamped mode shape, m (= −`node_x_m`); ±∞ for pure heave.
    pub amplitude_ratio_m: f64,
    /// Oscillation centre, m forward of the CG (negative = behind), where y + xθ = 0.
    pub node_x_m: f64,
    /// Undamped natural circular frequency, rad/s.
    pub omega_rad_s: f64,
    /// Mode shape (Y, Θ), normalized to unit modal mass (vᵀ M v = 1).
    #[serde(skip)]
    pub shape: Vector2<f64>,
}

/// Undamped generalized eigenproblem K v = ω² M v, solved through the symmetric matrix
/// M^{-1/2} K M^{-1/2}. Returns (ω² ascending, M-normalized shapes as columns).
pub fn undamped_eigen(m: &Matrices) -> (Vector2<f64>, Matrix2<f64>) {
    let m_half_inv = Matrix2::new(
        1.0 / m.mass[(0, 0)].sqrt(),
        0.0,
        0.0,
        1.0 / m.mass[(1, 1)].sqrt(),
    );
    let sym = m_half_inv * m.stiffness * m_half_inv;
    let sym = (sym + sym.transpose()) * 0.5;
    let eig = sym.symmetric_eigen();
    let mut order = [0usize, 1];
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let values = Vector2::new(eig.eigenvalues[order[0]], eig.eigenvalues[order[1]]);
    let mut shapes = Matrix2::zeros();
    for (col, &i) in order.iter().enumerate() {
        let mut v = m_half_inv * eig.eigenvectors.column(i);
        // Sign convention: positive pitch component (or heave when pitch is zero).
        let lead = if v[1].abs() > 1e-12 { v[1] } else { v[0] };
        if lead < 0.0 {
            v = -v;
        }
        shapes.set_column(col, &v);
    }
    (values, shapes)
}

/// A damped mode: one eigenvalue λ of the state matrix with Im λ >= 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedMode {
    /// The eigenvalue, 1/s.
    pub eigenvalue: Complex<f64>,
    /// Displacement part (Y, Θ) of its eigenvector.
    pub shape: Vector2<Complex<f64>>,
}

impl DampedMode {
    /// |λ|, rad/s.
    pub fn natural_rad_s(&self) -> f64 {
        self.eigenvalue.norm()
    }
    /// −Re λ / |λ|.
    pub fn damping_ratio(&self) -> f64 {
        -self.eigenvalue.re / self.eigenvalue.norm()
    }
    /// Im λ / 2π, Hz.
    pub fn damped_frequency_hz(&self) -> f64 {
        self.eigenvalue.im / TAU
    }
}

/// Roots of det(λ²M + λC + K) = 0, the damped modes, one per conjugate pair (Im λ >= 0),
/// sorted by |λ|. Overdamped pairs give two real roots; both are returned.
pub fn damped_modes(m: &Matrices) -> Vec<DampedMode> {
    let eigenvalues = m.state_matrix().complex_eigenvalues();
    let mut modes: Vec<DampedMode> = eigenvalues
        .iter()
        .filter(|l| l.im >= -1e-12)
        .map(|&l| {
            let lam = Complex::new(l.re, l.im.max(0.0));
            let q = |i: usize, j: usize| {
                lam * lam * m.mass[(i, j)] + lam * m.damping[(i, j)] + m.stiffness[(i, j)]
            };
            // Null vector of the singular 2×2 pencil Q(λ) = λ²M + λC + K, from its row of
            // larger norm (a, b): (−b, a). The other row is (numerically) parallel to it.
            let row0 = (q(0, 0), q(0, 1));
            let row1 = (q(1, 0), q(1, 1));
            let (a, b) = if row0.0.norm() + row0.1.norm() >= row1.0.norm() + row1.1.norm() {
                row0
            } else {
                row1
            };
            let shape = Vector2::new(-b, a);
            DampedMode {
                eigenvalue: lam,
                shape,
            }
        })
        .collect();
    // A real conjugate pair appears twice when Im λ is exactly zero for one of a complex
    // pair; keep the distinct ones.
    modes.sort_by(|a, b| a.natural_rad_s().total_cmp(&b.natural_rad_s()));
    modes
}

/// Modal assurance criterion of a real and a complex shape, 0..1.
fn mac(real: &Vector2<f64>, complex: &Vector2<Complex<f64>>) -> f64 {
    let dot = complex[0] * real[0] + complex[1] * real[1];
    let nr = real.norm_squared();
    let nc = complex[0].norm_sqr() + complex[1].norm_sqr();
    dot.norm_sqr() / (nr * nc)
}

/// The two modes of the vehicle, sorted by undamped frequency, each paired with the damped
/// mode whose shape it resembles most (modal assurance criterion).
pub fn modes(v: &Vehicle) -> Vec<Mode> {
    let m = Matrices::new(v);
    let (omega2, shapes) = undamped_eigen(&m);
    let damped: Vec<DampedMode> = damped_modes(&m)
        .into_iter()
        .filter(|d| d.eigenvalue.im > 0.0)
        .collect();
    let (lf, lr) = (v.front.cg_distance_m, v.rear.cg_distance_m);
    let shape_cols: [Vector2<f64>; 2] = [shapes.column(0).into(), shapes.column(1).into()];
    // Pair undamped mode i with damped mode p[i] maximizing total MAC.
    let pairing: [Option<usize>; 2] = match damped.len() {
        0 => [None, None],
        1 => {
            let first =
                mac(&shape_cols[0], &damped[0].shape) >= mac(&shape_cols[1], &damped[0].shape);
            if first {
                [Some(0), None]
            } else {
                [None, Some(0)]
            }
        }
        _ => {
            let straight =
                mac(&shape_cols[0], &damped[0].shape) + mac(&shape_cols[1], &damped[1].shape);
            let crossed =
                mac(&shape_cols[0], &damped[1].shape) + mac(&shape_cols[1], &damped[0].shape);
            if straight >= crossed {
                [Some(0), Some(1)]
            } else {
                [Some(1), Some(0)]
            }
        }
    };
    (0..2)
        .map(|i| {
            let shape = shape_cols[i];
            let amplitude_ratio_m = shape[0] / shape[1];
            let node_x_m = -amplitude_ratio_m;
            let kind = if node_x_m > lf || node_x_m < -lr || !node_x_m.is_finite() {
                ModeKind::Bounce
            } else {
                ModeKind::Pitch
            };
            let omega = omega2[i].max(0.0).sqrt();
            let (damped_frequency_hz, damping_ratio) = match pairing[i] {
                Some(j) => (damped[j].damped_frequency_hz(), damped[j].damping_ratio()),
                None => (0.0, 1.0),
            };
            Mode {
                kind,
                frequency_hz: omega / TAU,
                damped_frequency_hz,
                damping_ratio,
                amplitude_ratio_m,
                node_x_m,
                omega_rad_s: omega,
                shape,
            }
        })
        .collect()
}
