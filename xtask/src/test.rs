//! `cargo xtask test [--all]`: every test, in phases, each timed. A phase or a test that needs
//! a system tool the machine lacks is skipped with the reason and the install command; the run
//! ends with a summary of what ran, what was skipped and why. `--all` (what CI runs) makes
//! any skip a failure.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use crate::python::{self, Packages};
use crate::{cargo, fmu, root, run, Result};

/// What became of a phase.
enum Outcome {
    Passed,
    Failed(String),
    /// Not run: why, and the command that installs what it needs.
    Skipped(String),
}

struct Phase {
    name: &'static str,
    seconds: f64,
    outcome: Outcome,
}

/// A test of the pytest suite that did not run, and why.
struct SkippedTest {
    name: String,
    reason: String,
}

pub fn command(args: &[String]) -> Result {
    let all = match args {
        [] => false,
        [flag] if flag == "--all" => true,
        _ => return Err("usage: cargo xtask test [--all]".into()),
    };
    let mut run = Run {
        all,
        started: Instant::now(),
        phases: Vec::new(),
        skipped_tests: Vec::new(),
    };
    let linux = run.phase("Python packages, the Linux library", || {
        python::venv(&Packages::ALL)?;
        fmu::build_linux()
    });
    let Some(linux) = linux else {
        return run.summary();
    };
    // The Windows library builds beside every phase up to the packaging: on a fresh machine
    // zig spends two minutes on one core compiling the MinGW C runtime.
    let windows = {
        let library = linux.library.clone();
        std::thread::spawn(move || {
            let start = Instant::now();
            (fmu::build_windows(&library), start.elapsed().as_secs_f64())
        })
    };
    let probe = run.phase("panic-probe library", fmu::panic_probe_library);
    run.phase("compile the Rust tests", || {
        crate::run(cargo().args(RUST_TESTS).arg("--no-run"))?;
        crate::run(cargo().args(XTASK_TESTS).arg("--no-run"))
    });
    // The Rust tests and memcheck load only the Linux library: they take an archive without
    // the Windows one while it builds.
    let linux_only = run.phase("package the FMU without win64 (for the Rust tests)", || {
        fmu::pack_linux_only(&linux)
    });
    if let (Some(linux_fmu), Some(probe)) = (&linux_only, &probe) {
        run.phase("cargo test (physics, C ABI, description)", || {
            crate::run(
                cargo()
                    .args(RUST_TESTS)
                    .env("BRAKE_CONTACT_FMU", linux_fmu)
                    .env("BRAKE_CONTACT_PANIC_PROBE_SO", probe),
            )
        });
        run.phase("cargo test -p xtask (calibration, CSV corpus)", || {
            crate::run(cargo().args(XTASK_TESTS))
        });
        run.needing(
            "valgrind memcheck",
            "valgrind",
            "apt-get install valgrind",
            || memcheck(linux_fmu),
        );
    }
    run.needing_nightly_miri();
    let (windows, seconds) = windows
        .join()
        .map_err(|_| "the Windows build panicked".to_string())?;
    let windows = run.record(
        "Windows library (beside the phases above)",
        seconds,
        windows,
    );
    let packaged = windows.and_then(|windows| {
        run.phase("package the FMU (both platforms)", || {
            let fmu = fmu::pack_distributable(&linux, &windows)?;
            fmu::pack_fmi3_distributable(&linux, &windows)?;
            match &linux_only {
                Some(tested) => fmu::same_entries(tested, &fmu)?,
                None => return Err("no Linux-only archive to compare with".into()),
            }
            Ok(fmu)
        })
    });
    if let Some(fmu) = packaged {
        let junit = root().join("target").join("pytest.xml");
        run.phase(
            "pytest (fmpy, libcosim, ecos, Wine, Chromium, Dask)",
            || pytest(&fmu, &junit, all),
        );
        if let Some(skipped) = run.phase("pytest's report of what it skipped", || {
            skipped_tests(&junit)
        }) {
            run.skipped_tests = skipped;
        }
    }
    run.summary()
}

/// The crate's unit and integration tests and its examples, optimized like the packaged
/// library (the crate has no doc tests).
const RUST_TESTS: [&str; 8] = [
    "test",
    "--release",
    "--workspace",
    "--exclude",
    "xtask",
    "--lib",
    "--tests",
    "--examples",
];
/// xtask's own tests, in the profile `cargo xtask` itself is built in, which has compiled
/// their dependencies.
const XTASK_TESTS: [&str; 3] = ["test", "--package", "xtask"];

struct Run {
    all: bool,
    started: Instant,
    phases: Vec<Phase>,
    skipped_tests: Vec<SkippedTest>,
}

impl Run {
    /// Runs one phase, timed; its value when it passed.
    fn phase<T>(&mut self, name: &'static str, body: impl FnOnce() -> Result<T>) -> Option<T> {
        eprintln!("xtask test: {name}");
        let start = Instant::now();
        let result = body();
        self.record(name, start.elapsed().as_secs_f64(), result)
    }

    /// Notes a phase that took `seconds`; its value when it passed.
    fn record<T>(&mut self, name: &'static str, seconds: f64, result: Result<T>) -> Option<T> {
        let (outcome, value) = match result {
            Ok(v) => (Outcome::Passed, Some(v)),
            Err(e) => (Outcome::Failed(e), None),
        };
        self.phases.push(Phase {
            name,
            seconds,
            outcome,
        });
        value
    }

    /// A phase that needs a system tool: skipped (failed under --all) when it is missing.
    fn needing(
        &mut self,
        name: &'static str,
        tool: &str,
        install: &str,
        body: impl FnOnce() -> Result,
    ) {
        if on_path(tool) {
            self.phase(name, body);
        } else {
            self.skip(name, format!("needs {tool}: {install}"));
        }
    }

    /// Miri runs on the nightly toolchain; without one, the phase is skipped unless --all,
    /// which installs it.
    fn needing_nightly_miri(&mut self) {
        let name = "Miri (unit tests and the FFI layer)";
        let install =
            "rustup toolchain install nightly --profile minimal --component miri,rust-src";
        if self.all || has_nightly() {
            self.phase(name, crate::miri);
        } else {
            self.skip(name, format!("needs the nightly toolchain: {install}"));
        }
    }

    fn skip(&mut self, name: &'static str, reason: String) {
        eprintln!("xtask test: {name}: skipped, {reason}");
        self.phases.push(Phase {
            name,
            seconds: 0.0,
            outcome: Outcome::Skipped(reason),
        });
    }

    /// Prints what ran, its time, and what was skipped and why; an error when anything
    /// failed, or under --all when anything was skipped.
    fn summary(&self) -> Result {
        let mut failed = 0;
        let mut skipped = 0;
        println!("\nxtask test: summary");
        for phase in &self.phases {
            let (word, detail) = match &phase.outcome {
                Outcome::Passed => ("passed ", String::new()),
                Outcome::Failed(e) => {
                    failed += 1;
                    ("FAILED ", format!(": {e}"))
                }
                Outcome::Skipped(why) => {
                    skipped += 1;
                    ("skipped", format!(": {why}"))
                }
            };
            println!("  {word} {:>7.1} s  {}{detail}", phase.seconds, phase.name);
        }
        println!(
            "  total   {:>7.1} s  (wall clock, from the first phase)",
            self.started.elapsed().as_secs_f64()
        );
        if !self.skipped_tests.is_empty() {
            println!("  pytest skipped {} test(s):", self.skipped_tests.len());
            for t in &self.skipped_tests {
                println!("    {}: {}", t.name, t.reason);
            }
        }
        skipped += self.skipped_tests.len();
        match (failed, skipped) {
            (0, 0) => Ok(()),
            (0, n) if !self.all => {
                println!("  {n} skipped; `cargo xtask test --all` runs everything or fails");
                Ok(())
            }
            (0, n) => Err(format!("{n} skipped under --all, which skips nothing")),
            (n, _) => Err(format!("{n} phase(s) failed")),
        }
    }
}

fn on_path(tool: &str) -> bool {
    std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default())
        .any(|dir| dir.join(tool).is_file())
}

pub fn has_nightly() -> bool {
    Command::new("rustup")
        .args(["run", "nightly", "rustc", "--version"])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// 1000 instantiate / step / state / free cycles through the C ABI under valgrind memcheck.
fn memcheck(fmu: &Path) -> Result {
    run(cargo().args(["build", "--release", "--example", "lifecycle"]))?;
    let harness = root().join("target/release/examples/lifecycle");
    // Natively first: the peak resident memory must not grow with the cycles.
    run(Command::new(&harness)
        .arg("1000")
        .env("BRAKE_CONTACT_FMU", fmu))?;
    run(Command::new("valgrind")
        .args([
            "--quiet",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--error-exitcode=3",
        ])
        .arg(&harness)
        .args(["1000", "--no-rss-check"])
        .env("BRAKE_CONTACT_FMU", fmu))
}

/// The pytest suite on the packaged FMU, with a JUnit report of what it skipped. ecospy's
/// engine finds libtbb.so.12 in .venv/lib (the `tbb` wheel).
fn pytest(fmu: &Path, junit: &Path, all: bool) -> Result {
    let python = python::venv(&Packages::ALL)?;
    let library_path = std::env::join_paths(std::iter::once(python::lib()).chain(
        std::env::split_paths(&std::env::var_os("LD_LIBRARY_PATH").unwrap_or_default()),
    ))
    .map_err(|e| e.to_string())?;
    let mut cmd = Command::new(python);
    cmd.current_dir(root())
        .args([
            "-m",
            "pytest",
            "-q",
            "-rs",
            "--durations=15",
            "tests/python",
        ])
        .arg(format!("--junitxml={}", junit.display()))
        .env("BRAKE_CONTACT_FMU", fmu)
        .env("LD_LIBRARY_PATH", library_path);
    if all {
        cmd.env("BRAKE_CONTACT_TEST_ALL", "1");
    }
    run(&mut cmd)
}

/// The skipped test cases of a JUnit report (pytest's), with their reasons.
fn skipped_tests(junit: &Path) -> Result<Vec<SkippedTest>> {
    let xml = std::fs::read_to_string(junit).map_err(|e| format!("{}: {e}", junit.display()))?;
    let mut reader = quick_xml::Reader::from_str(&xml);
    let mut case = String::new();
    let mut found = Vec::new();
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e)) => {
                let attribute = |key: &[u8]| {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == key)
                        .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
                        .unwrap_or_default()
                };
                match e.name().as_ref() {
                    b"testcase" => {
                        case = format!("{}::{}", attribute(b"classname"), attribute(b"name"))
                    }
                    b"skipped" => found.push(SkippedTest {
                        name: case.clone(),
                        reason: attribute(b"message"),
                    }),
                    _ => {}
                }
            }
            Ok(quick_xml::events::Event::Eof) => break,
            Err(e) => return Err(format!("{}: {e}", junit.display())),
            _ => {}
        }
    }
    Ok(found)
}
