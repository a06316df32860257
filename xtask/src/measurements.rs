//! The calibration tool's reader of footprint measurements (CSV with units in the header).
//! Plain std + csv, so that the fuzz target `calibration_csv` includes this file as it is.

/// One measured footprint, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    pub line: usize,
    pub pressure_pa: f64,
    pub load_n: f64,
    pub width_m: f64,
    pub length_m: f64,
    pub deflection_m: f64,
}

/// Column kinds, recognised by the start of the header name.
const COLUMNS: [(&str, &[&str]); 5] = [
    ("pressure", &["pressure", "pa"]),
    ("load", &["load", "fz"]),
    ("width", &["width", "wc"]),
    ("length", &["length", "lc"]),
    ("deflection", &["deflection", "dr"]),
];

fn unit_factor(column: &str, unit: &str) -> Option<f64> {
    Some(match (column, unit) {
        ("pressure", "bar") => 1e5,
        ("pressure", "kPa") => 1e3,
        ("pressure", "Pa") => 1.0,
        ("load", "N") => 1.0,
        ("load", "kN") => 1e3,
        ("width" | "length" | "deflection", "mm") => 1e-3,
        ("width" | "length" | "deflection", "m") => 1.0,
        _ => return None,
    })
}

/// A header field `name [unit]`: the lower-case name and the unit; `example` shows the form.
pub fn name_and_unit<'a>(field: &'a str, example: &str) -> Result<(String, &'a str), String> {
    match (field.find('['), field.find(']')) {
        (Some(open), Some(close)) if close > open => Ok((
            field[..open].trim().to_lowercase(),
            field[open + 1..close].trim(),
        )),
        _ => Err(format!(
            "line 1: column {field:?} has no unit; write it as \"name [unit]\", e.g. \"{example}\""
        )),
    }
}

/// A record's field `index` (the `column` of `line`), as its text and its number.
pub fn number<'r>(
    record: &'r csv::StringRecord,
    index: usize,
    column: &str,
    line: usize,
) -> Result<(&'r str, f64), String> {
    let raw = record
        .get(index)
        .ok_or_else(|| format!("line {line}: missing the {column} value"))?;
    let x = raw
        .parse()
        .map_err(|_| format!("line {line}: {column} value {raw:?} is not a number"))?;
    Ok((raw, x))
}

pub fn parse_csv(text: &str) -> Result<Vec<Row>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| format!("line 1: {e}"))?
        .clone();
    let mut index = [usize::MAX; 5];
    let mut factor = [0.0; 5];
    for (i, field) in header.iter().enumerate() {
        let (name, unit) = name_and_unit(field, "load [N]")?;
        let Some(k) = COLUMNS
            .iter()
            .position(|(_, keys)| keys.iter().any(|key| name.starts_with(key)))
        else {
            return Err(format!("line 1: unknown column {field:?}; expected pressure, load, width, length, deflection"));
        };
        let kind = COLUMNS[k].0;
        factor[k] = unit_factor(kind, unit).ok_or_else(|| {
            format!("line 1: unit {unit:?} is not one for {kind} (SI or bar/kN/mm)")
        })?;
        index[k] = i;
    }
    if let Some(k) = index.iter().position(|&i| i == usize::MAX) {
        return Err(format!("line 1: no {} column", COLUMNS[k].0));
    }
    let mut rows = Vec::new();
    for (n, record) in reader.records().enumerate() {
        let line = n + 2;
        let record = record.map_err(|e| format!("line {line}: {e}"))?;
        let mut v = [0.0; 5];
        for k in 0..5 {
            let (raw, x) = number(&record, index[k], COLUMNS[k].0, line)?;
            if !(x.is_finite() && x > 0.0) {
                return Err(format!(
                    "line {line}: {} value {raw:?} must be positive",
                    COLUMNS[k].0
                ));
            }
            v[k] = x * factor[k];
        }
        rows.push(Row {
            line,
            pressure_pa: v[0],
            load_n: v[1],
            width_m: v[2],
            length_m: v[3],
            deflection_m: v[4],
        });
    }
    if rows.len() < 3 {
        return Err(format!("{} rows: the fit needs at least 3", rows.len()));
    }
    Ok(rows)
}

/// What the fuzz target checks of the reader, on any bytes: it never panics; rows it accepts
/// are finite and positive, in SI units; a refusal names the line it is about.
#[allow(dead_code)]
pub fn check_reader(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match parse_csv(text) {
        Ok(rows) => {
            assert!(rows.len() >= 3);
            for r in rows {
                for v in [
                    r.pressure_pa,
                    r.load_n,
                    r.width_m,
                    r.length_m,
                    r.deflection_m,
                ] {
                    assert!(v.is_finite() && v > 0.0, "{r:?}");
                }
            }
        }
        Err(e) => assert!(
            e.starts_with("line ") || e.ends_with("needs at least 3"),
            "{e}"
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fuzz corpus of `calibration_csv` and the paper's tables, through the invariants.
    #[test]
    fn the_fuzz_corpus_replays() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let mut files = Vec::new();
        for dir in ["fuzz/corpus/calibration_csv", "data"] {
            for entry in std::fs::read_dir(root.join(dir)).unwrap() {
                let path = entry.unwrap().path();
                if path.extension().is_none_or(|e| e != "md") && path.is_file() {
                    files.push(path);
                }
            }
        }
        assert!(files.len() >= 3);
        for f in files {
            check_reader(&std::fs::read(&f).unwrap());
        }
        // And some malformed texts of the shapes the fuzzer finds first.
        for text in [
            "",
            "[",
            "a [b]\n",
            "pressure [bar]\n1\n",
            "pressure [bar],load [N],width [mm],length [mm],deflection [mm]\n1,2,3,4,nan\n",
        ] {
            check_reader(text.as_bytes());
        }
    }
}
