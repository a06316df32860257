//! The friction fit: `tread.Kx` and the friction law's parameters, by Levenberg–Marquardt
//! (the `levenberg-marquardt` crate) on the unit's own steady march (physics::steady).
//!
//! Each point is a steady force at a load, a pressure, a speed and a slip κ (ISO 8855:
//! negative when braking). The unit is run at ω = V·(1 + κ)/re with its own free rolling
//! radius re, so that κ = 0 is where its sticking tread carries no force, the same point the
//! source's κ = 0 marks. The residuals are (Fx_unit − Fx_source)/Fz, so that every load weighs
//! alike in friction terms. Standard errors are the usual s²·(JᵀJ)⁻¹ at the optimum,
//! s² = Σr²/(n − p), carried through the log of the parameters that are fitted as logs.

use brake_contact::fmi::description::selectors;
use brake_contact::fmi::settings::Settings;
use brake_contact::physics::{steady, Contact};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra_lm::{DMatrix, DVector, Dyn, Owned};

use crate::Result;

/// One steady point of a source curve, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// The CSV line it came from (None for points evaluated from a .tir).
    pub line: Option<usize>,
    pub load_n: f64,
    pub pressure_pa: f64,
    pub speed_m_per_s: f64,
    /// κ of ISO 8855, (ω·re − V)/|V|: negative when braking.
    pub kappa: f64,
    pub fx_n: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    Exponential,
    Linear,
}

impl Law {
    pub fn parse(text: &str) -> Result<Law> {
        match text {
            "exponential" => Ok(Law::Exponential),
            "linear" => Ok(Law::Linear),
            other => Err(format!("--law {other:?}: expected exponential or linear")),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Law::Exponential => "exponential",
            Law::Linear => "linear",
        }
    }
}

/// A fitted parameter: how it enters θ, and where it goes in the settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unknown {
    pub variable: &'static str,
    pub unit: &'static str,
    /// Fitted as ln(value) (it must stay positive).
    pub logarithmic: bool,
    /// Otherwise fitted as θ = value/scale, and taken as scale·|θ| (every such parameter is
    /// ≥ 0: a trial step past zero mirrors instead of leaving the unit's range).
    pub scale: f64,
}

impl Unknown {
    fn theta_of(self, value: f64) -> f64 {
        if self.logarithmic {
            value.ln()
        } else {
            value / self.scale
        }
    }

    fn value_of(self, theta: f64) -> f64 {
        if self.logarithmic {
            theta.exp()
        } else {
            theta.abs() * self.scale
        }
    }

    /// d value / d θ.
    fn slope(self, value: f64) -> f64 {
        if self.logarithmic {
            value
        } else {
            self.scale
        }
    }
}

/// The contact-pressure sensitivity of friction, fitted in 1/bar.
pub const PRESSURE_SENSITIVITY: Unknown = Unknown {
    variable: "friction.pressureSensitivity",
    unit: "1/Pa",
    logarithmic: false,
    scale: 1e-5,
};

const KX: Unknown = Unknown {
    variable: "tread.Kx",
    unit: "N/m3",
    logarithmic: true,
    scale: 1.0,
};
const MU0: Unknown = Unknown {
    variable: "friction.mu0",
    unit: "1",
    logarithmic: false,
    scale: 1.0,
};

impl Law {
    /// The parameters this law's fit determines, tread.Kx first.
    pub fn unknowns(self) -> [Unknown; 4] {
        match self {
            Law::Exponential => [
                KX,
                MU0,
                Unknown {
                    variable: "friction.muK",
                    unit: "1",
                    logarithmic: false,
                    scale: 1.0,
                },
                Unknown {
                    variable: "friction.vS",
                    unit: "m/s",
                    logarithmic: true,
                    scale: 1.0,
                },
            ],
            Law::Linear => [
                KX,
                MU0,
                Unknown {
                    variable: "friction.beta",
                    unit: "s/m",
                    logarithmic: false,
                    scale: 1.0,
                },
                Unknown {
                    variable: "friction.muMin",
                    unit: "1",
                    logarithmic: false,
                    scale: 1.0,
                },
            ],
        }
    }

    fn selector(self) -> selectors::FrictionLaw {
        match self {
            Law::Exponential => selectors::FrictionLaw::Exponential,
            Law::Linear => selectors::FrictionLaw::Linear,
        }
    }
}

/// The unknowns of a fit: the law's four, and the pressure sensitivity when it is fitted.
pub fn unknowns(law: Law, pressure_sensitivity: bool) -> Vec<Unknown> {
    let mut u = law.unknowns().to_vec();
    if pressure_sensitivity {
        u.push(PRESSURE_SENSITIVITY);
    }
    u
}

/// Sets the law and the values (in [`unknowns`]' order) on settings.
pub fn apply(settings: &mut Settings, law: Law, values: &[f64]) {
    if let Some(kp) = values.get(4) {
        settings.friction.pressure_sensitivity_per_pa = *kp;
    }
    settings.friction_law = law.selector();
    settings.tread_stiffness_n_per_m3 = values[0];
    settings.friction.static_coefficient = values[1];
    match law {
        Law::Exponential => {
            settings.friction.kinetic_coefficient = values[2];
            settings.friction.stribeck_speed_m_per_s = values[3];
        }
        Law::Linear => {
            settings.friction.speed_decay_s_per_m = values[2];
            settings.friction.minimum_coefficient = values[3];
        }
    }
}

/// The values of the unknowns in settings.
pub fn values_of(settings: &Settings, law: Law, count: usize) -> Vec<f64> {
    let f = &settings.friction;
    let mut v = match law {
        Law::Exponential => [
            settings.tread_stiffness_n_per_m3,
            f.static_coefficient,
            f.kinetic_coefficient,
            f.stribeck_speed_m_per_s,
        ],
        Law::Linear => [
            settings.tread_stiffness_n_per_m3,
            f.static_coefficient,
            f.speed_decay_s_per_m,
            f.minimum_coefficient,
        ],
    }
    .to_vec();
    v.push(f.pressure_sensitivity_per_pa);
    v.truncate(count);
    v
}

/// The spin at which the unit runs a point: ω = V·(1 + κ)/re.
pub fn spin_for(
    settings: &Settings,
    load_n: f64,
    pressure_pa: f64,
    speed: f64,
    kappa: f64,
) -> Result<f64> {
    let params = settings.model_params();
    let contact = Contact::new(&params.tire, params.pressure, load_n, pressure_pa)
        .map_err(|e| format!("the geometry at Fz = {load_n} N, pa = {pressure_pa} Pa: {e}"))?;
    Ok(speed * (1.0 + kappa) / contact.free_rolling_radius_m)
}

/// The unit's steady Fx at a load, pressure, speed and spin (the march with tread.n intervals,
/// as the FMU's steady start).
pub fn unit_force(
    settings: &Settings,
    load_n: f64,
    pressure_pa: f64,
    speed: f64,
    omega: f64,
) -> Result<f64> {
    let mut s = *settings;
    s.inputs.load_n = load_n;
    s.inputs.inflation_pa = pressure_pa;
    s.inputs.speed_m_per_s = speed;
    s.inputs.wheel_speed_rad_per_s = omega;
    s.inputs.road_scale = 1.0;
    let params = s.model_params();
    steady::solve(&params, &s.inputs, params.element_count)
        .map(|solution| solution.totals.longitudinal_force_n)
        .map_err(|e| e.to_string())
}

/// The unit's steady Fx at a point's load, pressure, speed and slip κ.
pub fn unit_force_at(
    settings: &Settings,
    load_n: f64,
    pressure_pa: f64,
    speed: f64,
    kappa: f64,
) -> Result<f64> {
    let omega = spin_for(settings, load_n, pressure_pa, speed, kappa)?;
    unit_force(settings, load_n, pressure_pa, speed, omega)
}

/// What the fit holds the unit to at one load and pressure besides the force residuals: the
/// slip stiffness, as weight·(C_unit/C_source − 1), and the peak friction, as
/// weight·(μ_unit(κ*) − μ*)/μ* at the source's peak slip κ*. These are the two numbers that
/// braking control acts on (the slope where it starts, the peak it seeks), and the force
/// residuals alone would trade them for the shape between them (the brush's force bends over
/// from the first slip on, MF's is odd in κ; MF's peak falls with the load more than the
/// brush's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchor {
    pub load_n: f64,
    pub pressure_pa: f64,
    pub speed_m_per_s: f64,
    /// dFx/dκ at κ = 0 of the source [N].
    pub stiffness_n: f64,
    /// κ* (< 0) and μ* = −Fx/Fz of the source's braking peak.
    pub peak_kappa: f64,
    pub peak_mu: f64,
    pub weight: f64,
}

/// The unit's slip stiffness dFx/dκ at κ = 0 [N], by a central difference over ±1e-3.
pub fn unit_stiffness(
    settings: &Settings,
    load_n: f64,
    pressure_pa: f64,
    speed: f64,
) -> Result<f64> {
    let d = 1e-3;
    let f = |k: f64| unit_force_at(settings, load_n, pressure_pa, speed, k);
    Ok((f(d)? - f(-d)?) / (2.0 * d))
}

/// The least-squares problem over θ (Kx and vS as logs).
struct Problem<'a> {
    base: Settings,
    law: Law,
    unknowns: Vec<Unknown>,
    points: &'a [Point],
    anchors: &'a [Anchor],
    /// ω of each point (the geometry, and so re, does not change during the fit).
    spins: Vec<f64>,
    theta: DVector<f64>,
}

impl Problem<'_> {
    fn settings_at(&self, theta: &DVector<f64>) -> Settings {
        let values: Vec<f64> = self
            .unknowns
            .iter()
            .enumerate()
            .map(|(k, u)| u.value_of(theta[k]))
            .collect();
        let mut s = self.base;
        apply(&mut s, self.law, &values);
        s
    }

    fn residuals_at(&self, theta: &DVector<f64>) -> Option<DVector<f64>> {
        let s = self.settings_at(theta);
        let n = self.points.len();
        let mut r = DVector::zeros(n + 2 * self.anchors.len());
        for (i, p) in self.points.iter().enumerate() {
            let fx =
                unit_force(&s, p.load_n, p.pressure_pa, p.speed_m_per_s, self.spins[i]).ok()?;
            r[i] = (fx - p.fx_n) / p.load_n;
        }
        for (k, a) in self.anchors.iter().enumerate() {
            let c = unit_stiffness(&s, a.load_n, a.pressure_pa, a.speed_m_per_s).ok()?;
            r[n + 2 * k] = a.weight * (c / a.stiffness_n - 1.0);
            let mu = -unit_force_at(&s, a.load_n, a.pressure_pa, a.speed_m_per_s, a.peak_kappa)
                .ok()?
                / a.load_n;
            r[n + 2 * k + 1] = a.weight * (mu / a.peak_mu - 1.0);
        }
        r.iter().all(|x| x.is_finite()).then_some(r)
    }

    fn jacobian_at(&self, theta: &DVector<f64>) -> Option<DMatrix<f64>> {
        let base = self.residuals_at(theta)?;
        let mut j = DMatrix::zeros(base.len(), theta.len());
        for k in 0..theta.len() {
            // Large enough to step over the march's node-by-node decisions (where an element
            // sticks again), small against the parameters' own scales.
            let step = 1e-4 * theta[k].abs().max(1e-1);
            let mut t = theta.clone();
            t[k] += step;
            let r = self.residuals_at(&t)?;
            j.set_column(k, &((r - &base) / step));
        }
        Some(j)
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.theta.copy_from(x);
    }

    fn params(&self) -> DVector<f64> {
        self.theta.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        self.residuals_at(&self.theta)
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        self.jacobian_at(&self.theta)
    }
}

/// A fitted value with its standard error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    pub unknown: Unknown,
    pub value: f64,
    pub standard_error: f64,
}

#[derive(Debug, Clone)]
pub struct FrictionFit {
    /// The base settings with the fitted values in place.
    pub settings: Settings,
    pub estimates: Vec<Estimate>,
    /// Per point: the unit's steady Fx at the optimum, and its spin.
    pub unit_fx_n: Vec<f64>,
    pub spins: Vec<f64>,
    pub evaluations: usize,
}

/// A start for θ from the source's own curves: μ0 from the peak, the sliding value from the
/// largest braking slip, Kx from the slope near zero through the brush's C = 2·Kx·wc·a².
fn start(base: &Settings, law: Law, points: &[Point]) -> Result<Vec<f64>> {
    let peak = points
        .iter()
        .map(|p| -p.fx_n / p.load_n)
        .fold(0.0f64, f64::max)
        .max(0.1);
    let locked = points
        .iter()
        .filter(|p| p.kappa < 0.0)
        .min_by(|a, b| a.kappa.total_cmp(&b.kappa))
        .map_or(0.8 * peak, |p| (-p.fx_n / p.load_n).max(0.05));
    // The slope: small braking slips, through the origin.
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for p in points.iter().filter(|p| p.kappa < 0.0 && p.kappa > -0.02) {
        sxy += p.kappa * p.fx_n / p.load_n;
        sxx += p.kappa * p.kappa;
    }
    let stiffness_per_fz = if sxx > 0.0 { sxy / sxx } else { 15.0 };
    let reference = points
        .iter()
        .map(|p| (p.load_n, p.pressure_pa))
        .next()
        .ok_or("no points to fit")?;
    let params = base.model_params();
    let contact = Contact::new(&params.tire, params.pressure, reference.0, reference.1)
        .map_err(|e| e.to_string())?;
    let a = contact.half_length_m;
    let kx = (stiffness_per_fz * reference.0 / (2.0 * contact.width_m * a * a)).clamp(1e5, 1e10);
    let speed = points[0].speed_m_per_s.abs().max(1.0);
    Ok(match law {
        Law::Exponential => vec![kx, peak * 1.05, locked, 0.3 * speed],
        // The floor starts where it holds the locked wheel's friction, so that both the slope
        // and the floor act on the curves from the start.
        Law::Linear => vec![
            kx,
            peak * 1.05,
            (2.0 * (peak - locked) / speed).max(1e-4),
            locked,
        ],
    })
}

/// Fits the law's four parameters (and, with `pressure_sensitivity`, friction's fall with the
/// contact pressure) to the points and the anchors' stiffnesses, everything else from `base`.
pub fn fit(
    base: &Settings,
    law: Law,
    pressure_sensitivity: bool,
    points: &[Point],
    anchors: &[Anchor],
) -> Result<FrictionFit> {
    let problem = Problem::new(base, law, pressure_sensitivity, points, anchors)?;
    let (problem, report) = LevenbergMarquardt::new()
        .with_patience(200)
        .minimize(problem);
    if std::env::var_os("FIT_FRICTION_DEBUG").is_some() {
        eprintln!("{:?} {}", report.termination, report.number_of_evaluations);
    }
    if !report.termination.was_successful() {
        return Err(format!(
            "the friction fit did not converge: {:?} after {} evaluations",
            report.termination, report.number_of_evaluations
        ));
    }
    problem.fitted(report.number_of_evaluations)
}

impl<'a> Problem<'a> {
    /// The problem at its start: each point's spin, the law's start values (and no fall with
    /// the pressure) as the unknowns' θ.
    fn new(
        base: &Settings,
        law: Law,
        pressure_sensitivity: bool,
        points: &'a [Point],
        anchors: &'a [Anchor],
    ) -> Result<Problem<'a>> {
        if points.len() < 8 {
            return Err(format!(
                "{} points: the friction fit needs at least 8",
                points.len()
            ));
        }
        let spins = points
            .iter()
            .map(|p| spin_for(base, p.load_n, p.pressure_pa, p.speed_m_per_s, p.kappa))
            .collect::<Result<Vec<_>>>()?;
        let mut initial = start(base, law, points)?;
        let unknowns = unknowns(law, pressure_sensitivity);
        if pressure_sensitivity {
            initial.push(0.0);
        }
        let theta = DVector::from_iterator(
            unknowns.len(),
            initial.iter().zip(&unknowns).map(|(v, u)| u.theta_of(*v)),
        );
        Ok(Problem {
            base: *base,
            law,
            unknowns,
            points,
            anchors,
            spins,
            theta,
        })
    }

    /// The minimized problem as a fit: the settings, each estimate with its standard error
    /// (σ²·(JᵀJ)⁻¹ through the unknown's mapping), the unit's force at each point.
    fn fitted(self, evaluations: usize) -> Result<FrictionFit> {
        let theta = self.theta.clone();
        let settings = self.settings_at(&theta);
        let residuals = self
            .residuals_at(&theta)
            .ok_or("the fitted parameters give no steady solution")?;
        let jacobian = self
            .jacobian_at(&theta)
            .ok_or("the fitted parameters give no steady solution")?;
        let count = self.unknowns.len();
        let dof = residuals.len().saturating_sub(count).max(1) as f64;
        let sigma2 = residuals.norm_squared() / dof;
        let normal = (jacobian.transpose() * &jacobian)
            .try_inverse()
            .ok_or("the fit is singular: the curves do not determine the parameters")?;
        let values = values_of(&settings, self.law, count);
        let estimates = (0..count)
            .map(|k| Estimate {
                unknown: self.unknowns[k],
                value: values[k],
                standard_error: self.unknowns[k].slope(values[k])
                    * (sigma2 * normal[(k, k)]).max(0.0).sqrt(),
            })
            .collect();
        let unit_fx_n = self
            .points
            .iter()
            .zip(residuals.iter())
            .map(|(p, r)| p.fx_n + r * p.load_n)
            .collect();
        Ok(FrictionFit {
            settings,
            estimates,
            unit_fx_n,
            spins: self.spins,
            evaluations,
        })
    }
}
