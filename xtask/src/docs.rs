//! The FMU's own documentation (FMI 2.0 §2.1: `documentation/index.html` and `model.png`),
//! generated at packaging time from the packaged model description and the README's model
//! text, so that there is no second, hand-kept list of variables.

use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

use serde::Deserialize;

use crate::{root, Result};

#[derive(Deserialize)]
struct Description {
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@version")]
    version: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "ModelVariables")]
    variables: Variables,
}

#[derive(Deserialize)]
struct Variables {
    #[serde(rename = "ScalarVariable")]
    list: Vec<Variable>,
}

#[derive(Deserialize)]
struct Variable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@causality", default)]
    causality: String,
    #[serde(rename = "@variability", default)]
    variability: String,
    #[serde(rename = "@description", default)]
    description: String,
    #[serde(rename = "Real")]
    real: Option<Attributes>,
    #[serde(rename = "Integer")]
    integer: Option<Attributes>,
    #[serde(rename = "Boolean")]
    boolean: Option<Attributes>,
}

#[derive(Deserialize, Default)]
struct Attributes {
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
}

impl Variable {
    fn kind_and_attributes(&self) -> (&'static str, &Attributes) {
        match (&self.real, &self.integer, &self.boolean) {
            (Some(a), _, _) => ("Real", a),
            (_, Some(a), _) => ("Integer", a),
            (_, _, Some(a)) => ("Boolean", a),
            _ => ("?", &NO_ATTRIBUTES),
        }
    }
}

static NO_ATTRIBUTES: Attributes = Attributes {
    unit: None,
    display_unit: None,
    min: None,
    max: None,
    start: None,
};

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The README's section under `## {title}` (up to the next `## `), as HTML.
fn readme_section(readme: &str, title: &str) -> Result<String> {
    let start = readme
        .find(&format!("\n## {title}"))
        .ok_or_else(|| format!("README.md has no section {title:?}"))?;
    let body = &readme[start + 1..];
    let end = body[3..].find("\n## ").map_or(body.len(), |e| e + 3);
    let mut html = String::new();
    pulldown_cmark::html::push_html(
        &mut html,
        pulldown_cmark::Parser::new_ext(&body[..end], pulldown_cmark::Options::ENABLE_TABLES),
    );
    Ok(html.replacen("<h2>", "<h2 class=\"readme\">", 1))
}

/// The README's opening paragraph: what the unit is and where its model comes from.
fn readme_intro(readme: &str) -> String {
    let after_title = readme.split_once('\n').map_or("", |(_, rest)| rest);
    let paragraph = after_title
        .trim_start()
        .split("\n\n")
        .next()
        .unwrap_or_default();
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, pulldown_cmark::Parser::new(paragraph));
    html
}

fn variable_table(title: &str, variables: &[&Variable]) -> String {
    let mut s = format!(
        "<h2>{title}</h2>\n<table>\n<tr><th>name</th><th>type</th><th>unit (display)</th><th>min</th><th>max</th><th>start</th><th>variability</th><th>description</th><th>value reference</th></tr>\n"
    );
    for v in variables {
        let (kind, a) = v.kind_and_attributes();
        let unit = match (&a.unit, &a.display_unit) {
            (Some(u), Some(d)) => format!("{u} ({d})"),
            (Some(u), None) => u.clone(),
            _ => String::new(),
        };
        let cell = |x: &Option<String>| escape(x.as_deref().unwrap_or(""));
        let _ = writeln!(
            s,
            "<tr><td><code>{}</code></td><td>{kind}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            escape(&unit),
            cell(&a.min),
            cell(&a.max),
            cell(&a.start),
            escape(&v.variability),
            escape(&v.description),
            v.value_reference
        );
    }
    s.push_str("</table>\n");
    s
}

/// documentation/index.html from the packaged description and the README.
pub fn index_html(description_xml: &str) -> Result<String> {
    let md: Description =
        quick_xml::de::from_str(description_xml).map_err(|e| format!("modelDescription: {e}"))?;
    let readme =
        std::fs::read_to_string(root().join("README.md")).map_err(|e| format!("README.md: {e}"))?;
    let by = |causality: &str| -> Vec<&Variable> {
        md.variables
            .list
            .iter()
            .filter(|v| v.causality == causality)
            .collect()
    };
    let mut html = String::new();
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name} {version}</title>\n<style>\nbody {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; line-height: 1.45; color: #222; }}\ntable {{ border-collapse: collapse; font-size: 0.85em; margin: 1em 0; }}\nth, td {{ border: 1px solid #bbb; padding: 0.25em 0.5em; vertical-align: top; text-align: left; }}\nth {{ background: #eef2f7; }}\ncode {{ background: #f4f4f4; }}\nheader {{ display: flex; gap: 1.5em; align-items: center; }}\n</style>\n</head>\n<body>\n<header><img src=\"../model.png\" alt=\"contact pressure and shear stress\" width=\"128\" height=\"128\"><div><h1>{name}</h1><p>{description}</p><p>Version {version}, GUID <code>{guid}</code>. FMI 2.0 Co-Simulation; binaries for linux64 and win64.</p></div></header>\n",
        name = escape(&md.model_name),
        version = escape(&md.version),
        description = escape(&md.description),
        guid = escape(&md.guid),
    );
    html.push_str(&readme_intro(&readme));
    html.push_str(&variable_table("Inputs", &by("input")));
    html.push_str(&variable_table("Outputs", &by("output")));
    html.push_str(&variable_table("Parameters", &by("parameter")));
    html.push_str(&readme_section(&readme, "Wheel modes")?);
    html.push_str(&readme_section(&readme, "The model, and the choices")?);
    html.push_str(&readme_section(&readme, "Limitations")?);
    html.push_str("</body>\n</html>\n");
    Ok(html)
}

/// model.png: the Table 6 contact's pressure and shear stress from the physics core, drawn by
/// scripts/model_icon.py in the project's Python.
pub fn model_png(target: &Path) -> Result {
    let params = brake_contact::physics::ModelParams::default();
    let inputs = brake_contact::physics::Inputs::table6(&params.tire);
    let s =
        brake_contact::physics::steady::solve(&params, &inputs, 200).map_err(|e| e.to_string())?;
    let json = serde_json::json!({"x": s.x_m, "p": s.pressure_pa, "tau": s.stress_pa});
    let data = target.with_extension("json");
    std::fs::write(&data, json.to_string()).map_err(|e| format!("{}: {e}", data.display()))?;
    let python = crate::python::venv(&[crate::python::Packages::Demo])?;
    crate::run(
        Command::new(python)
            .current_dir(root())
            .arg("scripts/model_icon.py")
            .arg(&data)
            .arg(target),
    )
}
