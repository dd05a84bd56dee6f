//! The integrated state: earth-frame position and attitude η and body velocities ν.

use std::ops::{Add, Mul};

use nalgebra::{Vector3, Vector6};

use crate::frames::{euler_rate_matrix, rotation_body_to_earth};

/// State of the rigid ship.
///
/// η = (X, Y, Z, φ, θ, ψ): CG position in the earth frame (X north, Y east, Z down,
/// origin on the calm free surface), m, and ZYX Euler angles, rad.
/// ν = (u, v, w, p, q, r): body-frame velocities of the CG, m/s, and angular rates, rad/s.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    /// Earth-frame position and Euler angles η.
    pub eta: Vector6<f64>,
    /// Body-frame velocities ν.
    pub nu: Vector6<f64>,
}

impl State {
    /// Roll angle φ, rad.
    #[must_use]
    pub fn roll_rad(&self) -> f64 {
        self.eta[3]
    }
    /// Pitch angle θ, rad.
    #[must_use]
    pub fn pitch_rad(&self) -> f64 {
        self.eta[4]
    }
    /// Yaw angle ψ, rad (continuous, not wrapped).
    #[must_use]
    pub fn yaw_rad(&self) -> f64 {
        self.eta[5]
    }
    /// Linear body velocity (u, v, w), m/s.
    #[must_use]
    pub fn vel_body(&self) -> Vector3<f64> {
        Vector3::new(self.nu[0], self.nu[1], self.nu[2])
    }
    /// Angular body velocity (p, q, r), rad/s.
    #[must_use]
    pub fn omega_body(&self) -> Vector3<f64> {
        Vector3::new(self.nu[3], self.nu[4], self.nu[5])
    }
    /// Horizontal speed over ground √(u² + v²), m/s.
    #[must_use]
    pub fn speed_m_s(&self) -> f64 {
        self.nu[0].hypot(self.nu[1])
    }

    /// η̇ = J(η) ν (Fossen 2011, eq. 2.40).
    #[must_use]
    pub fn eta_rate(&self) -> Vector6<f64> {
        let (phi, theta, psi) = (self.eta[3], self.eta[4], self.eta[5]);
        let lin = rotation_body_to_earth(phi, theta, psi) * self.vel_body();
        let ang = euler_rate_matrix(phi, theta) * self.omega_body();
        Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
    }

    /// True if every component is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.eta.iter().chain(self.nu.iter()).all(|v| v.is_finite())
    }
}

impl Add for State {
    type Output = State;
    fn add(self, o: State) -> State {
        State {
            eta: self.eta + o.eta,
            nu: self.nu + o.nu,
        }
    }
}

impl Mul<f64> for State {
    type Output = State;
    fn mul(self, s: f64) -> State {
        State {
            eta: self.eta * s,
            nu: self.nu * s,
        }
    }
}
