//! Contact pressure along x (Eq. 17–18), uniform across the width.

/// Which distribution the contact carries.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum PressureShape {
    /// p = pmax·(1 − x²/a²), pmax = 3·Fz/(2·lc·wc) (Eq. 17–18).
    Parabolic,
    /// The parabola clipped at a limit, lengthened so that it still carries Fz (docs/model.md,
    /// Pressure).
    Limited { limit_pa: f64 },
}

/// p(x) = min(peak·(1 − x²/a²), limit) on [−a, a], zero outside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureProfile {
    pub half_length_m: f64,
    /// Vertex of the underlying parabola (Pa).
    pub parabola_peak_pa: f64,
    /// Plateau level; infinite for the plain parabola (Pa).
    pub limit_pa: f64,
    /// peak/a² (Pa/m²), so that p(x) costs no division: it is the sweep's inner loop.
    curvature_pa_per_m2: f64,
}

impl PressureProfile {
    /// `length_m` is the geometric lc of Eq. 3.
    ///
    /// For the limited shape the parabola keeps the vertex pmax of Eq. 18 and its half-length
    /// grows to a' so that wc·∫p dx = Fz. With s = sqrt(1 − plim/pmax), the clipped parabola
    /// carries (4/3)·wc·a'·pmax·(1 − s³), hence a' = a/(1 − s³).
    pub fn new(shape: PressureShape, load_n: f64, length_m: f64, width_m: f64) -> Self {
        let half = length_m / 2.0;
        let peak = 3.0 * load_n / (2.0 * length_m * width_m);
        match shape {
            PressureShape::Limited { limit_pa } if peak > limit_pa => {
                let s = (1.0 - limit_pa / peak).sqrt();
                Self::parabola(half / (1.0 - s * s * s), peak, limit_pa)
            }
            _ => Self::parabola(half, peak, f64::INFINITY),
        }
    }

    fn parabola(half_length_m: f64, parabola_peak_pa: f64, limit_pa: f64) -> Self {
        PressureProfile {
            half_length_m,
            parabola_peak_pa,
            limit_pa,
            curvature_pa_per_m2: if half_length_m > 0.0 {
                parabola_peak_pa / (half_length_m * half_length_m)
            } else {
                0.0
            },
        }
    }

    pub fn none() -> Self {
        Self::parabola(0.0, 0.0, f64::INFINITY)
    }

    #[inline]
    pub fn at(&self, x_m: f64) -> f64 {
        (self.parabola_peak_pa - self.curvature_pa_per_m2 * (x_m * x_m)).clamp(0.0, self.limit_pa)
    }

    /// The highest pressure in the contact.
    pub fn peak_pa(&self) -> f64 {
        self.parabola_peak_pa.min(self.limit_pa)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Simpson's rule, fine enough to be a reference for these smooth pieces.
    fn carried_load(p: &PressureProfile, width: f64) -> f64 {
        let n = 200_000;
        let a = p.half_length_m;
        let h = 2.0 * a / n as f64;
        let mut sum = p.at(-a) + p.at(a);
        for i in 1..n {
            let w = if i % 2 == 1 { 4.0 } else { 2.0 };
            sum += w * p.at(-a + i as f64 * h);
        }
        width * sum * h / 3.0
    }

    #[test]
    fn both_shapes_carry_the_load() {
        for shape in [
            PressureShape::Parabolic,
            PressureShape::Limited { limit_pa: 2.0e5 },
        ] {
            let p = PressureProfile::new(shape, 3000.0, 0.16, 0.093);
            let carried = carried_load(&p, 0.093);
            assert!((carried - 3000.0).abs() < 1e-4, "{shape:?}: {carried}");
        }
    }

    #[test]
    fn limited_shape_flattens_and_lengthens() {
        let plain = PressureProfile::new(PressureShape::Parabolic, 3000.0, 0.16, 0.093);
        let limited = PressureProfile::new(
            PressureShape::Limited { limit_pa: 2.0e5 },
            3000.0,
            0.16,
            0.093,
        );
        assert!(plain.peak_pa() > 2.0e5);
        assert_eq!(limited.peak_pa(), 2.0e5);
        assert!(limited.half_length_m > plain.half_length_m);
        // A limit above the peak changes nothing.
        let loose = PressureProfile::new(
            PressureShape::Limited { limit_pa: 1e7 },
            3000.0,
            0.16,
            0.093,
        );
        assert_eq!(loose.half_length_m, plain.half_length_m);
    }
}
