//! Physical constants and the unit conversions used at the edges of the engine.
//!
//! Inside the engine everything is SI (m, s, kg, N, rad). Knots and degrees appear
//! only in configuration files and output columns, and are converted here.

/// Standard gravitational acceleration, m/s². The value used by ITTC and by the
/// reference hydrostatics of the RoPax hull.
pub const G_M_S2: f64 = 9.81;

/// Density of sea water at 15 °C, kg/m³ (ITTC 7.5-02-01-03).
pub const RHO_SEA_KG_M3: f64 = 1025.0;

/// Kinematic viscosity of sea water at 15 °C, m²/s (ITTC 7.5-02-01-03).
pub const NU_SEA_M2_S: f64 = 1.188_31e-6;

/// One international knot in m/s (1852 m per hour).
pub const KNOT_M_S: f64 = 1852.0 / 3600.0;

/// Knots to m/s.
#[must_use]
pub fn knots_to_m_s(speed_kn: f64) -> f64 {
    speed_kn * KNOT_M_S
}

/// m/s to knots.
#[must_use]
pub fn m_s_to_knots(speed_m_s: f64) -> f64 {
    speed_m_s / KNOT_M_S
}

/// Wrap an angle to (−π, π].
#[must_use]
pub fn wrap_pi(angle_rad: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut a = angle_rad.rem_euclid(two_pi);
    if a > std::f64::consts::PI {
        a -= two_pi;
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn knots_round_trip() {
        assert_relative_eq!(knots_to_m_s(16.5), 8.488_333_333_333_333, epsilon = 1e-12);
        assert_relative_eq!(m_s_to_knots(knots_to_m_s(7.3)), 7.3, epsilon = 1e-12);
    }

    #[test]
    fn wrap_pi_maps_into_half_open_interval() {
        use std::f64::consts::PI;
        assert_relative_eq!(wrap_pi(3.0 * PI / 2.0), -PI / 2.0, epsilon = 1e-12);
        assert_relative_eq!(wrap_pi(-PI), PI, epsilon = 1e-12);
        assert_relative_eq!(wrap_pi(0.3), 0.3, epsilon = 1e-12);
    }
}
