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

/// Number of polygon edges per chunk of a [`PreparedPolygon`]: small enough that only
/// the one or two chunks the waterline cuts are walked edge by edge, large enough that
/// the chunk tests stay few (58 sections × 8 chunks for the RoPax).
const CHUNK_EDGES: usize = 8;

/// Green's-theorem terms of one edge (p, q): (c, (y_p + y_q) c, (z_p + z_q) c),
/// c = y_p z_q − y_q z_p.
#[inline]
fn edge_terms(p: [f64; 2], q: [f64; 2]) -> [f64; 3] {
    let cross = p[0] * q[1] - q[0] * p[1];
    [cross, (p[0] + q[0]) * cross, (p[1] + q[1]) * cross]
}

/// A run of consecutive edges with their bounding box and summed terms.
#[derive(Clone, Debug, PartialEq)]
struct Chunk {
    first_edge: usize,
    end_edge: usize,
    y_range: [f64; 2],
    z_range: [f64; 2],
    terms: [f64; 3],
}

/// A section polygon prepared for fast repeated clipping inside the time step.
///
/// The edges are grouped in chunks with bounding boxes. Against a cut line, a chunk
/// whose box lies wholly on the wet side adds its precomputed Green's terms, a chunk
/// wholly dry adds nothing, and only the chunks that the line crosses are walked edge
/// by edge (the Sutherland–Hodgman rule of [`clip_integrals`], with the cut-line
/// edges joining each exit crossing to the next entry). The result equals
/// [`clip_integrals`] up to the order of summation.
#[derive(Clone, Debug, PartialEq)]
pub struct PreparedPolygon {
    vertices: Vec<[f64; 2]>,
    edges: Vec<[f64; 3]>,
    chunks: Vec<Chunk>,
}

impl PreparedPolygon {
    /// Prepare a closed counter-clockwise polygon.
    #[must_use]
    pub fn new(polygon: &[[f64; 2]]) -> Self {
        let n = polygon.len();
        let edges: Vec<[f64; 3]> = (0..n)
            .map(|i| edge_terms(polygon[i], polygon[(i + 1) % n]))
            .collect();
        let chunks = (0..n)
            .step_by(CHUNK_EDGES)
            .map(|first_edge| {
                let end_edge = (first_edge + CHUNK_EDGES).min(n);
                let mut y_range = [f64::INFINITY, f64::NEG_INFINITY];
                let mut z_range = [f64::INFINITY, f64::NEG_INFINITY];
                let mut terms = [0.0; 3];
                for i in first_edge..end_edge {
                    for p in [polygon[i], polygon[(i + 1) % n]] {
                        y_range = [y_range[0].min(p[0]), y_range[1].max(p[0])];
                        z_range = [z_range[0].min(p[1]), z_range[1].max(p[1])];
                    }
                    for k in 0..3 {
                        terms[k] += edges[i][k];
                    }
                }
                Chunk {
                    first_edge,
                    end_edge,
                    y_range,
                    z_range,
                    terms,
                }
            })
            .collect();
        Self {
            vertices: polygon.to_vec(),
            edges,
            chunks,
        }
    }

    /// The polygon's vertices.
    #[must_use]
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }

    /// Integrals over the part where a·y + b·z + c ≥ 0 (as [`clip_integrals`]).
    #[must_use]
    pub fn clip(&self, a: f64, b: f64, c: f64) -> SectionIntegrals {
        let n = self.vertices.len();
        if n < 3 {
            return SectionIntegrals::default();
        }
        let side = |p: &[f64; 2]| a * p[0] + b * p[1] + c;
        let mut sum = [0.0f64; 3];
        let mut add = |t: [f64; 3]| {
            sum[0] += t[0];
            sum[1] += t[1];
            sum[2] += t[2];
        };
        let mut first_entry: Option<[f64; 2]> = None;
        let mut last_exit: Option<[f64; 2]> = None;
        let mut any_wet = false;
        for chunk in &self.chunks {
            // Extremes of a linear function over the box are at its corners.
            let (ay0, ay1) = (a * chunk.y_range[0], a * chunk.y_range[1]);
            let (bz0, bz1) = (b * chunk.z_range[0], b * chunk.z_range[1]);
            let lo = c + ay0.min(ay1) + bz0.min(bz1);
            let hi = c + ay0.max(ay1) + bz0.max(bz1);
            if lo >= 0.0 {
                add(chunk.terms);
                any_wet = true;
                continue;
            }
            if hi < 0.0 {
                continue;
            }
            for i in chunk.first_edge..chunk.end_edge {
                let p = self.vertices[i];
                let q = self.vertices[(i + 1) % n];
                let (dp, dq) = (side(&p), side(&q));
                match (dp >= 0.0, dq >= 0.0) {
                    (true, true) => {
                        add(self.edges[i]);
                        any_wet = true;
                    }
                    (false, false) => {}
                    (p_wet, _) => {
                        let s = dp / (dp - dq);
                        let x = [p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])];
                        any_wet = true;
                        if p_wet {
                            add(edge_terms(p, x));
                            last_exit = Some(x);
                        } else {
                            match last_exit {
                                Some(e) => add(edge_terms(e, x)),
                                None => first_entry = Some(x),
                            }
                            add(edge_terms(x, q));
                        }
                    }
                }
            }
        }
        if !any_wet {
            return SectionIntegrals::default();
        }
        if let (Some(e), Some(f)) = (last_exit, first_entry) {
            add(edge_terms(e, f));
        }
        SectionIntegrals {
            area_m2: 0.5 * sum[0],
            moment_y_m3: sum[1] / 6.0,
            moment_z_m3: sum[2] / 6.0,
        }
    }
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
        assert_relative_eq!(
            zc,
            t / 2.0 + b * b * alpha.tan().powi(2) / (24.0 * t),
            epsilon = 1e-10
        );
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
    fn inv_prepared_polygon_matches_direct_clip() {
        // Random cut lines through a non-convex 40-vertex polygon (a wavy section):
        // the chunked clip must equal the vertex-by-vertex clip to round-off.
        let mut poly: Vec<[f64; 2]> = (0..20)
            .map(|i| {
                let z = f64::from(i) * 0.75;
                [6.0 + 1.5 * (z * 1.3).sin(), z]
            })
            .collect();
        let port: Vec<[f64; 2]> = poly.iter().rev().map(|p| [-p[0], p[1]]).collect();
        poly.extend(port);
        let prepared = PreparedPolygon::new(&poly);
        let mut seed = 12345u64;
        let mut uniform = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..2000 {
            let angle = (uniform() - 0.5) * 2.4;
            let (sa, ca) = f64::sin_cos(angle);
            let c = uniform() * 18.0 - 2.0;
            let (a, b) = (sa, -ca * (1.0 + 0.5 * (uniform() - 0.5)));
            let direct = clip_integrals(&poly, a, b, c);
            let fast = prepared.clip(a, b, c);
            let scale = polygon_integrals(&poly).area_m2 * 10.0;
            assert!(
                (direct.area_m2 - fast.area_m2).abs() < 1e-12 * scale,
                "{direct:?} {fast:?}"
            );
            assert!((direct.moment_y_m3 - fast.moment_y_m3).abs() < 1e-12 * scale * 10.0);
            assert!((direct.moment_z_m3 - fast.moment_z_m3).abs() < 1e-12 * scale * 10.0);
        }
        // Fully wet and fully dry.
        assert_relative_eq!(
            prepared.clip(0.0, 0.0, 1.0).area_m2,
            polygon_integrals(&poly).area_m2,
            max_relative = 1e-13
        );
        assert_relative_eq!(prepared.clip(0.0, 0.0, -1.0).area_m2, 0.0);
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
