//! Vehicle parameters and the values derived from them: static axle loads, eq. 7 damping
//! ratios, ride frequencies.

/// Standard gravity, m/s².
pub const GRAVITY_M_S2: f64 = 9.81;

/// The half car: one sprung body on a front and a rear suspension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    /// Sprung mass M, kg (> 0).
    pub mass_kg: f64,
    /// Pitch moment of inertia J0 about the CG, kg·m² (> 0).
    pub pitch_inertia_kg_m2: f64,
    /// CG height above flat ground at rest, m (engine). Default: the front wheel radius,
    /// which puts the wheel centres at CG height.
    pub cg_height_m: f64,
    /// Driver's seat position along the body, m forward of the CG. Default 0 (the CG).
    pub seat_x_m: f64,
    /// The axle ahead of the CG, at +`cg_distance_m`.
    pub front: Axle,
    /// The axle behind the CG, at −`cg_distance_m`.
    pub rear: Axle,
}

/// Which axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum AxleId {
    /// Ahead of the CG.
    Front,
    /// Behind the CG.
    Rear,
}

impl AxleId {
    /// Both axles, front first.
    pub const BOTH: [AxleId; 2] = [AxleId::Front, AxleId::Rear];

    /// `"front"` or `"rear"`.
    pub fn name(self) -> &'static str {
        match self {
            AxleId::Front => "front",
            AxleId::Rear => "rear",
        }
    }
}

/// One axle: its equivalent (tyre + spring) stiffness, damper and wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axle {
    /// Distance from the CG along the body, m (> 0), measured positive both ways.
    pub cg_distance_m: f64,
    /// Equivalent tyre + spring stiffness k, N/m (> 0).
    pub stiffness_n_per_m: f64,
    /// Damping coefficient c, N·s/m (>= 0).
    pub damping_ns_per_m: f64,
    /// Wheel radius, m (> 0). Default 0.29.
    pub wheel_radius_m: f64,
    /// Wheel (unsprung) mass, kg (> 0), engine only. Default 2.0.
    pub wheel_mass_kg: f64,
    /// Compression travel before the bump stop, m from static equilibrium (engine). Default: none.
    pub bump_travel_m: Option<f64>,
    /// Extension travel before the rebound stop, m from static equilibrium (engine). Default: none.
    pub rebound_travel_m: Option<f64>,
}

impl Vehicle {
    /// The axle `id`.
    pub fn axle(&self, id: AxleId) -> &Axle {
        match id {
            AxleId::Front => &self.front,
            AxleId::Rear => &self.rear,
        }
    }

    /// Wheelbase l_f + l_r, m.
    pub fn wheelbase_m(&self) -> f64 {
        self.front.cg_distance_m + self.rear.cg_distance_m
    }

    /// Signed body coordinate of the axle: +l_f for the front, −l_r for the rear, m.
    pub fn axle_x_m(&self, id: AxleId) -> f64 {
        match id {
            AxleId::Front => self.front.cg_distance_m,
            AxleId::Rear => -self.rear.cg_distance_m,
        }
    }

    /// Static load on the axle from the sprung mass, N: M·g times the other axle's distance
    /// over the wheelbase.
    pub fn static_load_n(&self, id: AxleId) -> f64 {
        let other = match id {
            AxleId::Front => self.rear.cg_distance_m,
            AxleId::Rear => self.front.cg_distance_m,
        };
        self.mass_kg * GRAVITY_M_S2 * other / self.wheelbase_m()
    }

    /// Static deflection (sag) of the axle's equivalent spring, m.
    pub fn static_sag_m(&self, id: AxleId) -> f64 {
        self.static_load_n(id) / self.axle(id).stiffness_n_per_m
    }

    /// The paper's eq. 7 damping ratio of the axle: ζ = c / sqrt(4·k·M/2).
    pub fn damping_ratio(&self, id: AxleId) -> f64 {
        let a = self.axle(id);
        a.damping_ns_per_m / eq7_critical_damping(a.stiffness_n_per_m, self.mass_kg)
    }

    /// Ride frequency of the axle, Hz: sqrt(k / m_axle) / 2π with m_axle the static share of
    /// the sprung mass.
    pub fn ride_frequency_hz(&self, id: AxleId) -> f64 {
        let m_axle = self.static_load_n(id) / GRAVITY_M_S2;
        (self.axle(id).stiffness_n_per_m / m_axle).sqrt() / std::f64::consts::TAU
    }

    /// The same car seen from behind: front and rear swapped. Used to check that results
    /// do not depend on which axle is called front.
    pub fn mirrored(&self) -> Vehicle {
        Vehicle {
            front: self.rear,
            rear: self.front,
            seat_x_m: -self.seat_x_m,
            ..*self
        }
    }
}

/// The eq. 7 "critical" damping of an axle, sqrt(4·k·M/2), N·s/m, so that c = ζ·this.
pub fn eq7_critical_damping(stiffness_n_per_m: f64, mass_kg: f64) -> f64 {
    (4.0 * stiffness_n_per_m * mass_kg / 2.0).sqrt()
}
