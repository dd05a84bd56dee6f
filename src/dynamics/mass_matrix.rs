//! The constant 6×6 mass matrix M = M_RB + A and the Coriolis–centripetal forces.
//!
//! Equations of motion about the CG in body axes (Fossen 2011, eq. 6.7; the seed's
//! equations (5)–(7) in matrix form): M ν̇ = τ − C_RB(ν) ν − C_A(ν) ν.
//! - M_RB = diag(m, m, m, I_g) with the inertia tensor I_g about the CG;
//! - C_RB(ν) ν = (m ω × v, ω × I_g ω) (Fossen eq. 3.56 with r_g = 0);
//! - C_A(ν) ν = −(a₁ × ω, a₁ × v + a₂ × ω) with (a₁, a₂) = A ν (Fossen eq. 6.43).
//!
//! Both C matrices are skew-symmetric for a symmetric A, so νᵀ C ν = 0: they exchange
//! energy between degrees of freedom without creating or destroying it. M is factored
//! once (its inverse is stored) and never per step.
//!
//! ## References
//! - T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, Wiley 2011.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use crate::error::SimError;

/// Mass matrix and its inverse.
#[derive(Clone, Debug, PartialEq)]
pub struct MassMatrix {
    /// Ship mass m, kg.
    pub mass_kg: f64,
    /// Inertia tensor about the CG, body axes, kg·m².
    pub inertia_kg_m2: Matrix3<f64>,
    /// Added mass A (constant, e.g. a∞), indexed \[influenced\]\[radiating\].
    pub added: Matrix6<f64>,
    /// M = M_RB + A.
    pub total: Matrix6<f64>,
    /// M⁻¹.
    pub inverse: Matrix6<f64>,
}

impl MassMatrix {
    /// Assemble and factor. A is symmetrised (½(A + Aᵀ)) so that C_A conserves energy.
    ///
    /// # Errors
    /// [`SimError::SingularMassMatrix`] if M is not positive definite.
    pub fn new(
        mass_kg: f64,
        inertia_kg_m2: Matrix3<f64>,
        added: Matrix6<f64>,
    ) -> Result<Self, SimError> {
        let added = 0.5 * (added + added.transpose());
        let mut total = added;
        for i in 0..3 {
            total[(i, i)] += mass_kg;
            for j in 0..3 {
                total[(3 + i, 3 + j)] += inertia_kg_m2[(i, j)];
            }
        }
        let chol = total.cholesky().ok_or(SimError::SingularMassMatrix)?;
        let inverse = chol.inverse();
        Ok(Self {
            mass_kg,
            inertia_kg_m2,
            added,
            total,
            inverse,
        })
    }

    /// −C_RB(ν) ν − C_A(ν) ν, the Coriolis–centripetal generalised force.
    #[must_use]
    pub fn coriolis_force(&self, nu: &Vector6<f64>) -> Vector6<f64> {
        rigid_body_coriolis_force(self.mass_kg, &self.inertia_kg_m2, nu)
            + added_mass_coriolis_force(&self.added, nu)
    }

    /// Kinetic energy ½ νᵀ M ν, J.
    #[must_use]
    pub fn kinetic_energy_j(&self, nu: &Vector6<f64>) -> f64 {
        0.5 * nu.dot(&(self.total * nu))
    }
}

fn split(nu: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (
        Vector3::new(nu[0], nu[1], nu[2]),
        Vector3::new(nu[3], nu[4], nu[5]),
    )
}

fn join(f: Vector3<f64>, m: Vector3<f64>) -> Vector6<f64> {
    Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
}

/// −C_RB(ν) ν about the CG: (−m ω × v, −ω × I ω).
#[must_use]
pub fn rigid_body_coriolis_force(
    mass_kg: f64,
    inertia_kg_m2: &Matrix3<f64>,
    nu: &Vector6<f64>,
) -> Vector6<f64> {
    let (v, w) = split(nu);
    join(-mass_kg * w.cross(&v), -w.cross(&(inertia_kg_m2 * w)))
}

/// −C_A(ν) ν = (a₁ × ω, a₁ × v + a₂ × ω), (a₁, a₂) = A ν.
#[must_use]
pub fn added_mass_coriolis_force(added: &Matrix6<f64>, nu: &Vector6<f64>) -> Vector6<f64> {
    let (v, w) = split(nu);
    let (a1, a2) = split(&(added * nu));
    join(a1.cross(&w), a1.cross(&v) + a2.cross(&w))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    fn sample() -> MassMatrix {
        let inertia = Matrix3::new(2.0e9, 0.0, -1.0e7, 0.0, 2.2e10, 0.0, -1.0e7, 0.0, 2.2e10);
        let mut a = Matrix6::zeros();
        for (i, v) in [8e5, 1.2e7, 1.4e7, 3e8, 2e10, 1.6e10].iter().enumerate() {
            a[(i, i)] = *v;
        }
        a[(1, 5)] = -3e7;
        a[(5, 1)] = -3e7;
        a[(1, 3)] = 2e7;
        a[(3, 1)] = 2e7;
        MassMatrix::new(1.41e7, inertia, a).unwrap()
    }

    proptest! {
        #[test]
        fn inv_coriolis_does_no_work(u in -10.0f64..10.0, v in -3.0f64..3.0, w in -1.0f64..1.0,
                                     p in -0.2f64..0.2, q in -0.1f64..0.1, r in -0.1f64..0.1) {
            let m = sample();
            let nu = Vector6::new(u, v, w, p, q, r);
            let power = m.coriolis_force(&nu).dot(&nu);
            let scale = m.kinetic_energy_j(&nu).max(1.0);
            prop_assert!(power.abs() < 1e-12 * scale);
        }
    }

    #[test]
    fn inverse_is_inverse() {
        let m = sample();
        assert!((m.total * m.inverse - Matrix6::identity()).norm() < 1e-9);
    }

    #[test]
    fn val_centripetal_force_of_turn() {
        // Steady turn u, r: rigid body + surge added mass give −(m + a₁₁) u r in sway, and
        // the seed's equation (5) has (m + a₁₁)(p w − r u) on its right-hand side.
        let m = sample();
        let nu = Vector6::new(8.0, 0.0, 0.0, 0.0, 0.0, 0.01);
        let f = m.coriolis_force(&nu);
        assert_relative_eq!(f[1], -(1.41e7 + 8e5) * 8.0 * 0.01, max_relative = 1e-12);
    }
}
