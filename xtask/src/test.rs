//! `cargo xtask test [--all]`: every test, in phases, each timed. A phase or a test that needs
//! a system tool the machine lacks is skipped with the reason and the install command; the run
//! ends with a summary of what ran, what was skipped and why. `--all` (what CI runs) makes
//! any skip a failure.

use std::path::{Path, PathBuf};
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
    let other_platforms = build_other_platforms(&linux);
    run.lints();
    let linux_only = run.rust_tests(&linux);
    run.needing_nightly_miri();
    let (windows, aarch64) = run.other_platforms(other_platforms)?;
    if let Some(fmu) = run.package(&linux, linux_only, windows.zip(aarch64)) {
        run.pytest(&fmu);
    }
    run.summary()
}

/// The Windows and aarch64 libraries, each with its build's seconds.
type OtherPlatforms = ((Result<PathBuf>, f64), (Result<PathBuf>, f64));

/// Starts the Windows and aarch64 builds, one after the other beside every phase up to the
/// packaging: on a fresh machine zig spends two minutes on one core compiling the MinGW C
/// runtime, then compiles glibc's aarch64 stubs.
fn build_other_platforms(linux: &fmu::LinuxLibrary) -> std::thread::JoinHandle<OtherPlatforms> {
    let library = linux.library.clone();
    std::thread::spawn(move || {
        (
            timed(|| fmu::build_windows(&library)),
            timed(fmu::build_aarch64),
        )
    })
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
/// Clippy on every crate and target of the workspace, in the dev profile (the developer's own
/// `cargo clippy` shares its checked crates), every warning an error.
const CLIPPY: [&str; 6] = [
    "clippy",
    "--workspace",
    "--all-targets",
    "--",
    "-D",
    "warnings",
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
    /// cargo fmt's check and clippy, with the components added when rustup lacks them.
    fn lints(&mut self) {
        self.phase("cargo fmt --check", || {
            fmu::ensure_rustup("component", "rustfmt")?;
            run(cargo().args(["fmt", "--all", "--check"]))
        });
        self.phase("cargo clippy (every target, warnings denied)", || {
            fmu::ensure_rustup("component", "clippy")?;
            run(cargo().args(CLIPPY))
        });
    }

    /// The Rust tests and memcheck, on an archive with the Linux library alone (they load only
    /// that one, and the others are still building); returns that archive.
    fn rust_tests(&mut self, linux: &fmu::LinuxLibrary) -> Option<PathBuf> {
        let probe = self.phase("panic-probe library", fmu::panic_probe_library);
        self.phase("compile the Rust tests", || {
            run(cargo().args(RUST_TESTS).arg("--no-run"))?;
            run(cargo().args(XTASK_TESTS).arg("--no-run"))
        });
        let linux_only = self.phase("package the FMU without win64 (for the Rust tests)", || {
            fmu::pack_linux_only(linux)
        });
        if let (Some(linux_fmu), Some(probe)) = (&linux_only, &probe) {
            self.phase("cargo test (physics, C ABI, description)", || {
                run(cargo()
                    .args(RUST_TESTS)
                    .env("BRAKE_CONTACT_FMU", linux_fmu)
                    .env("BRAKE_CONTACT_PANIC_PROBE_SO", probe))
            });
            self.phase("cargo test -p xtask (calibration, CSV corpus)", || {
                run(cargo().args(XTASK_TESTS))
            });
            self.needing(
                "valgrind memcheck",
                "valgrind",
                "apt-get install valgrind",
                || memcheck(linux_fmu),
            );
        }
        linux_only
    }

    /// Waits for the Windows and aarch64 builds and records them: the libraries that built.
    fn other_platforms(
        &mut self,
        builds: std::thread::JoinHandle<OtherPlatforms>,
    ) -> Result<(Option<PathBuf>, Option<PathBuf>)> {
        let ((windows, windows_seconds), (aarch64, aarch64_seconds)) = builds
            .join()
            .map_err(|_| "the Windows or aarch64 build panicked".to_string())?;
        let windows = self.record(
            "Windows library (beside the phases above)",
            windows_seconds,
            windows,
        );
        let aarch64 = self.record(
            "aarch64 Linux library (beside the phases above, after Windows)",
            aarch64_seconds,
            aarch64,
        );
        Ok((windows, aarch64))
    }

    /// The distributable from the three platforms' libraries (the Linux-only archive the Rust
    /// tests ran on must be part of it) and its aarch64 copy; returns the distributable.
    fn package(
        &mut self,
        linux: &fmu::LinuxLibrary,
        linux_only: Option<PathBuf>,
        windows_and_aarch64: Option<(PathBuf, PathBuf)>,
    ) -> Option<PathBuf> {
        let (windows, aarch64) = windows_and_aarch64?;
        self.phase(
            "package the FMU (three platforms), its aarch64 copy and the FMI 3.0 unit",
            || {
                let fmu = fmu::pack_distributable(linux, &windows, &aarch64)?;
                let tested = linux_only.ok_or("no Linux-only archive to compare with")?;
                fmu::same_entries(&tested, &fmu)?;
                fmu::pack_aarch64(linux, &aarch64)?;
                fmu::pack_fmi3_distributable(linux, &windows, &aarch64)?;
                Ok(fmu)
            },
        )
    }

    /// The pytest suite on the distributable, and its report of what it skipped.
    fn pytest(&mut self, fmu: &Path) {
        let junit = root().join("target").join("pytest.xml");
        let all = self.all;
        self.phase(
            "pytest (fmpy, libcosim, ecos, Wine, qemu, Chromium, Dask)",
            || pytest(fmu, &junit, all),
        );
        if let Some(skipped) = self.phase("pytest's report of what it skipped", || {
            skipped_tests(&junit)
        }) {
            self.skipped_tests = skipped;
        }
    }

    /// Runs one phase, timed; its value when it passed.
    fn phase<T>(&mut self, name: &'static str, body: impl FnOnce() -> Result<T>) -> Option<T> {
        eprintln!("xtask test: {name}");
        let (result, seconds) = timed(body);
        self.record(name, seconds, result)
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

/// `body`'s result and how many seconds it took.
fn timed<T>(body: impl FnOnce() -> Result<T>) -> (Result<T>, f64) {
    let start = Instant::now();
    (body(), start.elapsed().as_secs_f64())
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
