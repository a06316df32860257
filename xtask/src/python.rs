//! The Python environment of the demo and the tests: .venv with scripts/requirements.txt.

use std::path::PathBuf;
use std::process::Command;

use crate::{root, run, Result};

/// Creates .venv and installs the pinned requirements when they changed; returns its python.
pub fn venv() -> Result<PathBuf> {
    let venv = root().join(".venv");
    let python = venv.join("bin").join("python");
    let requirements = root().join("scripts").join("requirements.txt");
    let wanted = std::fs::read_to_string(&requirements)
        .map_err(|e| format!("{}: {e}", requirements.display()))?;
    let stamp = venv.join("requirements.installed");
    if python.exists() && std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) {
        return Ok(python);
    }
    let system_python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    run(Command::new(system_python).args(["-m", "venv"]).arg(&venv))?;
    run(Command::new(&python)
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
        ])
        .arg(&requirements))?;
    std::fs::write(&stamp, wanted).map_err(|e| format!("{}: {e}", stamp.display()))?;
    Ok(python)
}
