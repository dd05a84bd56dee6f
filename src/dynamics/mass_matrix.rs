//! The constant 6×6 mass matrix M = M_RB + A and the Coriolis–centripetal forces.
//!
//! Equations of motion about the CG in body axes, M ν̇ = τ + F_C(ν), in one of two forms
//! ([`EquationsOfMotion`], key `equations_of_motion`):
//!
//! - **Seed** (the default): the seed's equations (5)–(7). M_RB = diag(m, m, m, I_g) with
//!   the inertia tensor I_g about the CG, A the constant (infinite-frequency) added mass;
//!   on the right-hand side the rigid-body terms in full,
//!   −C_RB(ν) ν = (−m ω × v, −ω × I_g ω) (Fossen eq. 3.56 with r_g = 0), which for a
//!   diagonal I_g are the seed's m(r v − q w), m(p w − r u), m(u q − v p),
//!   (I_y − I_z) q r, (I_z − I_x) r p, (I_x − I_y) p q, and of the added masses only
//!   the centripetal terms a₂₂(r v − q w) in surge and a₁₁(p w − r u) in sway:
//!   F_C = −C_RB(ν) ν + (a₂₂(r v − q w), a₁₁(p w − r u), 0, 0, 0, 0).
//!   The seed's pitch term reads (I_y − I_x) p r in the extracted text; Euler's
//!   equation, which the energy statement below needs, has (I_z − I_x) r p, and that
//!   is what is used.
//! - **Full added-mass Coriolis**: F_C = −C_RB(ν) ν − C_A(ν) ν with
//!   −C_A(ν) ν = (a₁ × ω, a₁ × v + a₂ × ω), (a₁, a₂) = A ν (Fossen eq. 6.43). Not the
//!   default: see [`EquationsOfMotion::FullAddedMassCoriolis`].
//!
//! ## Energy
//! The kinetic energy is T = ½ νᵀ M ν and dT/dt = νᵀ τ + νᵀ F_C. C_RB and C_A are
//! skew-symmetric for a symmetric A, so with the full form νᵀ F_C = 0: the terms
//! exchange energy between degrees of freedom without creating or destroying it. The
//! seed's form keeps only part of C_A, and its power is not zero in general:
//!
//! νᵀ F_C = (a₂₂ − a₁₁) u v r + w (a₁₁ p v − a₂₂ q u)   ([`seed_coriolis_power_w`]).
//!
//! It vanishes when a₁₁ = a₂₂ and the motion stays in the horizontal plane (w = 0), so
//! the seed's equations conserve energy exactly only there; otherwise the energy
//! changes by the work of this power, which tests/invariants.rs checks to RK4
//! accuracy.
//!
//! M is factored once (its inverse is stored) and never per step.
//!
//! ## References
//! - J. Matusiak, C. Stigler, "Ship motion in irregular waves during a turning circle
//!   manoeuvre", equations (5)–(7) (the seed paper; quoted in docs/CONVENTIONS.md § Equations of motion).
//! - T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, Wiley 2011.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use crate::error::SimError;

/// The form of the Coriolis–centripetal terms, chosen by name in the simulation and
/// study files.
pub use crate::config::options::EquationsOfMotion;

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
    /// Which Coriolis–centripetal terms [`MassMatrix::coriolis_force`] gives.
    pub equations: EquationsOfMotion,
}

impl MassMatrix {
    /// Assemble and factor, with the seed's equations of motion
    /// ([`MassMatrix::with_equations`] chooses). A is symmetrised (½(A + Aᵀ)) so that
    /// C_A conserves energy.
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
            equations: EquationsOfMotion::default(),
        })
    }

    /// The same mass matrix with the Coriolis–centripetal terms of `equations`.
    #[must_use]
    pub fn with_equations(mut self, equations: EquationsOfMotion) -> Self {
        self.equations = equations;
        self
    }

    /// The Coriolis–centripetal generalised force F_C(ν) of [`MassMatrix::equations`]
    /// (module docs), N and N·m, body axes at the CG.
    #[must_use]
    pub fn coriolis_force(&self, nu: &Vector6<f64>) -> Vector6<f64> {
        let rigid = rigid_body_coriolis_force(self.mass_kg, &self.inertia_kg_m2, nu);
        match self.equations {
            EquationsOfMotion::Seed => rigid + seed_added_mass_centripetal_force(&self.added, nu),
            EquationsOfMotion::FullAddedMassCoriolis => {
                rigid + added_mass_coriolis_force(&self.added, nu)
            }
        }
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

/// The seed's added-mass centripetal terms (equations (5)): a₂₂(r v − q w) in surge and
/// a₁₁(p w − r u) in sway, nothing in the other DOFs; N, body axes.
#[must_use]
pub fn seed_added_mass_centripetal_force(added: &Matrix6<f64>, nu: &Vector6<f64>) -> Vector6<f64> {
    let (u, v, w, p, q, r) = (nu[0], nu[1], nu[2], nu[3], nu[4], nu[5]);
    let (a11, a22) = (added[(0, 0)], added[(1, 1)]);
    Vector6::new(
        a22 * (r * v - q * w),
        a11 * (p * w - r * u),
        0.0,
        0.0,
        0.0,
        0.0,
    )
}

/// The power of the seed's Coriolis–centripetal terms, νᵀ F_C =
/// (a₂₂ − a₁₁) u v r + w (a₁₁ p v − a₂₂ q u), W (the rigid-body part does no work):
/// written out from the terms, not computed from them, for the energy balance.
#[must_use]
pub fn seed_coriolis_power_w(added: &Matrix6<f64>, nu: &Vector6<f64>) -> f64 {
    let (u, v, w, p, q, r) = (nu[0], nu[1], nu[2], nu[3], nu[4], nu[5]);
    let (a11, a22) = (added[(0, 0)], added[(1, 1)]);
    (a22 - a11) * u * v * r + w * (a11 * p * v - a22 * q * u)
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
        fn inv_full_coriolis_does_no_work(u in -10.0f64..10.0, v in -3.0f64..3.0, w in -1.0f64..1.0,
                                     p in -0.2f64..0.2, q in -0.1f64..0.1, r in -0.1f64..0.1) {
            let m = sample().with_equations(EquationsOfMotion::FullAddedMassCoriolis);
            let nu = Vector6::new(u, v, w, p, q, r);
            let power = m.coriolis_force(&nu).dot(&nu);
            let scale = m.kinetic_energy_j(&nu).max(1.0);
            prop_assert!(power.abs() < 1e-12 * scale);
        }

        /// The seed's terms do the work of the power written out in the module docs
        /// (the rigid-body part none), and none when a₁₁ = a₂₂ in plane motion.
        #[test]
        fn inv_seed_coriolis_power_is_the_stated_one(u in -10.0f64..10.0, v in -3.0f64..3.0,
                                     w in -1.0f64..1.0, p in -0.2f64..0.2, q in -0.1f64..0.1,
                                     r in -0.1f64..0.1) {
            let m = sample();
            prop_assert_eq!(m.equations, EquationsOfMotion::Seed);
            let nu = Vector6::new(u, v, w, p, q, r);
            let scale = m.kinetic_energy_j(&nu).max(1.0);
            let power = m.coriolis_force(&nu).dot(&nu);
            prop_assert!((power - seed_coriolis_power_w(&m.added, &nu)).abs() < 1e-12 * scale);
            let mut equal = m.added;
            equal[(0, 0)] = equal[(1, 1)];
            let m = MassMatrix::new(m.mass_kg, m.inertia_kg_m2, equal).unwrap();
            let plane = Vector6::new(u, v, 0.0, p, q, r);
            let power = m.coriolis_force(&plane).dot(&plane);
            prop_assert!(power.abs() < 1e-12 * m.kinetic_energy_j(&plane).max(1.0));
        }
    }

    /// The seed's rotational terms are Euler's (I_y − I_z) q r, (I_z − I_x) r p,
    /// (I_x − I_y) p q for a diagonal inertia, and there are no added-mass moments.
    #[test]
    fn val_seed_terms_by_hand() {
        let inertia = Matrix3::from_diagonal(&Vector3::new(2.0e9, 2.2e10, 2.3e10));
        let s = sample();
        let m = MassMatrix::new(1.41e7, inertia, s.added).unwrap();
        let (u, v, w, p, q, r) = (8.0, -0.7, 0.2, 0.05, -0.02, 0.03);
        let f = m.coriolis_force(&Vector6::new(u, v, w, p, q, r));
        let (mass, a11, a22) = (1.41e7, 8e5, 1.2e7);
        let (ix, iy, iz) = (2.0e9, 2.2e10, 2.3e10);
        let expect = [
            (mass + a22) * (r * v - q * w),
            (mass + a11) * (p * w - r * u),
            mass * (u * q - v * p),
            (iy - iz) * q * r,
            (iz - ix) * r * p,
            (ix - iy) * p * q,
        ];
        for (i, e) in expect.iter().enumerate() {
            assert_relative_eq!(f[i], *e, max_relative = 1e-12);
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
        for equations in [
            EquationsOfMotion::Seed,
            EquationsOfMotion::FullAddedMassCoriolis,
        ] {
            let m = sample().with_equations(equations);
            let nu = Vector6::new(8.0, 0.0, 0.0, 0.0, 0.0, 0.01);
            let f = m.coriolis_force(&nu);
            assert_relative_eq!(f[1], -(1.41e7 + 8e5) * 8.0 * 0.01, max_relative = 1e-12);
        }
    }
}
