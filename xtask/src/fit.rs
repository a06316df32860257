//! `cargo xtask fit <measurements.csv> [--R0 m] [--po Pa] [--name NAME] [--out DIR]`:
//! tire constants from footprint measurements, the way the paper obtains them.
//!
//! - C1, C2 of Eq. 2: linear least squares on dR² = C1·Fz + C2·Fz·dR/(pa + po), refined by
//!   Gauss–Newton on the deflection residuals;
//! - A, B of Eq. 4–5: k = sqrt((lc/2)² + (R0 − dR)²)/R0 from each row, then k = A − B·dR by
//!   least squares (R0 given);
//! - wc: the mean contact width.
//!
//! Every constant comes with its standard error; every row with its residuals. A data set
//! whose rms deflection residual exceeds [`RMS_LIMIT_M`] gets a warning naming the worst rows
//! and no parameter files. The files (an SSP `.ssv` parameter set and a `name = value` list for
//! fmpy's start_values) are written together or not at all.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use brake_contact::physics::geometry::deflection_with_gradient;
use nalgebra::{DMatrix, DVector};

pub use crate::measurements::{parse_csv, Row};
use crate::Result;

/// The model describes a tire when its deflections fit within this rms [m].
pub const RMS_LIMIT_M: f64 = 1.0e-3;

/// A fitted constant with its standard error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    pub value: f64,
    pub standard_error: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    pub c1: Estimate,
    pub c2: Estimate,
    pub a: Estimate,
    pub b: Estimate,
    pub wc: Estimate,
    pub free_radius_m: f64,
    pub carcass_rigidity_pa: f64,
    /// Per row: (line, deflection residual, length residual), model − measured [m].
    pub residuals: Vec<(usize, f64, f64)>,
    pub rms_deflection_m: f64,
    pub max_deflection_m: f64,
    pub rms_length_m: f64,
    pub max_length_m: f64,
}

/// Reads the measurements; the header must give every column with its unit, e.g.
/// `pressure [bar],load [N],width [mm],length [mm],deflection [mm]`.
pub fn read_csv(path: &Path) -> Result<Vec<Row>> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse_csv(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Eq. 2 (the physics core's) and its derivatives with respect to C1 and C2.
fn deflection(c1: f64, c2: f64, load: f64, stiffening: f64) -> (f64, f64, f64) {
    let (d, [d1, d2]) = deflection_with_gradient(c1, c2, load, stiffening);
    (d, d1, d2)
}

/// Least squares of y ≈ X·β: the estimate and its standard errors (σ²·(XᵀX)⁻¹).
fn least_squares(
    x: &DMatrix<f64>,
    y: &DVector<f64>,
) -> Result<(DVector<f64>, DVector<f64>, DVector<f64>)> {
    let (n, p) = x.shape();
    let svd = x.clone().svd(true, true);
    let beta = svd
        .solve(y, 1e-14)
        .map_err(|e| format!("least squares: {e}"))?;
    let residual = y - x * &beta;
    let dof = (n - p).max(1) as f64;
    let sigma2 = residual.norm_squared() / dof;
    let normal = (x.transpose() * x)
        .try_inverse()
        .ok_or("the fit is singular: the rows do not determine the constants")?;
    let se = DVector::from_iterator(p, (0..p).map(|i| (sigma2 * normal[(i, i)]).sqrt()));
    Ok((beta, se, residual))
}

/// The paper's constants from footprint rows: C1, C2 ([`deflection_constants`]), A, B
/// ([`length_constants`]), wc ([`mean_width`]), then the residuals of the fitted tire
/// ([`Fit::with_residuals`]).
pub fn fit(rows: &[Row], free_radius_m: f64, carcass_rigidity_pa: f64) -> Result<Fit> {
    let (c1, c2) = deflection_constants(rows, carcass_rigidity_pa)?;
    let (a, b) = length_constants(rows, free_radius_m)?;
    Fit {
        c1,
        c2,
        a,
        b,
        wc: mean_width(rows),
        free_radius_m,
        carcass_rigidity_pa,
        residuals: Vec::with_capacity(rows.len()),
        rms_deflection_m: 0.0,
        max_deflection_m: 0.0,
        rms_length_m: 0.0,
        max_length_m: 0.0,
    }
    .with_residuals(rows)
}

/// pa + po of a row: the stiffening in Eq. 2.
fn stiffening(row: &Row, carcass_rigidity_pa: f64) -> f64 {
    row.pressure_pa + carcass_rigidity_pa
}

/// C1, C2 of Eq. 2: the linear form's least squares as the start, Gauss–Newton on the
/// deflection residuals, the standard errors from the last Jacobian.
fn deflection_constants(rows: &[Row], carcass_rigidity_pa: f64) -> Result<(Estimate, Estimate)> {
    let (c1, c2) = gauss_newton(
        rows,
        carcass_rigidity_pa,
        linear_start(rows, carcass_rigidity_pa)?,
    )?;
    let (jacobian, residual) = deflection_jacobian(rows, carcass_rigidity_pa, c1, c2);
    let (_, se_c, _) = least_squares(&jacobian, &residual)?;
    Ok((
        Estimate {
            value: c1,
            standard_error: se_c[0],
        },
        Estimate {
            value: c2,
            standard_error: se_c[1],
        },
    ))
}

/// Eq. 2 in its linear form, dR² = C1·Fz + C2·Fz·dR/(pa + po), by least squares; when that
/// C1 is not positive, the mean dR²/Fz and C2 = 0.
fn linear_start(rows: &[Row], carcass_rigidity_pa: f64) -> Result<(f64, f64)> {
    let n = rows.len();
    let x = DMatrix::from_fn(n, 2, |i, j| {
        let r = &rows[i];
        if j == 0 {
            r.load_n
        } else {
            r.load_n * r.deflection_m / stiffening(r, carcass_rigidity_pa)
        }
    });
    let y = DVector::from_fn(n, |i, _| rows[i].deflection_m.powi(2));
    let (start, _, _) = least_squares(&x, &y)?;
    if start[0] > 0.0 {
        return Ok((start[0], start[1]));
    }
    let mean = rows
        .iter()
        .map(|r| r.deflection_m.powi(2) / r.load_n)
        .sum::<f64>()
        / n as f64;
    Ok((mean, 0.0))
}

/// The Jacobian of Eq. 2's deflections with respect to (C1, C2) and the residuals, measured −
/// model, at (c1, c2).
fn deflection_jacobian(
    rows: &[Row],
    carcass_rigidity_pa: f64,
    c1: f64,
    c2: f64,
) -> (DMatrix<f64>, DVector<f64>) {
    let mut jacobian = DMatrix::zeros(rows.len(), 2);
    let mut residual = DVector::zeros(rows.len());
    for (i, r) in rows.iter().enumerate() {
        let (d, d1, d2) = deflection(c1, c2, r.load_n, stiffening(r, carcass_rigidity_pa));
        residual[i] = r.deflection_m - d;
        jacobian[(i, 0)] = d1;
        jacobian[(i, 1)] = d2;
    }
    (jacobian, residual)
}

/// Gauss–Newton on the deflection residuals from `start`, with step halving so that every step
/// lowers the sum of squares and keeps C1 > 0 (Eq. 2 needs it).
fn gauss_newton(rows: &[Row], carcass_rigidity_pa: f64, start: (f64, f64)) -> Result<(f64, f64)> {
    let sum_of_squares = |c1: f64, c2: f64| -> f64 {
        if !(c1 > 0.0 && c1.is_finite() && c2.is_finite()) {
            return f64::INFINITY;
        }
        rows.iter()
            .map(|r| {
                let model = deflection(c1, c2, r.load_n, stiffening(r, carcass_rigidity_pa)).0;
                (r.deflection_m - model).powi(2)
            })
            .sum()
    };
    let (mut c1, mut c2) = start;
    for _ in 0..100 {
        let (jacobian, residual) = deflection_jacobian(rows, carcass_rigidity_pa, c1, c2);
        let (step, _, _) = least_squares(&jacobian, &residual)?;
        let current = sum_of_squares(c1, c2);
        let mut scale = 1.0;
        while scale > 1e-6 && sum_of_squares(c1 + scale * step[0], c2 + scale * step[1]) > current {
            scale *= 0.5;
        }
        if scale <= 1e-6 {
            break; // no step lowers the residuals: converged as far as the data allow
        }
        c1 += scale * step[0];
        c2 += scale * step[1];
        if (scale * step[0]).abs() <= 1e-12 * c1.abs()
            && (scale * step[1]).abs() <= 1e-12 * c2.abs().max(1e-12)
        {
            break;
        }
    }
    if !(c1 > 0.0 && c1.is_finite() && c2.is_finite()) {
        return Err(format!(
            "the deflection fit did not converge (C1 = {c1}, C2 = {c2})"
        ));
    }
    Ok((c1, c2))
}

/// A, B of Eq. 4–5: k = sqrt((lc/2)² + (R0 − dR)²)/R0 from each footprint, then k = A − B·dR
/// by least squares.
fn length_constants(rows: &[Row], free_radius_m: f64) -> Result<(Estimate, Estimate)> {
    let n = rows.len();
    let x = DMatrix::from_fn(
        n,
        2,
        |i, j| if j == 0 { 1.0 } else { -rows[i].deflection_m },
    );
    let k = DVector::from_fn(n, |i, _| {
        let r = &rows[i];
        ((0.5 * r.length_m).powi(2) + (free_radius_m - r.deflection_m).powi(2)).sqrt()
            / free_radius_m
    });
    let (ab, se_ab, _) = least_squares(&x, &k)?;
    Ok((
        Estimate {
            value: ab[0],
            standard_error: se_ab[0],
        },
        Estimate {
            value: ab[1],
            standard_error: se_ab[1],
        },
    ))
}

/// wc: the mean contact width, with the standard error of the mean.
fn mean_width(rows: &[Row]) -> Estimate {
    let n = rows.len();
    let widths: Vec<f64> = rows.iter().map(|r| r.width_m).collect();
    let mean_width = widths.iter().sum::<f64>() / n as f64;
    let sd = (widths.iter().map(|w| (w - mean_width).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
    Estimate {
        value: mean_width,
        standard_error: sd / (n as f64).sqrt(),
    }
}

impl Fit {
    /// This fit with each row's residuals, through the physics core's own Eq. 2 and Eq. 3,
    /// and their rms and largest magnitudes.
    fn with_residuals(mut self, rows: &[Row]) -> Result<Fit> {
        let tire = self.tire();
        for r in rows {
            let d = tire
                .deflection_m(r.load_n, r.pressure_pa)
                .map_err(|e| format!("line {}: {e}", r.line))?;
            let l = tire
                .contact_length_m(r.deflection_m)
                .map_err(|e| format!("line {}: {e}", r.line))?;
            self.residuals
                .push((r.line, d - r.deflection_m, l - r.length_m));
        }
        let n = rows.len();
        let rms = |v: &dyn Fn(&(usize, f64, f64)) -> f64| {
            (self.residuals.iter().map(|r| v(r).powi(2)).sum::<f64>() / n as f64).sqrt()
        };
        let max = |v: &dyn Fn(&(usize, f64, f64)) -> f64| {
            self.residuals
                .iter()
                .map(|r| v(r).abs())
                .fold(0.0, f64::max)
        };
        let (rms_d, max_d, rms_l, max_l) =
            (rms(&|r| r.1), max(&|r| r.1), rms(&|r| r.2), max(&|r| r.2));
        self.rms_deflection_m = rms_d;
        self.max_deflection_m = max_d;
        self.rms_length_m = rms_l;
        self.max_length_m = max_l;
        Ok(self)
    }

    /// The fitted tire, as the physics core takes it.
    pub fn tire(&self) -> brake_contact::physics::TireParams {
        brake_contact::physics::TireParams {
            free_radius_m: self.free_radius_m,
            contact_width_m: self.wc.value,
            deflection_c1_m2_per_n: self.c1.value,
            deflection_c2_per_m: self.c2.value,
            carcass_rigidity_pa: self.carcass_rigidity_pa,
            length_coeff_a: self.a.value,
            length_coeff_b_per_m: self.b.value,
            ..Default::default()
        }
    }

    /// (FMU variable, SI value, unit) of the parameter set.
    pub fn parameters(&self) -> [(&'static str, f64, &'static str); 7] {
        [
            ("tire.R0", self.free_radius_m, "m"),
            ("tire.wc", self.wc.value, "m"),
            ("tire.C1", self.c1.value, "m2/N"),
            ("tire.C2", self.c2.value, "1/m"),
            ("tire.po", self.carcass_rigidity_pa, "Pa"),
            ("tire.A", self.a.value, "1"),
            ("tire.B", self.b.value, "1/m"),
        ]
    }

    pub fn report(&self) -> String {
        let mut s = String::new();
        let e = |x: &Estimate| format!("{:.6e} ± {:.2e}", x.value, x.standard_error);
        let _ = writeln!(
            s,
            "tire.C1 = {} m²/N   ({:.5} ± {:.5} mm²/N)",
            e(&self.c1),
            self.c1.value * 1e6,
            self.c1.standard_error * 1e6
        );
        let _ = writeln!(
            s,
            "tire.C2 = {} 1/m    ({:.5} ± {:.5} mm·bar/N)",
            e(&self.c2),
            self.c2.value / 100.0,
            self.c2.standard_error / 100.0
        );
        let _ = writeln!(s, "tire.A  = {}", e(&self.a));
        let _ = writeln!(s, "tire.B  = {} 1/m", e(&self.b));
        let _ = writeln!(s, "tire.wc = {} m", e(&self.wc));
        let _ = writeln!(
            s,
            "tire.R0 = {} m (given), tire.po = {} Pa (given)",
            self.free_radius_m, self.carcass_rigidity_pa
        );
        let _ = writeln!(
            s,
            "\nline   dR residual [mm]   lc residual [mm]   (model − measured)"
        );
        for (line, d, l) in &self.residuals {
            let _ = writeln!(s, "{line:4}   {:16.3}   {:16.3}", d * 1e3, l * 1e3);
        }
        let _ = writeln!(
            s,
            "\ndeflection: rms {:.3} mm, max {:.3} mm",
            self.rms_deflection_m * 1e3,
            self.max_deflection_m * 1e3
        );
        let _ = writeln!(
            s,
            "length:     rms {:.3} mm, max {:.3} mm",
            self.rms_length_m * 1e3,
            self.max_length_m * 1e3
        );
        s
    }

    /// The rows with the largest deflection residuals, worst first.
    pub fn worst_rows(&self, count: usize) -> Vec<(usize, f64)> {
        let mut rows: Vec<(usize, f64)> = self.residuals.iter().map(|r| (r.0, r.1)).collect();
        rows.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        rows.truncate(count);
        rows
    }

    pub fn describes_the_data(&self) -> bool {
        self.rms_deflection_m <= RMS_LIMIT_M
    }

    /// The parameter set that `NAME.ssv` and `NAME.txt` carry.
    pub fn parameter_set(&self) -> ParameterSet {
        ParameterSet {
            tool: "cargo xtask fit",
            entries: self
                .parameters()
                .into_iter()
                .map(|(variable, value, unit)| Parameter::Real(variable, value, unit))
                .collect(),
        }
    }
}

/// One value of a parameter set, by its FMU variable name, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Parameter {
    /// (variable, value, unit)
    Real(&'static str, f64, &'static str),
    Integer(&'static str, i32),
}

/// Parameters as `cargo xtask fit` and `cargo xtask fit-friction` write them.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterSet {
    /// The command that made it, for the listing's header.
    pub tool: &'static str,
    pub entries: Vec<Parameter>,
}

/// The SI base units of the units a parameter set may use.
const BASE_UNITS: [(&str, &str); 9] = [
    ("m", r#"m="1""#),
    ("m2/N", r#"kg="-1" m="1" s="2""#),
    ("1/m", r#"m="-1""#),
    ("Pa", r#"kg="1" m="-1" s="-2""#),
    ("1", ""),
    ("N/m3", r#"kg="1" m="-2" s="-2""#),
    ("s/m", r#"m="-1" s="1""#),
    ("m/s", r#"m="1" s="-1""#),
    ("1/Pa", r#"kg="-1" m="1" s="2""#),
];

impl ParameterSet {
    /// The parameter set in the SSP 1.0 parameter-values format.
    pub fn ssv(&self, name: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(s, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
        let _ = writeln!(
            s,
            r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="{name}">"#
        );
        let _ = writeln!(s, "  <ssv:Parameters>");
        for entry in &self.entries {
            let _ = match entry {
                Parameter::Real(variable, value, unit) => writeln!(
                    s,
                    r#"    <ssv:Parameter name="{variable}"><ssv:Real value="{value:e}" unit="{unit}"/></ssv:Parameter>"#
                ),
                Parameter::Integer(variable, value) => writeln!(
                    s,
                    r#"    <ssv:Parameter name="{variable}"><ssv:Integer value="{value}"/></ssv:Parameter>"#
                ),
            };
        }
        let _ = writeln!(s, "  </ssv:Parameters>");
        let _ = writeln!(s, "  <ssv:Units>");
        let used = |unit: &str| {
            unit == "1"
                || self
                    .entries
                    .iter()
                    .any(|e| matches!(e, Parameter::Real(_, _, u) if *u == unit))
        };
        for (unit, base) in BASE_UNITS.iter().filter(|(unit, _)| used(unit)) {
            let _ = writeln!(
                s,
                r#"    <ssc:Unit name="{unit}"><ssc:BaseUnit {base}/></ssc:Unit>"#
            );
        }
        let _ = writeln!(s, "  </ssv:Units>");
        let _ = writeln!(s, "</ssv:ParameterSet>");
        s
    }

    /// `name = value` lines, for fmpy's start_values.
    pub fn listing(&self, name: &str) -> String {
        let mut s = format!("# {name}: fitted by `{}`; SI units\n", self.tool);
        for entry in &self.entries {
            let _ = match entry {
                Parameter::Real(variable, value, unit) => {
                    writeln!(s, "{variable} = {value:e}  # {unit}")
                }
                Parameter::Integer(variable, value) => writeln!(s, "{variable} = {value}"),
            };
        }
        s
    }
}

/// Writes `<name>.ssv` and `<name>.txt` into `dir`, both or neither.
pub fn write_parameter_files(set: &ParameterSet, dir: &Path, name: &str) -> Result<[PathBuf; 2]> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let targets = [
        dir.join(format!("{name}.ssv")),
        dir.join(format!("{name}.txt")),
    ];
    let contents = [set.ssv(name), set.listing(name)];
    let partials: Vec<PathBuf> = targets
        .iter()
        .map(|t| PathBuf::from(format!("{}.partial", t.display())))
        .collect();
    let written: std::io::Result<()> = partials
        .iter()
        .zip(&contents)
        .try_for_each(|(p, c)| std::fs::write(p, c));
    if let Err(e) = written {
        partials.iter().for_each(|p| drop(std::fs::remove_file(p)));
        return Err(format!("{}: {e}", dir.display()));
    }
    // Both or neither: files already there are set aside first, and put back if a rename fails.
    let backups: Vec<PathBuf> = targets
        .iter()
        .map(|t| PathBuf::from(format!("{}.previous", t.display())))
        .collect();
    let mut set_aside = Vec::new();
    let mut renamed = Vec::new();
    let mut outcome = Ok(());
    for ((p, t), b) in partials.iter().zip(&targets).zip(&backups) {
        let step = (|| {
            if t.is_file() {
                std::fs::rename(t, b)?;
                set_aside.push((t, b));
            }
            std::fs::rename(p, t)?;
            renamed.push(t);
            Ok::<(), std::io::Error>(())
        })();
        if let Err(e) = step {
            outcome = Err(format!("{}: {e}; nothing was written", t.display()));
            break;
        }
    }
    if outcome.is_err() {
        renamed.iter().for_each(|t| drop(std::fs::remove_file(t)));
        set_aside
            .iter()
            .for_each(|(t, b)| drop(std::fs::rename(b, t)));
        partials.iter().for_each(|p| drop(std::fs::remove_file(p)));
    } else {
        set_aside
            .iter()
            .for_each(|(_, b)| drop(std::fs::remove_file(b)));
    }
    outcome.map(|()| targets)
}

/// The presets of `data/presets.csv`: (name, fit of its measurements), each checked.
pub fn presets() -> Result<Vec<(String, Fit)>> {
    let data = crate::root().join("data");
    let manifest = data.join("presets.csv");
    let mut reader =
        csv::Reader::from_path(&manifest).map_err(|e| format!("{}: {e}", manifest.display()))?;
    let mut presets = Vec::new();
    for (n, record) in reader.records().enumerate() {
        let record = record.map_err(|e| format!("{}: line {}: {e}", manifest.display(), n + 2))?;
        let field = |i: usize| {
            record.get(i).ok_or_else(|| {
                format!("{}: line {}: missing column {i}", manifest.display(), n + 2)
            })
        };
        let name = field(0)?;
        let radius: f64 = field(2)?
            .parse()
            .map_err(|e| format!("{}: line {}: {e}", manifest.display(), n + 2))?;
        let rows = read_csv(&data.join(field(1)?))?;
        let fit = fit(&rows, radius, 0.0)?;
        if !fit.describes_the_data() {
            return Err(format!(
                "preset {name}: rms deflection residual {:.2} mm: not a usable preset",
                fit.rms_deflection_m * 1e3
            ));
        }
        presets.push((name.to_string(), fit));
    }
    Ok(presets)
}

/// Fits every preset of `data/presets.csv` and writes its files into `dir` (for the FMU's
/// resources/). A preset whose data the model cannot describe is an error.
pub fn write_presets(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for (name, fit) in presets()? {
        written.extend(write_parameter_files(&fit.parameter_set(), dir, &name)?);
    }
    Ok(written)
}

/// `cargo xtask fit`'s arguments.
struct Options {
    csv: PathBuf,
    radius_m: f64,
    carcass_rigidity_pa: f64,
    name: String,
    out: PathBuf,
    json: bool,
}

impl Options {
    fn parse(args: &[String]) -> Result<Options> {
        let mut csv = None;
        let mut radius = None;
        let mut po = 0.0;
        let mut name = None;
        let mut out = PathBuf::from(".");
        let mut json = false;
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let mut value = |flag: &str| crate::flag_value(&mut it, flag);
            match a.as_str() {
                "--R0" => {
                    radius = Some(
                        value("--R0")?
                            .parse::<f64>()
                            .map_err(|e| format!("--R0: {e}"))?,
                    )
                }
                "--po" => {
                    po = value("--po")?
                        .parse::<f64>()
                        .map_err(|e| format!("--po: {e}"))?
                }
                "--name" => name = Some(value("--name")?),
                "--out" => out = PathBuf::from(value("--out")?),
                "--json" => json = true,
                other if csv.is_none() && !other.starts_with("--") => {
                    csv = Some(PathBuf::from(other))
                }
                other => return Err(format!("unexpected argument {other:?}")),
            }
        }
        let csv = csv.ok_or("usage: cargo xtask fit <measurements.csv> --R0 <m> [--po Pa] [--name NAME] [--out DIR] [--json]")?;
        let radius_m = radius
            .ok_or("--R0 <m>: the free radius is needed for the contact-length fit (Eq. 3)")?;
        let name = name.unwrap_or_else(|| {
            csv.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "tire".into())
        });
        Ok(Options {
            csv,
            radius_m,
            carcass_rigidity_pa: po,
            name,
            out,
            json,
        })
    }
}

/// The command line: the fit's report (text, or JSON with each row's prediction), then the
/// parameter files, unless the model does not describe the data.
pub fn command(args: &[String]) -> Result {
    let o = Options::parse(args)?;
    let rows = read_csv(&o.csv)?;
    let fit = fit(&rows, o.radius_m, o.carcass_rigidity_pa)?;
    if o.json {
        println!("{}", fit.json(&rows));
    } else {
        print!("{}", fit.report());
    }
    if !fit.describes_the_data() {
        let worst: Vec<String> = fit
            .worst_rows(3)
            .iter()
            .map(|(line, d)| format!("line {line} ({:+.2} mm)", d * 1e3))
            .collect();
        return Err(format!(
            "warning: the model does not describe these data: rms deflection residual {:.2} mm exceeds {:.1} mm; worst rows: {}. No parameter files were written.",
            fit.rms_deflection_m * 1e3,
            RMS_LIMIT_M * 1e3,
            worst.join(", ")
        ));
    }
    let [ssv, txt] = write_parameter_files(&fit.parameter_set(), &o.out, &o.name)?;
    eprintln!("xtask: wrote {} and {}", ssv.display(), txt.display());
    Ok(())
}

impl Fit {
    /// The parameters and each row's predicted deflection and length, as JSON.
    fn json(&self, rows: &[Row]) -> serde_json::Value {
        let tire = self.tire();
        let predicted: Vec<_> = rows
            .iter()
            .map(|r| {
                let d = tire
                    .deflection_m(r.load_n, r.pressure_pa)
                    .unwrap_or(f64::NAN);
                let l = tire.contact_length_m(d).unwrap_or(f64::NAN);
                serde_json::json!({"pa": r.pressure_pa, "Fz": r.load_n, "dR": d, "lc": l})
            })
            .collect();
        let parameters: serde_json::Map<_, _> = self
            .parameters()
            .iter()
            .map(|(n, v, _)| (n.to_string(), serde_json::json!(v)))
            .collect();
        serde_json::json!({"parameters": parameters, "predicted": predicted, "rms_deflection_m": self.rms_deflection_m})
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};

    fn data(file: &str) -> Vec<Row> {
        read_csv(&crate::root().join("data").join(file)).unwrap()
    }

    fn rms_with(rows: &[Row], c1: f64, c2: f64) -> f64 {
        (rows
            .iter()
            .map(|r| (deflection(c1, c2, r.load_n, r.pressure_pa).0 - r.deflection_m).powi(2))
            .sum::<f64>()
            / rows.len() as f64)
            .sqrt()
    }

    #[test]
    fn table3_is_reproduced_and_near_the_printed_constants() {
        let f = fit(&data("table3_155R13.csv"), 0.292, 0.0).unwrap();
        assert!(f.rms_deflection_m < 0.2e-3, "rms {}", f.rms_deflection_m);
        assert!(
            (f.c1.value / 0.0495e-6 - 1.0).abs() < 0.10,
            "C1 {}",
            f.c1.value
        );
        assert!((f.c2.value / 1.19 - 1.0).abs() < 0.10, "C2 {}", f.c2.value);
        assert!(f.describes_the_data());
    }

    #[test]
    fn table2_fits_better_than_the_printed_145r13_constants() {
        let rows = data("table2_145R13.csv");
        let f = fit(&rows, 0.565_5 / 2.0, 0.0).unwrap();
        let printed = rms_with(&rows, 0.027e-6, 1.1);
        assert!(f.describes_the_data());
        assert!(
            f.rms_deflection_m < 0.25 * printed,
            "fit {} vs printed {printed}",
            f.rms_deflection_m
        );
    }

    #[test]
    fn synthetic_data_recover_the_constants_within_their_standard_errors() {
        let template = data("table3_155R13.csv");
        let (c1, c2) = (0.0495e-6, 1.19);
        let noise = Normal::new(0.0, 0.2e-3).unwrap();
        let seeds = 400;
        let mut inside = [0usize; 2];
        for seed in 0..seeds {
            let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
            let rows: Vec<Row> = template
                .iter()
                .map(|r| Row {
                    deflection_m: deflection(c1, c2, r.load_n, r.pressure_pa).0
                        + noise.sample(&mut rng),
                    ..*r
                })
                .collect();
            let f = fit(&rows, 0.292, 0.0).unwrap();
            inside[0] += ((f.c1.value - c1).abs() <= 1.96 * f.c1.standard_error) as usize;
            inside[1] += ((f.c2.value - c2).abs() <= 1.96 * f.c2.standard_error) as usize;
        }
        for (name, count) in ["C1", "C2"].iter().zip(inside) {
            let share = count as f64 / seeds as f64;
            assert!(
                (0.90..=0.99).contains(&share),
                "{name}: {share} of the 95 % intervals hold the truth"
            );
        }
    }

    #[test]
    fn data_the_model_cannot_describe_get_a_warning_and_no_files() {
        let mut rows = data("table3_155R13.csv");
        rows[3].deflection_m += 8e-3;
        rows[7].deflection_m -= 6e-3;
        let f = fit(&rows, 0.292, 0.0).unwrap();
        assert!(!f.describes_the_data());
        let worst = f.worst_rows(2);
        assert!(
            worst.iter().any(|(line, _)| *line == 5) || worst.iter().any(|(line, _)| *line == 9),
            "{worst:?}"
        );
    }

    #[test]
    fn bad_files_name_the_line() {
        let unitless = "pressure,load,width,length,deflection\n1.9,3000,99,170,26\n";
        assert!(parse_csv(unitless).unwrap_err().contains("line 1"));
        let bad_number = "pressure [bar],load [N],width [mm],length [mm],deflection [mm]\n1.9,3000,99,170,26\n1.9,abc,99,170,26\n2,3000,99,170,26\n";
        let e = parse_csv(bad_number).unwrap_err();
        assert!(e.contains("line 3") && e.contains("abc"), "{e}");
        let short =
            "pressure [bar],load [N],width [mm],length [mm],deflection [mm]\n1.9,3000,99,170\n";
        assert!(parse_csv(short).unwrap_err().contains("line 2"));
        let wrong_unit = "pressure [psi],load [N],width [mm],length [mm],deflection [mm]\n";
        assert!(parse_csv(wrong_unit).unwrap_err().contains("psi"));
    }

    #[test]
    fn si_and_paper_units_give_the_same_fit() {
        let paper = data("table3_155R13.csv");
        let mut si = String::from("pressure [Pa],load [kN],width [m],length [m],deflection [m]\n");
        for r in &paper {
            si += &format!(
                "{},{},{},{},{}\n",
                r.pressure_pa,
                r.load_n / 1e3,
                r.width_m,
                r.length_m,
                r.deflection_m
            );
        }
        let a = fit(&paper, 0.292, 0.0).unwrap();
        let b = fit(&parse_csv(&si).unwrap(), 0.292, 0.0).unwrap();
        assert!(
            (a.c1.value / b.c1.value - 1.0).abs() < 1e-9
                && (a.b.value / b.b.value - 1.0).abs() < 1e-9
        );
    }

    #[test]
    fn the_command_writes_nothing_for_bad_or_undescribable_data() {
        let dir = std::env::temp_dir().join(format!("fit-cmd-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("out");
        let bad = dir.join("bad.csv");
        std::fs::write(&bad, "pressure [bar],load [N],width [mm],length [mm],deflection [mm]\n1.9,3000,99,170,26\n1.9,x,99,170,26\n").unwrap();
        let args = |csv: &Path| {
            vec![
                csv.display().to_string(),
                "--R0".into(),
                "0.292".into(),
                "--out".into(),
                out.display().to_string(),
            ]
        };
        let e = command(&args(&bad)).unwrap_err();
        assert!(e.contains("line 3"), "{e}");
        // Deflections the model cannot follow: a warning with the worst rows, no files.
        let mut text =
            String::from("pressure [bar],load [N],width [mm],length [mm],deflection [mm]\n");
        for (k, r) in data("table3_155R13.csv").iter().enumerate() {
            let scatter = if k % 2 == 0 { 6.0 } else { -6.0 };
            text += &format!(
                "{},{},{},{},{}\n",
                r.pressure_pa / 1e5,
                r.load_n,
                r.width_m * 1e3,
                r.length_m * 1e3,
                r.deflection_m * 1e3 + scatter
            );
        }
        let scattered = dir.join("scattered.csv");
        std::fs::write(&scattered, text).unwrap();
        let e = command(&args(&scattered)).unwrap_err();
        assert!(
            e.contains("does not describe") && e.contains("worst rows: line"),
            "{e}"
        );
        assert!(
            !out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(),
            "no partial output"
        );
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn parameter_files_are_written_together() {
        let f = fit(&data("table3_155R13.csv"), 0.292, 0.0).unwrap();
        let dir = std::env::temp_dir().join(format!("fit-test-{}", std::process::id()));
        let [ssv, txt] = write_parameter_files(&f.parameter_set(), &dir, "t3").unwrap();
        let xml = std::fs::read_to_string(ssv).unwrap();
        assert!(xml.contains(r#"<ssv:Parameter name="tire.C1"><ssv:Real value="#));
        let list = std::fs::read_to_string(txt).unwrap();
        assert!(
            !xml.contains(" = ") && list.contains("tire.C1 = "),
            "each file has its own content"
        );
        assert!(list.lines().any(|l| l.starts_with("tire.B = ")));
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn parameter_files_are_written_both_or_neither() {
        let fit = fit(&data("table3_155R13.csv"), 0.292, 0.0).unwrap();
        let dir = std::env::temp_dir().join(format!("fit-both-or-neither-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        // An older .ssv is there, and the .txt cannot be written: its name is a folder in use.
        std::fs::write(dir.join("t.ssv"), "older").unwrap();
        std::fs::create_dir_all(dir.join("t.txt").join("occupied")).unwrap();
        let e = write_parameter_files(&fit.parameter_set(), &dir, "t").unwrap_err();
        assert!(e.contains("nothing was written"), "{e}");
        assert_eq!(std::fs::read_to_string(dir.join("t.ssv")).unwrap(), "older");
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        assert!(
            left.iter().all(|n| n == "t.ssv" || n == "t.txt"),
            "{left:?}"
        );
        // With the way clear, both are written.
        std::fs::remove_dir_all(dir.join("t.txt")).unwrap();
        write_parameter_files(&fit.parameter_set(), &dir, "t").unwrap();
        assert!(std::fs::read_to_string(dir.join("t.ssv"))
            .unwrap()
            .contains("tire.C1"));
        assert!(std::fs::read_to_string(dir.join("t.txt"))
            .unwrap()
            .contains("tire.C1"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
