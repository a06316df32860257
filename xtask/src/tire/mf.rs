//! The Magic Formula's pure longitudinal force Fx0(κ, Fz, pi) at zero camber and without turn
//! slip (ζ1 = 1), in each version's own equations (Pacejka, *Tire and Vehicle Dynamics*, 3rd
//! ed., §4.3.2 and App. 3; the MF-Tyre 5.2 and 6.1 equation manuals):
//!
//! ```text
//! Fz0' = FNOMIN·LFZO,  dfz = (Fz − Fz0')/Fz0',  dpi = (pi − NOMPRES)/NOMPRES   (6.x only)
//! SHx  = (PHX1 + PHX2·dfz)·LHX,   κx = κ + SHx
//! Cx   = PCX1·LCX
//! μx   = (PDX1 + PDX2·dfz)·(1 + PPX3·dpi + PPX4·dpi²)·LMUX*                  (γ = 0)
//! Dx   = μx·Fz
//! Ex   = (PEX1 + PEX2·dfz + PEX3·dfz²)·(1 − PEX4·sgn κx)·LEX,  at most 1
//! Kxκ  = Fz·(PKX1 + PKX2·dfz)·exp(PKX3·dfz)·(1 + PPX1·dpi + PPX2·dpi²)·LKX
//! Bx   = Kxκ/(Cx·Dx + ε)
//! SVx  = Fz·(PVX1 + PVX2·dfz)·LVX·λ'μx
//! Fx0  = Dx·sin(Cx·atan(Bx·κx − Ex·(Bx·κx − atan(Bx·κx)))) + SVx
//! ```
//!
//! The versions differ here in two places only: the pressure factors (MF 6.1 and 6.2; for
//! MF 5.2 and PAC2002 dpi = 0), and the friction scale in SVx: MF 5.2 takes LMUX itself,
//! PAC2002 and MF 6.x the degressive λ'μx = Aμ·LMUX*/(1 + (Aμ − 1)·LMUX*), Aμ = 10. For MF 6.x
//! LMUX* = LMUX/(1 + LMUV·Vs/LONGVL) with the slip speed Vs = |κ|·V (LMUV absent: 0); the
//! earlier versions have no LMUV. With LMUX = 1 and LMUV = 0 the four agree at pi = NOMPRES.
//! κ is ISO 8855's: negative when braking, where Fx0 < 0.

use super::tir::{TirFile, Version};

/// ε of Bx's denominator (MF-Tyre's guard against Dx = 0).
const EPSILON: f64 = 1e-6;
/// Aμ of the degressive friction scale λ'μx.
const A_MU: f64 = 10.0;

/// The pure-longitudinal part of a property file, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Longitudinal {
    pub version: Version,
    pub nominal_load_n: f64,
    /// NOMPRES (6.x); 0 for the versions without pressure terms [Pa].
    pub nominal_pressure_pa: f64,
    /// LONGVL, the measurement speed [m/s].
    pub reference_speed_m_per_s: f64,
    pub pcx1: f64,
    pub pdx1: f64,
    pub pdx2: f64,
    pub pex1: f64,
    pub pex2: f64,
    pub pex3: f64,
    pub pex4: f64,
    pub pkx1: f64,
    pub pkx2: f64,
    pub pkx3: f64,
    pub phx1: f64,
    pub phx2: f64,
    pub pvx1: f64,
    pub pvx2: f64,
    /// PPX1–PPX4 (6.x; zero otherwise).
    pub ppx: [f64; 4],
    pub lfzo: f64,
    pub lcx: f64,
    pub lmux: f64,
    pub lex: f64,
    pub lkx: f64,
    pub lhx: f64,
    pub lvx: f64,
    pub lmuv: f64,
}

/// The coefficients every version needs.
const COEFFICIENTS: [&str; 14] = [
    "PCX1", "PDX1", "PDX2", "PEX1", "PEX2", "PEX3", "PEX4", "PKX1", "PKX2", "PKX3", "PHX1", "PHX2",
    "PVX1", "PVX2",
];

impl Longitudinal {
    pub fn from_tir(f: &TirFile) -> Result<Longitudinal, String> {
        let version = f.version()?;
        let c = |k: &str| f.number("LONGITUDINAL_COEFFICIENTS", k);
        let mut v = [0.0; 14];
        for (slot, key) in v.iter_mut().zip(COEFFICIENTS) {
            *slot = c(key)?;
        }
        let (ppx, nominal_pressure_pa) = if version.has_pressure() {
            (
                [c("PPX1")?, c("PPX2")?, c("PPX3")?, c("PPX4")?],
                f.positive("OPERATING_CONDITIONS", "NOMPRES")?,
            )
        } else {
            ([0.0; 4], 0.0)
        };
        // A scaling coefficient that is absent is 1, MF-Tyre's convention.
        let s = |k: &str| f.number_or("SCALING_COEFFICIENTS", k, 1.0);
        let lmuv = if version.has_pressure() {
            f.number_or("SCALING_COEFFICIENTS", "LMUV", 0.0)?
        } else {
            0.0
        };
        let lfzo = s("LFZO")?;
        if lfzo <= 0.0 {
            let line = f.line_of("SCALING_COEFFICIENTS", "LFZO").unwrap_or(1);
            return Err(format!("line {line}: LFZO = {lfzo} must be positive"));
        }
        Ok(Longitudinal {
            version,
            nominal_load_n: f.positive("VERTICAL", "FNOMIN")?,
            nominal_pressure_pa,
            reference_speed_m_per_s: f.positive("MODEL", "LONGVL")?,
            pcx1: v[0],
            pdx1: v[1],
            pdx2: v[2],
            pex1: v[3],
            pex2: v[4],
            pex3: v[5],
            pex4: v[6],
            pkx1: v[7],
            pkx2: v[8],
            pkx3: v[9],
            phx1: v[10],
            phx2: v[11],
            pvx1: v[12],
            pvx2: v[13],
            ppx,
            lfzo,
            lcx: s("LCX")?,
            lmux: s("LMUX")?,
            lex: s("LEX")?,
            lkx: s("LKX")?,
            lhx: s("LHX")?,
            lvx: s("LVX")?,
            lmuv,
        })
    }

    /// (dfz, dpi) at a load and pressure.
    fn increments(&self, load_n: f64, pressure_pa: f64) -> (f64, f64) {
        let fz0 = self.nominal_load_n * self.lfzo;
        let dpi = if self.version.has_pressure() {
            (pressure_pa - self.nominal_pressure_pa) / self.nominal_pressure_pa
        } else {
            0.0
        };
        ((load_n - fz0) / fz0, dpi)
    }

    /// LMUX* at the slip speed |κ|·V.
    fn friction_scale(&self, kappa: f64, speed_m_per_s: f64) -> f64 {
        self.lmux / (1.0 + self.lmuv * (kappa * speed_m_per_s).abs() / self.reference_speed_m_per_s)
    }

    /// μx, the peak friction coefficient Dx/Fz (at κ = 0's friction scale).
    #[cfg(test)]
    pub fn peak_coefficient(&self, load_n: f64, pressure_pa: f64) -> f64 {
        self.mu_x(load_n, pressure_pa, self.lmux)
    }

    fn mu_x(&self, load_n: f64, pressure_pa: f64, lmux_star: f64) -> f64 {
        let (dfz, dpi) = self.increments(load_n, pressure_pa);
        let [_, _, p3, p4] = self.ppx;
        (self.pdx1 + self.pdx2 * dfz) * (1.0 + p3 * dpi + p4 * dpi * dpi) * lmux_star
    }

    /// Kxκ, the slip stiffness dFx0/dκx at κx = 0 [N per unit slip].
    pub fn slip_stiffness(&self, load_n: f64, pressure_pa: f64) -> f64 {
        let (dfz, dpi) = self.increments(load_n, pressure_pa);
        let [p1, p2, _, _] = self.ppx;
        load_n
            * (self.pkx1 + self.pkx2 * dfz)
            * (self.pkx3 * dfz).exp()
            * (1.0 + p1 * dpi + p2 * dpi * dpi)
            * self.lkx
    }

    /// SHx, the horizontal shift.
    pub fn horizontal_shift(&self, load_n: f64) -> f64 {
        let (dfz, _) = self.increments(load_n, self.nominal_pressure_pa);
        (self.phx1 + self.phx2 * dfz) * self.lhx
    }

    /// Fx0(κ) [N] at the load, the pressure and the wheel-centre speed V (V matters only
    /// through LMUV).
    pub fn force(&self, kappa: f64, load_n: f64, pressure_pa: f64, speed_m_per_s: f64) -> f64 {
        let (dfz, _) = self.increments(load_n, pressure_pa);
        let lmux_star = if self.version.has_pressure() {
            self.friction_scale(kappa, speed_m_per_s)
        } else {
            self.lmux
        };
        let lmux_prime = match self.version {
            Version::Mf52 => self.lmux,
            _ => A_MU * lmux_star / (1.0 + (A_MU - 1.0) * lmux_star),
        };
        let kx = kappa + self.horizontal_shift(load_n);
        let cx = self.pcx1 * self.lcx;
        let dx = self.mu_x(load_n, pressure_pa, lmux_star) * load_n;
        let sign = if kx > 0.0 {
            1.0
        } else if kx < 0.0 {
            -1.0
        } else {
            0.0
        };
        let ex = ((self.pex1 + self.pex2 * dfz + self.pex3 * dfz * dfz)
            * (1.0 - self.pex4 * sign)
            * self.lex)
            .min(1.0);
        let bx = self.slip_stiffness(load_n, pressure_pa) / (cx * dx + EPSILON);
        let svx = load_n * (self.pvx1 + self.pvx2 * dfz) * self.lvx * lmux_prime;
        let b = bx * kx;
        dx * (cx * (b - ex * (b - b.atan())).atan()).sin() + svx
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tire::tir::parse;

    /// A 6.1 file with round coefficients, so that the hand computations stay short.
    fn file(version: &str, extra: &str) -> String {
        format!(
            "[MODEL]\n{version}\nLONGVL = 16.7\n[OPERATING_CONDITIONS]\nNOMPRES = 200000\n\
             [VERTICAL]\nFNOMIN = 4000\n[SCALING_COEFFICIENTS]\nLMUX = 1\n\
             [LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6\nPDX1 = 1.1\nPDX2 = -0.1\nPEX1 = 0.2\n\
             PEX2 = 0.1\nPEX3 = 0\nPEX4 = 0.5\nPKX1 = 20\nPKX2 = 10\nPKX3 = -0.5\nPHX1 = 0\n\
             PHX2 = 0\nPVX1 = 0\nPVX2 = 0\nPPX1 = -0.4\nPPX2 = 0.4\nPPX3 = -0.1\nPPX4 = 0.1\n{extra}"
        )
    }

    fn mf(version: &str) -> Longitudinal {
        Longitudinal::from_tir(&parse(&file(version, "")).unwrap()).unwrap()
    }

    #[test]
    fn slope_at_zero_is_the_slip_stiffness() {
        for version in [
            "FITTYP = 61",
            "FITTYP = 21",
            "PROPERTY_FILE_FORMAT = 'PAC2002'",
        ] {
            let m = mf(version);
            for (fz, pa) in [(4000.0, 2e5), (2000.0, 2.4e5), (6000.0, 1.7e5)] {
                let d = 1e-7;
                let slope = (m.force(d, fz, pa, 16.7) - m.force(-d, fz, pa, 16.7)) / (2.0 * d);
                let kx = m.slip_stiffness(fz, pa);
                assert!(
                    (slope / kx - 1.0).abs() < 1e-6,
                    "{version} {fz}: {slope} vs {kx}"
                );
            }
        }
        // By hand at FNOMIN, nominal pressure: dfz = 0, Kxκ = Fz·PKX1 = 80 kN.
        assert_eq!(mf("FITTYP = 61").slip_stiffness(4000.0, 2e5), 80_000.0);
        // At 6 kN and 2.4 bar: dfz = 0.5, dpi = 0.2:
        // 6000·(20 + 5)·exp(−0.25)·(1 − 0.08 + 0.016) = 150000·0.778801·0.936.
        let by_hand = 150_000.0 * (-0.25f64).exp() * 0.936;
        let k = mf("FITTYP = 61").slip_stiffness(6000.0, 2.4e5);
        assert!((k / by_hand - 1.0).abs() < 1e-14, "{k} vs {by_hand}");
        // MF 5.2 has no pressure terms: the same at every pressure.
        let m = mf("FITTYP = 21");
        assert_eq!(
            m.slip_stiffness(6000.0, 2.4e5),
            m.slip_stiffness(6000.0, 1e5)
        );
    }

    #[test]
    fn the_peak_is_dx() {
        let m = mf("FITTYP = 61");
        for (fz, pa) in [(4000.0, 2e5), (6000.0, 2.4e5)] {
            // μx by hand: at 6 kN, 2.4 bar (1.1 − 0.05)·(1 − 0.02 + 0.004) = 1.03320.
            let dx = m.peak_coefficient(fz, pa) * fz;
            if fz == 6000.0 {
                assert!((dx / (1.0332 * 6000.0) - 1.0).abs() < 1e-14);
            }
            // The largest |Fx0| over braking slips is Dx (SVx = 0 here).
            let peak = (1..=100_000)
                .map(|i| -m.force(-(i as f64) * 1e-5, fz, pa, 16.7))
                .fold(0.0, f64::max);
            assert!((peak / dx - 1.0).abs() < 1e-9, "{peak} vs {dx}");
        }
    }

    #[test]
    fn the_value_at_a_locked_wheel_by_hand() {
        // FNOMIN, NOMPRES, braking: Cx = 1.6, Dx = 4400, Kxκ = 80000, Bx = 80000/(7040 + ε),
        // Ex = 0.2·(1 + 0.5) = 0.3, κ = −1.
        let m = mf("FITTYP = 61");
        let b = -80_000.0 / (1.6 * 4400.0 + 1e-6);
        let by_hand = 4400.0 * (1.6 * (b - 0.3 * (b - f64::atan(b))).atan()).sin();
        let fx = m.force(-1.0, 4000.0, 2e5, 16.7);
        assert!((fx - by_hand).abs() < 1e-9, "{fx} vs {by_hand}");
        assert!(fx < 0.0, "braking is negative");
        // Driving: Ex = 0.2·(1 − 0.5) = 0.1.
        let b = 80_000.0 / (1.6 * 4400.0 + 1e-6);
        let by_hand = 4400.0 * (1.6 * (b - 0.1 * (b - f64::atan(b))).atan()).sin();
        assert!((m.force(1.0, 4000.0, 2e5, 16.7) - by_hand).abs() < 1e-9);
    }

    #[test]
    fn shifts_and_the_versions_friction_scales() {
        // PHX1 = 0.01, PVX1 = 0.02, LMUX = 0.5: κ = −SHx gives SVx alone.
        let extra = "";
        let text = file("FITTYP = 61", extra)
            .replace("PHX1 = 0\n", "PHX1 = 0.01\n")
            .replace("PVX1 = 0\n", "PVX1 = 0.02\n")
            .replace("LMUX = 1\n", "LMUX = 0.5\n");
        let m61 = Longitudinal::from_tir(&parse(&text).unwrap()).unwrap();
        let m52 =
            Longitudinal::from_tir(&parse(&text.replace("FITTYP = 61", "FITTYP = 21")).unwrap())
                .unwrap();
        // λ'μx = 10·0.5/(1 + 9·0.5) = 0.90909…; MF 5.2 takes 0.5.
        let sv61 = m61.force(-0.01, 4000.0, 2e5, 16.7);
        let sv52 = m52.force(-0.01, 4000.0, 2e5, 16.7);
        assert!((sv61 - 4000.0 * 0.02 * 5.0 / 5.5).abs() < 1e-9, "{sv61}");
        assert!((sv52 - 4000.0 * 0.02 * 0.5).abs() < 1e-9, "{sv52}");
    }

    #[test]
    fn missing_coefficients_name_their_section() {
        let text = file("FITTYP = 61", "").replace("PKX2 = 10\n", "");
        let e = Longitudinal::from_tir(&parse(&text).unwrap()).unwrap_err();
        let header = text
            .lines()
            .position(|l| l == "[LONGITUDINAL_COEFFICIENTS]")
            .unwrap()
            + 1;
        assert!(
            e.starts_with(&format!("line {header}:")) && e.contains("PKX2"),
            "{e}"
        );
        // The pressure terms are needed from 6.1 on only.
        let text = file("FITTYP = 61", "").replace("PPX3 = -0.1\n", "");
        assert!(Longitudinal::from_tir(&parse(&text).unwrap())
            .unwrap_err()
            .contains("PPX3"));
        assert!(Longitudinal::from_tir(
            &parse(&text.replace("FITTYP = 61", "FITTYP = 6")).unwrap()
        )
        .is_ok());
        let text = file("FITTYP = 61", "").replace("FNOMIN = 4000", "FNOMIN = x");
        let e = Longitudinal::from_tir(&parse(&text).unwrap()).unwrap_err();
        assert!(e.starts_with("line 7:") && e.contains("FNOMIN"), "{e}");
    }
}
