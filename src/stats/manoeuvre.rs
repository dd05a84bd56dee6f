//! Manoeuvre metrics from simulated (or measured) time series: turning circle, roll
//! decay and zig-zag.
//!
//! All functions are pure, take parallel slices sampled at the same (strictly
//! increasing, not necessarily uniform) times `t_s`, and return `None` when the record
//! is too short for the metric, has slices of different lengths, non-finite values or
//! times that do not increase. None of them panics.
//!
//! Frames and signs (design.md §2): earth frame X north, Y east, Z down; yaw ψ positive
//! clockwise seen from above (bow to starboard), so a starboard turn has a positive yaw
//! rate; roll φ positive starboard down. In a steady starboard turn the ship heels
//! outward, to port, so the steady heel is negative. Headings must be continuous
//! (unwrapped), not wrapped to (−π, π].
//!
//! Angles are in radians on input; the reported metrics that are read by people
//! (heel, yaw rate, overshoot angles) are in degrees and say so in their names.
//!
//! ## References
//! - ITTC Recommended Procedure 7.5-04-02-01, *Full Scale Manoeuvring Trials* (2017):
//!   definitions of advance, transfer, tactical diameter, steady turning diameter,
//!   zig-zag overshoot angles and initial turning time.
//! - IMO Resolution MSC.137(76), *Standards for Ship Manoeuvrability* (2002), and
//!   MSC/Circ.1053, *Explanatory notes* (2002), §4.2 (turning circle) and §4.3 (zig-zag).
//! - I. Kåsa, "A circle fitting procedure and its error analysis", *IEEE Trans. Instrum.
//!   Meas.* IM-25(1), 8–14 (1976): the algebraic least-squares circle fit.
//! - ITTC Recommended Procedure 7.5-02-07-04.5, *Numerical Estimation of Roll Damping*
//!   (2011), and Y. Himeno, *Prediction of Ship Roll Damping — State of the Art*, Univ.
//!   Michigan NAME report 239 (1981): roll decay analysis, logarithmic decrement and the
//!   equivalent linear damping ζ_eq(A) = ζ₁ + (4/(3π)) b A of a linear-plus-quadratic
//!   damping law, which motivates the straight-line fit of ζ against amplitude.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::series::{
    Crossing, first_downcrossing, first_upcrossing, is_valid_record, lerp, linear_fit,
    parabolic_vertex, time_mean,
};

// ───────────────────────────── turning circle ─────────────────────────────

/// The steady phase of a turning circle must span at least this heading change beyond
/// the first 360°, rad. A quarter revolution determines the circle to a relative error
/// of the order of (position noise)/(radius), while shorter arcs make the algebraic fit
/// ill-conditioned.
pub const MIN_STEADY_ARC_RAD: f64 = FRAC_PI_2;

/// Fewest samples accepted in the steady phase (a circle needs three; five leave two
/// degrees of freedom for the residual).
const MIN_STEADY_SAMPLES: usize = 5;

/// Turning-circle metrics (ITTC 7.5-04-02-01, IMO MSC.137(76)), measured from the
/// instant of rudder execute t_e.
///
/// Geometry is expressed in the approach axes: origin at the CG position at t_e,
/// x̂ along the approach heading ψ_e (the yaw at t_e), ŷ perpendicular to it on the side
/// the ship turns to. With the approach heading ψ_e and the earth axes X north, Y east,
/// x̂ = (cos ψ_e, sin ψ_e) and the starboard normal n̂ = (−sin ψ_e, cos ψ_e);
/// ŷ = s n̂, with s = +1 for a starboard turn and −1 for a port turn. Lengths, times,
/// speeds and the turning diameters are therefore identical for a turn and its mirror
/// image; the signed heel and yaw rate change sign.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TurningMetrics {
    /// Advance, m: (P₉₀ − P_e) · x̂, where P₉₀ is the CG position when the heading has
    /// changed by 90° from ψ_e.
    pub advance_m: f64,
    /// Transfer, m: (P₉₀ − P_e) · ŷ, positive towards the inside of the turn.
    pub transfer_m: f64,
    /// Tactical diameter, m: (P₁₈₀ − P_e) · ŷ, the lateral distance perpendicular to the
    /// approach course when the heading has changed by 180°.
    pub tactical_diameter_m: f64,
    /// Steady turning diameter, m: 2R of the algebraic least-squares (Kåsa) circle
    /// through the CG positions of the steady phase.
    pub steady_turning_diameter_m: f64,
    /// Cross-check of the steady turning diameter, m: 2 U_ss / |r_ss| with the steady
    /// speed and yaw rate below (exact for a steady circle, where the course rate
    /// equals the yaw rate).
    pub steady_turning_diameter_from_rate_m: f64,
    /// Mean roll over the steady phase (trapezoidal time average), degrees, signed:
    /// positive starboard down, so negative (outward) in a starboard turn.
    pub steady_heel_deg: f64,
    /// Speed at rudder execute (linearly interpolated), m/s.
    pub approach_speed_m_s: f64,
    /// Mean speed over the steady phase (trapezoidal time average), m/s.
    pub steady_speed_m_s: f64,
    /// Speed loss, dimensionless: 1 − U_ss / U_approach.
    pub speed_loss: f64,
    /// Steady yaw rate, degrees per second, signed (positive in a starboard turn): the
    /// least-squares slope of ψ(t) over the steady phase.
    pub steady_yaw_rate_deg_s: f64,
    /// Time from execute to a 90° heading change, s.
    pub time_to_90_s: f64,
    /// Time from execute to a 180° heading change, s.
    pub time_to_180_s: f64,
    /// Start of the steady phase, s (time of the record, not from execute).
    pub steady_start_s: f64,
    /// End of the steady phase (the end of the record), s.
    pub steady_end_s: f64,
}

/// Turning-circle metrics from a time series; see [`TurningMetrics`] for each
/// definition.
///
/// - `t_s`: sample times, s, strictly increasing.
/// - `x_m`, `y_m`: CG position in the earth frame (X north, Y east), m.
/// - `yaw_rad`: heading ψ, continuous (unwrapped), positive clockwise seen from above.
/// - `roll_rad`: roll φ, positive starboard down.
/// - `speed_m_s`: speed over ground U = √(u² + v²), m/s.
/// - `t_execute_s`: time of rudder execute, s, within the record.
///
/// The turn direction s is the sign of the heading change when it first reaches 90°;
/// all crossings use d(t) = s (ψ(t) − ψ_e) and are interpolated linearly between samples
/// (position and time alike). The state at t_e is interpolated too, so t_e need not be a
/// sample time.
///
/// **Steady phase**: the samples from the first one at which d ≥ max(360°, d_end − 360°)
/// to the end of the record, d_end being the heading change at the last sample. That is
/// the motion after the first full revolution, or the last full revolution when the
/// record holds more; in waves, use a record of more than two revolutions so that the
/// steady averages cover a whole revolution of relative wave headings.
///
/// Returns `None` if the record is invalid (lengths, order, non-finite), t_e lies
/// outside it, the approach speed is not positive, or the heading change does not
/// reach 360° + [`MIN_STEADY_ARC_RAD`] with at least five steady samples (no steady
/// phase, so not a complete turning-circle record).
#[must_use]
pub fn turning_metrics(
    t_s: &[f64],
    x_m: &[f64],
    y_m: &[f64],
    yaw_rad: &[f64],
    roll_rad: &[f64],
    speed_m_s: &[f64],
    t_execute_s: f64,
) -> Option<TurningMetrics> {
    if !is_valid_record(t_s, &[x_m, y_m, yaw_rad, roll_rad, speed_m_s], 3)
        || !t_execute_s.is_finite()
    {
        return None;
    }
    let last = t_s.len() - 1;
    if t_execute_s < t_s[0] || t_execute_s > t_s[last] {
        return None;
    }
    // The record from execute on: the interpolated state at t_e, then every sample
    // strictly after it.
    let k = t_s.iter().position(|&t| t >= t_execute_s)?;
    let frac = if k == 0 {
        1.0
    } else {
        (t_execute_s - t_s[k - 1]) / (t_s[k] - t_s[k - 1])
    };
    let first_after = if t_s[k] > t_execute_s { k } else { k + 1 };
    let from_execute = |s: &[f64]| -> Vec<f64> {
        let at_execute = if k == 0 {
            s[0]
        } else {
            lerp(s[k - 1], s[k], frac)
        };
        std::iter::once(at_execute)
            .chain(s[first_after..].iter().copied())
            .collect()
    };
    let mut t = from_execute(t_s);
    t[0] = t_execute_s;
    let x = from_execute(x_m);
    let y = from_execute(y_m);
    let yaw = from_execute(yaw_rad);
    let roll = from_execute(roll_rad);
    let speed = from_execute(speed_m_s);
    let n = t.len();

    let (psi_e, x_e, y_e, u_approach) = (yaw[0], x[0], y[0], speed[0]);
    if u_approach <= 0.0 {
        return None;
    }
    // Turn direction from the first 90° of heading change.
    let sign = yaw
        .iter()
        .map(|&psi| psi - psi_e)
        .find(|dpsi| dpsi.abs() >= FRAC_PI_2)?
        .signum();
    let d: Vec<f64> = yaw.iter().map(|&psi| sign * (psi - psi_e)).collect();

    let c90 = first_upcrossing(&d, FRAC_PI_2, 0)?;
    let c180 = first_upcrossing(&d, PI, c90.index)?;
    let (ex, ey) = (psi_e.cos(), psi_e.sin());
    // Along the approach heading, and towards the inside of the turn.
    let along =
        |c: &Crossing| -> Option<f64> { Some((c.at(&x)? - x_e) * ex + (c.at(&y)? - y_e) * ey) };
    let inward = |c: &Crossing| -> Option<f64> {
        Some(sign * (-(c.at(&x)? - x_e) * ey + (c.at(&y)? - y_e) * ex))
    };

    // Steady phase.
    let d_end = d[n - 1];
    if d_end < TAU + MIN_STEADY_ARC_RAD {
        return None;
    }
    let steady_level = TAU.max(d_end - TAU);
    let i_s = first_upcrossing(&d, steady_level, c180.index)?.index;
    if n - i_s < MIN_STEADY_SAMPLES {
        return None;
    }
    let steady = i_s..n;
    let radius_m = kasa_circle_radius(&x[steady.clone()], &y[steady.clone()])?;
    let (_, yaw_rate_rad_s) = linear_fit(&t[steady.clone()], &yaw[steady.clone()])?;
    let steady_speed_m_s = time_mean(&t, &speed, steady.clone())?;
    let steady_heel_rad = time_mean(&t, &roll, steady)?;
    let diameter_from_rate_m = 2.0 * steady_speed_m_s / yaw_rate_rad_s.abs();
    if !diameter_from_rate_m.is_finite() {
        return None;
    }

    Some(TurningMetrics {
        advance_m: along(&c90)?,
        transfer_m: inward(&c90)?,
        tactical_diameter_m: inward(&c180)?,
        steady_turning_diameter_m: 2.0 * radius_m,
        steady_turning_diameter_from_rate_m: diameter_from_rate_m,
        steady_heel_deg: steady_heel_rad.to_degrees(),
        approach_speed_m_s: u_approach,
        steady_speed_m_s,
        speed_loss: 1.0 - steady_speed_m_s / u_approach,
        steady_yaw_rate_deg_s: yaw_rate_rad_s.to_degrees(),
        time_to_90_s: c90.at(&t)? - t_execute_s,
        time_to_180_s: c180.at(&t)? - t_execute_s,
        steady_start_s: t[i_s],
        steady_end_s: t[n - 1],
    })
}

/// Radius, m, of the algebraic least-squares circle (Kåsa 1976) through the points:
/// minimise Σ (x² + y² + D x + E y + F)² over (D, E, F), a linear problem; the centre
/// is (−D/2, −E/2) and R² = (D² + E²)/4 − F. The points are first shifted to their
/// centroid so that the 3×3 normal equations stay well conditioned far from the origin.
/// `None` for fewer than three points, collinear points or a non-positive R².
#[must_use]
fn kasa_circle_radius(x_m: &[f64], y_m: &[f64]) -> Option<f64> {
    if x_m.len() != y_m.len() || x_m.len() < 3 {
        return None;
    }
    let n = x_m.len() as f64;
    let x_mean = x_m.iter().sum::<f64>() / n;
    let y_mean = y_m.iter().sum::<f64>() / n;
    let mut normal = Matrix3::<f64>::zeros();
    let mut rhs = Vector3::<f64>::zeros();
    for (&xi, &yi) in x_m.iter().zip(y_m) {
        let (u, v) = (xi - x_mean, yi - y_mean);
        let row = Vector3::new(u, v, 1.0);
        normal += row * row.transpose();
        rhs -= row * (u * u + v * v);
    }
    let sol = normal.lu().solve(&rhs)?;
    let (d, e, f) = (sol[0], sol[1], sol[2]);
    let r2 = 0.25 * (d * d + e * e) - f;
    (r2 > 0.0 && r2.is_finite()).then(|| r2.sqrt())
}

// ─────────────────────────────── roll decay ───────────────────────────────

/// One cycle of a roll decay: two successive peaks of the same sign.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecayCycle {
    /// Time of the first of the two peaks, s.
    pub t_start_s: f64,
    /// Interval between the two peaks, s (one damped period).
    pub period_s: f64,
    /// Cycle amplitude, rad: the mean (|φ₁| + |φ₂|)/2 of the two peak magnitudes.
    pub amplitude_rad: f64,
    /// Logarithmic decrement δ = ln(|φ₁| / |φ₂|).
    pub log_decrement: f64,
    /// Damping ratio ζ = δ / √(4π² + δ²) (exact for a linear oscillator; negative if
    /// the amplitude grows).
    pub zeta: f64,
    /// `true` for a pair of positive (starboard-down) peaks, `false` for negative ones.
    pub positive_peaks: bool,
}

/// Roll-decay metrics; see [`decay_metrics`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecayMetrics {
    /// Damped natural roll period T_d, s: the mean interval between successive peaks of
    /// the same sign, pooled over the positive and the negative peaks (the period that
    /// model tests quote as the natural roll period; the undamped one is
    /// T_d √(1 − ζ²)).
    pub natural_period_s: f64,
    /// Cross-check of the period, s: the mean interval between successive zero
    /// up-crossings of roll bounding complete half-cycles (linearly interpolated).
    pub zero_upcrossing_period_s: f64,
    /// Every cycle, ordered by the time of its first peak (positive and negative pairs
    /// interleave).
    pub cycles: Vec<DecayCycle>,
    /// Threshold used for [`DecayMetrics::small_amplitude_zeta`], rad (the argument).
    pub small_amplitude_rad: f64,
    /// Mean ζ over the cycles with amplitude below `small_amplitude_rad`; `None` if no
    /// cycle is that small.
    pub small_amplitude_zeta: Option<f64>,
    /// Intercept ζ₀ of the least-squares line ζ(A) = ζ₀ + ζ₁ A over all cycles.
    pub zeta_fit_intercept: f64,
    /// Slope ζ₁ of that line, 1/rad (0 when all cycles have one amplitude).
    pub zeta_fit_slope_per_rad: f64,
    /// Largest cycle amplitude, rad.
    pub max_amplitude_rad: f64,
    /// The fitted ζ(A) at the largest cycle amplitude.
    pub zeta_at_max_amplitude: f64,
}

/// Roll-decay metrics from a free-decay record `roll_rad(t_s)` oscillating about zero.
///
/// **Peaks.** The record is cut into half-cycles (runs of φ > 0 and of φ ≤ 0); the
/// first and last runs are dropped because they may be incomplete (the release point
/// is not a peak). Each remaining half-cycle gives one peak at its discrete extremum,
/// refined by the parabola through that sample and its two neighbours (vertex time and
/// value).
///
/// **Cycles.** Each pair of successive positive peaks, and each pair of successive
/// negative peaks, is one [`DecayCycle`] with δ = ln(|φ₁|/|φ₂|) and
/// ζ = δ / √(4π² + δ²). For a linear oscillator e^{−ζωt} cos(ω_d t) the successive
/// maxima are exactly T_d = 2π/ω_d apart and their ratio is exactly e^{2πζ/√(1−ζ²)},
/// so both the period and ζ are recovered without bias apart from the peak
/// refinement.
///
/// **Damping against amplitude.** ζ is fitted by least squares as ζ₀ + ζ₁ A (the
/// equivalent linear damping of linear-plus-quadratic damping is linear in A); the
/// small-amplitude value is the mean ζ of the cycles with A < `small_amplitude_rad`.
///
/// The signal must be smooth (simulation output, or filtered measurements) and
/// oscillate about zero: subtract any static heel first, and filter noise that would
/// create spurious zero crossings.
///
/// Returns `None` for an invalid record or when fewer than two complete half-cycles of
/// the same sign exist (no cycle), or if `small_amplitude_rad` is not finite.
#[must_use]
pub fn decay_metrics(
    t_s: &[f64],
    roll_rad: &[f64],
    small_amplitude_rad: f64,
) -> Option<DecayMetrics> {
    if !is_valid_record(t_s, &[roll_rad], 5) || !small_amplitude_rad.is_finite() {
        return None;
    }
    let n = t_s.len();
    // Half-cycle runs [start, end) of constant sign (positive means φ > 0).
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut start = 0;
    for i in 1..n {
        if (roll_rad[i] > 0.0) != (roll_rad[i - 1] > 0.0) {
            runs.push((start, i));
            start = i;
        }
    }
    runs.push((start, n));

    // Peaks (t, φ, positive) of the complete half-cycles.
    let mut positive: Vec<(f64, f64)> = Vec::new();
    let mut negative: Vec<(f64, f64)> = Vec::new();
    let mut upcrossings_s: Vec<f64> = Vec::new();
    let inner = runs.get(1..runs.len().saturating_sub(1)).unwrap_or(&[]);
    for &(a, b) in inner {
        let is_positive = roll_rad[a] > 0.0;
        let (i_peak, _) = roll_rad[a..b]
            .iter()
            .enumerate()
            .map(|(j, &v)| (a + j, if is_positive { v } else { -v }))
            .fold((a, f64::NEG_INFINITY), |best, cur| {
                if cur.1 > best.1 { cur } else { best }
            });
        let peak = parabolic_vertex(t_s, roll_rad, i_peak);
        if is_positive {
            positive.push(peak);
            // The up-crossing that opens this positive half-cycle (a ≥ 1 here).
            let (t0, t1, y0, y1) = (t_s[a - 1], t_s[a], roll_rad[a - 1], roll_rad[a]);
            upcrossings_s.push(t0 + (0.0 - y0) / (y1 - y0) * (t1 - t0));
        } else {
            negative.push(peak);
        }
    }

    let mut cycles: Vec<DecayCycle> = Vec::new();
    for (peaks, positive_peaks) in [(&positive, true), (&negative, false)] {
        for w in peaks.windows(2) {
            let ((t1, p1), (t2, p2)) = (w[0], w[1]);
            let (a1, a2) = (p1.abs(), p2.abs());
            if a1 <= 0.0 || a2 <= 0.0 {
                // A half-cycle of exact zeros has no decrement.
                continue;
            }
            let log_decrement = (a1 / a2).ln();
            cycles.push(DecayCycle {
                t_start_s: t1,
                period_s: t2 - t1,
                amplitude_rad: 0.5 * (a1 + a2),
                log_decrement,
                zeta: log_decrement / (4.0 * PI * PI + log_decrement * log_decrement).sqrt(),
                positive_peaks,
            });
        }
    }
    if cycles.is_empty() || upcrossings_s.len() < 2 {
        return None;
    }
    cycles.sort_by(|a, b| a.t_start_s.total_cmp(&b.t_start_s));

    let n_cycles = cycles.len() as f64;
    let natural_period_s = cycles.iter().map(|c| c.period_s).sum::<f64>() / n_cycles;
    let zero_upcrossing_period_s = (upcrossings_s[upcrossings_s.len() - 1] - upcrossings_s[0])
        / (upcrossings_s.len() - 1) as f64;

    let amplitudes: Vec<f64> = cycles.iter().map(|c| c.amplitude_rad).collect();
    let zetas: Vec<f64> = cycles.iter().map(|c| c.zeta).collect();
    let (zeta_fit_intercept, zeta_fit_slope_per_rad) =
        linear_fit(&amplitudes, &zetas).unwrap_or((zetas.iter().sum::<f64>() / n_cycles, 0.0));
    let max_amplitude_rad = amplitudes.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let small: Vec<f64> = cycles
        .iter()
        .filter(|c| c.amplitude_rad < small_amplitude_rad)
        .map(|c| c.zeta)
        .collect();
    let small_amplitude_zeta =
        (!small.is_empty()).then(|| small.iter().sum::<f64>() / small.len() as f64);

    Some(DecayMetrics {
        natural_period_s,
        zero_upcrossing_period_s,
        cycles,
        small_amplitude_rad,
        small_amplitude_zeta,
        zeta_fit_intercept,
        zeta_fit_slope_per_rad,
        max_amplitude_rad,
        zeta_at_max_amplitude: zeta_fit_intercept + zeta_fit_slope_per_rad * max_amplitude_rad,
    })
}

// ──────────────────────────────── zig-zag ────────────────────────────────

/// Zig-zag metrics (ITTC 7.5-04-02-01 §2.3, IMO MSC/Circ.1053 §4.3) for an α/α test,
/// α being the zig-zag angle (rudder angle = heading-change trigger).
///
/// With ψ₀ the base course (the heading at the first execute) and s = ±1 the direction
/// of the first heading change, the heading deviation d(t) = s (ψ(t) − ψ₀) reaches the
/// check headings +α, −α, +α, … in turn; the rudder is reversed at each of them.
/// All times named `time_to_…` are measured from the first execute.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ZigzagMetrics {
    /// `true` if the heading first changed to starboard (ψ increasing).
    pub first_turn_to_starboard: bool,
    /// Base course ψ₀, degrees (the heading at the first execute).
    pub base_heading_deg: f64,
    /// Time of the first rudder execute, s (time of the record).
    pub time_first_execute_s: f64,
    /// Times from the first execute to each check heading in turn (d = +α, −α, +α, …),
    /// s, linearly interpolated between samples. These are the second, third, … rudder
    /// executes.
    pub time_to_check_headings_s: Vec<f64>,
    /// Initial turning time, s: from the first execute to the first check heading
    /// (the first entry of `time_to_check_headings_s`).
    pub initial_turning_time_s: f64,
    /// First overshoot angle, degrees: max d − α between the first and the second check
    /// headings (peak refined by a three-point parabola).
    pub first_overshoot_deg: f64,
    /// Time from the first execute to the first overshoot peak, s.
    pub time_to_first_overshoot_s: f64,
    /// Second overshoot angle, degrees: −α − min d between the second and the third
    /// check headings; `None` if the record ends before the heading turns back.
    pub second_overshoot_deg: Option<f64>,
    /// Time from the first execute to the second overshoot peak, s.
    pub time_to_second_overshoot_s: Option<f64>,
}

/// Zig-zag metrics from heading and rudder records; see [`ZigzagMetrics`].
///
/// - `t_s`: sample times, s, strictly increasing.
/// - `yaw_rad`: heading ψ, continuous (unwrapped), positive clockwise seen from above.
/// - `rudder_rad`: rudder angle, either sign convention (only its magnitude is used).
/// - `zigzag_angle_rad`: α > 0, e.g. 10° or 20° in radians.
///
/// **First execute**: the first sample at which |δ| reaches α/2 is found, and from it
/// the rudder record is followed backwards while |δ| keeps decreasing; the sample where
/// that stops (the last one before the rudder left its pre-manoeuvre value) is the
/// execute. Its resolution is one sample; the half-angle trigger makes it insensitive
/// to small rudder activity before the manoeuvre.
///
/// The direction s is the sign of the first heading deviation reaching α, so the
/// metrics do not depend on the rudder's sign convention, and a mirrored record gives
/// the same metrics (except `first_turn_to_starboard` and the mirrored base heading).
///
/// Returns `None` for an invalid record, a non-positive or non-finite α, a rudder that
/// never reaches α/2, a heading that never deviates by α, or a record that ends before
/// the first overshoot peak.
#[must_use]
pub fn zigzag_metrics(
    t_s: &[f64],
    yaw_rad: &[f64],
    rudder_rad: &[f64],
    zigzag_angle_rad: f64,
) -> Option<ZigzagMetrics> {
    if !is_valid_record(t_s, &[yaw_rad, rudder_rad], 3)
        || !zigzag_angle_rad.is_finite()
        || zigzag_angle_rad <= 0.0
    {
        return None;
    }
    let alpha = zigzag_angle_rad;
    let n = t_s.len();
    let i_trigger = rudder_rad.iter().position(|d| d.abs() >= 0.5 * alpha)?;
    let mut i_exec = i_trigger;
    while i_exec > 0 && rudder_rad[i_exec - 1].abs() < rudder_rad[i_exec].abs() {
        i_exec -= 1;
    }
    let (t_exec, psi0) = (t_s[i_exec], yaw_rad[i_exec]);
    let sign = yaw_rad[i_exec..]
        .iter()
        .map(|&psi| psi - psi0)
        .find(|dpsi| dpsi.abs() >= alpha)?
        .signum();
    let d: Vec<f64> = yaw_rad.iter().map(|&psi| sign * (psi - psi0)).collect();

    // Check-heading crossings, alternating +α (up) and −α (down).
    let mut checks: Vec<Crossing> = Vec::new();
    let mut from = i_exec;
    loop {
        let next = if checks.len().is_multiple_of(2) {
            first_upcrossing(&d, alpha, from)
        } else {
            first_downcrossing(&d, -alpha, from)
        };
        match next {
            Some(c) => {
                from = c.index;
                checks.push(c);
            }
            None => break,
        }
    }
    let first_check = *checks.first()?;
    let check_times_s = checks
        .iter()
        .map(|c| c.at(t_s).map(|t| t - t_exec))
        .collect::<Option<Vec<f64>>>()?;

    // Maximum (sign_ext = 1) or minimum (sign_ext = −1) of d over samples [a, b), as
    // (time from execute, d); `None` at the end of the record (the heading has not
    // turned back yet, so the peak is not known).
    let extremum = |a: usize, b: usize, sign_ext: f64| -> Option<(f64, f64)> {
        let (i_peak, _) =
            (a..b)
                .map(|i| (i, sign_ext * d[i]))
                .fold((a, f64::NEG_INFINITY), |best, cur| {
                    if cur.1 > best.1 { cur } else { best }
                });
        if i_peak + 1 >= n {
            return None;
        }
        // The parabola through d itself: its vertex is the extremum of d.
        let (t_peak, d_peak) = parabolic_vertex(t_s, &d, i_peak);
        Some((t_peak - t_exec, d_peak))
    };
    let end_of = |j: usize| checks.get(j).map_or(n, |c| c.index);
    let (t_os1, d_max) = extremum(first_check.index, end_of(1), 1.0)?;
    let second = checks
        .get(1)
        .and_then(|c2| extremum(c2.index, end_of(2), -1.0));

    Some(ZigzagMetrics {
        first_turn_to_starboard: sign > 0.0,
        base_heading_deg: psi0.to_degrees(),
        time_first_execute_s: t_exec,
        initial_turning_time_s: check_times_s[0],
        time_to_check_headings_s: check_times_s,
        first_overshoot_deg: (d_max - alpha).to_degrees(),
        time_to_first_overshoot_s: t_os1,
        second_overshoot_deg: second.map(|(_, d_min)| (-alpha - d_min).to_degrees()),
        time_to_second_overshoot_s: second.map(|(t, _)| t),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    // ── turning circle ──

    /// A turning record: a straight approach at heading `psi0` and speed `u0` up to
    /// `t_e`, then a turn of direction `sign` whose yaw rate, drift angle and speed
    /// relax exponentially to steady values. Positions are integrated with composite
    /// Simpson over 0.001 s substeps of the closed-form velocity, so they are exact to
    /// far below the tolerances used. Roll relaxes to `sign · heel_rad`.
    struct TurnModel {
        psi0: f64,
        sign: f64,
        u0: f64,
        u_ss: f64,
        r_ss: f64,
        beta_ss: f64,
        tau_r_s: f64,
        tau_u_s: f64,
        heel_rad: f64,
        t_e: f64,
        dt: f64,
        t_end: f64,
    }

    type Record = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);

    impl TurnModel {
        fn state(&self, t: f64) -> (f64, f64, f64, f64) {
            // (yaw, course, speed, roll)
            let tau = (t - self.t_e).max(0.0);
            let g_r = if self.tau_r_s > 0.0 {
                1.0 - (-tau / self.tau_r_s).exp()
            } else {
                1.0
            };
            let int_r = if self.tau_r_s > 0.0 {
                self.r_ss * (tau - self.tau_r_s * g_r)
            } else {
                self.r_ss * tau
            };
            let yaw = self.psi0 + self.sign * int_r;
            // Drift: the velocity points outside the heading, course = ψ − s β.
            let course = yaw - self.sign * self.beta_ss * g_r;
            let speed = if self.tau_u_s > 0.0 {
                self.u_ss + (self.u0 - self.u_ss) * (-tau / self.tau_u_s).exp()
            } else {
                self.u_ss
            };
            let roll = self.sign * self.heel_rad * g_r;
            (yaw, course, speed, roll)
        }

        fn record(&self) -> Record {
            let n = (self.t_end / self.dt).round() as usize + 1;
            let (mut t, mut x, mut y, mut yaw, mut roll, mut speed) =
                (vec![], vec![], vec![], vec![], vec![], vec![]);
            let (mut px, mut py) = (0.0, 0.0);
            let vel = |tt: f64| {
                let (_, c, u, _) = self.state(tt);
                (u * c.cos(), u * c.sin())
            };
            let sub = 50;
            for i in 0..n {
                let ti = i as f64 * self.dt;
                if i > 0 {
                    let h = self.dt / sub as f64;
                    for j in 0..sub {
                        let a = (i - 1) as f64 * self.dt + j as f64 * h;
                        let (v0, v1, v2) = (vel(a), vel(a + 0.5 * h), vel(a + h));
                        px += h / 6.0 * (v0.0 + 4.0 * v1.0 + v2.0);
                        py += h / 6.0 * (v0.1 + 4.0 * v1.1 + v2.1);
                    }
                }
                let (psi, _, u, phi) = self.state(ti);
                t.push(ti);
                x.push(px);
                y.push(py);
                yaw.push(psi);
                roll.push(phi);
                speed.push(u);
            }
            (t, x, y, yaw, roll, speed)
        }
    }

    fn metrics(r: &Record, t_e: f64) -> Option<TurningMetrics> {
        turning_metrics(&r.0, &r.1, &r.2, &r.3, &r.4, &r.5, t_e)
    }

    fn circle_model(sign: f64, psi0: f64, t_e: f64) -> TurnModel {
        TurnModel {
            psi0,
            sign,
            u0: 8.0,
            u_ss: 8.0,
            r_ss: 0.02,
            beta_ss: 0.0,
            tau_r_s: 0.0,
            tau_u_s: 0.0,
            heel_rad: -0.05,
            t_e,
            dt: 0.05,
            t_end: 900.0,
        }
    }

    #[test]
    fn val_turning_pure_circle_starboard_and_port() {
        // A turn that is a circle of radius R = U/r from the execute point on:
        // advance = transfer = R, tactical diameter = steady diameter = 2R,
        // t90 = (π/2)/r, t180 = π/r; heel outward = −s 0.05 rad.
        for sign in [1.0, -1.0] {
            let model = circle_model(sign, 0.4, 50.0);
            let m = metrics(&model.record(), 50.0).unwrap();
            let radius = 8.0 / 0.02;
            assert_relative_eq!(m.advance_m, radius, epsilon = 1e-3);
            assert_relative_eq!(m.transfer_m, radius, epsilon = 1e-3);
            assert_relative_eq!(m.tactical_diameter_m, 2.0 * radius, epsilon = 1e-3);
            assert_relative_eq!(m.steady_turning_diameter_m, 2.0 * radius, epsilon = 1e-3);
            assert_relative_eq!(
                m.steady_turning_diameter_from_rate_m,
                2.0 * radius,
                epsilon = 1e-6
            );
            assert_relative_eq!(m.time_to_90_s, FRAC_PI_2 / 0.02, epsilon = 1e-9);
            assert_relative_eq!(m.time_to_180_s, PI / 0.02, epsilon = 1e-9);
            assert_relative_eq!(
                m.steady_yaw_rate_deg_s,
                sign * 0.02_f64.to_degrees(),
                epsilon = 1e-9
            );
            assert_relative_eq!(
                m.steady_heel_deg,
                -sign * 0.05_f64.to_degrees(),
                epsilon = 1e-9
            );
            assert_relative_eq!(m.speed_loss, 0.0, epsilon = 1e-12);
            // 900 s at 0.02 rad/s after t_e = 50 s: 17 rad > 720°, so the steady phase
            // is the last full revolution.
            assert_relative_eq!(
                m.steady_end_s - m.steady_start_s,
                TAU / 0.02,
                epsilon = 0.051
            );
        }
    }

    #[test]
    fn val_turning_execute_between_samples() {
        // Rudder execute at 50.025 s, halfway between two samples, and the turn (the same
        // circle of R = 400 m) starting 0.075 s later at 50.1 s: the straight run in
        // between adds U · 0.075 s = 0.6 m to the advance and 0.075 s to the times.
        let model = circle_model(1.0, -2.5, 50.1);
        let m = metrics(&model.record(), 50.025).unwrap();
        assert_relative_eq!(m.advance_m, 400.6, epsilon = 1e-3);
        assert_relative_eq!(m.transfer_m, 400.0, epsilon = 1e-3);
        assert_relative_eq!(m.tactical_diameter_m, 800.0, epsilon = 1e-3);
        assert_relative_eq!(m.time_to_90_s, 0.075 + FRAC_PI_2 / 0.02, epsilon = 1e-6);
        assert_relative_eq!(m.time_to_180_s, 0.075 + PI / 0.02, epsilon = 1e-6);
    }

    fn transient_model(sign: f64) -> TurnModel {
        TurnModel {
            psi0: 1.1,
            sign,
            u0: 9.0,
            u_ss: 6.3,
            r_ss: 0.018,
            beta_ss: 0.12,
            tau_r_s: 12.0,
            tau_u_s: 20.0,
            heel_rad: -0.06,
            t_e: 30.0,
            dt: 0.05,
            t_end: 700.0,
        }
    }

    #[test]
    fn val_turning_steady_phase_with_drift_and_speed_loss() {
        // Yaw rate, drift and speed relax with time constants of 12 s and 20 s; by the
        // steady phase (after 360°, ≈ 380 s) they are steady to 1e-8, so the CG moves
        // on a circle of diameter 2 U_ss / r_ss whatever the drift angle.
        let m = metrics(&transient_model(1.0).record(), 30.0).unwrap();
        let d_ss = 2.0 * 6.3 / 0.018;
        assert_relative_eq!(m.steady_turning_diameter_m, d_ss, max_relative = 1e-6);
        assert_relative_eq!(
            m.steady_turning_diameter_from_rate_m,
            d_ss,
            max_relative = 1e-6
        );
        assert_relative_eq!(m.steady_speed_m_s, 6.3, epsilon = 1e-6);
        assert_relative_eq!(m.approach_speed_m_s, 9.0, epsilon = 1e-12);
        assert_relative_eq!(m.speed_loss, 1.0 - 6.3 / 9.0, epsilon = 1e-6);
        assert_relative_eq!(
            m.steady_yaw_rate_deg_s,
            0.018_f64.to_degrees(),
            epsilon = 1e-6
        );
        assert_relative_eq!(m.steady_heel_deg, -0.06_f64.to_degrees(), epsilon = 1e-6);
        // The lag of the yaw rate makes the 90° heading change later than for an
        // instantaneous turn.
        assert!(m.advance_m > 0.0 && m.transfer_m > 0.0);
        assert!(m.time_to_90_s > FRAC_PI_2 / 0.018);
    }

    #[test]
    fn inv_turning_mirrored_trajectory_gives_identical_metrics() {
        // Mirroring the record about the approach course (ψ → 2ψ_e − ψ, lateral offset
        // negated, roll negated) turns a starboard turn into a port turn: every length,
        // time and speed is unchanged; the signed heel and yaw rate change sign.
        let r = transient_model(1.0).record();
        let psi_e = 1.1_f64;
        let (ex, ey) = (psi_e.cos(), psi_e.sin());
        let mut mirrored = r.clone();
        for i in 0..r.0.len() {
            let (a, b) = (r.1[i] * ex + r.2[i] * ey, -r.1[i] * ey + r.2[i] * ex);
            mirrored.1[i] = a * ex + b * ey;
            mirrored.2[i] = a * ey - b * ex;
            mirrored.3[i] = 2.0 * psi_e - r.3[i];
            mirrored.4[i] = -r.4[i];
        }
        let m = metrics(&r, 30.0).unwrap();
        let p = metrics(&mirrored, 30.0).unwrap();
        let eps = 1e-7;
        assert_relative_eq!(m.advance_m, p.advance_m, epsilon = eps);
        assert_relative_eq!(m.transfer_m, p.transfer_m, epsilon = eps);
        assert_relative_eq!(m.tactical_diameter_m, p.tactical_diameter_m, epsilon = eps);
        assert_relative_eq!(
            m.steady_turning_diameter_m,
            p.steady_turning_diameter_m,
            epsilon = eps
        );
        assert_relative_eq!(
            m.steady_turning_diameter_from_rate_m,
            p.steady_turning_diameter_from_rate_m,
            epsilon = eps
        );
        assert_relative_eq!(m.steady_speed_m_s, p.steady_speed_m_s, epsilon = eps);
        assert_relative_eq!(m.speed_loss, p.speed_loss, epsilon = eps);
        assert_relative_eq!(m.time_to_90_s, p.time_to_90_s, epsilon = eps);
        assert_relative_eq!(m.time_to_180_s, p.time_to_180_s, epsilon = eps);
        assert_relative_eq!(m.steady_start_s, p.steady_start_s, epsilon = eps);
        assert_relative_eq!(m.steady_heel_deg, -p.steady_heel_deg, epsilon = eps);
        assert_relative_eq!(
            m.steady_yaw_rate_deg_s,
            -p.steady_yaw_rate_deg_s,
            epsilon = eps
        );
        // Conventions: a starboard turn has a positive yaw rate and heels to port.
        assert!(m.steady_yaw_rate_deg_s > 0.0 && m.steady_heel_deg < 0.0);
    }

    #[test]
    fn turning_short_or_invalid_records_give_none() {
        let r = transient_model(1.0).record();
        // Execute outside the record.
        assert!(metrics(&r, -1.0).is_none());
        assert!(metrics(&r, 1e4).is_none());
        assert!(metrics(&r, f64::NAN).is_none());
        // Cut before 360° + 90° of heading change (≈ 30 + 436 s).
        let cut = 8000; // 400 s
        let short = (
            r.0[..cut].to_vec(),
            r.1[..cut].to_vec(),
            r.2[..cut].to_vec(),
            r.3[..cut].to_vec(),
            r.4[..cut].to_vec(),
            r.5[..cut].to_vec(),
        );
        assert!(metrics(&short, 30.0).is_none());
        // Mismatched lengths.
        assert!(turning_metrics(&r.0, &r.1[1..], &r.2, &r.3, &r.4, &r.5, 30.0).is_none());
        // Empty.
        assert!(turning_metrics(&[], &[], &[], &[], &[], &[], 0.0).is_none());
    }

    #[test]
    fn val_kasa_fit_exact_on_a_far_away_arc() {
        // A 60° arc of radius 350 m centred 50 km from the origin.
        let (cx, cy, r) = (5.0e4, -3.0e4, 350.0);
        let (x, y): (Vec<f64>, Vec<f64>) = (0..100)
            .map(|i| {
                let a = 0.3 + i as f64 * (PI / 3.0) / 99.0;
                (cx + r * a.cos(), cy + r * a.sin())
            })
            .unzip();
        assert_relative_eq!(kasa_circle_radius(&x, &y).unwrap(), r, max_relative = 1e-9);
        assert!(kasa_circle_radius(&[0.0, 1.0, 2.0], &[0.0, 1.0, 2.0]).is_none());
    }

    // ── roll decay ──

    fn damped_cosine(
        zeta: f64,
        period_d_s: f64,
        amp: f64,
        dt: f64,
        t_end: f64,
    ) -> (Vec<f64>, Vec<f64>) {
        let omega_d = TAU / period_d_s;
        let omega = omega_d / (1.0 - zeta * zeta).sqrt();
        let n = (t_end / dt).round() as usize + 1;
        (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                (t, amp * (-zeta * omega * t).exp() * (omega_d * t).cos())
            })
            .unzip()
    }

    #[test]
    fn val_decay_damped_cosine_recovers_period_and_zeta() {
        // Periods that are not multiples of the 0.05 s sampling step, so that successive
        // peaks fall at different sampling phases and the parabolic refinement is really
        // exercised (with commensurate periods its errors cancel exactly).
        for (zeta, period) in [(0.05, 19.0137), (0.1, 8.0123), (0.02, 12.3456)] {
            let (t, roll) = damped_cosine(zeta, period, 0.35, 0.05, 250.0);
            let m = decay_metrics(&t, &roll, 0.1).unwrap();
            assert!(m.cycles.len() >= 4, "{} cycles", m.cycles.len());
            for c in &m.cycles {
                assert_relative_eq!(c.zeta, zeta, epsilon = 1e-4);
                assert_relative_eq!(c.period_s, period, epsilon = 1e-4);
            }
            assert_relative_eq!(m.natural_period_s, period, epsilon = 1e-5);
            assert_relative_eq!(m.zero_upcrossing_period_s, period, epsilon = 1e-5);
            assert_relative_eq!(m.zeta_at_max_amplitude, zeta, epsilon = 1e-4);
            assert_relative_eq!(m.zeta_fit_intercept, zeta, epsilon = 1e-4);
            assert_relative_eq!(m.zeta_fit_slope_per_rad, 0.0, epsilon = 1e-3);
            assert_relative_eq!(m.small_amplitude_zeta.unwrap(), zeta, epsilon = 1e-4);
            // Both signs of peak are used, in time order.
            assert!(m.cycles.iter().any(|c| c.positive_peaks));
            assert!(m.cycles.iter().any(|c| !c.positive_peaks));
            assert!(m.cycles.windows(2).all(|w| w[1].t_start_s > w[0].t_start_s));
        }
    }

    #[test]
    fn val_decay_quadratic_damping_matches_equivalent_linearisation() {
        // φ̈ + 2 ζ₁ ω φ̇ + b |φ̇| φ̇ + ω² φ = 0, a quadratic coefficient
        // B_q = b (1/rad): the equivalent linear damping at amplitude A,
        // (8/(3π)) B_q ω A = 2 ζ_q ω, gives ζ_q = 4 b A / (3π) (Himeno 1981), so
        // ζ(A) ≈ ζ₁ + 4 b A / (3π). Integrated by RK4 at 0.01 s.
        let (zeta1, b, omega) = (0.02_f64, 0.3_f64, TAU / 15.0);
        let rhs = |phi: f64, p: f64| -> f64 {
            -2.0 * zeta1 * omega * p - b * p.abs() * p - omega * omega * phi
        };
        let (h, mut phi, mut p) = (0.01, 0.4_f64, 0.0_f64);
        let (mut t, mut roll) = (vec![0.0], vec![phi]);
        for i in 1..=30_000 {
            let (k1x, k1v) = (p, rhs(phi, p));
            let (k2x, k2v) = (
                p + 0.5 * h * k1v,
                rhs(phi + 0.5 * h * k1x, p + 0.5 * h * k1v),
            );
            let (k3x, k3v) = (
                p + 0.5 * h * k2v,
                rhs(phi + 0.5 * h * k2x, p + 0.5 * h * k2v),
            );
            let (k4x, k4v) = (p + h * k3v, rhs(phi + h * k3x, p + h * k3v));
            phi += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            p += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            if i % 5 == 0 {
                t.push(i as f64 * h);
                roll.push(phi);
            }
        }
        let m = decay_metrics(&t, &roll, 0.05).unwrap();
        let slope = 4.0 * b / (3.0 * PI);
        assert_relative_eq!(m.zeta_fit_slope_per_rad, slope, max_relative = 0.05);
        assert_relative_eq!(m.zeta_fit_intercept, zeta1, max_relative = 0.05);
        assert_relative_eq!(
            m.zeta_at_max_amplitude,
            zeta1 + slope * m.max_amplitude_rad,
            max_relative = 0.02
        );
        let small = m.small_amplitude_zeta.unwrap();
        assert!(small > zeta1 && small < zeta1 + slope * 0.05);
    }

    #[test]
    fn decay_short_or_invalid_records_give_none() {
        let (t, roll) = damped_cosine(0.05, 10.0, 0.3, 0.05, 12.0);
        // One complete half-cycle of each sign at most: no cycle.
        assert!(decay_metrics(&t, &roll, 0.1).is_none());
        assert!(decay_metrics(&[0.0, 1.0], &[0.0, 1.0], 0.1).is_none());
        let (t, roll) = damped_cosine(0.05, 10.0, 0.3, 0.05, 60.0);
        assert!(decay_metrics(&t, &roll[1..], 0.1).is_none());
        assert!(decay_metrics(&t, &roll, f64::NAN).is_none());
        let m = decay_metrics(&t, &roll, 1e-6).unwrap();
        assert!(m.small_amplitude_zeta.is_none());
    }

    // ── zig-zag ──

    /// A zig-zag heading deviation with known overshoots `os1`, `os2` beyond the zig-zag
    /// angle `alpha` (all rad) and period `period_s`: d = A₁ sin ωτ up to the first peak,
    /// then a half cosine from +A₁ down to −A₂, then a cosine rising from −A₂, with
    /// A₁ = α + os1 and A₂ = α + os2 (continuous with continuous slope).
    struct Zigzag {
        alpha: f64,
        os1: f64,
        os2: f64,
        period_s: f64,
        t_e: f64,
    }

    impl Zigzag {
        fn omega(&self) -> f64 {
            TAU / self.period_s
        }
        fn deviation(&self, t: f64) -> f64 {
            let (a1, a2, w) = (self.alpha + self.os1, self.alpha + self.os2, self.omega());
            let tau = t - self.t_e;
            let (tp, tq) = (0.5 * PI / w, 1.5 * PI / w);
            if tau <= 0.0 {
                0.0
            } else if tau <= tp {
                a1 * (w * tau).sin()
            } else if tau <= tq {
                0.5 * (a1 - a2) + 0.5 * (a1 + a2) * (w * (tau - tp)).cos()
            } else {
                -a2 * (w * (tau - tq)).cos()
            }
        }
        /// Analytic times from execute to the three check headings.
        fn check_times(&self) -> [f64; 3] {
            let (a1, a2, w, al) = (
                self.alpha + self.os1,
                self.alpha + self.os2,
                self.omega(),
                self.alpha,
            );
            let (tp, tq) = (0.5 * PI / w, 1.5 * PI / w);
            let (m, c) = (0.5 * (a1 - a2), 0.5 * (a1 + a2));
            [
                (al / a1).asin() / w,
                tp + ((-al - m) / c).acos() / w,
                tq + (-al / a2).acos() / w,
            ]
        }
        /// (t, yaw, rudder) with base heading `psi0`, first turn direction `sign`, sampled
        /// at 0.05 s up to 1.9 half periods after the second peak.
        fn record(&self, psi0: f64, sign: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
            let dt = 0.05;
            let t_end = self.t_e + (1.5 * PI + 0.9 * PI) / self.omega();
            let n = (t_end / dt) as usize;
            let rate = 2.32_f64.to_radians();
            let (mut t, mut yaw, mut rudder) = (vec![], vec![], vec![]);
            for i in 0..n {
                let ti = i as f64 * dt;
                let tau = ti - self.t_e;
                t.push(ti);
                yaw.push(psi0 + sign * self.deviation(ti));
                // Rudder: a rate-limited ramp to α, then reversed at each check heading
                // (only its start matters to the metrics).
                let delta = if tau <= 0.0 {
                    0.0
                } else {
                    (rate * tau).min(self.alpha)
                        * if tau < self.check_times()[0] {
                            1.0
                        } else {
                            -1.0
                        }
                };
                rudder.push(sign * delta);
            }
            (t, yaw, rudder)
        }
    }

    #[test]
    fn val_zigzag_synthetic_heading_with_known_overshoots() {
        let z = Zigzag {
            alpha: 10f64.to_radians(),
            os1: 6f64.to_radians(),
            os2: 8.5f64.to_radians(),
            period_s: 90.0,
            t_e: 10.0,
        };
        let (t, yaw, rudder) = z.record(0.7, 1.0);
        let m = zigzag_metrics(&t, &yaw, &rudder, z.alpha).unwrap();
        assert!(m.first_turn_to_starboard);
        assert_relative_eq!(m.time_first_execute_s, 10.0, epsilon = 1e-9);
        assert_relative_eq!(m.base_heading_deg, 0.7_f64.to_degrees(), epsilon = 1e-9);
        assert_relative_eq!(m.first_overshoot_deg, 6.0, epsilon = 1e-3);
        assert_relative_eq!(m.second_overshoot_deg.unwrap(), 8.5, epsilon = 1e-3);
        let w = z.omega();
        assert_relative_eq!(m.time_to_first_overshoot_s, 0.5 * PI / w, epsilon = 1e-2);
        assert_relative_eq!(
            m.time_to_second_overshoot_s.unwrap(),
            1.5 * PI / w,
            epsilon = 1e-2
        );
        let expected = z.check_times();
        assert_eq!(m.time_to_check_headings_s.len(), 3);
        for (got, want) in m.time_to_check_headings_s.iter().zip(expected) {
            assert_relative_eq!(*got, want, epsilon = 1e-3);
        }
        assert_relative_eq!(m.initial_turning_time_s, expected[0], epsilon = 1e-3);
    }

    #[test]
    fn inv_zigzag_mirrored_record_gives_identical_metrics() {
        let z = Zigzag {
            alpha: 20f64.to_radians(),
            os1: 12f64.to_radians(),
            os2: 14f64.to_radians(),
            period_s: 120.0,
            t_e: 7.5,
        };
        let (t, yaw, rudder) = z.record(0.0, 1.0);
        let (_, yaw_p, rudder_p) = z.record(0.0, -1.0);
        let s = zigzag_metrics(&t, &yaw, &rudder, z.alpha).unwrap();
        let p = zigzag_metrics(&t, &yaw_p, &rudder_p, z.alpha).unwrap();
        assert!(s.first_turn_to_starboard && !p.first_turn_to_starboard);
        assert_relative_eq!(
            s.first_overshoot_deg,
            p.first_overshoot_deg,
            epsilon = 1e-12
        );
        assert_relative_eq!(
            s.second_overshoot_deg.unwrap(),
            p.second_overshoot_deg.unwrap(),
            epsilon = 1e-12
        );
        assert_eq!(s.time_to_check_headings_s, p.time_to_check_headings_s);
        assert_relative_eq!(s.time_first_execute_s, p.time_first_execute_s);
        assert_relative_eq!(s.first_overshoot_deg, 12.0, epsilon = 1e-3);
    }

    #[test]
    fn zigzag_short_or_invalid_records_give_none() {
        let z = Zigzag {
            alpha: 10f64.to_radians(),
            os1: 6f64.to_radians(),
            os2: 8f64.to_radians(),
            period_s: 90.0,
            t_e: 10.0,
        };
        let (t, yaw, rudder) = z.record(0.7, 1.0);
        // Ends before the first overshoot peak (at 10 + 22.5 s).
        let cut = 600; // 30 s
        assert!(zigzag_metrics(&t[..cut], &yaw[..cut], &rudder[..cut], z.alpha).is_none());
        // Ends after the first peak but before the second: second overshoot unknown.
        let cut = 1200; // 60 s
        let m = zigzag_metrics(&t[..cut], &yaw[..cut], &rudder[..cut], z.alpha).unwrap();
        assert_relative_eq!(m.first_overshoot_deg, 6.0, epsilon = 1e-3);
        assert!(m.second_overshoot_deg.is_none() && m.time_to_second_overshoot_s.is_none());
        // Bad angle, no rudder, mismatched lengths.
        assert!(zigzag_metrics(&t, &yaw, &rudder, 0.0).is_none());
        assert!(zigzag_metrics(&t, &yaw, &vec![0.0; t.len()], z.alpha).is_none());
        assert!(zigzag_metrics(&t, &yaw[1..], &rudder, z.alpha).is_none());
    }
}
