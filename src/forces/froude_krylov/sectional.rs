//! The fast path: per station, the section clipped by the zero line of a local pressure
//! field fitted to the incident wave, plus a linear correction tabulated per run.
//!
//! ## The local pressure field
//! Station s is the hull section in the body plane x = x_s, with the reference point
//! r_s = (x_s, 0, z_s) on its centreline at its calm-water waterline (body axes). At its
//! current along-wave coordinate ξ_s the component phases are θ_sj = ω_j t − k_j ξ_s + ε_j.
//! With w = h·(r − r_s) the in-plane along-wave offset of a section point (h the wave
//! direction in body axes) and Z its depth, the pressure head of [`super`] is replaced by
//!
//! - Z < 0: p/ρg = Z + ζ + σ w (the hydrostatic extension of a line surface),
//! - Z ≥ 0: p/ρg = (1 − η) Z + ζ + σ w + ½ c₂ Z² − τ Z w,
//!
//! continuous at Z = 0. Each parameter is a sum over the components of a_j cos θ_sj or
//! a_j sin θ_sj times a factor fixed per run, station and component:
//!
//! - across the section, the line through the true elevations at the two sides y = ±b
//!   (b the calm-water waterline half breadth; the waterline meets the hull there, where
//!   the non-linearity lives): ζ = Σ a cos u cos θ, σ = Σ a k sinc u sin θ, with
//!   u = k b |sin μ|;
//! - in depth, the least-squares fits of e^{−kZ} over the calm-water draught D that are
//!   exact at the surface: 1 − κ₁Z + ½κ₂Z² for the elevation term (η = Σ κ₁ a cos u cos θ,
//!   c₂ = Σ κ₂ a cos u cos θ) and 1 − κZ for the slope term (τ = Σ κ a k sinc u sin θ);
//! - along the ship, the average of the wave over the station's strip of the trapezoidal
//!   rule, sinc(k_x w_s/2) with k_x = k cos θ₀ |cos μ|: stations 5 m apart cannot resolve
//!   shorter waves, whose forces cancel along the hull;
//! - the x-derivatives of ζ, σ, η, c₂ and τ (the phases vary with x_s), so that the
//!   field is a consistent 3-D field between stations.
//!
//! That is ten sums per station, one `sin_cos` per component for all of them.
//!
//! ## The force of a station
//! The wet region is the section polygon clipped by the zero line of the linear part of
//! each piece and by Z = 0 ([`PreparedPolygon::clip2`]): above the mean level the local
//! incident surface, below it the trough line with its depth decay. With Gauss's
//! theorem, −∮ p n dl = −∫_A ∇p dA + ∫_cut p n dl; ∇p is affine in the section, so the
//! integral needs the area and the first, second and third moments of the two pieces,
//! and the cut term, where only the quadratic part ½c₂Z² − τZw is not zero, is a line
//! integral along the trough line (Simpson, exact). Moments are r × ∇p over the same
//! areas. Per unit length this gives all six components about the CG (surge from the
//! x-gradient: −∫ ∂p/∂x dV and its levers); the ship sums the stations with the
//! trapezoidal weights. In calm water it is [`HydrostaticForce`](crate::forces::hydrostatic::HydrostaticForce)
//! to round-off.
//!
//! ## The linear correction
//! The field is exact at first order near the surface and its clipping keeps the
//! hydrostatics non-linear (heel, deck edge, waterplane in crest and trough), but its
//! decay and its transverse shape are fitted. The exact linear Froude–Krylov force of
//! the calm-water section is added, and the model's own first-order part taken away:
//!
//! F_s = f_s(state, waves) + Σ_j Re[a_j e^{iθ_sj} E_sj(μ)] − J_s · (field parameters at rest).
//!
//! - E_sj(μ): the exact linear force of the calm-water wetted section per unit complex
//!   amplitude at the reference point: −ρg ∮ e^{−kz − iksy} (n_y, n_z, n_K) dl for sway,
//!   heave and roll (s = sin μ, z down from the waterline), the surge force
//!   ikρg cos μ ∫_A e^{−kz − iksy} dA and its levers in pitch and yaw (exact integrals of
//!   the exponential along each straight contour segment; the area integrals by Gauss's
//!   theorem with fields vanishing on the waterline), times the strip average. It
//!   depends on μ only through sin μ (times cos μ for surge and its levers): tabulated
//!   per run, station and component on 33 points of |sin μ| ∈ [0, 1], interpolated
//!   linearly, the sign of sin μ by the port–starboard symmetry; μ = β − ψ.
//! - J_s: the model's first-order response at the calm-water position, by central
//!   differences of f_s in each of the fourteen field parameters (per ship); it is
//!   linear in the sums, so taking it away costs nothing per component.
//!
//! At small wave height and small motion F_s is the exact linear Froude–Krylov force of
//! the strip (`tests/froude_krylov.rs`, linear check); at large motion the hydrostatics
//! and the near-surface pressure stay non-linear, and the depth decay follows the
//! section through the curvature terms.
//!
//! ## Assumptions and limits
//! - What is linear: the deviation of the pressure from the fitted field, taken on the
//!   calm-water section, and the cubic and higher terms of the depth fit.
//! - One line per section across the beam: a wave shorter than the beam meets the hull
//!   sides where the line passes through its elevation, but in between the line cannot
//!   follow it. Where a wide, flat, shallow bottom lies near the surface (the RoPax's
//!   buttocks near the transom) in beam seas this matters: there the pitch moment
//!   differed from the panel path by 10–18 % of its spread and the roll moment by about
//!   5 % in the development runs (not a test); the acceptance test
//!   `val_sectional_matches_panel_in_irregular_waves` holds the stern-quartering seed
//!   case within 3 %.
//! - Along x, the trapezoidal rule on the given stations with each wave averaged over
//!   the station's strip; the surge force, a small difference of the end pressures, keeps
//!   the largest error (about 8 % of its spread in the seed's sea).
//!
//! ## Cost
//! Per evaluation, per station and component: one `sin_cos`, the ten field sums at two
//! heading nodes and the correction at two nodes (44 multiply-adds against f32 tables).
//! Per station: two two-line clips with moments up to the third (one where the local
//! wave lies below the mean level across the whole section: nothing is above it). No
//! allocation, no dispatch. Per run: the tables (stations × components × 33 × 32 bytes
//! in f32, interleaved by blocks of eight components: 9.4 MB for the RoPax with 150
//! components) and their integrals.
//!
//! ## References
//! - N. Salvesen, E. O. Tuck, O. Faltinsen, "Ship motions and sea loads", Trans. SNAME
//!   78 (1970), eqs. 20–23 (the strip Froude–Krylov force).
//! - J. Matusiak, "On the modelling of irregular waves in the non-linear ship dynamics
//!   method Laidyn", 18th Int. Conf. on Hydrodynamics in Ship Design, Safety and
//!   Operation (HydroNav), Gdańsk 2010 (the sectional non-linear Froude–Krylov forces).

use std::sync::{Mutex, OnceLock, PoisonError};

use nalgebra::Vector3;
use rustfft::num_complex::Complex64;

#[cfg(target_arch = "x86_64")]
use super::sectional_avx2::{self, PassInput};
use super::{Placement, PreparedWaves, WaveForce, WettedHull};
use crate::error::WaveForceError;
use crate::forces::Force6;
use crate::hull::section::{HalfPlane, PreparedPolygon, SectionMoments};
use crate::hydro::strip_excitation::exponential_moments;
use crate::state::State;
use crate::trig::{Arith, Fused, Plain, REDUCTION_LIMIT_RAD, Reference, Simd};
use crate::waves::realisation::WaveComponents;

/// Points of the |sin μ| table, uniform on [0, 1]: spacing 1/32.
pub const HEADING_NODES: usize = 33;

/// A straight segment of a calm-water wetted contour (starboard half), section
/// coordinates y (starboard) and z down from the waterline.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Segment {
    start_m: [f64; 2],
    end_m: [f64; 2],
    /// Unit normal out of the hull, (n_y, n_z).
    normal: [f64; 2],
    length_m: f64,
}

/// Number of parameters of a station's local pressure field.
const FIELD_PARAMETERS: usize = 14;

/// Number of wave sums per station (module docs).
pub(super) const SUMS: usize = 10;

/// Components per lane block of the hot loop: the partial sums of each wave sum, and
/// the padding of a run's components (one AVX2 register of f64).
pub(super) const LANES: usize = 8;

/// Partial sums per wave sum in the hot loop: one 256-bit register of f64, so that the
/// ten field sums (or the six table sums) stay in the sixteen AVX2 registers; each lane
/// block of [`LANES`] components adds into them in two halves.
pub(super) const ACCUMULATORS: usize = 4;

/// Columns of a run's table per station and heading node, each over the components:
/// the amplitudes of the field's elevation term a·A·cos u and slope term a·A·k·sinc u
/// (A the strip average, u = k b |sin μ|), then the exact linear section force per unit
/// complex amplitude times a·A, one real number per DOF: for the port–starboard
/// symmetric section each DOF's force is purely real (heave, yaw lever) or purely
/// imaginary (surge, sway, roll, pitch lever), see [`EXACT_IS_REAL`].
pub(super) const NODE_COLUMNS: usize = 8;

/// Whether the exact linear force of each DOF (surge / cos μ, sway, heave, roll, pitch
/// lever / cos μ, yaw lever / cos μ) is real (its column holds Re E and the force is
/// Σ cos θ · Re E) or imaginary (the column holds Im E, the force is −Σ sin θ · Im E).
pub(super) const EXACT_IS_REAL: [bool; 6] = [false, false, true, false, false, true];

/// Columns per station that do not depend on the heading: the depth-fit rates κ₁, κ₂
/// (elevation term) and κ (slope term) of each component.
pub(super) const STATION_COLUMNS: usize = 3;

/// The local pressure field of one station (module docs): with w = h·(r − r_s) the
/// in-plane along-wave offset, above the mean level p/ρg = Z + ζ + σw, below it
/// p/ρg = (1 − η)Z + ζ + σw + ½c₂Z² − τZw, and the derivatives of ζ, σ, η along x.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct LocalField {
    /// Elevation ζ at the reference point, m.
    zeta_m: f64,
    /// Decay η of the dynamic head with depth at the mean level (dimensionless).
    eta: f64,
    /// Slope vector σ (h_y, h_z) in the section plane (dimensionless).
    slope: [f64; 2],
    /// ∂ζ/∂x (dimensionless).
    dzeta_dx: f64,
    /// ∂σ/∂x (h_y, h_z), 1/m.
    dslope_dx: [f64; 2],
    /// ∂η/∂x, 1/m.
    deta_dx: f64,
    /// Curvature c₂ of the dynamic head in depth, 1/m.
    curvature_per_m: f64,
    /// Decay of the slope with depth, τ (h_y, h_z), 1/m.
    slope_decay_per_m: [f64; 2],
    /// ∂c₂/∂x, 1/m².
    dcurvature_dx: f64,
    /// ∂τ/∂x (h_y, h_z), 1/m².
    dslope_decay_dx: [f64; 2],
}

impl LocalField {
    fn to_array(self) -> [f64; FIELD_PARAMETERS] {
        [
            self.zeta_m,
            self.eta,
            self.slope[0],
            self.slope[1],
            self.dzeta_dx,
            self.dslope_dx[0],
            self.dslope_dx[1],
            self.deta_dx,
            self.curvature_per_m,
            self.slope_decay_per_m[0],
            self.slope_decay_per_m[1],
            self.dcurvature_dx,
            self.dslope_decay_dx[0],
            self.dslope_decay_dx[1],
        ]
    }

    fn from_array(v: [f64; FIELD_PARAMETERS]) -> Self {
        Self {
            zeta_m: v[0],
            eta: v[1],
            slope: [v[2], v[3]],
            dzeta_dx: v[4],
            dslope_dx: [v[5], v[6]],
            deta_dx: v[7],
            curvature_per_m: v[8],
            slope_decay_per_m: [v[9], v[10]],
            dcurvature_dx: v[11],
            dslope_decay_dx: [v[12], v[13]],
        }
    }

    /// From the wave sums of a station (module docs) and the wave direction `h`:
    /// ζ = S₀, σ = S₁, η = S₂, c₂ = S₃, τ = S₄, ∂ζ/∂x = h_x S₅, ∂σ/∂x = −h_x S₆,
    /// ∂η/∂x = h_x S₇, ∂c₂/∂x = h_x S₈, ∂τ/∂x = −h_x S₉.
    fn from_sums(sums: &[f64; SUMS], h: [f64; 3]) -> Self {
        let (sigma, dsigma, tau) = (sums[1], -h[0] * sums[6], sums[4]);
        let dtau = -h[0] * sums[9];
        Self {
            zeta_m: sums[0],
            eta: sums[2],
            slope: [sigma * h[1], sigma * h[2]],
            dzeta_dx: h[0] * sums[5],
            dslope_dx: [dsigma * h[1], dsigma * h[2]],
            deta_dx: h[0] * sums[7],
            curvature_per_m: sums[3],
            slope_decay_per_m: [tau * h[1], tau * h[2]],
            dcurvature_dx: h[0] * sums[8],
            dslope_decay_dx: [dtau * h[1], dtau * h[2]],
        }
    }
}

/// One station prepared for the sectional path.
#[derive(Clone, Debug)]
struct Station {
    /// Body x, m.
    x_m: f64,
    /// Trapezoidal weight, m.
    weight_m: f64,
    polygon: PreparedPolygon,
    /// Body z of the reference point (the calm-water waterline at the centreline), m.
    z_ref_m: f64,
    /// The calm-water wetted contour, empty when the station is dry at rest.
    contour: Vec<Segment>,
    /// ∂f/∂(field parameter) at rest, per unit length, 6 DOF.
    jacobian: [[f64; 6]; FIELD_PARAMETERS],
    /// Half breadth over which the surface is fitted by a line, m: the calm-water
    /// waterline's, or the largest half breadth of a station dry at rest.
    fit_half_breadth_m: f64,
    /// Depth over which the decay e^{−kZ} is fitted by 1 − κZ, m: the calm-water
    /// draught (at least a tenth of the deepest station's).
    fit_depth_m: f64,
    /// The phase walk from the previous station: its spacing x_s − x_{s−1} (m; equal
    /// spacings share one bit pattern) and whether it differs from the previous
    /// station's (a new rotation); `None` for the first station.
    walk_gap: Option<(f64, bool)>,
}

/// The sectional (default) path of gravity, buoyancy and Froude–Krylov force.
#[derive(Clone, Debug)]
pub struct SectionalFroudeKrylov {
    hull: WettedHull,
    stations: Vec<Station>,
    /// Indices of the stations wet at rest (those with a table), in order.
    wet: Vec<usize>,
    /// The wave direction in body axes at the calm-water trim is
    /// (cos θ₀ cos μ, sin μ, sin θ₀ cos μ): (cos θ₀, sin θ₀).
    trim_cos_sin: (f64, f64),
    /// The instruction set of the hot loop ([`crate::trig`]).
    simd: Simd,
    /// Distance from the first to the last station, m (a bound on |ξ_s − ξ_0|).
    hull_length_m: f64,
}

impl SectionalFroudeKrylov {
    /// Prepare the stations of `hull`: body coordinates, reference points at the
    /// calm-water waterline, calm-water contours and the model's linear response.
    #[must_use]
    pub fn new(hull: &WettedHull) -> Self {
        let (z_eq, pitch_eq) = hull.equilibrium();
        let mut stations: Vec<Station> = hull
            .hull()
            .sections
            .iter()
            .map(|s| {
                let x_m = s.x_ap_m - hull.lcg_m();
                // Calm water at rest: Z = Z_G − sin θ₀ x + cos θ₀ z = 0 on the centreline.
                let z_ref_m = (pitch_eq.sin() * x_m - z_eq) / pitch_eq.cos();
                let z_wl_bl = hull.kg_m() - z_ref_m;
                let contour = calm_contour(&s.half_breadths, z_wl_bl);
                let widest = s.half_breadths.iter().map(|p| p[1]).fold(0.0, f64::max);
                let fit_half_breadth_m = contour
                    .last()
                    .map_or(widest, |seg| seg.end_m[0].max(seg.start_m[0]));
                let keel_depth = s.half_breadths.first().map_or(0.0, |p| z_wl_bl - p[0]);
                Station {
                    x_m,
                    weight_m: s.weight_m,
                    polygon: PreparedPolygon::new(&s.polygon),
                    z_ref_m,
                    contour,
                    jacobian: [[0.0; 6]; FIELD_PARAMETERS],
                    fit_half_breadth_m,
                    fit_depth_m: keel_depth,
                    walk_gap: None,
                }
            })
            .collect();
        // Spacings equal to 1e-12 m (round-off of the offsets' x minus the LCG) are
        // taken as one, so that the walk reuses the rotation along evenly spaced
        // stations; the walked positions then differ from the stations' by < 1e-10 m.
        let mut previous: Option<(f64, f64)> = None; // (x, spacing)
        for st in &mut stations {
            if let Some((x_prev, gap_prev)) = previous {
                let gap = st.x_m - x_prev;
                let same = (gap - gap_prev).abs() <= 1e-12;
                let gap = if same { gap_prev } else { gap };
                st.walk_gap = Some((gap, !same));
                previous = Some((st.x_m, gap));
            } else {
                previous = Some((st.x_m, f64::NAN));
            }
        }
        let deepest = stations.iter().map(|st| st.fit_depth_m).fold(0.0, f64::max);
        for st in &mut stations {
            st.fit_depth_m = st.fit_depth_m.max(0.1 * deepest).max(1e-3);
        }
        let mut model = Self {
            hull: hull.clone(),
            stations: Vec::new(),
            wet: Vec::new(),
            trim_cos_sin: (pitch_eq.cos(), pitch_eq.sin()),
            simd: Simd::detect(),
            hull_length_m: match (stations.first(), stations.last()) {
                (Some(a), Some(b)) => (b.x_m - a.x_m).abs(),
                _ => 0.0,
            },
        };
        let place = Placement {
            xi_g_m: 0.0,
            z_g_m: z_eq,
            along_wave_body: Vector3::x(),
            down_body: crate::frames::down_in_body(0.0, pitch_eq),
        };
        for st in &mut stations {
            st.jacobian = model.jacobian(st, &place);
        }
        model.wet = (0..stations.len())
            .filter(|&i| !stations[i].contour.is_empty())
            .collect();
        model.stations = stations;
        model
    }

    /// The same model with its hot loop on the instruction set `simd` (the default is
    /// [`Simd::detect`]; a set the CPU lacks falls back to the portable build).
    #[must_use]
    pub fn with_simd(mut self, simd: Simd) -> Self {
        self.simd = if simd == Simd::Avx2Fma && Simd::detect() != Simd::Avx2Fma {
            Simd::Portable
        } else {
            simd
        };
        self
    }

    /// Number of stations, and of those wet at rest.
    #[must_use]
    pub fn station_counts(&self) -> (usize, usize) {
        (self.stations.len(), self.wet.len())
    }

    /// The model force of one station per unit length (6 DOF, body axes about the CG)
    /// in the local field `field` (module docs).
    fn section_force(&self, st: &Station, place: &Placement, field: &LocalField) -> [f64; 6] {
        let d = place.down_body;
        let kg = self.hull.kg_m();
        let z_s = st.z_ref_m;
        let [sy, sz] = field.slope;
        // Section coordinates (y, z_bl), body z = KG − z_bl:
        // Z = c_z + d_y y − d_z z_bl; σw = s_y y − s_z z_bl + s_z (KG − z_s).
        let z_c = place.z_g_m + d.x * st.x_m;
        let c_z = z_c + d.z * kg;
        let depth = HalfPlane::new(d.y, -d.z, c_z);
        let c_wave = field.zeta_m + sz * (kg - z_s);
        let upper = HalfPlane::new(d.y + sy, -d.z - sz, c_z + c_wave);
        let scale = 1.0 - field.eta;
        let lower = HalfPlane::new(scale * d.y + sy, -scale * d.z - sz, scale * c_z + c_wave);
        let [ty, tz] = field.slope_decay_per_m;
        let c2 = field.curvature_per_m;
        // Body point of a section point, its depth Z and τw.
        let body = |p: [f64; 2]| Vector3::new(st.x_m, p[0], kg - p[1]);
        let depth_at = |r: &Vector3<f64>| z_c + d.y * r.y + d.z * r.z;
        // The quadratic part of the lower field, ½c₂Z² − Z τw, is not zero on the cut
        // line of the linear part: its line integral (Simpson, exact for quadratics).
        let mut cut_n = Vector3::zeros();
        let mut cut_rn = Vector3::zeros();
        let quadratic = |r: &Vector3<f64>| {
            let z = depth_at(r);
            0.5 * c2 * z * z - z * (ty * r.y + tz * (r.z - z_s))
        };
        // The cut is the surface P_lin = 0 of the linear part of the lower field; per
        // unit length of the ship its outward normal times area is
        // −∇P_lin/|∇⊥P_lin| dl, in-plane the edge normal and along x −∂ₓP_lin/|∇⊥P_lin|.
        let scale_cut = 1.0 - field.eta;
        let (gy, gz) = (scale_cut * d.y + sy, scale_cut * d.z + sz);
        let grad_in_plane = (gy * gy + gz * gz).sqrt();
        let [dsy_c, dsz_c] = field.dslope_dx;
        let dx_linear = |r: &Vector3<f64>| {
            scale_cut * d.x + field.dzeta_dx + dsy_c * r.y + dsz_c * (r.z - z_s)
                - field.deta_dx * depth_at(r)
        };
        let on_cut = |p: [f64; 2], q: [f64; 2]| {
            let (rp, rq) = (body(p), body(q));
            let rm = (rp + rq) * 0.5;
            // Outward normal (region on the left of p → q): (t_z, −t_y) in (y, z_bl),
            // body z reversed; times the length.
            let (ty_, tz_) = (q[0] - p[0], q[1] - p[1]);
            let length = (ty_ * ty_ + tz_ * tz_).sqrt();
            let n_len = Vector3::new(0.0, tz_, ty_);
            let weights = [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0];
            for (r, w) in [rp, rm, rq].iter().zip(weights) {
                let f = quadratic(r);
                let n_x = if grad_in_plane > 0.0 {
                    -dx_linear(r) / grad_in_plane * length
                } else {
                    0.0
                };
                let n = n_len + Vector3::x() * n_x;
                cut_n += n * (w * f);
                cut_rn += (r * (w * f)).cross(&n);
            }
        };
        let below = st.polygon.clip2_with_cut(lower, depth, on_cut);
        // upper = depth + W with W the wave part: where W < 0 over the whole section (a
        // trough) upper ≥ 0 only where depth > 0, and nothing lies above the mean level.
        let above = if st.polygon.box_outside(HalfPlane::new(sy, -sz, c_wave)) {
            SectionMoments::default()
        } else {
            st.polygon.clip2(upper, depth.opposite())
        };
        let mut sum_f = -cut_n;
        let mut sum_m = -cut_rn;
        for (region, is_below) in [(above, false), (below, true)] {
            let a = region.first.area_m2;
            if a == 0.0 {
                continue;
            }
            // Body moments: S_y, S_z = ∫ z dA, I_yy, I_yz, I_zz.
            let s_y = region.first.moment_y_m3;
            let s_z = kg * a - region.first.moment_z_m3;
            let i_yy = region.yy_m4;
            let i_yz = kg * s_y - region.yz_m4;
            let i_zz = kg * kg * a - 2.0 * kg * region.first.moment_z_m3 + region.zz_m4;
            // ∇p/ρg = g₀ + G_y y + G_z z (module docs); above the mean level the decay
            // terms vanish.
            let (eta, c2, t, deta) = if is_below {
                (field.eta, c2, [ty, tz], field.deta_dx)
            } else {
                (0.0, 0.0, [0.0, 0.0], 0.0)
            };
            let t_vec = Vector3::new(0.0, t[0], t[1]);
            let [dsy, dsz] = field.dslope_dx;
            let a0 = 1.0 - eta + c2 * z_c + t[1] * z_s;
            let (a_y, a_z) = (c2 * d.y - t[0], c2 * d.z - t[1]);
            let b0 = field.dzeta_dx - dsz * z_s - deta * z_c;
            let (b_y, b_z) = (dsy - deta * d.y, dsz - deta * d.z);
            let g0 = d * a0 + Vector3::new(b0, sy, sz) - t_vec * z_c;
            let g_y = d * a_y - t_vec * d.y + Vector3::x() * b_y;
            let g_z = d * a_z - t_vec * d.z + Vector3::x() * b_z;
            let v1 = g0 * a + g_y * s_y + g_z * s_z;
            let v2 = g0 * s_y + g_y * i_yy + g_z * i_yz;
            let v3 = g0 * s_z + g_y * i_yz + g_z * i_zz;
            sum_f += v1;
            sum_m += Vector3::new(0.0, -v1.z, v1.y) * st.x_m
                + Vector3::new(v2.z, 0.0, -v2.x)
                + Vector3::new(-v3.y, v3.x, 0.0);
            if is_below {
                // ∂/∂x of ½c₂Z² − τZw: ½c₂' Z² − Z (τ'w), quadratic in (y, z), with
                // Z = z_c + d_y y + d_z z and τ'w = e_y y + e_z z − e_z z_s.
                let c2x = field.dcurvature_dx;
                let [e_y, e_z] = field.dslope_decay_dx;
                let e_0 = -e_z * z_s;
                // Coefficients of 1, y, z, y², yz, z².
                let q = [
                    0.5 * c2x * z_c * z_c - z_c * e_0,
                    c2x * z_c * d.y - (z_c * e_y + d.y * e_0),
                    c2x * z_c * d.z - (z_c * e_z + d.z * e_0),
                    0.5 * c2x * d.y * d.y - d.y * e_y,
                    c2x * d.y * d.z - (d.y * e_z + d.z * e_y),
                    0.5 * c2x * d.z * d.z - d.z * e_z,
                ];
                let [yyy, yyz, yzz, zzz] = body_third_moments(&region, kg);
                let plain = [a, s_y, s_z, i_yy, i_yz, i_zz];
                let times_y = [s_y, i_yy, i_yz, yyy, yyz, yzz];
                let times_z = [s_z, i_yz, i_zz, yyz, yzz, zzz];
                let dot = |m: &[f64; 6]| q.iter().zip(m).map(|(c, v)| c * v).sum::<f64>();
                let (fx, my, mz) = (dot(&plain), dot(&times_z), -dot(&times_y));
                sum_f.x += fx;
                sum_m.y += my;
                sum_m.z += mz;
            }
        }
        let rho_g = self.hull.rho_g_n_m3();
        [sum_f.x, sum_f.y, sum_f.z, sum_m.x, sum_m.y, sum_m.z].map(|v| -rho_g * v)
    }

    /// The first-order response of the station's model force at rest, by central
    /// differences in each field parameter (the force is piecewise polynomial in them;
    /// the steps leave errors far below 1e-6 of the result).
    fn jacobian(&self, st: &Station, place: &Placement) -> [[f64; 6]; FIELD_PARAMETERS] {
        // Steps: 0.1 mm of elevation; 1e-6 of decay and slope; 1e-8 /m of the rest.
        let steps = [
            1e-4, 1e-6, 1e-6, 1e-6, 1e-6, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8,
        ];
        std::array::from_fn(|p| {
            let at = |sign: f64| {
                let mut v = [0.0; FIELD_PARAMETERS];
                v[p] = sign * steps[p];
                self.section_force(st, place, &LocalField::from_array(v))
            };
            let (plus, minus) = (at(1.0), at(-1.0));
            std::array::from_fn(|m| (plus[m] - minus[m]) / (2.0 * steps[p]))
        })
    }

    /// The mean of e^{−i k_x x} over the station's strip of the trapezoidal rule, taken
    /// as centred on the station: sinc(k_x w/2), with k_x = k cos θ₀ |cos μ| the
    /// wavenumber along the ship at the calm-water trim for |sin μ| = `sin_mu_abs` (module
    /// docs). 1 for waves long against the strip, → 0 for those the stations cannot
    /// resolve.
    fn strip_average(&self, st: &Station, k_per_m: f64, sin_mu_abs: f64) -> f64 {
        let cos_mu = (1.0 - sin_mu_abs * sin_mu_abs).max(0.0).sqrt();
        let u = 0.5 * k_per_m * self.trim_cos_sin.0 * cos_mu * st.weight_m;
        if u.abs() < 1e-4 {
            1.0 - u * u / 6.0
        } else {
            u.sin() / u
        }
    }

    /// The per-run form of a realisation: the validated components (padded with zero
    /// amplitudes to a multiple of the lanes), the local-field amplitudes of every
    /// component at every station and heading node, the depth-fit rates, and the table
    /// of exact linear section forces (module docs).
    ///
    /// # Errors
    /// As [`PreparedWaves::new`].
    pub fn prepare(&self, waves: &WaveComponents) -> Result<SectionalWaves, WaveForceError> {
        let waves = PreparedWaves::new(waves)?;
        let n = waves.len();
        let padded = n.div_ceil(LANES) * LANES;
        let pad = |v: &[f64]| {
            let mut p = v.to_vec();
            p.resize(padded, 0.0);
            p
        };
        let stations = self.stations.len();
        // The heading nodes' columns are filled when a force evaluation first needs
        // them ([`SectionalFroudeKrylov::fill_node`]): a run that keeps its course
        // touches a few of the 33.
        let node_columns = NodeTables::new(stations * NODE_COLUMNS * padded);
        let mut station_columns = vec![0.0f32; stations * STATION_COLUMNS * padded];
        for (si, st) in self.stations.iter().enumerate() {
            let rates = &mut station_columns
                [si * STATION_COLUMNS * padded..(si + 1) * STATION_COLUMNS * padded];
            for j in 0..n {
                let k = waves.wavenumber_per_m()[j];
                let (k1, k2) = quadratic_decay_fit(k, st.fit_depth_m);
                rates[interleaved::<STATION_COLUMNS>(0, j)] = k1 as f32;
                rates[interleaved::<STATION_COLUMNS>(1, j)] = k2 as f32;
                rates[interleaved::<STATION_COLUMNS>(2, j)] =
                    decay_fit_rate_per_m(k, st.fit_depth_m) as f32;
            }
        }
        let largest = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        Ok(SectionalWaves {
            largest_omega_rad_s: largest(waves.omega_rad_s()),
            largest_wavenumber_per_m: largest(waves.wavenumber_per_m()),
            largest_phase_rad: largest(waves.phase_rad()),
            omega_rad_s: pad(waves.omega_rad_s()),
            wavenumber_per_m: pad(waves.wavenumber_per_m()),
            phase_rad: pad(waves.phase_rad()),
            padded,
            waves,
            node_columns,
            station_columns,
        })
    }

    /// Fill heading node `node` of every station in `columns` (a run's node columns,
    /// [`SectionalWaves`]): the field amplitudes a·A·cos u and a·A·k·sinc u and the exact
    /// linear section force of each component at |sin μ| = node / 32.
    fn fill_node(&self, waves: &PreparedWaves, padded: usize, node: usize, columns: &mut [f32]) {
        debug_assert_eq!(columns.len(), self.stations.len() * NODE_COLUMNS * padded);
        let n = waves.len();
        let rho_g = self.hull.rho_g_n_m3();
        let s = node as f64 / (HEADING_NODES - 1) as f64;
        for (si, st) in self.stations.iter().enumerate() {
            let columns = &mut columns[si * NODE_COLUMNS * padded..][..NODE_COLUMNS * padded];
            for j in 0..n {
                let k = waves.wavenumber_per_m()[j];
                let a = waves.amplitude_m()[j] * self.strip_average(st, k, s);
                let (mean, slope) = side_line_factors(k * st.fit_half_breadth_m * s);
                columns[interleaved::<NODE_COLUMNS>(0, j)] = (a * mean) as f32;
                columns[interleaved::<NODE_COLUMNS>(1, j)] = (a * k * slope) as f32;
                if !st.contour.is_empty() {
                    let e = exact_section_force(&st.contour, k, s, st.z_ref_m, rho_g);
                    for (m, v) in e.iter().enumerate() {
                        let part = if EXACT_IS_REAL[m] { v.re } else { v.im };
                        columns[interleaved::<NODE_COLUMNS>(2 + m, j)] = (a * part) as f32;
                    }
                }
            }
        }
    }

    /// The columns of heading node `node` of `run`, filled if no evaluation has needed
    /// them yet.
    fn node<'a>(&self, run: &'a SectionalWaves, node: usize) -> &'a [f32] {
        run.node_columns.get_or_fill(node, |columns| {
            self.fill_node(&run.waves, run.padded, node, columns)
        })
    }

    /// The columns of heading nodes `node` and `node + 1` of `run`.
    fn node_pair<'a>(&self, run: &'a SectionalWaves, node: usize) -> (&'a [f32], &'a [f32]) {
        (self.node(run, node), self.node(run, node + 1))
    }

    /// Fill every heading node of `run` that no evaluation has filled yet (what the
    /// force evaluations would fill as the heading visits them; the values are the
    /// same).
    pub fn fill_all_nodes(&self, run: &SectionalWaves) {
        for node in 0..HEADING_NODES {
            self.node(run, node);
        }
    }

    /// Gravity + buoyancy + Froude–Krylov force, body axes, about the CG.
    #[must_use]
    pub fn force_in(&self, state: &State, run: &SectionalWaves, t_s: f64) -> Force6 {
        self.force_in_scaled(state, run, t_s, 1.0)
    }

    /// [`SectionalFroudeKrylov::force_in`] with the wave amplitudes times `wave_scale`:
    /// every field sum and table sum is linear in the amplitudes, so the scale multiplies
    /// the sums. The wave sums run on the model's instruction set ([`crate::trig`]).
    #[must_use]
    pub fn force_in_scaled(
        &self,
        state: &State,
        run: &SectionalWaves,
        t_s: f64,
        wave_scale: f64,
    ) -> Force6 {
        let waves = &run.waves;
        let place = Placement::new(state, waves);
        let h = place.along_wave_body;
        let h_now = [h.x, h.y, h.z];
        // Relative heading μ = β − ψ and the wave direction at the calm-water attitude.
        let beta = waves.sin_beta().atan2(waves.cos_beta());
        let (sin_mu, cos_mu) = (beta - state.eta[5]).sin_cos();
        let (cos_trim, sin_trim) = self.trim_cos_sin;
        let h_rest = [cos_trim * cos_mu, sin_mu, sin_trim * cos_mu];
        // Table interpolation in |sin μ| and the parity of each mode under sin μ → −sin μ.
        let pos = sin_mu.abs().min(1.0) * (HEADING_NODES - 1) as f64;
        let node = (pos.floor() as usize).min(HEADING_NODES - 2);
        let frac = pos - node as f64;
        let odd = if sin_mu < 0.0 { -1.0 } else { 1.0 };
        let parity = [1.0, odd, 1.0, odd, 1.0, odd];
        let tables = self.node_pair(run, node);

        // The phase walk (module docs, "Cost"): the along-wave coordinate of the station
        // reference points is ξ_s = ξ_0 + (h_x + h_z tan θ₀)(x_s − x_0), linear in x_s,
        // so along stations of equal spacing the phasors follow by one rotation each.
        let along_per_x = h.x + h.z * sin_trim / cos_trim;
        let xi_first = self.stations.first().map_or(0.0, |st| {
            place.earth_xi_z(&Vector3::new(st.x_m, 0.0, st.z_ref_m)).0
        });
        let walk_allowed = self.simd != Simd::Reference
            && run.padded <= WALK_COMPONENTS
            && run.largest_phase_rad(t_s, xi_first.abs() + self.hull_length_m)
                <= REDUCTION_LIMIT_RAD;
        let mut walk = PhaseWalk::new();
        let mut total = [0.0f64; 6];
        for (si, st) in self.stations.iter().enumerate() {
            let has_table = !st.contour.is_empty();
            let step = match (walk_allowed, st.walk_gap) {
                (true, Some((gap_m, new_gap))) => WalkStep::Rotate {
                    shift_m: along_per_x * gap_m,
                    new_gap,
                },
                _ => WalkStep::Start {
                    t_s,
                    xi_m: place.earth_xi_z(&Vector3::new(st.x_m, 0.0, st.z_ref_m)).0,
                },
            };
            let (raw_sums, raw_exact) =
                run.station_sums(self.simd, &mut walk, step, si, tables, frac, has_table);
            let sums: [f64; SUMS] = raw_sums.map(|v| wave_scale * v);
            let field = LocalField::from_sums(&sums, h_now);
            let mut section = self.section_force(st, &place, &field);
            if has_table {
                let exact: [f64; 6] =
                    std::array::from_fn(|m| wave_scale * parity[m] * raw_exact[m]);
                // E = (cos μ E_x, E_y, E_z, E_K, −x E_z + cos μ L_z, x E_y + cos μ L_y)
                // minus the model's own first-order part at rest.
                let correction = [
                    cos_mu * exact[0],
                    exact[1],
                    exact[2],
                    exact[3],
                    -st.x_m * exact[2] + cos_mu * exact[4],
                    st.x_m * exact[1] + cos_mu * exact[5],
                ];
                let rest = LocalField::from_sums(&sums, h_rest).to_array();
                for m in 0..6 {
                    let linear: f64 = (0..FIELD_PARAMETERS)
                        .map(|p| st.jacobian[p][m] * rest[p])
                        .sum();
                    section[m] += correction[m] - linear;
                }
            }
            for m in 0..6 {
                total[m] += st.weight_m * section[m];
            }
        }
        self.hull.gravity(&place.down_body)
            + Force6 {
                force_n: Vector3::new(total[0], total[1], total[2]),
                moment_n_m: Vector3::new(total[3], total[4], total[5]),
            }
    }
}

/// A realisation prepared for [`SectionalFroudeKrylov`]: the components padded with
/// zero amplitudes to a multiple of the lanes, and per station the columns of the hot
/// loop (structure of arrays, one contiguous run of components per column).
#[derive(Clone, Debug)]
pub struct SectionalWaves {
    waves: PreparedWaves,
    /// Components after padding.
    padded: usize,
    /// ω, k and ε of the components, padded with zeros.
    omega_rad_s: Vec<f64>,
    wavenumber_per_m: Vec<f64>,
    phase_rad: Vec<f64>,
    /// Per heading node `[station · NODE_COLUMNS · padded + i]`, `i` the [`interleaved`]
    /// index of (column, j): the field amplitudes and the exact linear section force
    /// ([`NODE_COLUMNS`]; zero for the force of a station dry at rest); filled by the
    /// first evaluation that needs the node ([`NodeTables`]).
    node_columns: NodeTables,
    /// `[station · STATION_COLUMNS · padded + i]`, `i` the [`interleaved`] index of
    /// (column, j): κ₁, κ₂, κ.
    station_columns: Vec<f32>,
    /// The largest ω, k and |ε| of the components: the phase bound.
    largest_omega_rad_s: f64,
    largest_wavenumber_per_m: f64,
    largest_phase_rad: f64,
}

/// The heading nodes' columns of a run, each filled by the first force evaluation that
/// needs it: a run that keeps its course touches a few of the [`HEADING_NODES`]. The
/// buffers are allocated when the run is prepared and handed out once each, so filling
/// a node inside the time step allocates nothing; afterwards a node is one atomic load
/// away ([`OnceLock::get`]). A node's values are those a full tabulation would give.
#[derive(Debug)]
struct NodeTables {
    nodes: Vec<OnceLock<Vec<f32>>>,
    /// Buffers not yet handed out.
    spare: Mutex<Vec<Vec<f32>>>,
    /// Length of one node's columns.
    node_len: usize,
}

impl NodeTables {
    fn new(node_len: usize) -> Self {
        Self {
            nodes: (0..HEADING_NODES).map(|_| OnceLock::new()).collect(),
            spare: Mutex::new((0..HEADING_NODES).map(|_| vec![0.0; node_len]).collect()),
            node_len,
        }
    }

    /// The columns of node `node`, filled by `fill` (given zeros) if not yet.
    fn get_or_fill(&self, node: usize, fill: impl FnOnce(&mut [f32])) -> &[f32] {
        self.nodes[node].get_or_init(|| {
            let spare = self
                .spare
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .pop();
            let mut columns = spare.unwrap_or_else(|| vec![0.0; self.node_len]);
            fill(&mut columns);
            columns
        })
    }

    /// Bytes of all nodes' columns.
    fn bytes(&self) -> usize {
        HEADING_NODES * self.node_len * std::mem::size_of::<f32>()
    }
}

impl Clone for NodeTables {
    fn clone(&self) -> Self {
        let spare = self.spare.lock().unwrap_or_else(PoisonError::into_inner);
        Self {
            nodes: self.nodes.clone(),
            spare: Mutex::new(spare.clone()),
            node_len: self.node_len,
        }
    }
}

impl SectionalWaves {
    /// The validated components.
    #[must_use]
    pub fn waves(&self) -> &PreparedWaves {
        &self.waves
    }

    /// Size of the run's tables, bytes.
    #[must_use]
    pub fn table_bytes(&self) -> usize {
        self.node_columns.bytes() + self.station_columns.len() * std::mem::size_of::<f32>()
    }

    /// A bound on |θ_j| = |ω_j t − k_j ξ + ε_j| over the components for |ξ| ≤ `xi_m`,
    /// rad.
    fn largest_phase_rad(&self, t_s: f64, xi_m: f64) -> f64 {
        self.largest_omega_rad_s * t_s.abs()
            + self.largest_wavenumber_per_m * xi_m.abs()
            + self.largest_phase_rad
    }

    /// [`SectionalWaves::station_sums_on`] on the instruction set `simd`; with the
    /// platform's `sin_cos` ([`Simd::Reference`]) also where a phase could exceed the
    /// polynomial's reduction limit (runs of years, or tens of thousands of kilometres).
    #[allow(clippy::too_many_arguments)]
    fn station_sums(
        &self,
        simd: Simd,
        walk: &mut PhaseWalk,
        step: WalkStep,
        si: usize,
        tables: (&[f32], &[f32]),
        frac: f64,
        with_table: bool,
    ) -> ([f64; SUMS], [f64; 6]) {
        let reference = match step {
            WalkStep::Start { t_s, xi_m } => {
                self.largest_phase_rad(t_s, xi_m) > REDUCTION_LIMIT_RAD
            }
            WalkStep::Rotate { .. } => false,
        };
        if simd == Simd::Reference || reference {
            return self
                .station_sums_on::<Reference, false>(walk, step, si, tables, frac, with_table);
        }
        #[cfg(target_arch = "x86_64")]
        if simd == Simd::Avx2Fma {
            // SAFETY: `simd` is Avx2Fma only when the CPU has AVX2 and FMA
            // (`Simd::detect`, `SectionalFroudeKrylov::with_simd`), the only requirement
            // of the call.
            return unsafe { self.station_sums_avx2_fma(walk, step, si, tables, frac, with_table) };
        }
        self.station_sums_on::<Plain, false>(walk, step, si, tables, frac, with_table)
    }

    /// [`SectionalWaves::station_sums_on`] compiled for AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[inline(never)]
    fn station_sums_avx2_fma(
        &self,
        walk: &mut PhaseWalk,
        step: WalkStep,
        si: usize,
        tables: (&[f32], &[f32]),
        frac: f64,
        with_table: bool,
    ) -> ([f64; SUMS], [f64; 6]) {
        self.station_sums_on::<Fused, true>(walk, step, si, tables, frac, with_table)
    }

    /// The wave sums of station `si` (module docs: S₀ … S₉ of the local field, and the
    /// six exact linear section forces), at |sin μ| between the heading nodes of
    /// `tables` (their columns, lower and upper) with weight `frac` on the upper; the table part only when
    /// `with_table`. The phasors e^{iθ_j} of the station come from `step`: computed
    /// from θ_j = ω_j t − k_j ξ + ε_j (a start), or the previous station's turned by
    /// e^{−i k_j Δξ} (a walk, [`PhaseWalk`]); runs of more than [`WALK_COMPONENTS`]
    /// components are started at every station, a buffer's worth at a time.
    ///
    /// With c = cos θ_j, s = sin θ_j, the interpolated amplitudes e = a A cos u and
    /// σ = a A k sinc u and the depth rates κ₁, κ₂, κ:
    /// S₀ = Σ c e, S₂ = Σ c κ₁ e, S₃ = Σ c κ₂ e, S₅ = Σ s k e, S₇ = Σ s κ₁ k e,
    /// S₈ = Σ s κ₂ k e, S₁ = Σ s σ, S₄ = Σ s κ σ, S₆ = Σ c k σ, S₉ = Σ c κ k σ, and the
    /// forces Σ c Re E or −Σ s Im E ([`EXACT_IS_REAL`]). The components go in blocks
    /// of [`LANES`], element-wise over fixed-size arrays (the compiler vectorises them),
    /// each sum in [`ACCUMULATORS`] partial sums added in lane order at the end: a fixed
    /// order, so a run is reproducible bit for bit. Allocation-free.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // lane `l` indexes several arrays at once
    fn station_sums_on<A: Arith, const INTRINSICS: bool>(
        &self,
        walk: &mut PhaseWalk,
        step: WalkStep,
        si: usize,
        tables: (&[f32], &[f32]),
        frac: f64,
        with_table: bool,
    ) -> ([f64; SUMS], [f64; 6]) {
        let p = self.padded;
        let block = si * NODE_COLUMNS * p..(si + 1) * NODE_COLUMNS * p;
        let (lo_blocks, hi_blocks) = (&tables.0[block.clone()], &tables.1[block]);
        let (lo_blocks, hi_blocks) = (
            lo_blocks.as_chunks::<{ NODE_COLUMNS * LANES }>().0,
            hi_blocks.as_chunks::<{ NODE_COLUMNS * LANES }>().0,
        );
        let rates = &self.station_columns[si * STATION_COLUMNS * p..][..STATION_COLUMNS * p];
        let rate_blocks = rates.as_chunks::<{ STATION_COLUMNS * LANES }>().0;
        // Column `c` of a lane block.
        let lanes_of = |block: &[f32], c: usize| -> [f32; LANES] {
            std::array::from_fn(|l| block[c * LANES + l])
        };
        let (omega, wavenumber, phase) = (
            lanes64(&self.omega_rad_s),
            lanes64(&self.wavenumber_per_m),
            lanes64(&self.phase_rad),
        );
        let lerp = |lo: f32, hi: f32| {
            let lo = f64::from(lo);
            A::mul_add(frac, f64::from(hi) - lo, lo)
        };
        let mut sums = [[0.0f64; ACCUMULATORS]; SUMS];
        let mut exact = [[0.0f64; ACCUMULATORS]; 6];
        let blocks = p / LANES;
        let per_buffer = WALK_COMPONENTS / LANES;
        let mut buffer_start = 0;
        while buffer_start < blocks {
            let buffer_blocks = per_buffer.min(blocks - buffer_start);
            let range = buffer_start..buffer_start + buffer_blocks;
            match step {
                #[cfg(target_arch = "x86_64")]
                WalkStep::Start { t_s, xi_m } if INTRINSICS => {
                    // SAFETY: as for the passes below; the phase bound was checked by
                    // the caller (`station_sums`).
                    unsafe {
                        sectional_avx2::start_phasors(
                            &omega[range.clone()],
                            &wavenumber[range.clone()],
                            &phase[range.clone()],
                            t_s,
                            xi_m,
                            &mut walk.cos[..buffer_blocks],
                            &mut walk.sin[..buffer_blocks],
                        );
                    }
                }
                WalkStep::Start { t_s, xi_m } => {
                    for (b, c) in range.clone().enumerate() {
                        let (om, k, ph) = (&omega[c], &wavenumber[c], &phase[c]);
                        let (cos, sin) = (&mut walk.cos[b], &mut walk.sin[b]);
                        for l in 0..LANES {
                            let theta = A::mul_add(om[l], t_s, A::mul_add(-k[l], xi_m, ph[l]));
                            (sin[l], cos[l]) = A::sin_cos(theta);
                        }
                    }
                }
                WalkStep::Rotate { shift_m, new_gap } => {
                    #[cfg(target_arch = "x86_64")]
                    if INTRINSICS && new_gap {
                        // SAFETY: as for the passes below; |k Δξ| is a spacing's phase.
                        unsafe {
                            sectional_avx2::gap_rotation(
                                &wavenumber[range.clone()],
                                shift_m,
                                &mut walk.rot_cos[..buffer_blocks],
                                &mut walk.rot_sin[..buffer_blocks],
                            );
                        }
                    }
                    let new_gap = new_gap && !(INTRINSICS && cfg!(target_arch = "x86_64"));
                    for (b, c) in range.clone().enumerate() {
                        let k = &wavenumber[c];
                        let (rot_cos, rot_sin) = (&mut walk.rot_cos[b], &mut walk.rot_sin[b]);
                        if new_gap {
                            for l in 0..LANES {
                                (rot_sin[l], rot_cos[l]) = A::sin_cos(-k[l] * shift_m);
                            }
                        }
                        let (cos, sin) = (&mut walk.cos[b], &mut walk.sin[b]);
                        for l in 0..LANES {
                            let (c0, s0) = (cos[l], sin[l]);
                            cos[l] = A::mul_add(c0, rot_cos[l], -(s0 * rot_sin[l]));
                            sin[l] = A::mul_add(s0, rot_cos[l], c0 * rot_sin[l]);
                        }
                    }
                }
            }
            // Two passes over the buffer, the field sums then the table, so that each
            // pass's partial sums stay in registers; with `INTRINSICS` (only inside
            // `station_sums_avx2_fma`) written out in AVX2 + FMA, bit-identical.
            #[cfg(target_arch = "x86_64")]
            if INTRINSICS {
                let input = PassInput {
                    cos: &walk.cos[..buffer_blocks],
                    sin: &walk.sin[..buffer_blocks],
                    wavenumber: &wavenumber[range.clone()],
                    lower_node: &lo_blocks[range.clone()],
                    upper_node: &hi_blocks[range.clone()],
                    rates: &rate_blocks[range.clone()],
                    frac,
                };
                // SAFETY: `INTRINSICS` is true only in `station_sums_avx2_fma`, called
                // when the CPU has AVX2 and FMA; the slices have one length.
                unsafe {
                    sectional_avx2::field_pass(&input, &mut sums);
                    if with_table {
                        sectional_avx2::table_pass(&input, &EXACT_IS_REAL, &mut exact);
                    }
                }
                buffer_start += buffer_blocks;
                continue;
            }
            for (b, c) in range.clone().enumerate() {
                let k = &wavenumber[c];
                let (cos, sin) = (&walk.cos[b], &walk.sin[b]);
                let (lo, hi, rates) = (&lo_blocks[c], &hi_blocks[c], &rate_blocks[c]);
                let (e_lo, e_hi, s_lo, s_hi) = (
                    lanes_of(lo, 0),
                    lanes_of(hi, 0),
                    lanes_of(lo, 1),
                    lanes_of(hi, 1),
                );
                let (k1, k2, kappa) = (lanes_of(rates, 0), lanes_of(rates, 1), lanes_of(rates, 2));
                for half in 0..LANES / ACCUMULATORS {
                    for a in 0..ACCUMULATORS {
                        let l = half * ACCUMULATORS + a;
                        let e = lerp(e_lo[l], e_hi[l]);
                        let sigma = lerp(s_lo[l], s_hi[l]);
                        let ce = cos[l] * e;
                        let ske = sin[l] * k[l] * e;
                        let ss = sin[l] * sigma;
                        let cks = cos[l] * k[l] * sigma;
                        let (k1, k2, kappa) =
                            (f64::from(k1[l]), f64::from(k2[l]), f64::from(kappa[l]));
                        sums[0][a] += ce;
                        sums[2][a] = A::mul_add(k1, ce, sums[2][a]);
                        sums[3][a] = A::mul_add(k2, ce, sums[3][a]);
                        sums[5][a] += ske;
                        sums[7][a] = A::mul_add(k1, ske, sums[7][a]);
                        sums[8][a] = A::mul_add(k2, ske, sums[8][a]);
                        sums[1][a] += ss;
                        sums[4][a] = A::mul_add(kappa, ss, sums[4][a]);
                        sums[6][a] += cks;
                        sums[9][a] = A::mul_add(kappa, cks, sums[9][a]);
                    }
                }
            }
            if with_table {
                for (b, c) in range.enumerate() {
                    let (cos, sin) = (&walk.cos[b], &walk.sin[b]);
                    let (lo_block, hi_block) = (&lo_blocks[c], &hi_blocks[c]);
                    for m in 0..6 {
                        let (lo, hi) = (lanes_of(lo_block, 2 + m), lanes_of(hi_block, 2 + m));
                        let real = EXACT_IS_REAL[m];
                        for half in 0..LANES / ACCUMULATORS {
                            for a in 0..ACCUMULATORS {
                                let l = half * ACCUMULATORS + a;
                                let trig = if real { cos[l] } else { -sin[l] };
                                exact[m][a] = A::mul_add(trig, lerp(lo[l], hi[l]), exact[m][a]);
                            }
                        }
                    }
                }
            }
            buffer_start += buffer_blocks;
        }
        let fold = |lanes: &[f64; ACCUMULATORS]| lanes.iter().fold(0.0, |a, v| a + v);
        (sums.map(|l| fold(&l)), exact.map(|l| fold(&l)))
    }
}

/// The index of component `j`'s value of column `column` in a station's (or heading
/// node's) table of `COLUMNS` columns, interleaved by lane blocks: the columns of one
/// block of [`LANES`] components lie together, so that the hot loop reads each table
/// in one stream.
#[inline]
const fn interleaved<const COLUMNS: usize>(column: usize, j: usize) -> usize {
    ((j / LANES) * COLUMNS + column) * LANES + j % LANES
}

/// Components whose phasors the walk keeps (on the stack, 16 KB).
const WALK_COMPONENTS: usize = 512;

/// The phasors e^{iθ_j} of the current station and the rotation e^{−i k_j Δξ} of the
/// current station spacing, over (up to) [`WALK_COMPONENTS`] components in lane
/// blocks. Along stations of equal spacing each station costs one complex multiply per
/// component instead of a sine and cosine; the rounding of the repeated products
/// grows like √(stations) ulp (`inv_sectional_phase_walk_matches_direct_phases`).
struct PhaseWalk {
    cos: [[f64; LANES]; WALK_COMPONENTS / LANES],
    sin: [[f64; LANES]; WALK_COMPONENTS / LANES],
    rot_cos: [[f64; LANES]; WALK_COMPONENTS / LANES],
    rot_sin: [[f64; LANES]; WALK_COMPONENTS / LANES],
}

impl PhaseWalk {
    fn new() -> Self {
        let zero = [[0.0; LANES]; WALK_COMPONENTS / LANES];
        Self {
            cos: zero,
            sin: zero,
            rot_cos: zero,
            rot_sin: zero,
        }
    }
}

/// How a station's phasors are found.
#[derive(Clone, Copy, Debug)]
enum WalkStep {
    /// From the phases at time `t_s` and along-wave coordinate `xi_m`.
    Start { t_s: f64, xi_m: f64 },
    /// The previous station's, turned by e^{−i k Δξ}, Δξ = `shift_m`; `new_gap`: the
    /// spacing differs from the previous station's, so the rotation is recomputed.
    Rotate { shift_m: f64, new_gap: bool },
}

/// `v` as chunks of [`LANES`] (the remainder dropped).
#[inline(always)]
fn lanes64(v: &[f64]) -> &[[f64; LANES]] {
    v.as_chunks::<LANES>().0
}

impl WaveForce for SectionalFroudeKrylov {
    type Waves = SectionalWaves;

    fn prepare_waves(&self, waves: &WaveComponents) -> Result<SectionalWaves, WaveForceError> {
        self.prepare(waves)
    }

    fn force_scaled(
        &self,
        state: &State,
        waves: &SectionalWaves,
        t_s: f64,
        wave_scale: f64,
    ) -> Force6 {
        self.force_in_scaled(state, waves, t_s, wave_scale)
    }
}

/// The calm-water wetted contour of a station: the half-breadth polyline (z_bl, y) below
/// the waterline height `z_wl_bl_m`, as segments in (y, z down from the waterline),
/// keel first, ending with the waterline point (interpolated), or across the deck to
/// the centreline when the whole station is under water. Empty when the keel is at or
/// above the waterline.
fn calm_contour(half_breadths: &[[f64; 2]], z_wl_bl_m: f64) -> Vec<Segment> {
    let Some(&[z0, y0]) = half_breadths.first() else {
        return Vec::new();
    };
    if z0 >= z_wl_bl_m {
        return Vec::new();
    }
    let depth = |z: f64| z_wl_bl_m - z;
    let mut points: Vec<[f64; 2]> = Vec::with_capacity(half_breadths.len() + 2);
    if y0 > 0.0 {
        points.push([0.0, depth(z0)]);
    }
    points.push([y0, depth(z0)]);
    let mut reached = false;
    for w in half_breadths.windows(2) {
        let ([za, ya], [zb, yb]) = (w[0], w[1]);
        if zb >= z_wl_bl_m {
            let s = if zb > za {
                (z_wl_bl_m - za) / (zb - za)
            } else {
                1.0
            };
            points.push([ya + s * (yb - ya), 0.0]);
            reached = true;
            break;
        }
        points.push([yb, depth(zb)]);
    }
    if !reached && let Some(&[z_top, _]) = half_breadths.last() {
        points.push([0.0, depth(z_top)]);
    }
    points
        .windows(2)
        .filter_map(|w| {
            let (p, q) = (w[0], w[1]);
            let (ty, tz) = (q[0] - p[0], q[1] - p[1]);
            let length_m = ty.hypot(tz);
            (length_m > 1e-12).then(|| Segment {
                start_m: p,
                end_m: q,
                normal: [-tz / length_m, ty / length_m],
                length_m,
            })
        })
        .collect()
}

/// The line α + β y through cos(θ − k'y) at y = ±b (the surface at the two sides of
/// the section), u = k'b: α = cos θ cos u, β = k' sin θ · sin u / u. Returns the two
/// factors (cos u, sinc u), 1 and 1 at u = 0 (the local value and slope).
fn side_line_factors(u: f64) -> (f64, f64) {
    let sinc = if u.abs() < 1e-4 {
        1.0 - u * u / 6.0
    } else {
        u.sin() / u
    };
    (u.cos(), sinc)
}

/// The least-squares rate κ of 1 − κz through e^{−kz} over z ∈ [0, D] (exact at the
/// surface): κ = 3 (D²/2 − G₁(D))/D³ with G₁(D) = ∫₀^D z e^{−kz} dz
/// = (1 − e^{−kD}(1 + kD))/k²; k at kD → 0, 3/(2D) at kD → ∞. 1/m.
fn decay_fit_rate_per_m(k_per_m: f64, depth_m: f64) -> f64 {
    let x = k_per_m * depth_m;
    if x < 1e-2 {
        k_per_m * (1.0 - 0.375 * x + 0.1 * x * x)
    } else {
        let g1 = -((-x).exp_m1() + x * (-x).exp()) / (k_per_m * k_per_m);
        3.0 * (0.5 * depth_m * depth_m - g1) / depth_m.powi(3)
    }
}

/// The least-squares quadratic 1 − κ₁z + ½κ₂z² through e^{−kz} over z ∈ [0, D] (exact
/// at the surface): the normal equations with ∫z², ∫z³, ∫z⁴ and the moments
/// H₁ = ∫z(1 − e^{−kz}) dz, H₂ = ∫z²(e^{−kz} − 1) dz, by their series for kD < 1.
/// (κ₁, κ₂) → (k, k²) as kD → 0. 1/m, 1/m².
fn quadratic_decay_fit(k_per_m: f64, depth_m: f64) -> (f64, f64) {
    let (k, d) = (k_per_m, depth_m);
    let x = k * d;
    let (h1, h2) = if x < 1.0 {
        // Σ_{m≥1} (−k)^m D^{m+n+1}/(m! (m+n+1)) for n = 1, 2.
        let (mut h1, mut h2) = (0.0, 0.0);
        let mut term = 1.0; // (−x)^m / m!
        for m in 1..40 {
            term *= -x / f64::from(m);
            h1 -= term * d * d / f64::from(m + 2);
            h2 += term * d * d * d / f64::from(m + 3);
        }
        (h1, h2)
    } else {
        let e = (-x).exp();
        let g1 = (1.0 - e * (1.0 + x)) / (k * k);
        let g2 = (2.0 - e * (x * x + 2.0 * x + 2.0)) / (k * k * k);
        (0.5 * d * d - g1, g2 - d * d * d / 3.0)
    };
    // Basis −z and ½z²: [[D³/3, −D⁴/8], [−D⁴/8, D⁵/20]] (κ₁, κ₂) = (H₁, ½H₂).
    let (a, b, c) = (d.powi(3) / 3.0, -d.powi(4) / 8.0, d.powi(5) / 20.0);
    let det = a * c - b * b;
    let (r1, r2) = (h1, 0.5 * h2);
    ((c * r1 - b * r2) / det, (a * r2 - b * r1) / det)
}

/// The third moments (∫y³, ∫y²z, ∫yz², ∫z³) dA of a clipped section in body
/// coordinates (z = KG − z_bl), from those in section coordinates, m⁵.
fn body_third_moments(m: &crate::hull::section::SectionMoments, kg: f64) -> [f64; 4] {
    let a = m.first.area_m2;
    let (sy, sz) = (m.first.moment_y_m3, m.first.moment_z_m3);
    let (yy, yz, zz) = (m.yy_m4, m.yz_m4, m.zz_m4);
    let [yyy, yyz, yzz, zzz] = m.third_m5;
    [
        yyy,
        kg * yy - yyz,
        kg * kg * sy - 2.0 * kg * yz + yzz,
        kg * kg * kg * a - 3.0 * kg * kg * sz + 3.0 * kg * zz - zzz,
    ]
}

/// The exact linear Froude–Krylov force of a calm-water section per unit complex
/// amplitude at its reference point (module docs), for wavenumber `k_per_m` and
/// s = sin μ: [ikρg A_k, −ρg F_y, −ρg F_z, −ρg F_K, ikρg Z_k, −ikρg Y_k] with
/// F = ∮ e^{−kz−iksy} (n_y, n_z, n_K) dl over both halves, n_K = y n_z − (z + z_ref) n_y
/// (roll about the CG, which lies z_ref above the waterline), and the area integrals
/// A_k = ∫ e^{−kz−iksy} dA, Z_k = ∫ (z + z_ref) e^{…} dA, Y_k = ∫ y e^{…} dA.
///
/// Both halves from the starboard one: a port integral is ± the conjugate of the
/// starboard one, so the sum is 2 Re (modes even in y) or 2i Im (odd). The area
/// integrals by Gauss's theorem, A_k = ∮ G₀(z) e^{−iksy} n_z dl with G₀ = (1 − e^{−kz})/k,
/// ∫ z e^{…} dA = ∮ G₁(z) e^{−iksy} n_z dl with G₁ = (1 − e^{−kz}(1 + kz))/k²: both vanish
/// on the waterline, and along a straight segment every term is an exponential of a
/// linear function times a polynomial of degree ≤ 1, integrated exactly.
fn exact_section_force(
    contour: &[Segment],
    k_per_m: f64,
    sin_mu: f64,
    z_ref_m: f64,
    rho_g: f64,
) -> [Complex64; 6] {
    let i = Complex64::new(0.0, 1.0);
    let (k, s) = (k_per_m, sin_mu);
    // Starboard integrals: F_y, F_z, F_K, and for the area terms ∮ (1, y, z) e^{w} n_z,
    // with w = −kz − iksy (decaying) and w₂ = −iksy (none).
    let mut f = [Complex64::new(0.0, 0.0); 3];
    let mut decay = [Complex64::new(0.0, 0.0); 3];
    let mut flat = [Complex64::new(0.0, 0.0); 2];
    for seg in contour {
        let ([ya, za], [yb, zb]) = (seg.start_m, seg.end_m);
        let [ny, nz] = seg.normal;
        let l = seg.length_m;
        let wa = Complex64::new(-k * za, -k * s * ya);
        let dw = Complex64::new(-k * (zb - za), -k * s * (yb - ya));
        let (m0, m1) = exponential_moments(dw);
        let ea = wa.exp() * l;
        let wa2 = Complex64::new(0.0, -k * s * ya);
        let dw2 = Complex64::new(0.0, -k * s * (yb - ya));
        let (q0, q1) = exponential_moments(dw2);
        let ea2 = wa2.exp() * l;
        // n_K = y n_z − (z + z_ref) n_y = f0 + t f1 along the segment.
        let f0 = ya * nz - (za + z_ref_m) * ny;
        let f1 = (yb - ya) * nz - (zb - za) * ny;
        f[0] += ea * m0 * ny;
        f[1] += ea * m0 * nz;
        f[2] += ea * (m0 * f0 + m1 * f1);
        decay[0] += ea * m0 * nz;
        decay[1] += ea * (m0 * ya + m1 * (yb - ya)) * nz;
        decay[2] += ea * (m0 * za + m1 * (zb - za)) * nz;
        flat[0] += ea2 * q0 * nz;
        flat[1] += ea2 * (q0 * ya + q1 * (yb - ya)) * nz;
    }
    let even = |c: Complex64| Complex64::new(2.0 * c.re, 0.0);
    let odd = |c: Complex64| Complex64::new(0.0, 2.0 * c.im);
    let (fy, fz, fk) = (odd(f[0]), even(f[1]), odd(f[2]));
    // A_k = (1/k) ∮ (e^{w₂} − e^{w}) n_z; Y_k = (1/k) ∮ y (e^{w₂} − e^{w}) n_z;
    // ∫ z e^{w} dA = (1/k²) ∮ (e^{w₂} − e^{w} − kz e^{w}) n_z.
    let area = even((flat[0] - decay[0]) / k);
    let y_moment = odd((flat[1] - decay[1]) / k);
    let z_moment = even((flat[0] - decay[0] - k * decay[2]) / (k * k)) + area * z_ref_m;
    let ik = i * k * rho_g;
    [
        ik * area,
        -rho_g * fy,
        -rho_g * fz,
        -rho_g * fk,
        ik * z_moment,
        -ik * y_moment,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hydro::frank::ContourPanel;
    use crate::hydro::strip_excitation::{froude_krylov_2d, wave_weighted_area};
    use approx::assert_relative_eq;

    fn close(a: Complex64, b: Complex64, tol: f64) -> bool {
        (a - b).norm() <= tol * b.norm().max(1e-30)
    }

    /// A rectangle of half beam b and draught T, ρg = 1: bottom and sides give (both
    /// halves, a = k sin μ) F_z = e^{−kT} 2 sin(ab)/a, F_y = −2i sin(ab) G₀, F_K =
    /// e^{−kT} Y(b) + 2i sin(ab) (G₁ + z_ref G₀), A_k = G₀ 2 sin(ab)/a, Z_k = (G₁ + z_ref G₀)
    /// 2 sin(ab)/a, Y_k = G₀ Y(b), with G₀ = (1 − e^{−kT})/k, G₁ = (1 − e^{−kT}(1 + kT))/k²,
    /// Y(b) = ∫ y e^{−iay} dy = −2i (sin(ab)/a² − b cos(ab)/a): analytic.
    #[test]
    fn val_exact_section_force_of_a_rectangle_is_analytic() {
        let (b, t, z_ref) = (6.0, 4.0, 3.5);
        let contour = calm_contour(&[[0.0, 0.0], [0.0, b], [10.0, b]], t);
        assert_eq!(contour.len(), 2);
        let i = Complex64::new(0.0, 1.0);
        for (k, s) in [(0.05, 0.3), (0.4, 0.8), (1.2, 1.0), (0.7, -0.6)] {
            let a: f64 = k * s;
            let g0 = (1.0 - (-k * t).exp()) / k;
            let g1 = (1.0 - (-k * t).exp() * (1.0 + k * t)) / (k * k);
            let lateral = 2.0 * (a * b).sin() / a;
            let first_y = -2.0 * i * ((a * b).sin() / (a * a) - b * (a * b).cos() / a);
            let fz = (-k * t).exp() * lateral;
            let fy = -2.0 * i * (a * b).sin() * g0;
            let fk = (-k * t).exp() * first_y + 2.0 * i * (a * b).sin() * (g1 + z_ref * g0);
            let expected = [
                i * k * g0 * lateral,
                -fy,
                Complex64::new(-fz, 0.0),
                -fk,
                i * k * (g1 + z_ref * g0) * lateral,
                -i * k * g0 * first_y,
            ];
            let got = exact_section_force(&contour, k, s, z_ref, 1.0);
            for (m, (g, e)) in got.iter().zip(expected).enumerate() {
                assert!(close(*g, e, 1e-11), "k {k} s {s} mode {m}: {g} vs {e}");
                // The run's table keeps one part per DOF: the other is exactly zero.
                let dropped = if EXACT_IS_REAL[m] { g.im } else { g.re };
                assert_eq!(dropped, 0.0, "mode {m}");
            }
        }
    }

    /// The sway, heave and roll integrals equal those of the strip theory's
    /// `froude_krylov_2d` (exact per panel, both halves summed explicitly), and the
    /// wave-weighted area its `wave_weighted_area` (three-point Gauss), on the RoPax
    /// midship section: two implementations of the same integrals.
    #[test]
    fn val_exact_section_force_matches_strip_excitation() {
        let station = crate::hydro::frank::tests::ropax_midship_section();
        let contour = calm_contour(&station.half_breadths, 6.1);
        let panels: Vec<ContourPanel> = contour
            .iter()
            .map(|s| ContourPanel {
                start_m: s.start_m,
                end_m: s.end_m,
                normal: s.normal,
                length_m: s.length_m,
            })
            .collect();
        let z_ref = 10.9 - 6.1;
        for (k, s) in [(0.02, 0.5), (0.1, 1.0), (0.3, 0.7), (0.9, 0.2)] {
            let mine = exact_section_force(&contour, k, s, z_ref, 1.0);
            let strip = froude_krylov_2d(&panels, k, s, -z_ref);
            for (m, f) in strip.iter().enumerate() {
                assert!(close(mine[1 + m], -*f, 1e-10), "k {k} s {s}: {m}");
            }
            // The strip module's three-point Gauss rule, on panels cut in 16 to converge.
            let fine: Vec<ContourPanel> = panels
                .iter()
                .flat_map(|p| {
                    (0..16).map(move |q| {
                        let lerp = |t: f64| {
                            [
                                p.start_m[0] + t * (p.end_m[0] - p.start_m[0]),
                                p.start_m[1] + t * (p.end_m[1] - p.start_m[1]),
                            ]
                        };
                        ContourPanel {
                            start_m: lerp(f64::from(q) / 16.0),
                            end_m: lerp(f64::from(q + 1) / 16.0),
                            normal: p.normal,
                            length_m: p.length_m / 16.0,
                        }
                    })
                })
                .collect();
            let area = wave_weighted_area(&fine, k, s);
            assert_relative_eq!(mine[0].im / k, area, max_relative = 1e-8);
        }
    }

    /// The least-squares fits of e^{−kz} on [0, D], against the normal equations solved
    /// with integrals by the composite Simpson rule (an independent quadrature), and
    /// their long-wave limits κ → k, (κ₁, κ₂) → (k, k²).
    #[test]
    fn val_decay_fits_are_least_squares() {
        for (k, d) in [(0.01, 6.0), (0.08, 6.0), (0.5, 6.0), (2.0, 3.0)] {
            let steps = 4000;
            let h = d / f64::from(steps);
            let simpson = |f: &dyn Fn(f64) -> f64| {
                (0..=steps)
                    .map(|i| {
                        let w = if i == 0 || i == steps {
                            1.0
                        } else if i % 2 == 1 {
                            4.0
                        } else {
                            2.0
                        };
                        w * f(f64::from(i) * h)
                    })
                    .sum::<f64>()
                    * h
                    / 3.0
            };
            let g = |z: f64| (-k * z).exp() - 1.0;
            // Linear: minimise ∫ (g + κ z)² → κ = −∫ g z / ∫ z².
            let kappa = -simpson(&|z| g(z) * z) / simpson(&|z| z * z);
            assert_relative_eq!(decay_fit_rate_per_m(k, d), kappa, max_relative = 1e-9);
            // Quadratic, basis (−z, ½z²).
            let (a11, a12, a22) = (
                simpson(&|z| z * z),
                simpson(&|z| -0.5 * z * z * z),
                simpson(&|z| 0.25 * z.powi(4)),
            );
            let (r1, r2) = (simpson(&|z| -g(z) * z), simpson(&|z| 0.5 * g(z) * z * z));
            let det = a11 * a22 - a12 * a12;
            let (k1, k2) = quadratic_decay_fit(k, d);
            assert_relative_eq!(k1, (a22 * r1 - a12 * r2) / det, max_relative = 1e-8);
            assert_relative_eq!(k2, (a11 * r2 - a12 * r1) / det, max_relative = 1e-7);
        }
        let (k, d) = (1e-4, 5.0);
        assert_relative_eq!(decay_fit_rate_per_m(k, d), k, max_relative = 1e-3);
        let (k1, k2) = quadratic_decay_fit(k, d);
        assert_relative_eq!(k1, k, max_relative = 1e-3);
        assert_relative_eq!(k2, k * k, max_relative = 1e-2);
    }

    /// The side-matching line passes through cos(θ ∓ u) at y = ±b for every phase.
    #[test]
    fn val_side_line_interpolates_the_sides() {
        for u in [0.0, 1e-5, 0.3, 1.7, 4.0] {
            let (mean, slope) = side_line_factors(u);
            for theta in [0.0f64, 0.7, 2.9] {
                // Line: cos θ · mean + y/b · u sin θ · slope.
                for side in [1.0, -1.0] {
                    let line = theta.cos() * mean + side * u * theta.sin() * slope;
                    let exact = (theta - side * u).cos();
                    assert!((line - exact).abs() < 1e-9, "u {u} θ {theta}");
                }
            }
        }
    }
}
