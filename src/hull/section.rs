//! Integrals over a hull section clipped by a straight waterline.
//!
//! A section is a closed polygon in its own plane, in coordinates (y, z) with y to
//! starboard and z up from the baseline, vertices counter-clockwise (starboard side up,
//! across the deck, port side down). The wetted part is the half-plane
//! a·y + b·z + c ≥ 0. The clipped polygon is walked once (Sutherland–Hodgman against one
//! line) and its area and first moments follow from Green's theorem; nothing is
//! allocated, so this runs inside the time step.
//!
//! Green's theorem for a polygon with vertices (yᵢ, zᵢ), cᵢ = yᵢ zᵢ₊₁ − yᵢ₊₁ zᵢ:
//! A = ½ Σ cᵢ, ∫y dA = ⅙ Σ (yᵢ + yᵢ₊₁) cᵢ, ∫z dA = ⅙ Σ (zᵢ + zᵢ₊₁) cᵢ.
//! For a non-convex section cut in several places the clipped "polygon" contains edges
//! lying on the cut line; they enclose no area and the sums stay exact.

/// Area and first moments of the wetted part of a section.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SectionIntegrals {
    /// Wetted area, m².
    pub area_m2: f64,
    /// ∫ y dA over the wetted area, m³.
    pub moment_y_m3: f64,
    /// ∫ z dA over the wetted area, m³ (z in the polygon's coordinates).
    pub moment_z_m3: f64,
}

impl SectionIntegrals {
    /// Centroid (y, z) of the wetted area, or `None` when it is empty.
    #[must_use]
    pub fn centroid(&self) -> Option<[f64; 2]> {
        (self.area_m2 > 0.0).then(|| {
            [
                self.moment_y_m3 / self.area_m2,
                self.moment_z_m3 / self.area_m2,
            ]
        })
    }
}

/// Running Green's-theorem sums over the vertices of the clipped polygon.
struct Accumulator {
    first: Option<[f64; 2]>,
    last: [f64; 2],
    twice_area: f64,
    six_moment_y: f64,
    six_moment_z: f64,
}

impl Accumulator {
    fn new() -> Self {
        Self {
            first: None,
            last: [0.0; 2],
            twice_area: 0.0,
            six_moment_y: 0.0,
            six_moment_z: 0.0,
        }
    }

    #[inline]
    fn edge(&mut self, p: [f64; 2], q: [f64; 2]) {
        let cross = p[0] * q[1] - q[0] * p[1];
        self.twice_area += cross;
        self.six_moment_y += (p[0] + q[0]) * cross;
        self.six_moment_z += (p[1] + q[1]) * cross;
    }

    #[inline]
    fn push(&mut self, p: [f64; 2]) {
        match self.first {
            None => self.first = Some(p),
            Some(_) => self.edge(self.last, p),
        }
        self.last = p;
    }

    fn finish(mut self) -> SectionIntegrals {
        if let Some(first) = self.first {
            self.edge(self.last, first);
        }
        SectionIntegrals {
            area_m2: 0.5 * self.twice_area,
            moment_y_m3: self.six_moment_y / 6.0,
            moment_z_m3: self.six_moment_z / 6.0,
        }
    }
}

/// Integrals over the part of `polygon` where a·y + b·z + c ≥ 0.
///
/// `polygon` is closed implicitly (last vertex joins the first), counter-clockwise.
#[must_use]
pub fn clip_integrals(polygon: &[[f64; 2]], a: f64, b: f64, c: f64) -> SectionIntegrals {
    let n = polygon.len();
    if n < 3 {
        return SectionIntegrals::default();
    }
    let side = |p: &[f64; 2]| a * p[0] + b * p[1] + c;
    let mut acc = Accumulator::new();
    let mut prev = polygon[n - 1];
    let mut d_prev = side(&prev);
    for &cur in polygon {
        let d_cur = side(&cur);
        let prev_in = d_prev >= 0.0;
        let cur_in = d_cur >= 0.0;
        if prev_in != cur_in {
            // Crossing point on the line: linear interpolation along the edge.
            let s = d_prev / (d_prev - d_cur);
            acc.push([
                prev[0] + s * (cur[0] - prev[0]),
                prev[1] + s * (cur[1] - prev[1]),
            ]);
        }
        if cur_in {
            acc.push(cur);
        }
        prev = cur;
        d_prev = d_cur;
    }
    acc.finish()
}

/// Integrals over the whole polygon (no clipping).
#[must_use]
pub fn polygon_integrals(polygon: &[[f64; 2]]) -> SectionIntegrals {
    let mut acc = Accumulator::new();
    for &p in polygon {
        acc.push(p);
    }
    acc.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn rectangle(half_b: f64, height: f64) -> Vec<[f64; 2]> {
        vec![
            [0.0, 0.0],
            [half_b, 0.0],
            [half_b, height],
            [-half_b, height],
            [-half_b, 0.0],
        ]
    }

    #[test]
    fn val_rectangle_upright_draught() {
        // Box section, half breadth 5 m, depth 10 m, water to z = 4 m: region 4 − z ≥ 0.
        let s = clip_integrals(&rectangle(5.0, 10.0), 0.0, -1.0, 4.0);
        assert_relative_eq!(s.area_m2, 40.0, epsilon = 1e-12);
        assert_relative_eq!(s.moment_y_m3, 0.0, epsilon = 1e-12);
        assert_relative_eq!(s.centroid().unwrap()[1], 2.0, epsilon = 1e-12);
    }

    #[test]
    fn val_rectangle_heeled_triangle_wedge() {
        // Heel the waterline through (0, 4) by angle α: region (z − 4) cos α − y sin α ≤ 0
        // … written as −y sin α − (z − 4) cos α ≥ 0 with the wedge theory for a box:
        // the area is unchanged while the waterline stays inside the sides, and the
        // centroid shifts by Δy = B² tan α / (12 T) (exact for a wall-sided box).
        let alpha: f64 = 0.2;
        let (sa, ca) = alpha.sin_cos();
        let s = clip_integrals(&rectangle(5.0, 10.0), sa, -ca, 4.0 * ca);
        assert_relative_eq!(s.area_m2, 40.0, epsilon = 1e-10);
        let [yc, zc] = s.centroid().unwrap();
        let t = 4.0;
        let b = 10.0;
        assert_relative_eq!(yc, b * b * alpha.tan() / (12.0 * t), epsilon = 1e-10);
        assert_relative_eq!(zc, t / 2.0 + b * b * alpha.tan().powi(2) / (24.0 * t), epsilon = 1e-10);
    }

    #[test]
    fn inv_full_and_empty() {
        let r = rectangle(2.0, 3.0);
        let all = clip_integrals(&r, 0.0, 0.0, 1.0);
        assert_relative_eq!(all.area_m2, polygon_integrals(&r).area_m2, epsilon = 1e-12);
        assert_relative_eq!(all.area_m2, 12.0, epsilon = 1e-12);
        let none = clip_integrals(&r, 0.0, 0.0, -1.0);
        assert_relative_eq!(none.area_m2, 0.0);
        assert!(none.centroid().is_none());
    }

    #[test]
    fn inv_nonconvex_cut_twice() {
        // A "U" shape cut above its notch bottom: two separate wetted pieces.
        let u = vec![
            [-3.0, 0.0],
            [3.0, 0.0],
            [3.0, 4.0],
            [1.0, 4.0],
            [1.0, 1.0],
            [-1.0, 1.0],
            [-1.0, 4.0],
            [-3.0, 4.0],
        ];
        // Below z = 2: full bottom bar 6×1 plus two legs 2×1 each = 10.
        let s = clip_integrals(&u, 0.0, -1.0, 2.0);
        assert_relative_eq!(s.area_m2, 10.0, epsilon = 1e-12);
        assert_relative_eq!(s.moment_y_m3, 0.0, epsilon = 1e-12);
        // z moment: bar 6×0.5 + legs 2×(2×1.5) = 3 + 6 = 9.
        assert_relative_eq!(s.moment_z_m3, 9.0, epsilon = 1e-12);
    }
}
