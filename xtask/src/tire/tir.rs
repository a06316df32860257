//! A reader of MF-Tyre property files (`.tir`): sections `[NAME]`, lines `KEY = value`, `$`
//! comments, `!` header notes and the `{…}` headers and number rows of tables (`[SHAPE]`).
//!
//! Every refusal names its line: a malformed line, a duplicated key, a value that is no number
//! where the model reads one, a version this reader has no equations for, and a missing
//! coefficient (named at its section's header line, or at line 1 when the section is missing).

use std::collections::BTreeMap;

/// One `KEY = value` of a section.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub line: usize,
    pub value: Value,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Number(f64),
    /// A quoted or bare word, without its quotes.
    Text(String),
}

/// A section and the line of its header.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Section {
    pub line: usize,
    pub entries: BTreeMap<String, Entry>,
}

/// The file's sections by upper-case name.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TirFile {
    pub sections: BTreeMap<String, Section>,
}

/// The Magic Formula versions whose pure-longitudinal equations [`super::mf`] evaluates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Version {
    /// MF-Tyre 5.2 (FITTYP 6 or 21).
    Mf52,
    /// MSC Adams' PAC2002 (PROPERTY_FILE_FORMAT = 'PAC2002').
    Pac2002,
    /// MF-Tyre 6.1 (FITTYP 61): with inflation pressure.
    Mf61,
    /// MF-Tyre 6.2 (FITTYP 62): 6.1's pure-longitudinal equations.
    Mf62,
}

impl Version {
    pub fn name(self) -> &'static str {
        match self {
            Version::Mf52 => "MF 5.2",
            Version::Pac2002 => "PAC2002",
            Version::Mf61 => "MF 6.1",
            Version::Mf62 => "MF 6.2",
        }
    }

    /// Whether the version has inflation-pressure terms (PPX1–PPX4, NOMPRES).
    pub fn has_pressure(self) -> bool {
        matches!(self, Version::Mf61 | Version::Mf62)
    }
}

/// Strips a `$` comment (outside quotes).
fn strip_comment(line: &str) -> &str {
    let mut quoted = false;
    for (i, c) in line.char_indices() {
        match c {
            '\'' | '"' => quoted = !quoted,
            '$' if !quoted => return &line[..i],
            _ => {}
        }
    }
    line
}

fn parse_value(raw: &str) -> Option<Value> {
    let raw = raw.trim();
    if raw.is_empty() {
        return None;
    }
    for q in ['\'', '"'] {
        if raw.starts_with(q) {
            return (raw.len() >= 2 && raw.ends_with(q))
                .then(|| Value::Text(raw[1..raw.len() - 1].trim().to_string()));
        }
    }
    if let Ok(x) = raw.parse::<f64>() {
        return x.is_finite().then_some(Value::Number(x));
    }
    // A bare word (TYRESIDE = LEFT): letters, digits and underscores only.
    raw.chars()
        .all(|c| c.is_ascii_alphanumeric() || c == '_')
        .then(|| Value::Text(raw.to_string()))
}

/// A `.tir` file's sections and their `KEY = value` entries; comments, table headers and the
/// rows of numbers ([SHAPE]) are skipped. Every refusal names its line.
pub fn parse(text: &str) -> Result<TirFile, String> {
    let mut file = TirFile::default();
    let mut current: Option<String> = None;
    for (n, raw_line) in text.lines().enumerate() {
        let line = n + 1;
        let trimmed = raw_line.trim();
        if trimmed.is_empty() || trimmed.starts_with('$') || trimmed.starts_with('!') {
            continue;
        }
        let content = strip_comment(trimmed).trim();
        if content.is_empty() {
            continue;
        }
        if let Some(rest) = content.strip_prefix('[') {
            current = Some(file.open_section(rest, content, line)?);
            continue;
        }
        // Table headers {…} and rows of numbers (the [SHAPE] table).
        if content.starts_with('{') && content.ends_with('}') {
            continue;
        }
        if content
            .split_whitespace()
            .all(|t| t.parse::<f64>().is_ok_and(f64::is_finite))
        {
            if current.is_none() {
                return Err(format!(
                    "line {line}: numbers before any [SECTION]: {content:?}"
                ));
            }
            continue;
        }
        file.add_entry(current.as_deref(), content, line)?;
    }
    Ok(file)
}

impl TirFile {
    /// A section header `[NAME]` (`rest` follows its `[`): a new section, named in upper case.
    fn open_section(&mut self, rest: &str, content: &str, line: usize) -> Result<String, String> {
        let name = rest
            .strip_suffix(']')
            .map(str::trim)
            .filter(|s| !s.is_empty() && !s.contains(['[', ']']))
            .ok_or_else(|| {
                format!("line {line}: malformed section header {content:?}; expected [NAME]")
            })?
            .to_uppercase();
        if let Some(previous) = self.sections.get(&name) {
            return Err(format!(
                "line {line}: section [{name}] again (first at line {})",
                previous.line
            ));
        }
        self.sections.insert(
            name.clone(),
            Section {
                line,
                entries: BTreeMap::new(),
            },
        );
        Ok(name)
    }

    /// A `KEY = value` line into the current section, the key in upper case, once per section.
    fn add_entry(
        &mut self,
        current: Option<&str>,
        content: &str,
        line: usize,
    ) -> Result<(), String> {
        let Some((key, value)) = content.split_once('=') else {
            return Err(format!(
                "line {line}: malformed line {content:?}; expected KEY = value"
            ));
        };
        let key = key.trim();
        if key.is_empty() || !key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!("line {line}: malformed key {key:?} in {content:?}"));
        }
        let value = parse_value(value).ok_or_else(|| {
            format!(
                "line {line}: malformed value {:?} for {key}; expected a number or a quoted text",
                value.trim()
            )
        })?;
        let Some(section) = current.and_then(|s| self.sections.get_mut(s)) else {
            return Err(format!("line {line}: {key} before any [SECTION]"));
        };
        let key = key.to_uppercase();
        if let Some(first) = section.entries.get(&key) {
            return Err(format!(
                "line {line}: {key} again in [{}] (first at line {})",
                current.unwrap_or_default(),
                first.line
            ));
        }
        section.entries.insert(key, Entry { line, value });
        Ok(())
    }

    fn entry(&self, section: &str, key: &str) -> Option<&Entry> {
        self.sections.get(section)?.entries.get(key)
    }

    /// Where a missing key of `section` is reported: its header, or line 1.
    fn missing(&self, section: &str, key: &str) -> String {
        match self.sections.get(section) {
            Some(s) => format!("line {}: [{section}] has no {key}", s.line),
            None => format!("line 1: the file has no [{section}] section (needed for {key})"),
        }
    }

    /// A number, if the key is there; an error if it is there and no number.
    pub fn number_or_none(&self, section: &str, key: &str) -> Result<Option<f64>, String> {
        match self.entry(section, key) {
            None => Ok(None),
            Some(Entry {
                value: Value::Number(x),
                ..
            }) => Ok(Some(*x)),
            Some(Entry {
                line,
                value: Value::Text(t),
            }) => Err(format!(
                "line {line}: {key} = {t:?} in [{section}] must be a number"
            )),
        }
    }

    /// A number that must be there.
    pub fn number(&self, section: &str, key: &str) -> Result<f64, String> {
        self.number_or_none(section, key)?
            .ok_or_else(|| self.missing(section, key))
    }

    /// A number that must be there and be positive.
    pub fn positive(&self, section: &str, key: &str) -> Result<f64, String> {
        let x = self.number(section, key)?;
        if x > 0.0 {
            Ok(x)
        } else {
            let line = self.entry(section, key).map_or(1, |e| e.line);
            Err(format!(
                "line {line}: {key} = {x} in [{section}] must be positive"
            ))
        }
    }

    /// A number with a default where the key is absent.
    pub fn number_or(&self, section: &str, key: &str, default: f64) -> Result<f64, String> {
        Ok(self.number_or_none(section, key)?.unwrap_or(default))
    }

    pub fn line_of(&self, section: &str, key: &str) -> Option<usize> {
        self.entry(section, key).map(|e| e.line)
    }

    /// The Magic Formula version, from [MODEL] PROPERTY_FILE_FORMAT, else FITTYP.
    pub fn version(&self) -> Result<Version, String> {
        let format = self.entry("MODEL", "PROPERTY_FILE_FORMAT");
        if let Some(Entry {
            line,
            value: Value::Text(t),
        }) = format
        {
            match t.to_uppercase().as_str() {
                "PAC2002" => return Ok(Version::Pac2002),
                "MF_05" | "MF_52" | "MF52" | "MF5.2" => return Ok(Version::Mf52),
                "MF_61" | "MF61" | "MF6.1" => return Ok(Version::Mf61),
                "MF_62" | "MF62" | "MF6.2" => return Ok(Version::Mf62),
                // MF-Tyre's own files say 'USER' (or 'MF-TYRE') and give FITTYP.
                "USER" | "MF-TYRE" | "MF_TYRE" => {}
                other => {
                    return Err(format!(
                        "line {line}: PROPERTY_FILE_FORMAT = '{other}' is not a Magic Formula version this reader evaluates (PAC2002, MF 5.2, MF 6.1, MF 6.2)"
                    ))
                }
            }
        }
        let Some(fittyp) = self.entry("MODEL", "FITTYP") else {
            return Err(self.missing("MODEL", "FITTYP (or PROPERTY_FILE_FORMAT)"));
        };
        match &fittyp.value {
            Value::Number(x) if *x == 6.0 || *x == 21.0 => Ok(Version::Mf52),
            Value::Number(x) if *x == 61.0 => Ok(Version::Mf61),
            Value::Number(x) if *x == 62.0 => Ok(Version::Mf62),
            Value::Number(x) => Err(format!(
                "line {}: FITTYP = {x} is not a Magic Formula version this reader evaluates (6 or 21: MF 5.2; 61: MF 6.1; 62: MF 6.2)",
                fittyp.line
            )),
            Value::Text(t) => Err(format!(
                "line {}: FITTYP = {t:?} must be a number",
                fittyp.line
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = "\
[MDI_HEADER]
FILE_TYPE = 'tir'
! a note
$ a comment
[MODEL]
FITTYP = 61 $ MF 6.1
TYRESIDE = LEFT
[SHAPE]
{radial width}
 1.0 0.0
 1.0 0.4
[VERTICAL]
FNOMIN = 4000
";

    #[test]
    fn sections_values_comments_and_tables() {
        let f = parse(SMALL).unwrap();
        assert_eq!(f.number("VERTICAL", "FNOMIN").unwrap(), 4000.0);
        assert_eq!(f.line_of("VERTICAL", "FNOMIN"), Some(13));
        assert_eq!(f.version().unwrap(), Version::Mf61);
        assert_eq!(
            f.entry("MODEL", "TYRESIDE").unwrap().value,
            Value::Text("LEFT".into())
        );
        assert_eq!(
            f.entry("MDI_HEADER", "FILE_TYPE").unwrap().value,
            Value::Text("tir".into())
        );
    }

    fn error(text: &str) -> String {
        parse(text).unwrap_err()
    }

    #[test]
    fn malformed_lines_are_refused_with_their_line() {
        let cases = [
            ("[MODEL]\nFITTYP = 61\nPCX1 1.5\n", "line 3"),
            ("[MODEL]\nFITTYP = \n", "line 2"),
            ("[MODEL\nFITTYP = 61\n", "line 1"),
            ("[MODEL]\nFITTYP = 6 1\n", "line 2"),
            ("[MODEL]\nFITTYP = 61\nFITTYP = 62\n", "line 3"),
            ("FITTYP = 61\n", "line 1"),
            ("[MODEL]\nFITTYP = 61\n\n[MODEL]\n", "line 4"),
            ("[MODEL]\nFITTYP = 'unterminated\n", "line 2"),
            ("[MODEL]\n= 61\n", "line 2"),
            ("[MODEL]\nLONGVL = 1e400\n", "line 2"),
        ];
        for (text, line) in cases {
            let e = error(text);
            assert!(e.starts_with(&format!("{line}:")), "{text:?}: {e}");
        }
    }

    #[test]
    fn versions() {
        let v = |text: &str| parse(text).unwrap().version();
        assert_eq!(v("[MODEL]\nFITTYP = 6\n").unwrap(), Version::Mf52);
        assert_eq!(v("[MODEL]\nFITTYP = 21\n").unwrap(), Version::Mf52);
        assert_eq!(v("[MODEL]\nFITTYP = 62\n").unwrap(), Version::Mf62);
        assert_eq!(
            v("[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\n").unwrap(),
            Version::Pac2002
        );
        assert_eq!(
            v("[MODEL]\nPROPERTY_FILE_FORMAT = 'USER'\nFITTYP = 61\n").unwrap(),
            Version::Mf61
        );
        let e = v("[MODEL]\nLONGVL = 16.7\nFITTYP = 5\n").unwrap_err();
        assert!(e.starts_with("line 3:") && e.contains("FITTYP = 5"), "{e}");
        let e = v("[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC89'\n").unwrap_err();
        assert!(e.starts_with("line 2:") && e.contains("PAC89"), "{e}");
        let e = v("[MODEL]\nLONGVL = 16.7\n").unwrap_err();
        assert!(e.starts_with("line 1:") && e.contains("FITTYP"), "{e}");
        let e = v("[VERTICAL]\nFNOMIN = 1\n").unwrap_err();
        assert!(e.starts_with("line 1:") && e.contains("[MODEL]"), "{e}");
    }

    #[test]
    fn missing_and_textual_numbers_name_the_line() {
        let f = parse("[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = 'big'\n").unwrap();
        let e = f.number("VERTICAL", "FNOMIN").unwrap_err();
        assert!(e.starts_with("line 4:"), "{e}");
        let e = f.number("VERTICAL", "VERTICAL_STIFFNESS").unwrap_err();
        assert!(
            e.starts_with("line 3:") && e.contains("VERTICAL_STIFFNESS"),
            "{e}"
        );
        let e = f.number("DIMENSION", "WIDTH").unwrap_err();
        assert!(e.starts_with("line 1:") && e.contains("[DIMENSION]"), "{e}");
        let f = parse("[VERTICAL]\nFNOMIN = -3\n").unwrap();
        let e = f.positive("VERTICAL", "FNOMIN").unwrap_err();
        assert!(e.starts_with("line 2:"), "{e}");
    }
}
