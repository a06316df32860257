//! The FMI 3.0 description, generated from the FMI 2.0 source and checked against it.
//!
//! The source stays the one description: the FMI 3.0 unit has the same names, value
//! references, start values, ranges and units. What FMI 3.0 adds or renames:
//! - Real → `Float64`, Integer → `Int32`, Boolean → `Boolean`, each element typed directly;
//! - the elements `name[1]` … `name[n]` of a structured name become one `Float64` array
//!   `name` with `<Dimension start="n"/>`, whose value reference is that of `name[1]`; its
//!   element k is the source's `name[k]` (the source's references run on from the first);
//! - the independent variable `time`, which FMI 3.0 requires (value reference 0);
//! - `instantiationToken` for `guid`, the CoSimulation attributes of FMI 3.0, and
//!   `<Output>` / `<InitialUnknown>` by value reference.
//!
//! UnitDefinitions, LogCategories and DefaultExperiment have the same form in both versions
//! and are copied as they are.

use super::{BaseType, ModelDescription, ScalarVariable, UnitDefinitions};
use serde::Deserialize;
use std::collections::{HashMap, HashSet};
use std::fmt::Write as _;

/// The value reference of the independent variable `time`.
pub const TIME_VALUE_REFERENCE: u32 = 0;

/// One variable of the FMI 3.0 unit: a scalar of the source, or the elements
/// `name[1]` … `name[n]` of one array.
pub struct Fmi3Variable<'a> {
    pub name: String,
    /// In index order; one for a scalar.
    pub elements: Vec<&'a ScalarVariable>,
    pub array: bool,
}

impl Fmi3Variable<'_> {
    fn first(&self) -> &ScalarVariable {
        self.elements[0]
    }

    pub fn value_reference(&self) -> u32 {
        self.first().value_reference
    }
}

/// `contact.x[3]` → (`contact.x`, 3).
fn element_of(name: &str) -> Option<(&str, usize)> {
    let open = name.find('[')?;
    let index = name[open + 1..].strip_suffix(']')?.parse().ok()?;
    Some((&name[..open], index))
}

/// The source's variables as FMI 3.0 variables, in source order (an array where its first
/// element was); every array is checked to be one: indices 1..n in order, value references
/// running on from the first, the same causality, variability, unit and range.
pub fn fmi3_variables(md: &ModelDescription) -> Result<Vec<Fmi3Variable<'_>>, Vec<String>> {
    let mut variables: Vec<Fmi3Variable> = Vec::new();
    let mut arrays: HashMap<&str, usize> = HashMap::new();
    for v in &md.model_variables.variables {
        match element_of(&v.name) {
            Some((base, _)) => match arrays.get(base) {
                Some(&i) => variables[i].elements.push(v),
                None => {
                    arrays.insert(base, variables.len());
                    variables.push(Fmi3Variable {
                        name: base.to_string(),
                        elements: vec![v],
                        array: true,
                    });
                }
            },
            None => variables.push(Fmi3Variable {
                name: v.name.clone(),
                elements: vec![v],
                array: false,
            }),
        }
    }
    let errors: Vec<String> = variables
        .iter()
        .filter(|a| a.array)
        .flat_map(check_array)
        .chain(
            md.model_variables
                .variables
                .iter()
                .filter_map(unsupported_type),
        )
        .collect();
    if errors.is_empty() {
        Ok(variables)
    } else {
        Err(errors)
    }
}

/// The FMI 3.0 unit carries Real, Integer, Enumeration and Boolean variables only (its
/// exports and its check know no others).
fn unsupported_type(v: &ScalarVariable) -> Option<String> {
    match v.base_type() {
        Ok((BaseType::String, _)) => Some(format!(
            "{:?} is a String variable: the FMI 3.0 unit has no String variables (fmi3GetString and fmi3SetString refuse every value reference)",
            v.name
        )),
        Ok((BaseType::Real | BaseType::Integer | BaseType::Enumeration | BaseType::Boolean, _))
        | Err(_) => None,
    }
}

fn check_array(array: &Fmi3Variable) -> Vec<String> {
    let first = array.first();
    let (_, first_attrs) = first.base_type().expect("checked");
    let mut errors = Vec::new();
    for (k, e) in array.elements.iter().enumerate() {
        let (_, attrs) = e.base_type().expect("checked");
        let same = e.causality == first.causality
            && e.variability == first.variability
            && e.initial == first.initial
            && attrs.unit == first_attrs.unit
            && attrs.display_unit == first_attrs.display_unit
            && attrs.min == first_attrs.min
            && attrs.max == first_attrs.max;
        if element_of(&e.name).map(|(_, i)| i) != Some(k + 1) {
            errors.push(format!(
                "{:?} must be element {} of {}: FMI 3.0 makes the elements one array",
                e.name,
                k + 1,
                array.name
            ));
        }
        if e.value_reference != first.value_reference + k as u32 {
            errors.push(format!(
                "{:?} has value reference {}, expected {} (the FMI 3.0 array's element {} is its first reference + {k})",
                e.name,
                e.value_reference,
                first.value_reference + k as u32,
                k + 1
            ));
        }
        if !same {
            errors.push(format!(
                "{:?} must have the causality, variability, initial, unit and range of {:?} (one FMI 3.0 array)",
                e.name, first.name
            ));
        }
    }
    errors
}

/// The description of an array: the first element's with its index written as `i`, when the
/// elements' descriptions differ only in a number that follows the index; else the first's.
fn array_description(elements: &[&ScalarVariable]) -> String {
    let first = &elements[0].description;
    let n = elements.len();
    let Some(second) = elements.get(1).map(|e| &e.description) else {
        return first.clone();
    };
    let mut start = first
        .bytes()
        .zip(second.bytes())
        .take_while(|(a, b)| a == b)
        .count();
    while start > 0 && first.as_bytes()[start - 1].is_ascii_digit() {
        start -= 1;
    }
    let digits = first[start..]
        .bytes()
        .take_while(u8::is_ascii_digit)
        .count();
    let (head, tail) = (&first[..start], &first[start + digits..]);
    let Ok(number) = first[start..start + digits].parse::<i64>() else {
        return first.clone();
    };
    let offset = number - 1;
    let follows = elements
        .iter()
        .enumerate()
        .all(|(k, e)| e.description == format!("{head}{}{tail}", k as i64 + 1 + offset));
    if !follows {
        return first.clone();
    }
    let index = match offset {
        0 => "i".to_string(),
        o if o < 0 => format!("(i - {})", -o),
        o => format!("(i + {o})"),
    };
    format!("{head}{index}{tail}, element i = 1..{n}")
}

/// XML attribute text.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The attributes of the first element `name` of the source, in their order.
fn attributes_of(xml: &str, name: &str) -> Vec<(String, String)> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    loop {
        match reader.read_event() {
            Ok(Event::Start(e) | Event::Empty(e)) if e.name().as_ref() == name.as_bytes() => {
                return e
                    .attributes()
                    .flatten()
                    .map(|a| {
                        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
                        let value = a
                            .unescape_value()
                            .map(|v| v.into_owned())
                            .unwrap_or_default();
                        (key, value)
                    })
                    .collect();
            }
            Ok(Event::Eof) | Err(_) => return Vec::new(),
            _ => {}
        }
    }
}

/// The source's `<name>…</name>` or `<name …/>`, as it is written.
fn section<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
    let rest = &xml[xml.find(&format!("<{name}"))?..];
    let tag_end = rest.find('>')? + 1;
    if rest[..tag_end].ends_with("/>") {
        return Some(&rest[..tag_end]);
    }
    let close = format!("</{name}>");
    Some(&rest[..rest.find(&close)? + close.len()])
}

/// The FMI 3.0 name of each FMI 2.0 CoSimulation attribute; None for those FMI 3.0 dropped
/// (canInterpolateInputs, canRunAsynchronuously, canNotUseMemoryManagementFunctions).
fn fmi3_co_simulation_attribute(fmi2: &str) -> Option<&'static str> {
    Some(match fmi2 {
        "modelIdentifier" => "modelIdentifier",
        "needsExecutionTool" => "needsExecutionTool",
        "canBeInstantiatedOnlyOncePerProcess" => "canBeInstantiatedOnlyOncePerProcess",
        "canGetAndSetFMUstate" => "canGetAndSetFMUState",
        "canSerializeFMUstate" => "canSerializeFMUState",
        "providesDirectionalDerivative" => "providesDirectionalDerivatives",
        "canHandleVariableCommunicationStepSize" => "canHandleVariableCommunicationStepSize",
        "maxOutputDerivativeOrder" => "maxOutputDerivativeOrder",
        _ => return None,
    })
}

/// What the unit does not do, in FMI 3.0's terms: no events, no early return, no
/// intermediate update, no adjoint derivatives.
const FMI3_ONLY_CO_SIMULATION: [(&str, &str); 5] = [
    ("providesAdjointDerivatives", "false"),
    ("providesIntermediateUpdate", "false"),
    ("mightReturnEarlyFromDoStep", "false"),
    ("canReturnEarlyAfterIntermediateUpdate", "false"),
    ("hasEventMode", "false"),
];

/// The packaged FMI 3.0 description.
pub fn fmi3_description(xml: &str, md: &ModelDescription, guid: &str) -> String {
    let variables = fmi3_variables(md).expect("checked");
    let mut s = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription\n  fmiVersion=\"3.0\"",
    );
    for (key, value) in attributes_of(xml, "fmiModelDescription") {
        match key.as_str() {
            "fmiVersion" | "numberOfEventIndicators" => {}
            "guid" => {
                let _ = write!(s, "\n  instantiationToken=\"{}\"", escape(guid));
            }
            _ => {
                let _ = write!(s, "\n  {key}=\"{}\"", escape(&value));
            }
        }
    }
    s.push_str(">\n  <CoSimulation");
    for (key, value) in attributes_of(xml, "CoSimulation") {
        if let Some(name) = fmi3_co_simulation_attribute(&key) {
            let _ = write!(s, "\n    {name}=\"{}\"", escape(&value));
        }
    }
    for (name, value) in FMI3_ONLY_CO_SIMULATION {
        let _ = write!(s, "\n    {name}=\"{value}\"");
    }
    s.push_str("/>\n");
    for name in ["UnitDefinitions", "LogCategories", "DefaultExperiment"] {
        if let Some(text) = section(xml, name) {
            let _ = writeln!(s, "  {text}");
        }
    }
    write_model_variables(&mut s, &variables);
    write_model_structure(&mut s, &variables);
    s.push_str("</fmiModelDescription>\n");
    s
}

fn write_model_variables(s: &mut String, variables: &[Fmi3Variable]) {
    s.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        s,
        "    <Float64 name=\"time\" valueReference=\"{TIME_VALUE_REFERENCE}\" causality=\"independent\" variability=\"continuous\" description=\"Simulation time\" unit=\"s\"/>"
    );
    for variable in variables {
        write_variable(s, variable);
    }
    s.push_str("  </ModelVariables>\n");
}

fn fmi3_type(base: BaseType) -> &'static str {
    match base {
        BaseType::Real => "Float64",
        BaseType::Integer | BaseType::Enumeration => "Int32",
        BaseType::Boolean => "Boolean",
        BaseType::String => "String",
    }
}

fn write_variable(s: &mut String, variable: &Fmi3Variable) {
    let first = variable.first();
    let (base, attrs) = first.base_type().expect("checked");
    let element = fmi3_type(base);
    let description = if variable.array {
        array_description(&variable.elements)
    } else {
        first.description.clone()
    };
    let _ = write!(
        s,
        "    <{element} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        escape(&variable.name),
        first.value_reference,
        escape(&description),
        first.causality,
        first.variability
    );
    let starts: Vec<&str> = variable
        .elements
        .iter()
        .filter_map(|e| e.base_type().expect("checked").1.start.as_deref())
        .collect();
    let start = (!starts.is_empty()).then(|| starts.join(" "));
    let optional = [
        ("initial", first.initial.as_deref()),
        ("unit", attrs.unit.as_deref()),
        ("displayUnit", attrs.display_unit.as_deref()),
        ("min", attrs.min.as_deref()),
        ("max", attrs.max.as_deref()),
        ("start", start.as_deref()),
    ];
    for (key, value) in optional {
        if let Some(value) = value {
            let _ = write!(s, " {key}=\"{}\"", escape(value));
        }
    }
    if variable.array {
        let _ = writeln!(
            s,
            ">\n      <Dimension start=\"{}\"/>\n    </{element}>",
            variable.elements.len()
        );
    } else {
        s.push_str("/>\n");
    }
}

fn initial_unknown(v: &ScalarVariable) -> bool {
    v.causality == "output" && matches!(v.effective_initial(), Some("approx" | "calculated"))
}

fn write_model_structure(s: &mut String, variables: &[Fmi3Variable]) {
    s.push_str("  <ModelStructure>\n");
    for v in variables.iter().filter(|v| v.first().causality == "output") {
        let _ = writeln!(
            s,
            "    <Output valueReference=\"{}\"/>",
            v.value_reference()
        );
    }
    for v in variables.iter().filter(|v| initial_unknown(v.first())) {
        let _ = writeln!(
            s,
            "    <InitialUnknown valueReference=\"{}\"/>",
            v.value_reference()
        );
    }
    s.push_str("  </ModelStructure>\n");
}

/// Rust source: what each FMI 3.0 Float64 value reference names (included by
/// `src/fmi/description.rs` into its `fmi3` module).
pub fn fmi3_rust(md: &ModelDescription) -> String {
    let variables = fmi3_variables(md).expect("checked");
    let mut s = String::new();
    let _ = writeln!(s, "// Generated by build.rs (build/fmi3.rs). Do not edit.");
    let _ = writeln!(
        s,
        "pub const TIME_VALUE_REFERENCE: u32 = {TIME_VALUE_REFERENCE};"
    );
    let _ = writeln!(s, "\n/// What an FMI 3.0 Float64 value reference names; None for any other.\npub fn float64_reference(vr: u32) -> Option<Float64Reference> {{\n    match vr {{");
    let _ = writeln!(
        s,
        "        {TIME_VALUE_REFERENCE} => Some(Float64Reference::Time),"
    );
    for v in &variables {
        if v.first().base_type().expect("checked").0 == BaseType::Real {
            let _ = writeln!(
                s,
                "        {} => Some(Float64Reference::Elements {{ first: {}, count: {} }}),",
                v.value_reference(),
                v.value_reference(),
                v.elements.len()
            );
        }
    }
    let _ = writeln!(s, "        _ => None,\n    }}\n}}");
    s
}

// The check: the generated description read back, and compared with the source.

#[derive(Debug, Deserialize)]
struct Fmi3Description {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@instantiationToken")]
    instantiation_token: String,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<Fmi3CoSimulation>,
    #[serde(rename = "UnitDefinitions", default)]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "ModelVariables")]
    model_variables: Fmi3ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: Fmi3ModelStructure,
}

#[derive(Debug, Deserialize)]
struct Fmi3CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@hasEventMode")]
    has_event_mode: Option<bool>,
}

#[derive(Debug, Deserialize)]
struct Fmi3ModelVariables {
    #[serde(rename = "$value", default)]
    variables: Vec<Fmi3Element>,
}

#[derive(Debug, Deserialize)]
enum Fmi3Element {
    Float64(Fmi3Attributes),
    Int32(Fmi3Attributes),
    Boolean(Fmi3Attributes),
}

impl Fmi3Element {
    fn parts(&self) -> (&'static str, &Fmi3Attributes) {
        match self {
            Fmi3Element::Float64(a) => ("Float64", a),
            Fmi3Element::Int32(a) => ("Int32", a),
            Fmi3Element::Boolean(a) => ("Boolean", a),
        }
    }
}

#[derive(Debug, Deserialize)]
struct Fmi3Attributes {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@causality")]
    causality: Option<String>,
    #[serde(rename = "@variability")]
    variability: Option<String>,
    #[serde(rename = "@initial")]
    initial: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    display_unit: Option<String>,
    #[serde(rename = "@min")]
    min: Option<String>,
    #[serde(rename = "@max")]
    max: Option<String>,
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "Dimension", default)]
    dimensions: Vec<Fmi3Dimension>,
}

#[derive(Debug, Deserialize)]
struct Fmi3Dimension {
    #[serde(rename = "@start")]
    start: usize,
}

#[derive(Debug, Deserialize)]
struct Fmi3ModelStructure {
    #[serde(rename = "Output", default)]
    outputs: Vec<Fmi3Unknown>,
    #[serde(rename = "InitialUnknown", default)]
    initial_unknowns: Vec<Fmi3Unknown>,
}

#[derive(Debug, Deserialize)]
struct Fmi3Unknown {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
}

/// Reads the generated FMI 3.0 description back and checks it against the source: every
/// source variable is there, as a scalar or as its array's element, with the same value
/// reference, type, causality, variability, initial, unit, range and start; nothing else is
/// there but `time`; references are unique; the structure lists the outputs; the units used
/// are defined.
pub fn check_fmi3(generated: &str, md: &ModelDescription, guid: &str) -> Result<(), Vec<String>> {
    let fmi3: Fmi3Description = quick_xml::de::from_str(generated).map_err(|e| {
        vec![format!(
            "cannot read the generated FMI 3.0 description: {e}"
        )]
    })?;
    let mut errors = Vec::new();
    check_fmi3_root(&fmi3, md, guid, &mut errors);
    let by_name: HashMap<&str, &Fmi3Element> = fmi3
        .model_variables
        .variables
        .iter()
        .map(|e| (e.parts().1.name.as_str(), e))
        .collect();
    let mut references = HashSet::new();
    for element in &fmi3.model_variables.variables {
        let (_, a) = element.parts();
        if !references.insert(a.value_reference) {
            errors.push(format!(
                "FMI 3.0: value reference {} used twice",
                a.value_reference
            ));
        }
    }
    let mut covered: HashMap<&str, usize> = HashMap::new();
    for v in &md.model_variables.variables {
        let (name, index) = match element_of(&v.name) {
            Some((base, i)) => (base, Some(i)),
            None => (v.name.as_str(), None),
        };
        match by_name.get(name) {
            None => errors.push(format!("FMI 3.0: {:?} is missing", v.name)),
            Some(element) => {
                *covered.entry(name).or_default() += 1;
                check_fmi3_variable(v, index, element, &mut errors);
            }
        }
    }
    for element in &fmi3.model_variables.variables {
        let (_, a) = element.parts();
        let elements = a.dimensions.first().map_or(1, |d| d.start);
        let is_time = a.name == "time" && a.causality.as_deref() == Some("independent");
        if !is_time && covered.get(a.name.as_str()) != Some(&elements) {
            errors.push(format!(
                "FMI 3.0: {:?} ({elements} values) is not the source's",
                a.name
            ));
        }
    }
    check_fmi3_structure(&fmi3, &mut errors);
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors)
    }
}

fn check_fmi3_root(
    fmi3: &Fmi3Description,
    md: &ModelDescription,
    guid: &str,
    errors: &mut Vec<String>,
) {
    if fmi3.fmi_version != "3.0" {
        errors.push(format!("FMI 3.0: fmiVersion is {:?}", fmi3.fmi_version));
    }
    if fmi3.instantiation_token != guid {
        errors.push("FMI 3.0: instantiationToken is not the source's GUID".into());
    }
    let source_identifier = md.co_simulation.as_ref().map(|c| &c.model_identifier);
    match &fmi3.co_simulation {
        Some(cs) if Some(&cs.model_identifier) == source_identifier => {
            if cs.has_event_mode != Some(false) {
                errors.push("FMI 3.0: CoSimulation must declare hasEventMode=\"false\"".into());
            }
        }
        _ => errors.push("FMI 3.0: <CoSimulation> with the source's modelIdentifier".into()),
    }
    let independents: Vec<&Fmi3Attributes> = fmi3
        .model_variables
        .variables
        .iter()
        .map(|e| e.parts().1)
        .filter(|a| a.causality.as_deref() == Some("independent"))
        .collect();
    match independents.as_slice() {
        [time] if time.start.is_none() && time.initial.is_none() => {}
        _ => errors
            .push("FMI 3.0: exactly one independent variable, without start or initial".into()),
    }
}

fn check_fmi3_variable(
    v: &ScalarVariable,
    index: Option<usize>,
    element: &Fmi3Element,
    errors: &mut Vec<String>,
) {
    let (type_name, a) = element.parts();
    let (base, attrs) = v.base_type().expect("checked");
    let reference = a.value_reference + index.map_or(0, |i| i as u32 - 1);
    let start = match (&a.start, index) {
        (Some(s), Some(i)) => s.split_whitespace().nth(i - 1).map(String::from),
        (s, _) => s.clone(),
    };
    // Numbers compare as numbers ("1" = "1.0"), anything else ("true") as text.
    let same_number = |x: &Option<String>, y: &Option<String>| match (x, y) {
        (Some(x), Some(y)) => match (x.parse::<f64>(), y.parse::<f64>()) {
            (Ok(x), Ok(y)) => x == y,
            _ => x == y,
        },
        (None, None) => true,
        _ => false,
    };
    let differences = [
        ("type", type_name != fmi3_type(base)),
        ("value reference", reference != v.value_reference),
        (
            "causality",
            a.causality.as_deref() != Some(v.causality.as_str()),
        ),
        (
            "variability",
            a.variability.as_deref() != Some(v.variability.as_str()),
        ),
        ("initial", a.initial != v.initial),
        (
            "unit",
            a.unit != attrs.unit || a.display_unit != attrs.display_unit,
        ),
        (
            "range",
            !same_number(&a.min, &attrs.min) || !same_number(&a.max, &attrs.max),
        ),
        ("start", !same_number(&start, &attrs.start)),
        ("dimension", index.is_some() == a.dimensions.is_empty()),
    ];
    for (what, differs) in differences {
        if differs {
            errors.push(format!(
                "FMI 3.0: {:?} has another {what} than the source",
                v.name
            ));
        }
    }
}

fn check_fmi3_structure(fmi3: &Fmi3Description, errors: &mut Vec<String>) {
    let units: HashSet<&str> = fmi3
        .unit_definitions
        .units
        .iter()
        .map(|u| u.name.as_str())
        .collect();
    let attributes = || fmi3.model_variables.variables.iter().map(|e| e.parts().1);
    for a in attributes() {
        if let Some(unit) = &a.unit {
            if !units.contains(unit.as_str()) {
                errors.push(format!(
                    "FMI 3.0: {:?} uses undefined unit {unit:?}",
                    a.name
                ));
            }
        }
    }
    let outputs: Vec<u32> = attributes()
        .filter(|a| a.causality.as_deref() == Some("output"))
        .map(|a| a.value_reference)
        .collect();
    let listed: Vec<u32> = fmi3
        .model_structure
        .outputs
        .iter()
        .map(|u| u.value_reference)
        .collect();
    if listed != outputs {
        errors.push(format!(
            "FMI 3.0: <Output> must list every output once, in order: expected {outputs:?}, found {listed:?}"
        ));
    }
    let initial: Vec<u32> = fmi3
        .model_structure
        .initial_unknowns
        .iter()
        .map(|u| u.value_reference)
        .collect();
    let expected: Vec<u32> = attributes()
        .filter(|a| {
            a.causality.as_deref() == Some("output")
                && a.initial
                    .as_deref()
                    .is_none_or(|i| i == "calculated" || i == "approx")
        })
        .map(|a| a.value_reference)
        .collect();
    if initial != expected {
        errors.push(format!(
            "FMI 3.0: <InitialUnknown> must list the calculated outputs: expected {expected:?}, found {initial:?}"
        ));
    }
}
