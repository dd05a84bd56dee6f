//! The ship model assembled from a validated ship file: hull, mass properties, the
//! constant mass matrix and the calm-water force model, all in body axes at the CG.
//!
//! Conversions done here, once: x_body = x_AP − LCG, y_body = y, z_body = KG − z_BL.

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::config::ship::{ResistanceConfig, RollInertia, RollModel, ShipConfig};
use crate::dynamics::mass_matrix::{EquationsOfMotion, MassMatrix};
use crate::error::{ConfigError, HydrostaticsError, SimError, WaveForceError};
use crate::forces::calm_water::CalmWaterForces;
use crate::forces::froude_krylov::{CalmPosition, WettedHull};
use crate::forces::hydrostatic::HydrostaticForce;
use crate::forces::manoeuvring::{
    CrossFlowStrip, LOW_FREQUENCY_TIME_CONSTANT_S, LinearDerivatives, LowFrequencyVelocity,
    ManoeuvringHull, ManoeuvringVelocity,
};
use crate::forces::propeller::Propeller;
use crate::forces::resistance::{Resistance, ResistanceCurve};
use crate::forces::roll_damping::{Damping, IkedaSetup};
use crate::forces::rudder::Rudder;
use crate::forces::{Actuators, ForceModel};
use crate::hull::Hull;
use crate::hull::hydrostatics::{FloatingPosition, FormCoefficients, Hydrostatics};
use crate::hull::offsets::read_offsets;
use crate::hydro::estimate::{MainParticulars, ROLL_ADDED_FRACTION, estimate_added_mass};
use crate::hydro::ikeda::{BilgeKeels, IkedaParticulars};
use crate::state::State;

/// The calm-water floating position of the CG found from the force model itself.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Equilibrium {
    /// Earth Z of the CG (down positive; negative when G is above the water), m.
    pub z_g_m: f64,
    /// Trim angle (pitch, bow up positive), rad.
    pub pitch_rad: f64,
}

/// A ship ready to simulate.
#[derive(Clone, Debug)]
pub struct Ship {
    /// Name.
    pub name: String,
    /// Hull geometry.
    pub hull: Hull,
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Design draught, m.
    pub draught_m: f64,
    /// Waterline beam at the design draught, m.
    pub beam_m: f64,
    /// Block coefficient at the design draught.
    pub block_coefficient: f64,
    /// Displacement volume, m³.
    pub volume_m3: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// LCG from the AP, m.
    pub lcg_m: f64,
    /// KG above the baseline, m.
    pub kg_m: f64,
    /// Upright hydrostatics at the design draught.
    pub design_hydrostatics: Hydrostatics,
    /// Transverse metacentric height from the force model at equilibrium, m.
    pub gm_t_m: f64,
    /// Total roll inertia I_x + a₄₄, kg·m².
    pub roll_inertia_total_kg_m2: f64,
    /// Whether the total roll inertia was fixed by `mass.roll_period_s` (then the
    /// period is kept when the added mass changes).
    pub roll_inertia_from_period: bool,
    /// Natural roll period 2π √((I_x + a₄₄)/(ρ g ∇ GM)) with the constant added mass
    /// a₄₄ of the calm-water model, s (`None` when GM ≤ 0: the upright ship does not
    /// oscillate).
    pub roll_period_s: Option<f64>,
    /// Mass matrix M_RB + A.
    pub mass_matrix: MassMatrix,
    /// Calm-water forces.
    pub forces: CalmWaterForces,
    /// Floating position at rest.
    pub equilibrium: Equilibrium,
    /// Rudder limit, rad.
    pub rudder_max_rad: f64,
    /// Steering-gear rate, rad/s.
    pub rudder_rate_rad_s: f64,
    /// Warnings for the user (each states the rule and the fix).
    pub warnings: Vec<String>,
}

/// Body-frame position of a point given from the AP, to starboard and above the baseline.
fn body_point(x_ap_m: f64, y_m: f64, z_bl_m: f64, lcg_m: f64, kg_m: f64) -> Vector3<f64> {
    Vector3::new(x_ap_m - lcg_m, y_m, kg_m - z_bl_m)
}

/// Half breadth of a section at height `z_bl_m` (linear in the polyline), m.
fn half_breadth_at(polyline: &[[f64; 2]], z_bl_m: f64) -> f64 {
    let mut last = 0.0;
    for w in polyline.windows(2) {
        let ([z0, y0], [z1, y1]) = (w[0], w[1]);
        if z_bl_m >= z0 && z_bl_m <= z1 {
            return if z1 > z0 {
                y0 + (y1 - y0) * (z_bl_m - z0) / (z1 - z0)
            } else {
                y1
            };
        }
        last = y1;
    }
    if polyline.first().is_some_and(|p| z_bl_m < p[0]) {
        0.0
    } else {
        last
    }
}

fn hydro_err(path: &std::path::Path, key: &str, e: HydrostaticsError) -> ConfigError {
    ConfigError::out_of_range(
        path,
        key,
        "as given",
        format!("a floating condition of the hull ({e})"),
    )
}

/// The hull afloat at rest: design hydrostatics, displacement, the hydrostatic force
/// model, the equilibrium it finds and the metacentric height there.
struct Afloat {
    design: Hydrostatics,
    form: FormCoefficients,
    volume_m3: f64,
    mass_kg: f64,
    hydrostatic: HydrostaticForce,
    equilibrium: Equilibrium,
    gm_t_m: f64,
}

/// The mass properties: the added masses as assembled (before [`MassMatrix::new`]
/// symmetrises them), the mass matrix, the total roll inertia and the natural roll
/// period.
struct MassProperties {
    added: Matrix6<f64>,
    mass_matrix: MassMatrix,
    roll_inertia_total_kg_m2: f64,
    roll_period_s: Option<f64>,
}

impl Ship {
    /// Assemble the ship: the closed hull, its floating position, the mass properties,
    /// then each calm-water force model.
    ///
    /// # Errors
    /// [`ConfigError`] for an unreadable or bad offsets file, or values that leave the
    /// hull without a floating position.
    pub fn from_config(cfg: &ShipConfig) -> Result<Ship, ConfigError> {
        let hull = closed_hull(cfg)?;
        let mut warnings = Vec::new();
        let afloat = afloat(cfg, &hull, &mut warnings)?;
        let estimated = mass_properties(cfg, &hull, &afloat, &mut warnings)?;
        let props = with_hydrodynamic_added_mass(cfg, &hull, estimated)?;
        let (rho, lcg, kg) = (cfg.rho_kg_m3, cfg.mass.lcg_m, cfg.mass.kg_m);
        let side_force_z = kg - cfg.manoeuvring.side_force_z_bl_m;
        let forces = CalmWaterForces {
            resistance: Some(resistance(cfg, &afloat.design)),
            propellers: propellers(cfg, lcg, kg),
            rudders: rudders(cfg, lcg, kg, side_force_z),
            manoeuvring: Some(manoeuvring_hull(
                cfg,
                &hull,
                &afloat.form,
                &props.added,
                side_force_z,
            )),
            damping: damping(cfg, &hull, &afloat, &props)?,
            hydrostatic: afloat.hydrostatic,
            rho_kg_m3: rho,
            manoeuvring_velocity: ManoeuvringVelocity::default(),
            low_frequency: LowFrequencyVelocity::new(LOW_FREQUENCY_TIME_CONSTANT_S),
        };
        let gm = afloat.gm_t_m;
        Ok(Ship {
            name: cfg.name.clone(),
            hull,
            lpp_m: cfg.lpp_m,
            draught_m: cfg.draught_m,
            beam_m: afloat.form.breadth_m,
            block_coefficient: afloat.form.cb,
            volume_m3: afloat.volume_m3,
            mass_kg: afloat.mass_kg,
            lcg_m: lcg,
            kg_m: kg,
            design_hydrostatics: afloat.design,
            gm_t_m: gm,
            roll_inertia_total_kg_m2: props.roll_inertia_total_kg_m2,
            roll_inertia_from_period: matches!(cfg.mass.roll_inertia, RollInertia::Period { .. })
                && gm > 0.0,
            roll_period_s: props.roll_period_s,
            mass_matrix: props.mass_matrix,
            forces,
            equilibrium: afloat.equilibrium,
            rudder_max_rad: cfg.rudder_max_rad,
            rudder_rate_rad_s: cfg.rudder_rate_rad_s,
            warnings,
        })
    }

    /// The ship as the non-linear wave-force models need it
    /// ([`crate::forces::froude_krylov`]): hull, CG, mass, water and the calm-water
    /// equilibrium.
    ///
    /// # Errors
    /// [`WaveForceError`] when a value is out of range (not for a ship that assembled).
    pub fn wetted_hull(&self) -> Result<WettedHull, WaveForceError> {
        WettedHull::new(
            &self.hull,
            self.lcg_m,
            self.kg_m,
            self.mass_kg,
            self.forces.rho_kg_m3,
            self.forces.hydrostatic.g_m_s2(),
            CalmPosition {
                z_g_m: self.equilibrium.z_g_m,
                pitch_rad: self.equilibrium.pitch_rad,
            },
        )
    }

    /// The state at rest in the equilibrium floating position, heading `heading_rad`,
    /// moving ahead at `speed_m_s`, heeled by `roll_rad`.
    #[must_use]
    pub fn initial_state(&self, speed_m_s: f64, heading_rad: f64, roll_rad: f64) -> State {
        let mut s = State::default();
        s.eta[2] = self.equilibrium.z_g_m;
        s.eta[3] = roll_rad;
        s.eta[4] = self.equilibrium.pitch_rad;
        s.eta[5] = heading_rad;
        s.nu[0] = speed_m_s;
        s
    }

    /// The mass matrix in waves, M_RB + A: the constant estimates of the radiating DOFs
    /// (sway, heave, roll, pitch, yaw and their couplings) replaced by the
    /// infinite-frequency added mass `added_mass_inf` (a∞ of the hydrodynamic data, body
    /// axes at the CG); surge keeps its constant added mass ([`crate::forces::seaway`]). When the roll inertia was fixed by
    /// `mass.roll_period_s`, I_x is chosen so that the natural roll period stays:
    /// I_x = (I_x + a₄₄)_total − a₄₄(ω_φ), with `a44_at_roll_frequency` the data's a₄₄ at
    /// ω_φ = 2π/T_φ (kg·m²); otherwise I_x is kept.
    ///
    /// # Errors
    /// [`SimError::SingularMassMatrix`] when the result is not positive definite (I_x ≤ 0
    /// when the data's a₄₄ exceeds the total roll inertia).
    pub fn seaway_mass_matrix(
        &self,
        added_mass_inf: &Matrix6<f64>,
        a44_at_roll_frequency: f64,
    ) -> Result<MassMatrix, SimError> {
        self.seaway_mass_matrix_of(
            added_mass_inf,
            a44_at_roll_frequency,
            &crate::forces::seaway::MEMORY_DOFS,
        )
    }

    /// [`Ship::seaway_mass_matrix`] with the radiating DOFs `dofs`
    /// ([`crate::forces::seaway::radiating_dofs`]): the entries of a∞ among `dofs`
    /// replace the constant estimates; with surge among them, a₁₁ and the surge
    /// couplings (a₁₅ …) are the data's.
    ///
    /// # Errors
    /// As [`Ship::seaway_mass_matrix`].
    pub fn seaway_mass_matrix_of(
        &self,
        added_mass_inf: &Matrix6<f64>,
        a44_at_roll_frequency: f64,
        dofs: &[usize],
    ) -> Result<MassMatrix, SimError> {
        let base = &self.mass_matrix;
        let mut added = base.added;
        for &i in dofs {
            for &j in dofs {
                added[(i, j)] = added_mass_inf[(i, j)];
            }
        }
        let mut inertia = base.inertia_kg_m2;
        if self.roll_inertia_from_period {
            inertia[(0, 0)] = self.roll_inertia_total_kg_m2 - a44_at_roll_frequency;
            if inertia[(0, 0)] <= 0.0 {
                return Err(SimError::SingularMassMatrix);
            }
        }
        MassMatrix::new(base.mass_kg, inertia, added)
    }

    /// Propeller rate at which thrust balances resistance at `speed_m_s` on a straight
    /// course (the self-propulsion point), rev/s. Zero at zero speed.
    #[must_use]
    pub fn self_propulsion_rps(&self, speed_m_s: f64) -> f64 {
        if speed_m_s <= 0.0 || self.forces.propellers.is_empty() {
            return 0.0;
        }
        let state = self.initial_state(speed_m_s, 0.0, 0.0);
        let surge = |n: f64| {
            self.forces
                .evaluate(
                    &state,
                    &Actuators {
                        rudder_rad: 0.0,
                        propeller_rps: n,
                    },
                    0.0,
                )
                .force_n
                .x
        };
        // Surge force grows with n; bracket then bisect to round-off.
        let (mut lo, mut hi) = (0.0, 1.0);
        while surge(hi) < 0.0 && hi < 1.0e3 {
            lo = hi;
            hi *= 2.0;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if surge(mid) < 0.0 {
                lo = mid
            } else {
                hi = mid
            }
            if hi - lo <= 1e-14 * hi {
                break;
            }
        }
        0.5 * (lo + hi)
    }
}

/// The hull closed at `hull.closed_at_m` (default: the top of the offsets), read from
/// the offsets file again; the design draught must lie below the closing height.
fn closed_hull(cfg: &ShipConfig) -> Result<Hull, ConfigError> {
    let path = cfg.path.as_path();
    let offsets = read_offsets(&cfg.offsets_path).map_err(|e| match e {
        ConfigError::Io { source, .. } => ConfigError::out_of_range(
            path,
            "hull.offsets",
            format!("\"{}\"", cfg.offsets.display()),
            format!("a readable offsets CSV relative to the ship file ({source})"),
        ),
        other => other,
    })?;
    let top = offsets
        .stations
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.z_bl_m))
        .fold(f64::NEG_INFINITY, f64::max);
    let closed_at_m = cfg.closed_at_m.unwrap_or(top);
    let hull = Hull::from_offsets(&offsets, closed_at_m, path)?;
    let draught = cfg.draught_m;
    if draught >= closed_at_m {
        return Err(ConfigError::out_of_range(
            path,
            "hull.draught_m",
            draught,
            format!("below the closing height {closed_at_m} m"),
        ));
    }
    Ok(hull)
}

/// The design hydrostatics (upright at the design draught), the displacement
/// (`mass.volume_m3`, default the hull's), the calm-water equilibrium of the CG and
/// GM_T there; a GM ≤ 0 is warned about in `warnings`.
fn afloat(
    cfg: &ShipConfig,
    hull: &Hull,
    warnings: &mut Vec<String>,
) -> Result<Afloat, ConfigError> {
    let path = cfg.path.as_path();
    let (rho, g) = (cfg.rho_kg_m3, cfg.g_m_s2);
    let (lpp, draught) = (cfg.lpp_m, cfg.draught_m);
    let design = Hydrostatics::compute(hull, &FloatingPosition::upright(draught, 0.5 * lpp))
        .map_err(|e| hydro_err(path, "hull.draught_m", e))?;
    let form = FormCoefficients::upright(hull, draught, lpp)
        .map_err(|e| hydro_err(path, "hull.draught_m", e))?;
    let volume = cfg.mass.volume_m3.unwrap_or(design.volume_m3);
    let mass = rho * volume;
    let (lcg, kg) = (cfg.mass.lcg_m, cfg.mass.kg_m);
    let hydrostatic = HydrostaticForce::new(hull, lcg, kg, mass, rho, g);
    let equilibrium = find_equilibrium(&hydrostatic, draught - kg)
        .map_err(|e| hydro_err(path, "mass.volume_m3", e))?;
    let gm = metacentric_height(&hydrostatic, &equilibrium, rho * g * volume);
    if gm <= 0.0 {
        warnings.push(format!(
            "warning: {}: key `mass.kg_m` = {kg}: gives GM = {gm:.3} m ≤ 0, the upright ship is unstable; the allowed range for a stable ship is kg_m < {:.3} m (KM)",
            path.display(),
            kg + gm
        ));
    }
    Ok(Afloat {
        design,
        form,
        volume_m3: volume,
        mass_kg: mass,
        hydrostatic,
        equilibrium,
        gm_t_m: gm,
    })
}

/// The rigid-body inertia and the constant added masses (given, else estimated from
/// the hull's strips), the mass matrix M_RB + A, and the natural roll period
/// T_φ = 2π √((I_x + a₄₄)/(ρ g ∇ GM)) (`None` when GM ≤ 0). With `mass.roll_period_s`
/// and GM > 0 the total roll inertia is ρ g ∇ GM (T_φ/2π)² and I_x what a₄₄ leaves of
/// it; with GM ≤ 0 it falls back to k_xx = 0.40 B, warned about in `warnings`.
fn mass_properties(
    cfg: &ShipConfig,
    hull: &Hull,
    afloat: &Afloat,
    warnings: &mut Vec<String>,
) -> Result<MassProperties, ConfigError> {
    let path = cfg.path.as_path();
    let (rho, g) = (cfg.rho_kg_m3, cfg.g_m_s2);
    let (lpp, draught, lcg) = (cfg.lpp_m, cfg.draught_m, cfg.mass.lcg_m);
    let (volume, mass, gm) = (afloat.volume_m3, afloat.mass_kg, afloat.gm_t_m);
    let beam = afloat.form.breadth_m;
    let particulars = MainParticulars {
        lpp_m: lpp,
        beam_m: beam,
        draught_m: draught,
        block_coefficient: afloat.form.cb,
        volume_m3: volume,
    };
    let strips: Vec<(f64, f64, f64)> = hull
        .sections
        .iter()
        .map(|s| {
            (
                s.x_ap_m - lcg,
                2.0 * half_breadth_at(&s.half_breadths, draught),
                s.weight_m,
            )
        })
        .collect();
    let est = estimate_added_mass(&particulars, &strips, rho);
    let am = &cfg.added_mass;
    let fraction = am.roll_added_fraction.unwrap_or(ROLL_ADDED_FRACTION);
    let (ix, a44) = match (cfg.mass.roll_inertia, am.a44_kg_m2) {
        (RollInertia::Period { roll_period_s: t }, a44) if gm > 0.0 => {
            let total = rho * g * volume * gm * (t / std::f64::consts::TAU).powi(2);
            let a44 = a44.unwrap_or(fraction * total);
            if a44 >= total {
                return Err(ConfigError::out_of_range(
                    path,
                    "added_mass.a44_kg_m2",
                    a44,
                    format!(
                        "below the total roll inertia {total:.4e} kg·m² implied by mass.roll_period_s"
                    ),
                ));
            }
            (total - a44, a44)
        }
        (RollInertia::Period { .. }, a44) => {
            let kxx = 0.40 * beam;
            warnings.push(format!(
                "warning: {}: key `mass.roll_period_s`: cannot fix the roll inertia with GM ≤ 0; using kxx = 0.40 B = {kxx:.2} m instead (give mass.kxx_m to choose)",
                path.display()
            ));
            let ix = mass * kxx * kxx;
            (ix, a44.unwrap_or(fraction / (1.0 - fraction) * ix))
        }
        (RollInertia::Gyradius { kxx_m: kxx }, a44) => {
            let ix = mass * kxx * kxx;
            (ix, a44.unwrap_or(fraction / (1.0 - fraction) * ix))
        }
    };
    let (kyy, kzz) = (cfg.mass.kyy_m, cfg.mass.kzz_m);
    let inertia = Matrix3::from_diagonal(&Vector3::new(ix, mass * kyy * kyy, mass * kzz * kzz));
    let mut added = Matrix6::zeros();
    added[(0, 0)] = am.a11_kg.unwrap_or(est.a11_kg);
    added[(1, 1)] = am.a22_kg.unwrap_or(est.a22_kg);
    added[(2, 2)] = am.a33_kg.unwrap_or(est.a33_kg);
    added[(3, 3)] = a44;
    added[(4, 4)] = am.a55_kg_m2.unwrap_or(est.a55_kg_m2);
    added[(5, 5)] = am.a66_kg_m2.unwrap_or(est.a66_kg_m2);
    let a26 = am.a26_kg_m.unwrap_or(est.a26_kg_m);
    added[(1, 5)] = a26;
    added[(5, 1)] = a26;
    let a24 = am.a24_kg_m;
    added[(1, 3)] = a24;
    added[(3, 1)] = a24;
    let mass_matrix = MassMatrix::new(mass, inertia, added).map_err(|e: SimError| {
        ConfigError::out_of_range(
            path,
            "added_mass",
            "as given",
            format!("a positive-definite mass matrix ({e})"),
        )
    })?;
    let roll_inertia_total = ix + a44;
    let roll_period_s = (gm > 0.0)
        .then(|| std::f64::consts::TAU * (roll_inertia_total / (rho * g * volume * gm)).sqrt());
    Ok(MassProperties {
        added,
        mass_matrix,
        roll_inertia_total_kg_m2: roll_inertia_total,
        roll_period_s,
    })
}

/// The mass properties of the calm-water model on the hydrodynamic data of the wave
/// model (issue 21: one data set for both): the entries of sway, heave, roll, pitch and
/// yaw (and surge when the data radiate in surge) that the ship file does not give are
/// the data's a∞, as in [`Ship::seaway_mass_matrix_of`]; roll takes a₄₄(ω_φ), the
/// added mass at the natural roll frequency (what a∞ plus the memory give at ω_φ in
/// waves; the calm-water model has no memory), with I_x = (I_x + a₄₄)_total − a₄₄(ω_φ)
/// when `mass.roll_period_s` fixed the total, so the natural roll period is kept. The
/// data are the built-in strip theory's (a∞ of the sections directly, a₄₄ at ω_φ) or
/// the imported set's (a∞ given or fitted by the kernels, a₄₄ interpolated at ω_φ).
fn with_hydrodynamic_added_mass(
    cfg: &ShipConfig,
    hull: &Hull,
    props: MassProperties,
) -> Result<MassProperties, ConfigError> {
    use crate::config::ship::HydrodynamicsSource;
    let path = cfg.path.as_path();
    let fail = |e: &dyn std::fmt::Display| {
        ConfigError::out_of_range(
            path,
            "hydrodynamics",
            "as given",
            format!("hydrodynamic data that give the added masses ({e})"),
        )
    };
    let omega_roll = props
        .roll_period_s
        .filter(|t| t.is_finite())
        .map(|t| std::f64::consts::TAU / t);
    let a11 = props.added[(0, 0)];
    let (a_inf, a44_roll, dofs): (Matrix6<f64>, Option<f64>, &[usize]) = match &cfg.hydrodynamics {
        HydrodynamicsSource::Strip => {
            let options = crate::hydro::frank::FrankOptions {
                rho_kg_m3: cfg.rho_kg_m3,
                g_m_s2: cfg.g_m_s2,
                ..crate::hydro::frank::FrankOptions::default()
            };
            let model = crate::hydro::strip::StripModel::new(
                hull,
                cfg.draught_m,
                cfg.mass.lcg_m,
                cfg.mass.kg_m,
                options,
            )
            .map_err(|e| fail(&e))?;
            let a_inf = model.added_mass_inf(a11).map_err(|e| fail(&e))?;
            let a44 = match omega_roll {
                Some(w) => Some(
                    model
                        .radiation(&[w], 0.0, a11)
                        .map_err(|e| fail(&e))?
                        .added_mass[0][(3, 3)],
                ),
                None => None,
            };
            (a_inf, a44, &crate::forces::seaway::MEMORY_DOFS)
        }
        _ => {
            let body = crate::hydro::source::FloatingBody {
                hull,
                draught_m: cfg.draught_m,
                lcg_m: cfg.mass.lcg_m,
                kg_m: cfg.mass.kg_m,
                surge_added_mass_kg: a11,
            };
            let data =
                crate::hydro::source::seaway_data(cfg, &body, 0.0, 0.0).map_err(|e| fail(&e))?;
            let kernels = crate::hydro::retardation::RetardationKernels::compute(
                &data.radiation,
                Matrix6::zeros(),
                crate::hydro::retardation::KernelOptions {
                    dt_s: None,
                    memory_s: None,
                },
            )
            .map_err(|e| fail(&e))?;
            let a44 = match omega_roll {
                Some(w) => {
                    let lo = data.radiation.omega_rad_s.first().copied().unwrap_or(0.0);
                    Some(
                        crate::hydro::rao::radiation_at(&data.radiation, w.max(lo))
                            .map_err(|e| fail(&e))?
                            .added_mass[(3, 3)],
                    )
                }
                None => None,
            };
            (
                kernels.added_mass_inf,
                a44,
                crate::forces::seaway::radiating_dofs(&data.radiation),
            )
        }
    };
    let am = &cfg.added_mass;
    let given = |i: usize, j: usize| match (i.min(j), i.max(j)) {
        (0, 0) => am.a11_kg.is_some(),
        (1, 1) => am.a22_kg.is_some(),
        (2, 2) => am.a33_kg.is_some(),
        (3, 3) => am.a44_kg_m2.is_some(),
        (4, 4) => am.a55_kg_m2.is_some(),
        (5, 5) => am.a66_kg_m2.is_some(),
        (1, 5) => am.a26_kg_m.is_some(),
        (1, 3) => am.a24_kg_m != 0.0,
        _ => false,
    };
    let mut added = props.added;
    for &i in dofs {
        for &j in dofs {
            if !given(i, j) && (i, j) != (3, 3) {
                added[(i, j)] = a_inf[(i, j)];
            }
        }
    }
    let base = &props.mass_matrix;
    let mut inertia = base.inertia_kg_m2;
    let from_period = matches!(cfg.mass.roll_inertia, RollInertia::Period { .. });
    if let (Some(a44), false) = (a44_roll, given(3, 3)) {
        if from_period {
            let ix = props.roll_inertia_total_kg_m2 - a44;
            if ix > 0.0 {
                inertia[(0, 0)] = ix;
                added[(3, 3)] = a44;
            }
        } else {
            added[(3, 3)] = a44;
        }
    }
    let mass_matrix = MassMatrix::new(base.mass_kg, inertia, added).map_err(|e| fail(&e))?;
    let roll_inertia_total = inertia[(0, 0)] + added[(3, 3)];
    let roll_period_s = props
        .roll_period_s
        .map(|t| t * (roll_inertia_total / props.roll_inertia_total_kg_m2).sqrt());
    Ok(MassProperties {
        added,
        mass_matrix,
        roll_inertia_total_kg_m2: roll_inertia_total,
        roll_period_s,
    })
}

/// The resistance curve with its wetted surface (`resistance.wetted_surface_m2`,
/// default the hull's and the transom's at the design draught, from `design`).
fn resistance(cfg: &ShipConfig, design: &Hydrostatics) -> Resistance {
    let curve = match &cfg.resistance {
        ResistanceConfig::Ittc57 {
            form_factor,
            allowance,
            froude,
            cr,
        } => ResistanceCurve::Ittc57 {
            form_factor: *form_factor,
            allowance: *allowance,
            froude: froude.clone(),
            cr: cr.clone(),
        },
        ResistanceConfig::CtTable { froude, ct } => ResistanceCurve::CtTable {
            froude: froude.clone(),
            ct: ct.clone(),
        },
    };
    Resistance {
        curve,
        wetted_surface_m2: cfg
            .wetted_surface_m2
            .unwrap_or(design.wetted_surface_m2 + design.wetted_transom_m2),
        lpp_m: cfg.lpp_m,
        rho_kg_m3: cfg.rho_kg_m3,
        nu_m2_s: cfg.nu_m2_s,
        g_m_s2: cfg.g_m_s2,
    }
}

/// The lateral offsets of `count` twin devices at ±|`y`|, starboard first (one on the
/// centreline).
fn sides(count: u32, y: f64) -> Vec<f64> {
    if count == 2 {
        vec![y.abs(), -y.abs()]
    } else {
        vec![0.0]
    }
}

/// The propellers in body axes at the CG (`lcg`, `kg`).
fn propellers(cfg: &ShipConfig, lcg: f64, kg: f64) -> Vec<Propeller> {
    let p = &cfg.propellers;
    sides(p.count, p.y_m)
        .into_iter()
        .map(|y| Propeller {
            diameter_m: p.diameter_m,
            kt: p.kt.clone(),
            wake_fraction: p.wake_fraction,
            thrust_deduction: p.thrust_deduction,
            position_m: body_point(p.x_ap_m, y, p.z_bl_m, lcg, kg),
        })
        .collect()
}

/// The rudders in body axes at the CG (`lcg`, `kg`), each in a propeller's slipstream
/// when the counts match; the induced hull force acts at body z `side_force_z`.
fn rudders(cfg: &ShipConfig, lcg: f64, kg: f64, side_force_z: f64) -> Vec<Rudder> {
    let (p, rd) = (&cfg.propellers, &cfg.rudders);
    let behind_propellers = rd.count == p.count;
    sides(rd.count, rd.y_m)
        .into_iter()
        .map(|y| Rudder {
            area_m2: rd.area_m2,
            span_m: rd.span_m,
            position_m: body_point(rd.x_ap_m, y, rd.z_bl_m, lcg, kg),
            propeller_diameter_m: if behind_propellers { p.diameter_m } else { 0.0 },
            drag_deduction: rd.drag_deduction,
            hull_interaction: rd.hull_interaction,
            hull_force_x_m: rd.hull_force_x_ap_m - lcg,
            hull_force_z_m: side_force_z,
            flow_straightening: rd.flow_straightening,
            slipstream_kappa: rd.slipstream_kappa,
            wake_ratio: rd.wake_ratio,
            rho_kg_m3: cfg.rho_kg_m3,
        })
        .collect()
}

/// The manoeuvring hull: the linear derivatives (given, else Clarke et al.'s from the
/// main particulars and `form`), the cross-flow strips below the design waterline, the
/// side force at body z `side_force_z`, and the constant added masses of `added`.
fn manoeuvring_hull(
    cfg: &ShipConfig,
    hull: &Hull,
    form: &FormCoefficients,
    added: &Matrix6<f64>,
    side_force_z: f64,
) -> ManoeuvringHull {
    let (lpp, draught, lcg) = (cfg.lpp_m, cfg.draught_m, cfg.mass.lcg_m);
    let mv = &cfg.manoeuvring;
    let clarke = LinearDerivatives::clarke(lpp, form.breadth_m, draught, form.cb);
    let derivatives = LinearDerivatives {
        yv: mv.yv.unwrap_or(clarke.yv),
        yr: mv.yr.unwrap_or(clarke.yr),
        nv: mv.nv.unwrap_or(clarke.nv),
        nr: mv.nr.unwrap_or(clarke.nr),
    };
    let cross_strips = hull
        .sections
        .iter()
        .filter_map(|s| {
            let keel = s.half_breadths.first().map_or(draught, |p| p[0]);
            let local = draught - keel;
            (local > 0.0).then_some(CrossFlowStrip {
                x_m: s.x_ap_m - lcg,
                length_m: s.weight_m,
                draught_m: local,
            })
        })
        .collect();
    ManoeuvringHull {
        derivatives,
        lpp_m: lpp,
        rho_kg_m3: cfg.rho_kg_m3,
        cross_flow_cd: mv.cross_flow_cd,
        strips: cross_strips,
        side_force_z_m: side_force_z,
        a11_kg: added[(0, 0)],
        a22_kg: added[(1, 1)],
        a26_kg_m: added[(1, 5)],
        equations: EquationsOfMotion::default(),
    }
}

/// Roll, heave and pitch damping from their ratios of critical: roll at the natural
/// roll frequency (0 without one) on the total roll inertia, heave and pitch at their
/// undamped frequencies √(C/M) with the design waterplane. With
/// `damping.roll_model = "ikeda"` the roll law is Ikeda's at the natural roll frequency
/// ([`crate::forces::roll_damping::IkedaRollDamping`]; none without a roll period).
fn damping(
    cfg: &ShipConfig,
    hull: &Hull,
    afloat: &Afloat,
    props: &MassProperties,
) -> Result<Damping, ConfigError> {
    let (rho, g) = (cfg.rho_kg_m3, cfg.g_m_s2);
    let d = &cfg.damping;
    let omega_roll = match props.roll_period_s {
        Some(t) if t.is_finite() => std::f64::consts::TAU / t,
        _ => 0.0,
    };
    let design = &afloat.design;
    let c33 = rho * g * design.awp_m2;
    let c55 = rho * g * afloat.volume_m3 * design.gm_l_m(cfg.mass.kg_m);
    let m33 = props.mass_matrix.total[(2, 2)];
    let m55 = props.mass_matrix.total[(4, 4)];
    let mut damping = Damping {
        roll_linear_n_m_s: Damping::linear_from_ratio(
            d.roll_zeta,
            omega_roll,
            props.roll_inertia_total_kg_m2,
        ),
        roll_quadratic_n_m_s2: d.roll_quadratic_n_m_s2,
        heave_linear_n_s_m: Damping::linear_from_ratio(d.heave_zeta, (c33 / m33).sqrt(), m33),
        pitch_linear_n_m_s: Damping::linear_from_ratio(
            d.pitch_zeta,
            (c55.max(0.0) / m55).sqrt(),
            m55,
        ),
        roll_ikeda: None,
    };
    if matches!(d.roll_model, RollModel::Ikeda { .. }) && omega_roll > 0.0 {
        let setup = ikeda_setup(
            cfg,
            hull,
            afloat.form.breadth_m,
            afloat.form.cb,
            design.wetted_surface_m2,
            omega_roll,
        )?;
        let (b1, b2) = setup.law.coefficients(0.0);
        damping.roll_linear_n_m_s = b1;
        damping.roll_quadratic_n_m_s2 = b2;
        damping.roll_ikeda = Some(setup.law);
    }
    Ok(damping)
}

/// Ikeda's roll damping of the ship file `cfg` with hull `hull`, waterline beam
/// `beam_m`, block coefficient `cb` and wetted surface `wetted_m2` at the design
/// draught, at the roll frequency `omega_rad_s`, with the bilge keels of
/// `damping.bilge_keel_*` (none for the linear roll model).
///
/// # Errors
/// [`ConfigError`] (key `damping.roll_model`) when the strip sections cannot be solved.
pub fn ikeda_setup(
    cfg: &ShipConfig,
    hull: &Hull,
    beam_m: f64,
    cb: f64,
    wetted_m2: f64,
    omega_rad_s: f64,
) -> Result<IkedaSetup, ConfigError> {
    let particulars = IkedaParticulars {
        lpp_m: cfg.lpp_m,
        beam_m,
        draught_m: cfg.draught_m,
        block_coefficient: cb,
        wetted_surface_m2: wetted_m2,
        kg_m: cfg.mass.kg_m,
        rho_kg_m3: cfg.rho_kg_m3,
        nu_m2_s: cfg.nu_m2_s,
        g_m_s2: cfg.g_m_s2,
    };
    let keels = match cfg.damping.roll_model {
        RollModel::Ikeda {
            bilge_keels: Some(k),
        } => Some(BilgeKeels {
            length_m: k.length_m,
            breadth_m: k.breadth_m,
            x_ap_m: k.x_ap_m,
        }),
        _ => None,
    };
    IkedaSetup::new(hull, &particulars, cfg.mass.lcg_m, keels, omega_rad_s).map_err(|e| {
        ConfigError::out_of_range(
            &cfg.path,
            "damping.roll_model",
            "\"ikeda\"",
            format!("a hull whose sections the strip theory solves ({e})"),
        )
    })
}

impl Ship {
    /// Ikeda's roll damping of this ship at its natural roll frequency, whatever its
    /// `damping.roll_model` (for reports); `None` without a roll period (GM ≤ 0).
    ///
    /// # Errors
    /// As [`ikeda_setup`].
    pub fn ikeda_roll_damping(&self, cfg: &ShipConfig) -> Result<Option<IkedaSetup>, ConfigError> {
        let Some(t) = self.roll_period_s.filter(|t| t.is_finite()) else {
            return Ok(None);
        };
        ikeda_setup(
            cfg,
            &self.hull,
            self.beam_m,
            self.block_coefficient,
            self.design_hydrostatics.wetted_surface_m2,
            std::f64::consts::TAU / t,
        )
        .map(Some)
    }
}

/// Newton iteration from the guess `z_guess_m` (earth Z of the CG) on (Z_G, θ) for zero vertical force and zero pitch moment of
/// gravity and buoyancy, upright. The Jacobian is by central differences.
///
/// # Errors
/// [`HydrostaticsError::NotConverged`] after 50 iterations or when the hull goes dry.
pub fn find_equilibrium(
    hs: &HydrostaticForce,
    z_guess_m: f64,
) -> Result<Equilibrium, HydrostaticsError> {
    let residual = |z: f64, th: f64| {
        let f = hs.force(z, 0.0, th);
        // Vertical (earth) force and pitch moment; body y is horizontal when φ = 0.
        let down = crate::frames::down_in_body(0.0, th);
        (f.force_n.dot(&down), f.moment_n_m.y)
    };
    let weight = hs.weight_n();
    let (mut z, mut th) = (z_guess_m, 0.0);
    for _ in 0..50 {
        let (f1, f2) = residual(z, th);
        if f1.abs() < 1e-11 * weight && f2.abs() < 1e-11 * weight * 1.0 {
            return Ok(Equilibrium {
                z_g_m: z,
                pitch_rad: th,
            });
        }
        let (hz, ht) = (1e-4, 1e-6);
        let (a1, a2) = residual(z + hz, th);
        let (b1, b2) = residual(z - hz, th);
        let (c1, c2) = residual(z, th + ht);
        let (d1, d2) = residual(z, th - ht);
        let (j11, j21) = ((a1 - b1) / (2.0 * hz), (a2 - b2) / (2.0 * hz));
        let (j12, j22) = ((c1 - d1) / (2.0 * ht), (c2 - d2) / (2.0 * ht));
        let det = j11 * j22 - j12 * j21;
        if !det.is_finite() || det == 0.0 {
            return Err(HydrostaticsError::NotConverged(
                "singular equilibrium Jacobian (is the hull dry?)".into(),
            ));
        }
        let dz = (f1 * j22 - f2 * j12) / det;
        let dth = (j11 * f2 - j21 * f1) / det;
        z -= dz;
        th = (th - dth).clamp(-0.3, 0.3);
    }
    Err(HydrostaticsError::NotConverged(
        "calm-water equilibrium after 50 Newton iterations".into(),
    ))
}

/// GM_T = −(∂K/∂φ)/(ρ g ∇) at the equilibrium, by a central difference of the
/// hydrostatic roll moment at fixed CG depth and trim (the volume change with heel is
/// second order, so its moment is third order and drops out).
#[must_use]
pub fn metacentric_height(hs: &HydrostaticForce, eq: &Equilibrium, rho_g_volume_n: f64) -> f64 {
    let h = 1e-4;
    let kp = hs.force(eq.z_g_m, h, eq.pitch_rad).moment_n_m.x;
    let km = hs.force(eq.z_g_m, -h, eq.pitch_rad).moment_n_m.x;
    -(kp - km) / (2.0 * h) / rho_g_volume_n
}
