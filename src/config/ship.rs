//! The ship file: hull, mass, added mass, resistance, propellers, rudders, manoeuvring
//! and damping. Positions are given as naval architects write them (x from the AP,
//! z above the baseline, y to starboard); degrees only where the key says `_deg`.
//! [`RawShip`] is what the TOML says; [`ShipConfig::from_file`] validates it and
//! converts to SI. Every key is documented in the README.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::check::Checker;
use super::toml_file::{FileKind, parse_toml_as, read_config_input};
use crate::error::ConfigError;
use crate::hull::offsets::read_offsets;

/// The box every position key of the ship file must lie in, from the hull: x in
/// [−0.2 Lpp, 1.2 Lpp] from the AP, |y| ≤ B (the offsets' largest breadth), z in
/// [−T, top + 10 m] above the baseline (T the design draught, top the highest offsets
/// point or the closing height). Wide enough for any appendage, narrow enough to catch
/// a unit error or a typo.
struct PositionBounds<'a> {
    c: &'a Checker,
    lpp_m: f64,
    beam_m: f64,
    draught_m: f64,
    top_m: f64,
}

impl PositionBounds<'_> {
    fn x(&self, key: &str, x_ap_m: f64) -> Result<f64, ConfigError> {
        let (lo, hi) = (-0.2 * self.lpp_m, 1.2 * self.lpp_m);
        self.c
            .in_closed(key, x_ap_m, lo, hi, "m from the AP ([−0.2 Lpp, 1.2 Lpp])")
    }

    fn y(&self, key: &str, y_m: f64) -> Result<f64, ConfigError> {
        let b = self.beam_m;
        self.c
            .in_closed(key, y_m, -b, b, "m to starboard (|y| ≤ the hull's breadth)")
    }

    fn z(&self, key: &str, z_bl_m: f64) -> Result<f64, ConfigError> {
        let (lo, hi) = (-self.draught_m, self.top_m + 10.0);
        self.c.in_closed(
            key,
            z_bl_m,
            lo,
            hi,
            "m above the baseline ([−T, hull top + 10 m])",
        )
    }
}

/// `[hull]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHull {
    /// Offsets CSV, relative to the ship file.
    pub offsets: PathBuf,
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Design draught (even keel), m.
    pub draught_m: f64,
    /// Height of the weather-tight closing deck above the baseline, m (default: top of
    /// the offsets).
    pub closed_at_m: Option<f64>,
}

/// `[mass]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMass {
    /// Displacement volume, m³ (default: the hull's volume at the design draught).
    pub volume_m3: Option<f64>,
    /// Longitudinal centre of gravity from the AP, m.
    pub lcg_m: f64,
    /// Vertical centre of gravity above the baseline, m.
    pub kg_m: f64,
    /// Natural roll period, s: fixes I_x + a₄₄ (give this or `kxx_m`).
    pub roll_period_s: Option<f64>,
    /// Roll radius of gyration (dry), m.
    pub kxx_m: Option<f64>,
    /// Pitch radius of gyration, m.
    pub kyy_m: f64,
    /// Yaw radius of gyration, m (default: `kyy_m`).
    pub kzz_m: Option<f64>,
}

/// `[added_mass]`: constant added masses; missing entries are estimated.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAddedMass {
    /// a₁₁, kg.
    pub a11_kg: Option<f64>,
    /// a₂₂, kg.
    pub a22_kg: Option<f64>,
    /// a₃₃, kg.
    pub a33_kg: Option<f64>,
    /// a₄₄, kg·m².
    pub a44_kg_m2: Option<f64>,
    /// a₅₅, kg·m².
    pub a55_kg_m2: Option<f64>,
    /// a₆₆, kg·m².
    pub a66_kg_m2: Option<f64>,
    /// a₂₆ = a₆₂, kg·m.
    pub a26_kg_m: Option<f64>,
    /// a₂₄ = a₄₂, kg·m.
    pub a24_kg_m: Option<f64>,
    /// Fraction of the total roll inertia that is added mass, when a₄₄ is not given.
    pub roll_added_fraction: Option<f64>,
}

/// `[resistance]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawResistance {
    /// `"ittc57"` or `"ct_table"`.
    pub method: String,
    /// Form factor k (ittc57).
    pub form_factor: Option<f64>,
    /// Correlation allowance C_A (ittc57), default 0.
    pub allowance: Option<f64>,
    /// Residual coefficient table `[[Fn, C_R], …]` (ittc57).
    pub residual: Option<Vec<[f64; 2]>>,
    /// Total coefficient table `[[Fn, C_T], …]` (ct_table).
    pub ct: Option<Vec<[f64; 2]>>,
    /// Wetted surface, m² (default: from the hull at the design draught).
    pub wetted_surface_m2: Option<f64>,
}

/// `[propellers]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPropellers {
    /// 1 (on the centreline) or 2 (at ±y_m).
    pub count: u32,
    /// Diameter, m.
    pub diameter_m: f64,
    /// K_T(J) polynomial coefficients c₀, c₁, …
    pub kt: Vec<f64>,
    /// Taylor wake fraction w.
    pub wake_fraction: f64,
    /// Thrust deduction t.
    pub thrust_deduction: f64,
    /// Propeller x from the AP, m.
    pub x_ap_m: f64,
    /// Lateral offset of each of twin propellers, m.
    #[serde(default)]
    pub y_m: f64,
    /// Shaft height above the baseline, m.
    pub z_bl_m: f64,
}

/// `[rudders]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRudders {
    /// 1 or 2 (each behind a propeller when the counts match).
    pub count: u32,
    /// Lateral area of each rudder, m².
    pub area_m2: f64,
    /// Span of each rudder, m.
    pub span_m: f64,
    /// Rudder centre of pressure x from the AP, m.
    pub x_ap_m: f64,
    /// Lateral offset of each of twin rudders, m.
    #[serde(default)]
    pub y_m: f64,
    /// Centre of pressure above the baseline, m.
    pub z_bl_m: f64,
    /// Largest rudder angle, degrees (default 35).
    pub max_angle_deg: Option<f64>,
    /// Steering-gear rate, degrees per second (default 2.3).
    pub rate_deg_s: Option<f64>,
    /// Steering resistance deduction t_R (default 0.3).
    pub drag_deduction: Option<f64>,
    /// Hull interaction factor a_H (default 0.2).
    pub hull_interaction: Option<f64>,
    /// x of the induced hull force from the AP, m (default 0.05 Lpp).
    pub hull_force_x_ap_m: Option<f64>,
    /// Flow straightening γ_R (default 0.5).
    pub flow_straightening: Option<f64>,
    /// Slipstream factor κ (default 0.5).
    pub slipstream_kappa: Option<f64>,
    /// Rudder-to-propeller wake ratio ε (default 1.0).
    pub wake_ratio: Option<f64>,
}

/// `[manoeuvring]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawManoeuvring {
    /// Y′ᵥ (default: Clarke et al. 1983).
    pub yv: Option<f64>,
    /// Y′ᵣ.
    pub yr: Option<f64>,
    /// N′ᵥ.
    pub nv: Option<f64>,
    /// N′ᵣ.
    pub nr: Option<f64>,
    /// Cross-flow drag coefficient (default 0.6).
    pub cross_flow_cd: Option<f64>,
    /// Height of the side force's line of action above the baseline, m (default T/2).
    pub side_force_z_bl_m: Option<f64>,
}

/// `[damping]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDamping {
    /// Roll damping ratio ζ of the linear viscous term (default 0.05).
    pub roll_zeta: Option<f64>,
    /// Quadratic roll damping, N·m·s² (default 0).
    pub roll_quadratic_n_m_s2: Option<f64>,
    /// Linear heave damping ratio (default 0.2), a stand-in for radiation damping.
    pub heave_zeta: Option<f64>,
    /// Linear pitch damping ratio (default 0.2), a stand-in for radiation damping.
    pub pitch_zeta: Option<f64>,
    /// Roll damping model: `"linear"` (ζ of critical, the default) or `"ikeda"`.
    pub roll_model: Option<String>,
    /// Bilge-keel length (each side), m (`ikeda` only; no keels when left out).
    pub bilge_keel_length_m: Option<f64>,
    /// Bilge-keel breadth, m (`ikeda` only; with the length).
    pub bilge_keel_breadth_m: Option<f64>,
    /// x of the bilge keels' centre from the AP, m (default Lpp/2).
    pub bilge_keel_x_ap_m: Option<f64>,
}

/// `[water]`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawWater {
    /// Density, kg/m³ (default 1025).
    pub density_kg_m3: Option<f64>,
    /// Kinematic viscosity, m²/s (default 1.18831e-6).
    pub kinematic_viscosity_m2_s: Option<f64>,
    /// Gravity, m/s² (default 9.81).
    pub gravity_m_s2: Option<f64>,
}

/// `[hydrodynamics]`: where the frequency-domain data come from.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHydrodynamics {
    /// `"strip"` (built-in strip theory, the default), `"wamit"` or `"veres"`.
    pub source: Option<String>,
    /// WAMIT-format files: the path stem (`box` for box.1, box.3, …), relative to the
    /// ship file. ShipX Veres: the `.re7` file (the `.re8` beside it is read if present).
    pub files: Option<PathBuf>,
    /// WAMIT length scale ULEN, m (default 1, as Capytaine writes).
    pub ulen_m: Option<f64>,
    /// x of the WAMIT body origin from the AP, m (default: the LCG).
    pub origin_x_ap_m: Option<f64>,
    /// z of the WAMIT body origin above the baseline, m (default: the design waterline).
    pub origin_z_bl_m: Option<f64>,
}

/// The validated data source.
#[derive(Clone, Debug, PartialEq)]
pub enum HydrodynamicsSource {
    /// Built-in strip theory.
    Strip,
    /// WAMIT-format files.
    Wamit {
        /// Path stem.
        stem: PathBuf,
        /// ULEN, m.
        ulen_m: f64,
        /// Body origin x from the AP, m.
        origin_x_ap_m: f64,
        /// Body origin z above the baseline, m.
        origin_z_bl_m: f64,
    },
    /// ShipX Veres files.
    Veres {
        /// The `.re7`.
        re7: PathBuf,
        /// The `.re8`, when present beside it.
        re8: Option<PathBuf>,
    },
}

/// The whole ship file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawShip {
    /// A name for reports.
    pub name: String,
    /// Hull.
    pub hull: RawHull,
    /// Mass properties.
    pub mass: RawMass,
    /// Added mass.
    #[serde(default)]
    pub added_mass: RawAddedMass,
    /// Resistance.
    pub resistance: RawResistance,
    /// Propellers.
    pub propellers: RawPropellers,
    /// Rudders.
    pub rudders: RawRudders,
    /// Manoeuvring derivatives.
    #[serde(default)]
    pub manoeuvring: RawManoeuvring,
    /// Damping.
    #[serde(default)]
    pub damping: RawDamping,
    /// Water properties.
    #[serde(default)]
    pub water: RawWater,
    /// Frequency-domain data source.
    #[serde(default)]
    pub hydrodynamics: RawHydrodynamics,
}

/// Resistance as validated.
#[derive(Clone, Debug, PartialEq)]
pub enum ResistanceConfig {
    /// ITTC-57 with form factor, allowance and C_R(Fn).
    Ittc57 {
        /// k.
        form_factor: f64,
        /// C_A.
        allowance: f64,
        /// Fn.
        froude: Vec<f64>,
        /// C_R.
        cr: Vec<f64>,
    },
    /// C_T(Fn).
    CtTable {
        /// Fn.
        froude: Vec<f64>,
        /// C_T.
        ct: Vec<f64>,
    },
}

/// How the roll inertia is fixed (`mass.roll_period_s` or `mass.kxx_m`, exactly one).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RollInertia {
    /// The natural roll period T_φ, s: fixes I_x + a₄₄ = ρ g ∇ GM (T_φ/2π)².
    Period {
        /// T_φ, s.
        roll_period_s: f64,
    },
    /// The dry roll radius of gyration k_xx, m: I_x = m k_xx².
    Gyradius {
        /// k_xx, m.
        kxx_m: f64,
    },
}

/// `[mass]`, validated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassConfig {
    /// Displacement volume, m³ (`None`: the hull's volume at the design draught).
    pub volume_m3: Option<f64>,
    /// Longitudinal centre of gravity from the AP, m.
    pub lcg_m: f64,
    /// Vertical centre of gravity above the baseline, m.
    pub kg_m: f64,
    /// What fixes the roll inertia.
    pub roll_inertia: RollInertia,
    /// Pitch radius of gyration, m.
    pub kyy_m: f64,
    /// Yaw radius of gyration, m (`mass.kzz_m`, default `kyy_m`).
    pub kzz_m: f64,
}

/// `[added_mass]`, validated: each entry given, or `None` to be estimated from the
/// hull ([`crate::hydro::estimate`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AddedMassConfig {
    /// a₁₁, kg.
    pub a11_kg: Option<f64>,
    /// a₂₂, kg.
    pub a22_kg: Option<f64>,
    /// a₃₃, kg.
    pub a33_kg: Option<f64>,
    /// a₄₄, kg·m² (`None`: a share of the total roll inertia).
    pub a44_kg_m2: Option<f64>,
    /// a₅₅, kg·m².
    pub a55_kg_m2: Option<f64>,
    /// a₆₆, kg·m².
    pub a66_kg_m2: Option<f64>,
    /// a₂₆ = a₆₂, kg·m.
    pub a26_kg_m: Option<f64>,
    /// a₂₄ = a₄₂, kg·m (default 0).
    pub a24_kg_m: f64,
    /// Fraction of the total roll inertia that is added mass when a₄₄ is not given
    /// (`None`: [`crate::hydro::estimate::ROLL_ADDED_FRACTION`]).
    pub roll_added_fraction: Option<f64>,
}

/// `[propellers]`, validated; the position is that of the (starboard) propeller, from
/// the AP, to starboard and above the baseline, m.
#[derive(Clone, Debug, PartialEq)]
pub struct PropellersConfig {
    /// 1 (on the centreline) or 2 (at ±`y_m`).
    pub count: u32,
    /// Diameter, m.
    pub diameter_m: f64,
    /// K_T(J) polynomial coefficients c₀, c₁, …
    pub kt: Vec<f64>,
    /// Taylor wake fraction w.
    pub wake_fraction: f64,
    /// Thrust deduction t.
    pub thrust_deduction: f64,
    /// x from the AP, m.
    pub x_ap_m: f64,
    /// Lateral offset of each of twin propellers, m.
    pub y_m: f64,
    /// Shaft height above the baseline, m.
    pub z_bl_m: f64,
}

/// `[rudders]`, validated, defaults applied (MMG factors, the hull force's x); the
/// angle and rate limits are [`ShipConfig::rudder_max_rad`] and
/// [`ShipConfig::rudder_rate_rad_s`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RuddersConfig {
    /// 1 or 2 (each behind a propeller when the counts match).
    pub count: u32,
    /// Lateral area of each rudder, m².
    pub area_m2: f64,
    /// Span of each rudder, m.
    pub span_m: f64,
    /// Centre of pressure x from the AP, m.
    pub x_ap_m: f64,
    /// Lateral offset of each of twin rudders, m.
    pub y_m: f64,
    /// Centre of pressure above the baseline, m.
    pub z_bl_m: f64,
    /// Steering resistance deduction t_R (default 0.3).
    pub drag_deduction: f64,
    /// Hull interaction factor a_H (default 0.2).
    pub hull_interaction: f64,
    /// x of the induced hull force from the AP, m (default 0.05 Lpp).
    pub hull_force_x_ap_m: f64,
    /// Flow straightening γ_R (default 0.5).
    pub flow_straightening: f64,
    /// Slipstream factor κ (default 0.5).
    pub slipstream_kappa: f64,
    /// Rudder-to-propeller wake ratio ε (default 1.0).
    pub wake_ratio: f64,
}

/// `[manoeuvring]`, validated: the linear derivatives given (`None`: Clarke et al.
/// 1983, from the main particulars), the cross-flow drag and the side force's height.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ManoeuvringConfig {
    /// Y′ᵥ.
    pub yv: Option<f64>,
    /// Y′ᵣ.
    pub yr: Option<f64>,
    /// N′ᵥ.
    pub nv: Option<f64>,
    /// N′ᵣ.
    pub nr: Option<f64>,
    /// Cross-flow drag coefficient (default 0.6).
    pub cross_flow_cd: f64,
    /// Height of the side force's line of action above the baseline, m (default T/2).
    pub side_force_z_bl_m: f64,
}

/// `[damping]`, validated, defaults applied.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DampingConfig {
    /// Roll damping ratio ζ of the linear viscous term (default 0.05).
    pub roll_zeta: f64,
    /// Quadratic roll damping, N·m·s² (default 0).
    pub roll_quadratic_n_m_s2: f64,
    /// Linear heave damping ratio (default 0.2).
    pub heave_zeta: f64,
    /// Linear pitch damping ratio (default 0.2).
    pub pitch_zeta: f64,
    /// Roll damping model.
    pub roll_model: RollModel,
}

/// `damping.roll_model`: how the viscous roll damping is formed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RollModel {
    /// −2 ζ ω_φ (I_x + a₄₄) p − B_q p|p| with the ship file's `roll_zeta` and
    /// `roll_quadratic_n_m_s2` (the seed paper's linear term; the default).
    Linear,
    /// Ikeda's components ([`crate::hydro::ikeda`]), amplitude and speed dependent
    /// ([`crate::forces::roll_damping`]).
    Ikeda {
        /// Bilge keels, if any.
        bilge_keels: Option<BilgeKeelConfig>,
    },
}

/// Bilge keels as given (`damping.bilge_keel_*`), one on each side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BilgeKeelConfig {
    /// Length of each keel, m.
    pub length_m: f64,
    /// Breadth (height normal to the hull), m.
    pub breadth_m: f64,
    /// x of the keels' centre from the AP, m.
    pub x_ap_m: f64,
}

/// The ship file, validated; SI units, radians; positions still from the AP and the
/// baseline (the ship model converts them to body axes once). Nothing of the file as
/// written is kept but the offsets path as given (for messages).
#[derive(Clone, Debug)]
pub struct ShipConfig {
    /// The ship file.
    pub path: PathBuf,
    /// A name for reports.
    pub name: String,
    /// `hull.offsets` as written (relative to the ship file; for messages).
    pub offsets: PathBuf,
    /// Absolute path of the offsets file.
    pub offsets_path: PathBuf,
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Design draught (even keel), m.
    pub draught_m: f64,
    /// Weather-tight closing height, m above baseline (`None`: top of the offsets).
    pub closed_at_m: Option<f64>,
    /// Mass properties.
    pub mass: MassConfig,
    /// Added masses given.
    pub added_mass: AddedMassConfig,
    /// Resistance curve.
    pub resistance: ResistanceConfig,
    /// Wetted surface of the resistance, m² (`None`: hull and transom at the design
    /// draught).
    pub wetted_surface_m2: Option<f64>,
    /// Propellers.
    pub propellers: PropellersConfig,
    /// Rudders.
    pub rudders: RuddersConfig,
    /// Rudder limit, rad.
    pub rudder_max_rad: f64,
    /// Steering-gear rate, rad/s.
    pub rudder_rate_rad_s: f64,
    /// Manoeuvring hull.
    pub manoeuvring: ManoeuvringConfig,
    /// Damping.
    pub damping: DampingConfig,
    /// Water density, kg/m³.
    pub rho_kg_m3: f64,
    /// Kinematic viscosity, m²/s.
    pub nu_m2_s: f64,
    /// Gravity, m/s².
    pub g_m_s2: f64,
    /// Frequency-domain data source.
    pub hydrodynamics: HydrodynamicsSource,
}

/// A resistance table `[[Fn, C], …]`: Fn strictly increasing in [0, 2], the
/// coefficient (C_R or C_T, ≈ 10⁻³ for a ship) in [−0.1, 0.1].
fn coefficient_table(
    c: &Checker,
    key: &str,
    rows: &[[f64; 2]],
) -> Result<(Vec<f64>, Vec<f64>), ConfigError> {
    let (froude, coefficient) = c.increasing_table(key, rows)?;
    for (i, row) in rows.iter().enumerate() {
        if !((0.0..=2.0).contains(&row[0]) && (-0.1..=0.1).contains(&row[1])) {
            return Err(c.error(
                &format!("{key}[{i}]"),
                format!("{row:?}"),
                "[Fn in [0, 2], coefficient in [-0.1, 0.1]]",
            ));
        }
    }
    Ok((froude, coefficient))
}

/// `[water]`, validated: ρ, ν, g.
struct Water {
    rho_kg_m3: f64,
    nu_m2_s: f64,
    g_m_s2: f64,
}

impl ShipConfig {
    /// Read and validate a ship file.
    ///
    /// # Errors
    /// Any [`ConfigError`]: unreadable file, bad TOML, unknown key, value out of range.
    pub fn from_file(path: &Path) -> Result<Self, ConfigError> {
        let text = read_config_input(path)?;
        let raw: RawShip = parse_toml_as(&text, path, FileKind::Ship)?;
        Self::validate(raw, path)
    }

    /// Validate a parsed ship file: each section in the file's order, then the
    /// positions against the hull's box (which needs the offsets), then the
    /// hydrodynamic data source.
    ///
    /// # Errors
    /// [`ConfigError::OutOfRange`] naming the key and the allowed range.
    pub fn validate(raw: RawShip, path: &Path) -> Result<Self, ConfigError> {
        let c = Checker::new(path);
        let h = &raw.hull;
        let lpp = raw.hull.check(&c)?;
        let top = h.closed_at_m.unwrap_or(100.0);
        let mass = raw.mass.check(&c, lpp, top)?;
        let added_mass = raw.added_mass.check(&c)?;
        let (resistance, wetted_surface_m2) = raw.resistance.check(&c)?;
        let propellers = raw.propellers.check(&c)?;
        let (rudders, max_deg, rate_deg) = raw.rudders.check(&c, lpp)?;
        let manoeuvring = raw.manoeuvring.check(&c, h.draught_m)?;
        let damping = raw.damping.check(&c, lpp)?;
        let water = raw.water.check(&c)?;
        let base = path.parent().unwrap_or_else(|| Path::new("."));
        let offsets_path = base.join(&h.offsets);
        let bounds = PositionBounds::of_offsets(&c, h, &offsets_path, lpp)?;
        let (p, rd, mv) = (&raw.propellers, &raw.rudders, &raw.manoeuvring);
        bounds.x("propellers.x_ap_m", p.x_ap_m)?;
        bounds.y("propellers.y_m", p.y_m)?;
        bounds.z("propellers.z_bl_m", p.z_bl_m)?;
        bounds.x("rudders.x_ap_m", rd.x_ap_m)?;
        bounds.y("rudders.y_m", rd.y_m)?;
        bounds.z("rudders.z_bl_m", rd.z_bl_m)?;
        if let Some(x) = rd.hull_force_x_ap_m {
            bounds.x("rudders.hull_force_x_ap_m", x)?;
        }
        if let Some(z) = mv.side_force_z_bl_m {
            bounds.z("manoeuvring.side_force_z_bl_m", z)?;
        }
        let hydrodynamics = raw.hydrodynamics.check(&c, &bounds, base, &raw)?;
        Ok(Self {
            hydrodynamics,
            path: path.to_path_buf(),
            name: raw.name.clone(),
            offsets: h.offsets.clone(),
            offsets_path,
            lpp_m: lpp,
            draught_m: h.draught_m,
            closed_at_m: h.closed_at_m,
            mass,
            added_mass,
            resistance,
            wetted_surface_m2,
            propellers,
            rudders,
            rudder_max_rad: max_deg.to_radians(),
            rudder_rate_rad_s: rate_deg.to_radians(),
            manoeuvring,
            damping,
            rho_kg_m3: water.rho_kg_m3,
            nu_m2_s: water.nu_m2_s,
            g_m_s2: water.g_m_s2,
        })
    }
}

impl PositionBounds<'_> {
    /// The box of the hull whose offsets are at `offsets_path` (`hull.offsets` of `h`,
    /// read here: an unreadable file is an error naming that key).
    fn of_offsets<'c>(
        c: &'c Checker,
        h: &RawHull,
        offsets_path: &Path,
        lpp_m: f64,
    ) -> Result<PositionBounds<'c>, ConfigError> {
        c.input_file(
            "hull.offsets",
            &h.offsets,
            offsets_path,
            "a readable offsets CSV relative to the ship file",
        )?;
        let offsets = read_offsets(offsets_path).map_err(|e| match e {
            ConfigError::Io { path, source } => c.error(
                "hull.offsets",
                format!("\"{}\"", h.offsets.display()),
                &format!(
                    "a readable offsets CSV relative to the ship file ({}: {source})",
                    path.display()
                ),
            ),
            other => other,
        })?;
        let points = || offsets.stations.iter().flat_map(|s| s.points.iter());
        Ok(PositionBounds {
            c,
            lpp_m,
            beam_m: 2.0 * points().map(|p| p.half_breadth_m).fold(0.0, f64::max),
            draught_m: h.draught_m,
            top_m: points()
                .map(|p| p.z_bl_m)
                .fold(h.closed_at_m.unwrap_or(0.0), f64::max),
        })
    }
}

impl RawHull {
    /// `lpp_m`, `closed_at_m`, `draught_m` (below the closing height, or 100 m); the
    /// length, m.
    fn check(&self, c: &Checker) -> Result<f64, ConfigError> {
        let lpp = c.in_open_closed("hull.lpp_m", self.lpp_m, 0.0, 500.0, "m")?;
        if let Some(z) = self.closed_at_m {
            c.in_open_closed("hull.closed_at_m", z, 0.0, 100.0, "m")?;
        }
        let top = self.closed_at_m.unwrap_or(100.0);
        c.in_open_closed(
            "hull.draught_m",
            self.draught_m,
            0.0,
            top,
            "m (below the closing height)",
        )?;
        Ok(lpp)
    }
}

impl RawMass {
    /// `[mass]` for a hull of length `lpp` closed at `top` (m above the baseline).
    fn check(&self, c: &Checker, lpp: f64, top: f64) -> Result<MassConfig, ConfigError> {
        let m = self;
        if let Some(v) = m.volume_m3 {
            c.in_open_closed("mass.volume_m3", v, 0.0, 1.0e7, "m³")?;
        }
        c.in_closed(
            "mass.lcg_m",
            m.lcg_m,
            -0.5 * lpp,
            1.5 * lpp,
            "m from the AP",
        )?;
        c.in_open_closed(
            "mass.kg_m",
            m.kg_m,
            0.0,
            top,
            "m above the baseline, below the closing height",
        )?;
        let roll_inertia = match (m.roll_period_s, m.kxx_m) {
            (Some(t), None) => RollInertia::Period {
                roll_period_s: c.in_open_closed("mass.roll_period_s", t, 0.0, 200.0, "s")?,
            },
            (None, Some(k)) => RollInertia::Gyradius {
                kxx_m: c.in_open_closed("mass.kxx_m", k, 0.0, lpp, "m")?,
            },
            (Some(t), Some(_)) => {
                return Err(c.error(
                    "mass.roll_period_s",
                    t,
                    "given alone: give roll_period_s or kxx_m, not both",
                ));
            }
            (None, None) => {
                return Err(c.error(
                    "mass.roll_period_s",
                    "missing",
                    "given: give roll_period_s or kxx_m",
                ));
            }
        };
        c.in_open_closed("mass.kyy_m", m.kyy_m, 0.0, lpp, "m")?;
        if let Some(k) = m.kzz_m {
            c.in_open_closed("mass.kzz_m", k, 0.0, lpp, "m")?;
        }
        Ok(MassConfig {
            volume_m3: m.volume_m3,
            lcg_m: m.lcg_m,
            kg_m: m.kg_m,
            roll_inertia,
            kyy_m: m.kyy_m,
            kzz_m: m.kzz_m.unwrap_or(m.kyy_m),
        })
    }
}

impl RawAddedMass {
    /// `[added_mass]`: diagonal entries ≥ 0, couplings of either sign.
    fn check(&self, c: &Checker) -> Result<AddedMassConfig, ConfigError> {
        let a = self;
        for (key, v) in [
            ("added_mass.a11_kg", a.a11_kg),
            ("added_mass.a22_kg", a.a22_kg),
            ("added_mass.a33_kg", a.a33_kg),
            ("added_mass.a44_kg_m2", a.a44_kg_m2),
            ("added_mass.a55_kg_m2", a.a55_kg_m2),
            ("added_mass.a66_kg_m2", a.a66_kg_m2),
        ] {
            if let Some(v) = v {
                c.in_closed(key, v, 0.0, 1.0e16, "(≥ 0)")?;
            }
        }
        for (key, v) in [
            ("added_mass.a24_kg_m", a.a24_kg_m),
            ("added_mass.a26_kg_m", a.a26_kg_m),
        ] {
            if let Some(v) = v {
                c.in_closed(key, v, -1.0e16, 1.0e16, "kg·m")?;
            }
        }
        if let Some(f) = a.roll_added_fraction {
            c.in_closed("added_mass.roll_added_fraction", f, 0.0, 0.9, "")?;
        }
        Ok(AddedMassConfig {
            a11_kg: a.a11_kg,
            a22_kg: a.a22_kg,
            a33_kg: a.a33_kg,
            a44_kg_m2: a.a44_kg_m2,
            a55_kg_m2: a.a55_kg_m2,
            a66_kg_m2: a.a66_kg_m2,
            a26_kg_m: a.a26_kg_m,
            a24_kg_m: a.a24_kg_m.unwrap_or(0.0),
            roll_added_fraction: a.roll_added_fraction,
        })
    }
}

impl RawResistance {
    /// `[resistance]`: the curve and the wetted surface given.
    fn check(&self, c: &Checker) -> Result<(ResistanceConfig, Option<f64>), ConfigError> {
        let r = self;
        let resistance = match r.method.as_str() {
            "ittc57" => {
                let rows = r.residual.as_deref().unwrap_or(&[]);
                let (froude, cr) = coefficient_table(c, "resistance.residual", rows)?;
                let form_factor = c.in_closed(
                    "resistance.form_factor",
                    r.form_factor.unwrap_or(0.0),
                    0.0,
                    2.0,
                    "",
                )?;
                let allowance = c.in_closed(
                    "resistance.allowance",
                    r.allowance.unwrap_or(0.0),
                    -0.01,
                    0.01,
                    "",
                )?;
                ResistanceConfig::Ittc57 {
                    form_factor,
                    allowance,
                    froude,
                    cr,
                }
            }
            "ct_table" => {
                let rows = r.ct.as_deref().unwrap_or(&[]);
                let (froude, ct) = coefficient_table(c, "resistance.ct", rows)?;
                ResistanceConfig::CtTable { froude, ct }
            }
            other => {
                return Err(c.error(
                    "resistance.method",
                    format!("\"{other}\""),
                    "\"ittc57\" or \"ct_table\"",
                ));
            }
        };
        if let Some(s) = r.wetted_surface_m2 {
            c.in_open_closed("resistance.wetted_surface_m2", s, 0.0, 1.0e6, "m²")?;
        }
        Ok((resistance, r.wetted_surface_m2))
    }
}

impl RawPropellers {
    /// `[propellers]`; the position is checked against the hull's box later
    /// ([`ShipConfig::validate`]).
    fn check(&self, c: &Checker) -> Result<PropellersConfig, ConfigError> {
        let p = self;
        if !(1..=2).contains(&p.count) {
            return Err(c.error("propellers.count", p.count, "1 or 2"));
        }
        c.in_open_closed("propellers.diameter_m", p.diameter_m, 0.0, 20.0, "m")?;
        if p.kt.is_empty() {
            return Err(c.error(
                "propellers.kt",
                format!("{:?}", p.kt),
                "a non-empty list of finite coefficients",
            ));
        }
        for (i, &k) in p.kt.iter().enumerate() {
            c.in_closed(&format!("propellers.kt[{i}]"), k, -10.0, 10.0, "")?;
        }
        c.in_closed("propellers.wake_fraction", p.wake_fraction, 0.0, 0.8, "")?;
        c.in_closed(
            "propellers.thrust_deduction",
            p.thrust_deduction,
            0.0,
            0.8,
            "",
        )?;
        Ok(PropellersConfig {
            count: p.count,
            diameter_m: p.diameter_m,
            kt: p.kt.clone(),
            wake_fraction: p.wake_fraction,
            thrust_deduction: p.thrust_deduction,
            x_ap_m: p.x_ap_m,
            y_m: p.y_m,
            z_bl_m: p.z_bl_m,
        })
    }
}

impl RawRudders {
    /// `[rudders]` (the positions are checked against the hull's box later), with the
    /// angle limit and the rate in degrees and degrees per second; `lpp` gives the
    /// default x of the hull force.
    fn check(&self, c: &Checker, lpp: f64) -> Result<(RuddersConfig, f64, f64), ConfigError> {
        let rd = self;
        if !(1..=2).contains(&rd.count) {
            return Err(c.error("rudders.count", rd.count, "1 or 2"));
        }
        c.in_open_closed("rudders.area_m2", rd.area_m2, 0.0, 500.0, "m²")?;
        c.in_open_closed("rudders.span_m", rd.span_m, 0.0, 50.0, "m")?;
        let max_deg = c.in_open_closed(
            "rudders.max_angle_deg",
            rd.max_angle_deg.unwrap_or(35.0),
            0.0,
            90.0,
            "degrees",
        )?;
        let rate_deg = c.in_open_closed(
            "rudders.rate_deg_s",
            rd.rate_deg_s.unwrap_or(2.3),
            0.0,
            90.0,
            "degrees per second",
        )?;
        for (key, v, hi) in [
            ("rudders.drag_deduction", rd.drag_deduction, 1.0),
            ("rudders.hull_interaction", rd.hull_interaction, 2.0),
            ("rudders.flow_straightening", rd.flow_straightening, 2.0),
            ("rudders.slipstream_kappa", rd.slipstream_kappa, 2.0),
            ("rudders.wake_ratio", rd.wake_ratio, 3.0),
        ] {
            if let Some(v) = v {
                c.in_closed(key, v, 0.0, hi, "")?;
            }
        }
        let rudders = RuddersConfig {
            count: rd.count,
            area_m2: rd.area_m2,
            span_m: rd.span_m,
            x_ap_m: rd.x_ap_m,
            y_m: rd.y_m,
            z_bl_m: rd.z_bl_m,
            drag_deduction: rd.drag_deduction.unwrap_or(0.3),
            hull_interaction: rd.hull_interaction.unwrap_or(0.2),
            hull_force_x_ap_m: rd.hull_force_x_ap_m.unwrap_or(0.05 * lpp),
            flow_straightening: rd.flow_straightening.unwrap_or(0.5),
            slipstream_kappa: rd.slipstream_kappa.unwrap_or(0.5),
            wake_ratio: rd.wake_ratio.unwrap_or(1.0),
        };
        Ok((rudders, max_deg, rate_deg))
    }
}

impl RawManoeuvring {
    /// `[manoeuvring]`; the side force's height (default half the design draught
    /// `draught_m`) is checked against the hull's box later.
    fn check(&self, c: &Checker, draught_m: f64) -> Result<ManoeuvringConfig, ConfigError> {
        let mv = self;
        for (key, v) in [
            ("manoeuvring.yv", mv.yv),
            ("manoeuvring.yr", mv.yr),
            ("manoeuvring.nv", mv.nv),
            ("manoeuvring.nr", mv.nr),
        ] {
            if let Some(v) = v {
                c.in_closed(key, v, -1.0, 1.0, "(non-dimensional, prime system)")?;
            }
        }
        if let Some(cd) = mv.cross_flow_cd {
            c.in_closed("manoeuvring.cross_flow_cd", cd, 0.0, 5.0, "")?;
        }
        Ok(ManoeuvringConfig {
            yv: mv.yv,
            yr: mv.yr,
            nv: mv.nv,
            nr: mv.nr,
            cross_flow_cd: mv.cross_flow_cd.unwrap_or(0.6),
            side_force_z_bl_m: mv.side_force_z_bl_m.unwrap_or(0.5 * draught_m),
        })
    }
}

impl RawDamping {
    /// `[damping]`: ratios of critical in [0, 2], the quadratic roll term ≥ 0;
    /// `roll_model` one of `"linear"`, `"ikeda"`; with `"ikeda"` no `roll_zeta` or
    /// `roll_quadratic_n_m_s2` (Ikeda's method replaces them), bilge keels of length in
    /// (0, Lpp] m and breadth in (0, 5] m given together, centred in [0, Lpp] m.
    fn check(&self, c: &Checker, lpp_m: f64) -> Result<DampingConfig, ConfigError> {
        let d = self;
        for (key, v) in [
            ("damping.roll_zeta", d.roll_zeta),
            ("damping.heave_zeta", d.heave_zeta),
            ("damping.pitch_zeta", d.pitch_zeta),
        ] {
            if let Some(v) = v {
                c.in_closed(key, v, 0.0, 2.0, "(fraction of critical)")?;
            }
        }
        if let Some(q) = d.roll_quadratic_n_m_s2 {
            c.in_closed("damping.roll_quadratic_n_m_s2", q, 0.0, 1.0e15, "N·m·s²")?;
        }
        let roll_model = match d.roll_model.as_deref().unwrap_or("linear") {
            "linear" => {
                for (key, given) in [
                    ("damping.bilge_keel_length_m", d.bilge_keel_length_m),
                    ("damping.bilge_keel_breadth_m", d.bilge_keel_breadth_m),
                    ("damping.bilge_keel_x_ap_m", d.bilge_keel_x_ap_m),
                ] {
                    if let Some(v) = given {
                        return Err(c.error(key, v, "only with damping.roll_model = \"ikeda\""));
                    }
                }
                RollModel::Linear
            }
            "ikeda" => {
                for (key, given) in [
                    ("damping.roll_zeta", d.roll_zeta),
                    ("damping.roll_quadratic_n_m_s2", d.roll_quadratic_n_m_s2),
                ] {
                    if let Some(v) = given {
                        return Err(c.error(
                            key,
                            v,
                            "not with damping.roll_model = \"ikeda\" (remove it: Ikeda's method gives the roll damping)",
                        ));
                    }
                }
                let bilge_keels = match (d.bilge_keel_length_m, d.bilge_keel_breadth_m) {
                    (None, None) => {
                        if let Some(x) = d.bilge_keel_x_ap_m {
                            return Err(c.error(
                                "damping.bilge_keel_x_ap_m",
                                x,
                                "with damping.bilge_keel_length_m and damping.bilge_keel_breadth_m",
                            ));
                        }
                        None
                    }
                    (Some(length_m), Some(breadth_m)) => Some(BilgeKeelConfig {
                        length_m: c.in_open_closed(
                            "damping.bilge_keel_length_m",
                            length_m,
                            0.0,
                            lpp_m,
                            "m (at most Lpp)",
                        )?,
                        breadth_m: c.in_open_closed(
                            "damping.bilge_keel_breadth_m",
                            breadth_m,
                            0.0,
                            5.0,
                            "m",
                        )?,
                        x_ap_m: c.in_closed(
                            "damping.bilge_keel_x_ap_m",
                            d.bilge_keel_x_ap_m.unwrap_or(0.5 * lpp_m),
                            0.0,
                            lpp_m,
                            "m from the AP",
                        )?,
                    }),
                    (Some(v), None) => {
                        return Err(c.error(
                            "damping.bilge_keel_breadth_m",
                            format!("missing (length {v} m given)"),
                            "in (0, 5] m, given with damping.bilge_keel_length_m",
                        ));
                    }
                    (None, Some(v)) => {
                        return Err(c.error(
                            "damping.bilge_keel_length_m",
                            format!("missing (breadth {v} m given)"),
                            "in (0, Lpp] m, given with damping.bilge_keel_breadth_m",
                        ));
                    }
                };
                RollModel::Ikeda { bilge_keels }
            }
            other => {
                return Err(c.error(
                    "damping.roll_model",
                    format!("\"{other}\""),
                    "one of \"linear\", \"ikeda\"",
                ));
            }
        };
        Ok(DampingConfig {
            roll_zeta: d.roll_zeta.unwrap_or(0.05),
            roll_quadratic_n_m_s2: d.roll_quadratic_n_m_s2.unwrap_or(0.0),
            heave_zeta: d.heave_zeta.unwrap_or(0.2),
            pitch_zeta: d.pitch_zeta.unwrap_or(0.2),
            roll_model,
        })
    }
}

impl RawWater {
    /// `[water]`, defaults applied.
    fn check(&self, c: &Checker) -> Result<Water, ConfigError> {
        let w = self;
        let rho_kg_m3 = c.in_closed(
            "water.density_kg_m3",
            w.density_kg_m3.unwrap_or(crate::units::RHO_SEA_KG_M3),
            900.0,
            1100.0,
            "kg/m³",
        )?;
        let nu_m2_s = c.in_open_closed(
            "water.kinematic_viscosity_m2_s",
            w.kinematic_viscosity_m2_s
                .unwrap_or(crate::units::NU_SEA_M2_S),
            0.0,
            1e-4,
            "m²/s",
        )?;
        let g_m_s2 = c.in_closed(
            "water.gravity_m_s2",
            w.gravity_m_s2.unwrap_or(crate::units::G_M_S2),
            9.7,
            9.9,
            "m/s²",
        )?;
        Ok(Water {
            rho_kg_m3,
            nu_m2_s,
            g_m_s2,
        })
    }
}

impl RawHydrodynamics {
    /// `[hydrodynamics]`: the WAMIT origin in the hull's box `bounds`, ULEN, and the
    /// source with its files (relative to the ship file's folder `base`); the origin
    /// defaults come from `ship`'s LCG and draught.
    fn check(
        &self,
        c: &Checker,
        bounds: &PositionBounds<'_>,
        base: &Path,
        ship: &RawShip,
    ) -> Result<HydrodynamicsSource, ConfigError> {
        let hd = self;
        if let Some(x) = hd.origin_x_ap_m {
            bounds.x("hydrodynamics.origin_x_ap_m", x)?;
        }
        if let Some(z) = hd.origin_z_bl_m {
            bounds.z("hydrodynamics.origin_z_bl_m", z)?;
        }
        if let Some(u) = hd.ulen_m {
            c.in_open_closed("hydrodynamics.ulen_m", u, 0.0, 1000.0, "m")?;
        }
        let files = || {
            hd.files.as_ref().map(|f| base.join(f)).ok_or_else(|| {
                c.error(
                    "hydrodynamics.files",
                    "missing",
                    "given for an imported data set (path relative to the ship file)",
                )
            })
        };
        Ok(match hd.source.as_deref() {
            None | Some("strip") => HydrodynamicsSource::Strip,
            Some("wamit") => {
                let stem = files()?;
                let mut radiation = stem.as_os_str().to_owned();
                radiation.push(".1");
                if !Path::new(&radiation).is_file() {
                    return Err(c.error(
                        "hydrodynamics.files",
                        format!("\"{}\"", stem.display()),
                        "the stem of an existing WAMIT .1 file",
                    ));
                }
                HydrodynamicsSource::Wamit {
                    stem,
                    ulen_m: c.in_open_closed(
                        "hydrodynamics.ulen_m",
                        hd.ulen_m.unwrap_or(1.0),
                        0.0,
                        1000.0,
                        "m",
                    )?,
                    origin_x_ap_m: hd.origin_x_ap_m.unwrap_or(ship.mass.lcg_m),
                    origin_z_bl_m: hd.origin_z_bl_m.unwrap_or(ship.hull.draught_m),
                }
            }
            Some("veres") => {
                let re7 = files()?;
                if !re7.is_file() {
                    return Err(c.error(
                        "hydrodynamics.files",
                        format!("\"{}\"", re7.display()),
                        "an existing Veres .re7 file",
                    ));
                }
                let re8 = Some(re7.with_extension("re8")).filter(|p| p.is_file());
                HydrodynamicsSource::Veres { re7, re8 }
            }
            Some(other) => {
                return Err(c.error(
                    "hydrodynamics.source",
                    format!("\"{other}\""),
                    "\"strip\", \"wamit\" or \"veres\"",
                ));
            }
        })
    }
}
