//! Natural frequencies, mode shapes, oscillation centres and damped modes, for the 2-DOF and
//! the 4-DOF car alike.

use super::dims::{Eigenvalues, Size, SymmetricEigen, MAX_EIGEN_ITERATIONS};
use super::model::{HalfCarMatrices, Matrices, Matrices4};
use super::LinearError;
use crate::vehicle::Vehicle;
use nalgebra::{Complex, SMatrix, SVector};
use serde::Serialize;
use std::f64::consts::TAU;

/// What moves in a mode. Body modes are bounce or pitch by Gillespie's rule: a mode whose
/// oscillation centre lies outside the wheelbase is bounce, inside is pitch. A 4-DOF car's
/// other two modes are wheel hop, named by the wheel that holds most of the kinetic energy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeKind {
    /// Body mode, centre outside the wheelbase.
    Bounce,
    /// Body mode, centre inside the wheelbase.
    Pitch,
    /// The front unsprung mass on its tyre.
    FrontWheelHop,
    /// The rear unsprung mass on its tyre.
    RearWheelHop,
}

impl ModeKind {
    /// `bounce`, `pitch`, `front_wheel_hop` or `rear_wheel_hop`, as in JSON.
    pub fn name(self) -> &'static str {
        match self {
            ModeKind::Bounce => "bounce",
            ModeKind::Pitch => "pitch",
            ModeKind::FrontWheelHop => "front_wheel_hop",
            ModeKind::RearWheelHop => "rear_wheel_hop",
        }
    }

    /// Whether the body moves in it (bounce or pitch).
    pub fn is_body(self) -> bool {
        matches!(self, ModeKind::Bounce | ModeKind::Pitch)
    }
}

/// One vibration mode of the half car.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Bounce, pitch or wheel hop.
    pub kind: ModeKind,
    /// Undamped natural frequency, Hz.
    pub frequency_hz: f64,
    /// Damped natural frequency of the paired damped mode, Hz (0 when overdamped).
    pub damped_frequency_hz: f64,
    /// Modal damping ratio of the paired damped mode, −Re λ / |λ|.
    pub damping_ratio: f64,
    /// Y/Θ of the undamped mode shape, m (= −`node_x_m`); ±∞ for pure heave.
    pub amplitude_ratio_m: f64,
    /// Oscillation centre of the body, m forward of the CG (negative = behind), where
    /// y + xθ = 0.
    pub node_x_m: f64,
    /// Undamped natural circular frequency, rad/s.
    pub omega_rad_s: f64,
    /// Mode shape: (Y, Θ) or (Y, Θ, Y_f, Y_r), normalized to unit modal mass (vᵀ M v = 1).
    #[serde(skip)]
    pub shape: Vec<f64>,
    /// Share of the mode's kinetic energy in the body, the front and the rear unsprung mass
    /// (sums to 1; the wheels' shares are 0 for the 2-DOF car).
    #[serde(skip)]
    pub energy_share: [f64; 3],
}

/// Undamped generalized eigenproblem K v = ω² M v, solved through the symmetric matrix
/// M^{-1/2} K M^{-1/2}. Returns (ω² ascending, M-normalized shapes as columns).
pub fn undamped_eigen<const N: usize>(
    m: &HalfCarMatrices<N>,
) -> Result<(SVector<f64, N>, SMatrix<f64, N, N>), LinearError>
where
    Size: SymmetricEigen<N>,
{
    let m_half_inv: SMatrix<f64, N, N> = SMatrix::from_fn(|i, j| {
        if i == j {
            1.0 / m.mass[(i, i)].sqrt()
        } else {
            0.0
        }
    });
    let sym = m_half_inv * m.stiffness * m_half_inv;
    let sym = (sym + sym.transpose()) * 0.5;
    let (eigenvalues, eigenvectors) = Size::symmetric_eigen(sym).ok_or(LinearError::Eigen {
        what: "undamped modes",
    })?;
    let mut order: [usize; N] = std::array::from_fn(|i| i);
    order.sort_by(|&a, &b| eigenvalues[a].total_cmp(&eigenvalues[b]));
    let values = SVector::from_fn(|i, _| eigenvalues[order[i]]);
    let mut shapes = SMatrix::<f64, N, N>::zeros();
    for (col, &i) in order.iter().enumerate() {
        let mut v = m_half_inv * eigenvectors.column(i);
        if lead(&v) < 0.0 {
            v = -v;
        }
        shapes.set_column(col, &v);
    }
    Ok((values, shapes))
}

/// The component whose sign fixes a shape's sign: the pitch (or the heave when the pitch is
/// zero); for a shape the wheels dominate, the larger wheel's.
fn lead<const N: usize>(v: &SVector<f64, N>) -> f64 {
    let body = if v[1].abs() > 1e-12 { v[1] } else { v[0] };
    if N == 4 {
        let wheel = if v[2].abs() >= v[3].abs() { v[2] } else { v[3] };
        if wheel.abs() > body.abs().max(v[0].abs()) {
            return wheel;
        }
    }
    body
}

/// A damped mode: one eigenvalue λ of the state matrix with Im λ >= 0.
#[derive(Debug, Clone, PartialEq)]
pub struct DampedMode {
    /// The eigenvalue, 1/s.
    pub eigenvalue: Complex<f64>,
    /// Displacement part of its eigenvector: (Y, Θ) or (Y, Θ, Y_f, Y_r).
    pub shape: Vec<Complex<f64>>,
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

/// Q(λ) = λ²M + λC + K, the pencil whose null vector is a damped mode's shape.
fn pencil<const N: usize>(
    m: &HalfCarMatrices<N>,
    lam: Complex<f64>,
) -> SMatrix<Complex<f64>, N, N> {
    SMatrix::from_fn(|i, j| {
        lam * lam * m.mass[(i, j)] + lam * m.damping[(i, j)] + m.stiffness[(i, j)]
    })
}

/// The null vector of the singular pencil Q(λ). For 2×2, from its row of larger norm (a, b):
/// (−b, a); larger, the right singular vector of its smallest singular value, `None` if the
/// SVD does not converge: bounded like the other solvers (an unbounded one spun for ever on
/// a 3.4e-241 kg wheel).
fn null_vector<const N: usize>(q: &SMatrix<Complex<f64>, N, N>) -> Option<Vec<Complex<f64>>> {
    if N == 2 {
        let row_norm = |r: usize| q[(r, 0)].norm() + q[(r, 1)].norm();
        let r = if row_norm(0) >= row_norm(1) { 0 } else { 1 };
        return Some(vec![-q[(r, 1)], q[(r, 0)]]);
    }
    if !q.iter().all(|c| c.re.is_finite() && c.im.is_finite()) {
        return None;
    }
    let q = nalgebra::DMatrix::from_fn(N, N, |i, j| q[(i, j)]);
    let svd = q.try_svd(false, true, f64::EPSILON, MAX_EIGEN_ITERATIONS)?;
    let v_t = svd.v_t?;
    let k = (0..N)
        .min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]))
        .unwrap_or(0);
    Some((0..N).map(|j| v_t[(k, j)].conj()).collect())
}

/// Roots of det(λ²M + λC + K) = 0, the damped modes, one per conjugate pair (Im λ >= 0),
/// sorted by |λ|. Overdamped pairs give two real roots; both are returned.
pub fn damped_modes_of<const N: usize, const S: usize>(
    m: &HalfCarMatrices<N>,
) -> Result<Vec<DampedMode>, LinearError>
where
    Size: Eigenvalues<S>,
{
    let eigenvalues = Size::eigenvalues(m.state_matrix_of::<S>()).ok_or(LinearError::Eigen {
        what: "damped modes",
    })?;
    let mut modes: Vec<DampedMode> = eigenvalues
        .iter()
        .filter(|l| l.im >= -1e-12)
        .map(|&l| {
            let lam = Complex::new(l.re, l.im.max(0.0));
            let shape = null_vector(&pencil(m, lam)).ok_or(LinearError::Eigen {
                what: "damped modes",
            })?;
            Ok(DampedMode {
                eigenvalue: lam,
                shape,
            })
        })
        .collect::<Result<_, LinearError>>()?;
    modes.sort_by(|a, b| a.natural_rad_s().total_cmp(&b.natural_rad_s()));
    Ok(modes)
}

/// The damped modes of the paper's 2-DOF car.
pub fn damped_modes(m: &Matrices) -> Result<Vec<DampedMode>, LinearError> {
    damped_modes_of::<2, 4>(m)
}

/// Modal assurance criterion of a real and a complex shape, 0..1.
fn mac(real: &[f64], complex: &[Complex<f64>]) -> f64 {
    let dot = real
        .iter()
        .zip(complex)
        .fold(Complex::new(0.0, 0.0), |acc, (r, c)| acc + c * *r);
    let nr: f64 = real.iter().map(|r| r * r).sum();
    let nc: f64 = complex.iter().map(|c| c.norm_sqr()).sum();
    dot.norm_sqr() / (nr * nc)
}

/// For each undamped shape, the damped mode paired with it (or none), maximizing the total
/// MAC over all one-to-one pairings; ties keep the earlier pairing.
fn pair(shapes: &[Vec<f64>], damped: &[DampedMode]) -> Vec<Option<usize>> {
    let n = shapes.len();
    let mut best: (f64, Vec<Option<usize>>) = (f64::NEG_INFINITY, vec![None; n]);
    let mut assign = vec![None; n];
    fn go(
        d: usize,
        shapes: &[Vec<f64>],
        damped: &[DampedMode],
        assign: &mut Vec<Option<usize>>,
        best: &mut (f64, Vec<Option<usize>>),
    ) {
        if d == damped.len() {
            let total = (0..damped.len()).fold(0.0, |acc, j| {
                let i = assign.iter().position(|a| *a == Some(j)).expect("assigned");
                acc + mac(&shapes[i], &damped[j].shape)
            });
            if total > best.0 {
                *best = (total, assign.clone());
            }
            return;
        }
        for i in 0..shapes.len() {
            if assign[i].is_none() {
                assign[i] = Some(d);
                go(d + 1, shapes, damped, assign, best);
                assign[i] = None;
            }
        }
    }
    if damped.len() <= n {
        go(0, shapes, damped, &mut assign, &mut best);
    }
    best.1
}

/// Kinetic-energy shares (body, front wheel, rear wheel) of an M-normalized shape.
fn energy_share<const N: usize>(m: &HalfCarMatrices<N>, v: &[f64]) -> [f64; 3] {
    let e: Vec<f64> = (0..N).map(|i| m.mass[(i, i)] * v[i] * v[i]).collect();
    let total: f64 = e.iter().sum();
    if N == 4 {
        [(e[0] + e[1]) / total, e[2] / total, e[3] / total]
    } else {
        [1.0, 0.0, 0.0]
    }
}

/// The modes of a car given its matrices: sorted by undamped frequency, each paired with the
/// damped mode whose shape it resembles most.
fn modes_of<const N: usize, const S: usize>(
    m: &HalfCarMatrices<N>,
    v: &Vehicle,
) -> Result<Vec<Mode>, LinearError>
where
    Size: SymmetricEigen<N> + Eigenvalues<S>,
{
    let (omega2, shapes) = undamped_eigen(m)?;
    let damped: Vec<DampedMode> = damped_modes_of::<N, S>(m)?
        .into_iter()
        .filter(|d| d.eigenvalue.im > 0.0)
        .collect();
    let cols: Vec<Vec<f64>> = (0..N)
        .map(|i| shapes.column(i).iter().copied().collect())
        .collect();
    let pairing = pair(&cols, &damped);
    let (lf, lr) = (v.front.cg_distance_m, v.rear.cg_distance_m);
    Ok((0..N)
        .map(|i| {
            let shape = cols[i].clone();
            let amplitude_ratio_m = shape[0] / shape[1];
            let node_x_m = -amplitude_ratio_m;
            let share = energy_share(m, &shape);
            let kind = if share[0] < share[1].max(share[2]) {
                if share[1] >= share[2] {
                    ModeKind::FrontWheelHop
                } else {
                    ModeKind::RearWheelHop
                }
            } else if node_x_m > lf || node_x_m < -lr || !node_x_m.is_finite() {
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
                energy_share: share,
            }
        })
        .collect())
}

/// The modes of the vehicle (two for the paper's car, four with tyres), sorted by undamped
/// frequency, each paired with the damped mode whose shape it resembles most (modal
/// assurance criterion).
///
/// ```
/// use halfcar::linear::{modes, ModeKind};
///
/// // The paper's car (Matos et al., Table 1): pitch at 2.023 Hz, bounce at 2.765 Hz.
/// let scene = halfcar::Scene::load("scenes/baja-paper.toml")?;
/// let m = modes(scene.vehicle())?;
/// assert_eq!((m[0].kind, m[1].kind), (ModeKind::Pitch, ModeKind::Bounce));
/// assert!((m[0].frequency_hz - 2.023).abs() < 5e-4);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn modes(v: &Vehicle) -> Result<Vec<Mode>, LinearError> {
    match Matrices4::new(v) {
        Some(m4) => modes_of::<4, 8>(&m4, v),
        None => modes_of::<2, 4>(&Matrices::new(v), v),
    }
}
