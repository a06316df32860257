//! Measured steady μ–slip points (a trailer, a drum, a flat track) as CSV, units in the header
//! as `cargo xtask fit` reads them, e.g.
//! `slip [%],load [N],speed [km/h],pressure [bar],Fx [N]`.
//!
//! - `slip` is the unit's brake slip, (V − ω·re)/max(V, ω·re): positive when braking, 1 locked;
//!   or `kappa`, ISO 8855's (ω·re − V)/V, negative when braking. Units `1` or `%`.
//! - `load` (or `Fz`) in N or kN; `speed` (or `V`) in m/s or km/h, forward (> 0); `pressure`
//!   (or `pa`) in Pa, kPa or bar; `Fx` (or `force`) in N or kN, ISO 8855 (braking < 0).

use super::fitting::Point;
use crate::measurements::{name_and_unit, number};

const COLUMNS: [(&str, &[&str]); 5] = [
    ("slip", &["slip", "kappa"]),
    ("load", &["load", "fz"]),
    ("speed", &["speed", "v"]),
    ("pressure", &["pressure", "pa"]),
    ("Fx", &["fx", "force"]),
];

fn unit_factor(column: &str, unit: &str) -> Option<f64> {
    Some(match (column, unit) {
        ("slip", "1" | "-") => 1.0,
        ("slip", "%") => 0.01,
        ("load" | "Fx", "N") => 1.0,
        ("load" | "Fx", "kN") => 1e3,
        ("speed", "m/s") => 1.0,
        ("speed", "km/h") => 1.0 / 3.6,
        ("pressure", "Pa") => 1.0,
        ("pressure", "kPa") => 1e3,
        ("pressure", "bar") => 1e5,
        _ => return None,
    })
}

/// The points of a CSV, SI units, κ of ISO 8855; every refusal names its line.
pub fn parse_csv(text: &str) -> Result<Vec<Point>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| format!("line 1: {e}"))?
        .clone();
    let layout = Layout::of(&header)?;
    let mut points = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            format!("line {line}: {e}")
        })?;
        points.push(layout.point(&record)?);
    }
    if points.len() < 8 {
        return Err(format!(
            "{} rows: the friction fit needs at least 8",
            points.len()
        ));
    }
    Ok(points)
}

/// Where the header puts each of [`COLUMNS`], its unit's factor to SI, and whether the slip
/// column is κ.
struct Layout {
    index: [usize; 5],
    factor: [f64; 5],
    is_kappa: bool,
}

impl Layout {
    fn of(header: &csv::StringRecord) -> Result<Layout, String> {
        let mut index = [usize::MAX; 5];
        let mut factor = [0.0; 5];
        let mut is_kappa = false;
        for (i, field) in header.iter().enumerate() {
            let (name, unit) = name_and_unit(field, "Fx [N]")?;
            let Some(k) = COLUMNS.iter().position(|(_, keys)| {
                keys.iter()
                    .any(|key| name == *key || name.starts_with(&format!("{key} ")))
            }) else {
                return Err(format!(
                    "line 1: unknown column {field:?}; expected slip (or kappa), load, speed, pressure, Fx"
                ));
            };
            if index[k] != usize::MAX {
                return Err(format!("line 1: two {} columns", COLUMNS[k].0));
            }
            let kind = COLUMNS[k].0;
            factor[k] = unit_factor(kind, unit)
                .ok_or_else(|| format!("line 1: unit {unit:?} is not one for {kind}"))?;
            if k == 0 {
                is_kappa = name.starts_with("kappa");
            }
            index[k] = i;
        }
        if let Some(k) = index.iter().position(|&i| i == usize::MAX) {
            return Err(format!("line 1: no {} column", COLUMNS[k].0));
        }
        Ok(Layout {
            index,
            factor,
            is_kappa,
        })
    }

    /// One row as a point: finite values, positive load, speed and pressure, κ from the slip.
    fn point(&self, record: &csv::StringRecord) -> Result<Point, String> {
        let line = record.position().map_or(0, |p| p.line() as usize);
        let mut v = [0.0; 5];
        for k in 0..5 {
            let (raw, x) = number(record, self.index[k], COLUMNS[k].0, line)?;
            if !x.is_finite() {
                return Err(format!(
                    "line {line}: {} value {raw:?} is not finite",
                    COLUMNS[k].0
                ));
            }
            v[k] = x * self.factor[k];
        }
        let [slip, load, speed, pressure, fx] = v;
        for (what, x) in [("load", load), ("speed", speed), ("pressure", pressure)] {
            if x <= 0.0 {
                return Err(format!("line {line}: the {what} must be positive, got {x}"));
            }
        }
        Ok(Point {
            line: Some(line),
            load_n: load,
            pressure_pa: pressure,
            speed_m_per_s: speed,
            kappa: kappa_of(slip, self.is_kappa, line)?,
            fx_n: fx,
        })
    }
}

/// κ from the slip column: κ itself (≥ −1), or from the brake slip s, κ = −s braking
/// (V ≥ ω·re), κ = −s/(1 + s) driving.
fn kappa_of(slip: f64, is_kappa: bool, line: usize) -> Result<f64, String> {
    if is_kappa {
        if slip < -1.0 {
            return Err(format!(
                "line {line}: kappa {slip} < −1 would spin the wheel backwards"
            ));
        }
        return Ok(slip);
    }
    if !(-1.0 < slip && slip <= 1.0) {
        return Err(format!(
            "line {line}: slip {slip} is outside (−1, 1] (1 is a locked wheel)"
        ));
    }
    Ok(if slip >= 0.0 {
        -slip
    } else {
        -slip / (1.0 + slip)
    })
}

/// dFx/dκ at 0 from the points within |κ| ≤ 0.02, through the origin; None with fewer
/// than two.
pub fn slope_at_zero<'a>(points: impl Iterator<Item = &'a Point>) -> Option<f64> {
    let (mut sxy, mut sxx, mut n) = (0.0, 0.0, 0);
    for p in points.filter(|p| p.kappa.abs() <= 0.02 && p.kappa != 0.0) {
        sxy += p.kappa * p.fx_n;
        sxx += p.kappa * p.kappa;
        n += 1;
    }
    (n >= 2).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "slip [%],load [kN],speed [km/h],pressure [bar],Fx [N]\n";

    fn rows(n: usize) -> String {
        (1..=n)
            .map(|i| format!("{},4,60,2.2,-{}\n", i, 300 * i))
            .collect()
    }

    #[test]
    fn units_and_slips_are_converted() {
        let p = parse_csv(&format!("{HEADER}{}-10,4,60,2.2,500\n", rows(8))).unwrap();
        assert_eq!(p.len(), 9);
        assert_eq!(p[0].line, Some(2));
        assert!((p[0].kappa + 0.01).abs() < 1e-15);
        assert_eq!(p[0].load_n, 4000.0);
        assert!((p[0].speed_m_per_s - 60.0 / 3.6).abs() < 1e-12);
        assert!((p[0].pressure_pa - 2.2e5).abs() < 1e-6);
        // Driving: a brake slip of −10 % is κ = 0.1/0.9.
        assert!((p[8].kappa - 0.1 / 0.9).abs() < 1e-12);
        let k = parse_csv(&format!(
            "kappa [1],Fz [N],V [m/s],pa [Pa],Fx [kN]\n{}",
            (1..=8)
                .map(|i| format!("-0.0{i},4000,20,220000,-1.{i}\n"))
                .collect::<String>()
        ))
        .unwrap();
        assert!((k[2].kappa + 0.03).abs() < 1e-15 && (k[2].fx_n + 1300.0).abs() < 1e-9);
    }

    #[test]
    fn bad_files_name_the_line() {
        let cases = [
            (
                "slip,load [N],speed [m/s],pressure [bar],Fx [N]\n".to_string(),
                "line 1",
            ),
            (
                "slip [1],load [lb],speed [m/s],pressure [bar],Fx [N]\n".into(),
                "line 1",
            ),
            ("slip [1],load [N],speed [m/s],Fx [N]\n".into(), "line 1"),
            (
                "slip [1],mass [kg],speed [m/s],pressure [bar],Fx [N]\n".into(),
                "line 1",
            ),
            (
                format!("{HEADER}{}", rows(3) + "4,abc,60,2.2,-900\n" + &rows(5)),
                "line 5",
            ),
            (
                format!("{HEADER}{}", rows(2) + "4,4,60,2.2\n" + &rows(6)),
                "line 4",
            ),
            (
                format!("{HEADER}{}", rows(6) + "150,4,60,2.2,-900\n" + &rows(2)),
                "line 8",
            ),
            (
                format!("{HEADER}{}", rows(1) + "1,4,-60,2.2,-900\n" + &rows(7)),
                "line 3",
            ),
            (
                format!("{HEADER}{}", rows(7) + "1,0,60,2.2,-900\n"),
                "line 9",
            ),
            (
                format!("{HEADER}{}", rows(2) + "1,4,60,2.2,inf\n" + &rows(6)),
                "line 4",
            ),
        ];
        for (text, line) in cases {
            let e = parse_csv(&text).unwrap_err();
            assert!(e.starts_with(&format!("{line}:")), "{text:?}: {e}");
        }
        let e = parse_csv(&format!("{HEADER}{}", rows(3))).unwrap_err();
        assert!(e.contains("at least 8"), "{e}");
    }

    #[test]
    fn the_slope_through_the_origin() {
        let points: Vec<Point> = [-0.01, -0.02, 0.01, -0.2]
            .iter()
            .map(|&kappa| Point {
                line: None,
                load_n: 4000.0,
                pressure_pa: 2e5,
                speed_m_per_s: 20.0,
                kappa,
                fx_n: 80_000.0 * kappa,
            })
            .collect();
        assert!((slope_at_zero(points.iter()).unwrap() - 80_000.0).abs() < 1e-6);
        assert_eq!(slope_at_zero(points[3..].iter()), None);
    }
}
