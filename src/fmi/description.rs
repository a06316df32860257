//! The interface as `build.rs` generated it from `modelDescription/modelDescription.xml`.

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// One ScalarVariable: its identity, role, start value and declared bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VariableInfo<V: 'static> {
    pub name: &'static str,
    pub value_reference: u32,
    pub variable: V,
    pub causality: Causality,
    pub variability: Variability,
    /// Booleans as 0/1, enumerations and integers as their value.
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: &'static str,
}

impl<V> VariableInfo<V> {
    /// "[min, max]" with open ends where the description gives none.
    pub fn range_text(&self) -> String {
        let lo = self.min.map_or("-inf".to_string(), |v| format!("{v}"));
        let hi = self.max.map_or("inf".to_string(), |v| format!("{v}"));
        format!("[{lo}, {hi}]")
    }

    pub fn in_range(&self, value: f64) -> bool {
        self.min.is_none_or(|lo| value >= lo) && self.max.is_none_or(|hi| value <= hi)
    }
}

/// A selector set to a value its description does not list.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UnknownSelectorValue {
    pub variable: &'static str,
    pub value: i32,
    /// The values it takes, as `1 = name, 2 = other`.
    pub valid: &'static str,
}

impl std::fmt::Display for UnknownSelectorValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {} is not one of its values ({})",
            self.variable, self.value, self.valid
        )
    }
}

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
