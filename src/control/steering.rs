//! The steering gear: the rudder follows its command at a limited rate up to a limit.
//!
//! δₙ₊₁ = δₙ + clamp(δ_cmd − δₙ, −ṙ_max Δt, +ṙ_max Δt), |δ_cmd| ≤ δ_max. The angle is
//! updated once per step and held over the RK4 stages (a zero-order hold, as a
//! real steering gear's controller samples).

/// Rate-limited rudder actuator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteeringGear {
    /// Current rudder angle, rad.
    pub angle_rad: f64,
    /// Largest angle, rad.
    pub max_angle_rad: f64,
    /// Largest rate, rad/s.
    pub max_rate_rad_s: f64,
}

impl SteeringGear {
    /// Move towards `command_rad` over `dt_s`; returns the new angle.
    pub fn follow(&mut self, command_rad: f64, dt_s: f64) -> f64 {
        let target = command_rad.clamp(-self.max_angle_rad, self.max_angle_rad);
        let step = self.max_rate_rad_s * dt_s;
        self.angle_rad += (target - self.angle_rad).clamp(-step, step);
        self.angle_rad
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn rate_and_angle_limits() {
        let mut g = SteeringGear {
            angle_rad: 0.0,
            max_angle_rad: 35f64.to_radians(),
            max_rate_rad_s: 2.3f64.to_radians(),
        };
        // 35° at 2.3°/s takes 15.2 s.
        let mut t = 0.0;
        while g.angle_rad < g.max_angle_rad - 1e-12 {
            g.follow(1.0, 0.05);
            t += 0.05;
        }
        assert_relative_eq!(t, 35.0 / 2.3, epsilon = 0.05);
        assert_relative_eq!(g.follow(10.0, 0.05), 35f64.to_radians());
    }
}
