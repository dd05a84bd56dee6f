//! Frames, degrees of freedom and the ZYX Euler kinematics.
//!
//! Body frame: origin at the centre of gravity, x forward, y to starboard, z down.
//! Earth frame: X north, Y east, Z down. Attitude by ZYX Euler angles (yaw ψ, then
//! pitch θ, then roll φ). Body velocities ν = (u, v, w, p, q, r); position
//! η = (X, Y, Z, φ, θ, ψ); η̇ = J(η) ν (Fossen 2011, eq. 2.40).
//!
//! ## References
//! - T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, Wiley 2011,
//!   §2.2 (eqs. 2.18, 2.28–2.29, 2.40).

use nalgebra::{Matrix3, Vector3};

/// A degree of freedom, in the order used by every 6-vector and 6×6 matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Dof {
    /// Translation along body x (forward).
    Surge = 0,
    /// Translation along body y (starboard).
    Sway = 1,
    /// Translation along body z (down).
    Heave = 2,
    /// Rotation about body x (starboard down positive).
    Roll = 3,
    /// Rotation about body y (bow up positive).
    Pitch = 4,
    /// Rotation about body z (bow to starboard positive).
    Yaw = 5,
}

impl Dof {
    /// All six, in order.
    pub const ALL: [Dof; 6] = [
        Dof::Surge,
        Dof::Sway,
        Dof::Heave,
        Dof::Roll,
        Dof::Pitch,
        Dof::Yaw,
    ];

    /// Index 0–5 into 6-vectors.
    #[must_use]
    pub fn index(self) -> usize {
        self as usize
    }

    /// Number 1–6 as used in output tables and WAMIT files.
    #[must_use]
    pub fn number(self) -> usize {
        self as usize + 1
    }
}

/// Rotation matrix R(Θ) from body to earth, ZYX Euler angles (Fossen eq. 2.18):
/// v_earth = R v_body.
#[must_use]
pub fn rotation_body_to_earth(roll_rad: f64, pitch_rad: f64, yaw_rad: f64) -> Matrix3<f64> {
    let (sphi, cphi) = roll_rad.sin_cos();
    let (sth, cth) = pitch_rad.sin_cos();
    let (spsi, cpsi) = yaw_rad.sin_cos();
    Matrix3::new(
        cpsi * cth,
        -spsi * cphi + cpsi * sth * sphi,
        spsi * sphi + cpsi * cphi * sth,
        spsi * cth,
        cpsi * cphi + sphi * sth * spsi,
        -cpsi * sphi + sth * spsi * cphi,
        -sth,
        cth * sphi,
        cth * cphi,
    )
}

/// Transformation T(Θ) of body angular rates to Euler-angle rates (Fossen eq. 2.28):
/// (φ̇, θ̇, ψ̇) = T (p, q, r). Singular at θ = ±90°, far outside the ship's range.
#[must_use]
pub fn euler_rate_matrix(roll_rad: f64, pitch_rad: f64) -> Matrix3<f64> {
    let (sphi, cphi) = roll_rad.sin_cos();
    let (sth, cth) = pitch_rad.sin_cos();
    let tth = sth / cth;
    Matrix3::new(
        1.0,
        sphi * tth,
        cphi * tth,
        0.0,
        cphi,
        -sphi,
        0.0,
        sphi / cth,
        cphi / cth,
    )
}

/// Unit vector of the earth's downward vertical expressed in the body frame: the third
/// row of R(Θ), (−sin θ, cos θ sin φ, cos θ cos φ). Gravity on the ship is m g times it.
#[must_use]
pub fn down_in_body(roll_rad: f64, pitch_rad: f64) -> Vector3<f64> {
    let (sphi, cphi) = roll_rad.sin_cos();
    let (sth, cth) = pitch_rad.sin_cos();
    Vector3::new(-sth, cth * sphi, cth * cphi)
}

/// Skew-symmetric cross-product matrix S(a): S(a) b = a × b.
#[must_use]
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn inv_rotation_is_orthonormal(phi in -1.5f64..1.5, th in -1.2f64..1.2, psi in -3.2f64..3.2) {
            let r = rotation_body_to_earth(phi, th, psi);
            let should_be_identity = r.transpose() * r;
            prop_assert!((should_be_identity - Matrix3::identity()).norm() < 1e-12);
            prop_assert!((r.determinant() - 1.0).abs() < 1e-12);
            let down = down_in_body(phi, th);
            let from_r = r.transpose() * Vector3::z();
            prop_assert!((down - from_r).norm() < 1e-12);
        }

        #[test]
        fn inv_euler_rates_match_finite_difference_of_rotation(
            phi in -0.8f64..0.8, th in -0.5f64..0.5, psi in -3.0f64..3.0,
            p in -0.2f64..0.2, q in -0.2f64..0.2, r in -0.2f64..0.2) {
            // Ṙ = R S(ω): step the Euler angles by T ω dt and compare with R exp(S(ω) dt).
            let dt = 1e-6;
            let omega = Vector3::new(p, q, r);
            let rates = euler_rate_matrix(phi, th) * omega;
            let r0 = rotation_body_to_earth(phi, th, psi);
            let r1 = rotation_body_to_earth(phi + rates.x * dt, th + rates.y * dt, psi + rates.z * dt);
            let expected = r0 * skew(&omega);
            let numeric = (r1 - r0) / dt;
            prop_assert!((numeric - expected).norm() < 1e-5);
        }
    }

    #[test]
    fn dof_numbering() {
        assert_eq!(Dof::Roll.index(), 3);
        assert_eq!(Dof::Yaw.number(), 6);
        assert_relative_eq!(down_in_body(0.0, 0.0).z, 1.0);
    }
}
