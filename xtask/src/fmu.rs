//! Builds the cdylib in release mode and zips it with its description into an .fmu.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Stdio;

use crate::{root, Result};

use brake_contact::fmi::description::MODEL_IDENTIFIER;

/// Builds every platform's library and packages target/fmu/BrakeContact.fmu, the
/// distributable unit, and target/fmu/BrakeContact-aarch64-linux.fmu (see [`pack_aarch64`]);
/// returns the distributable's path.
pub fn package() -> Result<PathBuf> {
    let linux = build_linux()?;
    let aarch64 = std::thread::spawn(build_aarch64);
    let windows = build_windows(&linux.library);
    let aarch64 = aarch64
        .join()
        .map_err(|_| "the aarch64 build panicked".to_string())?;
    let (windows, aarch64) = (windows?, aarch64?);
    let fmu = pack_distributable(&linux, &windows, &aarch64)?;
    pack_aarch64(&linux, &aarch64)?;
    pack_fmi3_distributable(&linux, &windows, &aarch64)?;
    Ok(fmu)
}

/// The Linux library, and the build script's output folder with the generated description.
pub struct LinuxLibrary {
    pub library: PathBuf,
    out_dir: PathBuf,
}

/// binaries/linux64: the library for glibc GLIBC_BASELINE, by cargo-zigbuild, copied out of
/// cargo's folder (target/fmu/linux64/), where the panic-probe build, which shares that folder,
/// cannot replace it before it is packed.
pub fn build_linux() -> Result<LinuxLibrary> {
    let (built, out_dir) = build()?;
    let folder = root().join("target").join("fmu").join("linux64");
    std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    let library = folder.join(format!("{MODEL_IDENTIFIER}.so"));
    std::fs::copy(&built, &library).map_err(|e| format!("{}: {e}", library.display()))?;
    Ok(LinuxLibrary { library, out_dir })
}

/// target/fmu/linux64-only/BrakeContact.fmu: the distributable but for its Windows library,
/// for the tests that load only the Linux one while the Windows library is still building.
/// Its description, library, icon and presets are the distributable's, byte for byte
/// ([`same_entries`] checks it); only its page differs, which names the platforms.
pub fn pack_linux_only(linux: &LinuxLibrary) -> Result<PathBuf> {
    pack_into(
        &root().join("target").join("fmu").join("linux64-only"),
        Standard::Fmi2,
        &linux.out_dir,
        &[(
            format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
            linux.library.clone(),
        )],
        MODEL_IDENTIFIER,
    )
}

/// Checks that every entry of the archive `part` but its documentation is in `whole` with the
/// same bytes.
pub fn same_entries(part: &Path, whole: &Path) -> Result {
    let open = |path: &Path| -> Result<zip::ZipArchive<std::fs::File>> {
        let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
        zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", path.display()))
    };
    let read = |archive: &mut zip::ZipArchive<std::fs::File>, name: &str| -> Result<Vec<u8>> {
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(
            &mut archive.by_name(name).map_err(|e| format!("{name}: {e}"))?,
            &mut bytes,
        )
        .map_err(|e| format!("{name}: {e}"))?;
        Ok(bytes)
    };
    let (mut part_archive, mut whole_archive) = (open(part)?, open(whole)?);
    let names: Vec<String> = part_archive
        .file_names()
        .filter(|name| !name.starts_with("documentation/"))
        .map(String::from)
        .collect();
    for name in names {
        if read(&mut part_archive, &name)? != read(&mut whole_archive, &name)? {
            return Err(format!(
                "{name} differs between {} and {}",
                part.display(),
                whole.display()
            ));
        }
    }
    Ok(())
}

/// target/fmu/BrakeContact.fmu from the three platforms' libraries: linux64 (x86-64), win64
/// and, in the folder FMI 2.0.4 names for it, aarch64-linux.
pub fn pack_distributable(
    linux: &LinuxLibrary,
    windows_library: &Path,
    aarch64_library: &Path,
) -> Result<PathBuf> {
    pack(
        Standard::Fmi2,
        &linux.out_dir,
        &[
            (
                format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
                linux.library.clone(),
            ),
            (
                format!("binaries/win64/{MODEL_IDENTIFIER}.dll"),
                windows_library.to_path_buf(),
            ),
            (
                format!("binaries/{AARCH64_FOLDER}/{MODEL_IDENTIFIER}.so"),
                aarch64_library.to_path_buf(),
            ),
        ],
        MODEL_IDENTIFIER,
    )
}

/// The FMI 2.0.4 (and FMI 3.0) platform folder of 64-bit ARM Linux.
pub const AARCH64_FOLDER: &str = "aarch64-linux";

/// target/fmu/BrakeContact-aarch64-linux.fmu: the aarch64 library in binaries/linux64, where
/// fmpy, FMI Library (and so libcosim) and fmi4c look for an FMI 2 library on an aarch64 host,
/// and in binaries/aarch64-linux as well. The distributable's linux64 holds the x86-64 library,
/// and one folder holds one library, so these importers need an archive of their own.
pub fn pack_aarch64(linux: &LinuxLibrary, aarch64_library: &Path) -> Result<PathBuf> {
    pack(
        Standard::Fmi2,
        &linux.out_dir,
        &["linux64", AARCH64_FOLDER].map(|folder| {
            (
                format!("binaries/{folder}/{MODEL_IDENTIFIER}.so"),
                aarch64_library.to_path_buf(),
            )
        }),
        &format!("{MODEL_IDENTIFIER}-{AARCH64_FOLDER}"),
    )
}

/// target/fmu/BrakeContact-fmi3.fmu, the FMI 3.0 unit: the FMI 2.0 unit's three libraries in
/// their FMI 3.0 platform folders, with the FMI 3.0 description the build script generates
/// from the same source ([`brake_contact::fmi::description::fmi3::MODEL_DESCRIPTION`]).
pub fn pack_fmi3_distributable(
    linux: &LinuxLibrary,
    windows_library: &Path,
    aarch64_library: &Path,
) -> Result<PathBuf> {
    let binaries = [
        ("x86_64-linux", linux.library.as_path(), "so"),
        ("x86_64-windows", windows_library, "dll"),
        (AARCH64_FOLDER, aarch64_library, "so"),
    ]
    .map(|(tuple, library, extension)| {
        (
            format!("binaries/{tuple}/{MODEL_IDENTIFIER}.{extension}"),
            library.to_path_buf(),
        )
    });
    pack(
        Standard::Fmi3,
        &linux.out_dir,
        &binaries,
        &format!("{MODEL_IDENTIFIER}-fmi3"),
    )
}

/// The standard an archive is for: which of the build script's descriptions it carries, and
/// how its page says so.
#[derive(Clone, Copy)]
enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    /// The description in the build script's output folder.
    fn description(self, out_dir: &Path) -> PathBuf {
        match self {
            Standard::Fmi2 => out_dir.join("modelDescription.xml"),
            Standard::Fmi3 => out_dir.join("fmi3").join("modelDescription.xml"),
        }
    }

    fn sentence(self) -> &'static str {
        match self {
            Standard::Fmi2 => "FMI 2.0 Co-Simulation.",
            Standard::Fmi3 => "FMI 3.0 Co-Simulation, from the description of the FMI 2.0 unit BrakeContact.fmu: the same variables, but each contact.* profile is one Float64 array of 41 values (value reference of its element 1), and time is declared (value reference 0).",
        }
    }
}

/// This machine's library, built by a plain `cargo build` for the host's own C library.
pub struct HostLibrary {
    library: PathBuf,
    out_dir: PathBuf,
    folder: &'static str,
    extension: &'static str,
}

/// Builds this machine's library only: what the demo needs, in a fraction of the
/// distributable's build.
pub fn build_host() -> Result<HostLibrary> {
    let (folder, extension) = host_platform()?;
    let (library, out_dir) = built(
        crate::cargo().args(["build", "--release", "--lib", "--package", "brake-contact"]),
        extension,
    )?;
    Ok(HostLibrary {
        library,
        out_dir,
        folder,
        extension,
    })
}

/// Packages the host's library alone as target/fmu/BrakeContact-<platform>.fmu, whose name
/// says the one platform it carries.
pub fn package_host(host: HostLibrary) -> Result<PathBuf> {
    let HostLibrary {
        library,
        out_dir,
        folder,
        extension,
    } = host;
    pack(
        Standard::Fmi2,
        &out_dir,
        &[(
            format!("binaries/{folder}/{MODEL_IDENTIFIER}.{extension}"),
            library,
        )],
        &format!("{MODEL_IDENTIFIER}-{folder}"),
    )
}

/// The FMI 2.0 platform folder and library extension of the machine xtask runs on.
fn host_platform() -> Result<(&'static str, &'static str)> {
    use std::env::consts::{ARCH, OS};
    match (OS, ARCH) {
        // fmpy looks in linux64 on any 64-bit Linux, aarch64 included.
        ("linux", "x86_64" | "aarch64") => Ok(("linux64", "so")),
        ("macos", "x86_64" | "aarch64") => Ok(("darwin64", "dylib")),
        ("windows", "x86_64") => Ok(("win64", "dll")),
        _ => Err(format!("no FMI 2.0 platform folder for {OS} on {ARCH}")),
    }
}

/// Packages `binaries` (path in the archive, file) with the `standard`'s description, the
/// documentation, the icon and the presets into target/fmu/<file_stem>.fmu; returns its path.
fn pack(
    standard: Standard,
    out_dir: &Path,
    binaries: &[(String, PathBuf)],
    file_stem: &str,
) -> Result<PathBuf> {
    pack_into(
        &root().join("target").join("fmu"),
        standard,
        out_dir,
        binaries,
        file_stem,
    )
}

/// Packages `binaries` with the `standard`'s description from the build script's `out_dir`
/// into `<target>/<file_stem>.fmu`, writing its working files (the page, the icon, the
/// presets) in `target`. The page is made from the FMI 2.0 description, which names every
/// variable of both.
fn pack_into(
    target: &Path,
    standard: Standard,
    out_dir: &Path,
    binaries: &[(String, PathBuf)],
    file_stem: &str,
) -> Result<PathBuf> {
    std::fs::create_dir_all(target).map_err(|e| format!("{}: {e}", target.display()))?;
    let fmu = target.join(format!("{file_stem}.fmu"));
    let resources = target.join("resources");
    if resources.exists() {
        std::fs::remove_dir_all(&resources).map_err(|e| format!("{}: {e}", resources.display()))?;
    }
    crate::fit::write_presets(&resources)?;
    let index = target.join("index.html");
    let fmi2_description = Standard::Fmi2.description(out_dir);
    let xml = std::fs::read_to_string(&fmi2_description)
        .map_err(|e| format!("{}: {e}", fmi2_description.display()))?;
    let platforms = binaries
        .iter()
        .map(|(name, library)| platform_label(name, library))
        .collect::<Result<Vec<String>>>()?;
    let platforms: Vec<&str> = platforms.iter().map(String::as_str).collect();
    let page = crate::docs::index_html(&xml, standard.sentence(), &platforms)?;
    std::fs::write(&index, page).map_err(|e| format!("{}: {e}", index.display()))?;
    let icon = target.join("model.png");
    crate::docs::model_png(&icon)?;
    write_archive(
        &fmu,
        &Archive {
            description: &standard.description(out_dir),
            binaries,
            resources: &resources,
            index: &index,
            icon: &icon,
        },
    )
}

/// Writes the archive beside `fmu` and moves it there when complete, so that `fmu` is never
/// a partial zip.
fn write_archive(fmu: &Path, archive: &Archive) -> Result<PathBuf> {
    let partial = fmu.with_extension("fmu.partial");
    write_zip(&partial, archive)?;
    std::fs::rename(&partial, fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    eprintln!("xtask: packaged {}", fmu.display());
    Ok(fmu.to_path_buf())
}

/// How the archive's page names the platform of `binaries/<folder>/<library>`: the folder, and
/// for FMI 2.0's linux64 and win64, which say "64-bit" only, the machine from the library's
/// ELF or PE header.
fn platform_label(name_in_archive: &str, library: &Path) -> Result<String> {
    let folder = name_in_archive
        .split('/')
        .nth(1)
        .ok_or_else(|| format!("{name_in_archive} is not in binaries/<platform>/"))?;
    if !["linux64", "win64"].contains(&folder) {
        return Ok(folder.to_string());
    }
    let bytes = std::fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
    let u16_at = |at: usize| {
        bytes
            .get(at..at + 2)
            .map(|b| u16::from_le_bytes([b[0], b[1]]))
    };
    let machine = if bytes.starts_with(b"\x7fELF") {
        u16_at(18) // e_machine
    } else if bytes.starts_with(b"MZ") {
        // The PE header's offset at 0x3c; its machine field follows the "PE\0\0" signature.
        bytes
            .get(0x3c..0x40)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
            .and_then(|pe| u16_at(pe + 4))
    } else {
        None
    };
    let machine = match machine {
        Some(0x3e | 0x8664) => "x86-64",
        Some(0xb7 | 0xaa64) => "aarch64",
        _ => {
            return Err(format!(
                "{}: no known machine in its header",
                library.display()
            ))
        }
    };
    Ok(format!("{folder} ({machine})"))
}

/// The test-only build with `--features panic-probe`, linked exactly like the packaged one
/// (so that its unwinding is the packaged library's), copied to target/panic-probe/. It
/// shares the packaged build's target folder, and so its compiled dependencies; cargo puts
/// the packaged library back in place at the next `package()`.
pub fn panic_probe_library() -> Result<PathBuf> {
    let (built, _) = built(
        zigbuild_command(&glibc_target(X86_64_LINUX_TRIPLE))?.args(["--features", "panic-probe"]),
        "so",
    )?;
    let folder = root().join("target").join("panic-probe");
    std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    let probe = folder.join("libbrake_contact.so");
    std::fs::copy(&built, &probe).map_err(|e| format!("{}: {e}", probe.display()))?;
    Ok(probe)
}

/// The Windows target: the GNU ABI, linked by zig like the Linux build.
pub const WINDOWS_TRIPLE: &str = "x86_64-pc-windows-gnu";

/// Adds a rustup target or component (`kind` "target" or "component") when the toolchain does
/// not have it yet: `rustup <kind> list --installed` names a target by its triple, a component
/// by its name and the host's triple. One at a time: the builds beside each other would
/// otherwise let two rustups change the toolchain at once.
pub fn ensure_rustup(kind: &str, name: &str) -> Result {
    static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let installed = std::process::Command::new("rustup")
        .args([kind, "list", "--installed"])
        .output()
        .map_err(|e| format!("cannot run rustup: {e}"))?;
    if String::from_utf8_lossy(&installed.stdout)
        .lines()
        .map(str::trim)
        .any(|l| l == name || l.starts_with(&format!("{name}-")))
    {
        return Ok(());
    }
    crate::run(std::process::Command::new("rustup").args([kind, "add", name]))
}

/// The symbols a library exports (`nm -D --defined-only`).
fn exported_symbols(library: &Path) -> Result<Vec<String>> {
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library)
        .output()
        .map_err(|e| format!("cannot run nm: {e}"))?;
    if !out.status.success() {
        return Err(format!("nm {} failed", library.display()));
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(String::from))
        .collect())
}

/// binaries/win64: the same crate for x86_64-pc-windows-gnu with cargo-zigbuild; returns the
/// DLL's path. zig's linker does not take rustc's export list for this target, so the DLL gets
/// a module-definition file naming what the Linux library exports, the fmi2 and fmi3 functions. It
/// builds in a target folder of its own (`windows/` in cargo's), so that it can run beside the
/// other builds: on a fresh machine zig first compiles the MinGW C runtime, on one core.
pub fn build_windows(linux_library: &Path) -> Result<PathBuf> {
    ensure_rustup("target", WINDOWS_TRIPLE)?;
    let exports = exported_symbols(linux_library)?;
    let target_dir = separate_target_dir("windows")?;
    let def = target_dir.join(format!("{MODEL_IDENTIFIER}.def"));
    let text = format!(
        "LIBRARY {MODEL_IDENTIFIER}\nEXPORTS\n{}\n",
        exports
            .iter()
            .map(|e| format!("    {e}"))
            .collect::<Vec<_>>()
            .join("\n")
    );
    std::fs::write(&def, text).map_err(|e| format!("{}: {e}", def.display()))?;
    let (library, _) = built(
        zigbuild_command(WINDOWS_TRIPLE)?
            .arg("--target-dir")
            .arg(&target_dir)
            .env(
                "CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUSTFLAGS",
                format!("-C link-arg={}", def.display()),
            ),
        "dll",
    )?;
    Ok(library)
}

/// The aarch64 Linux target, for glibc GLIBC_BASELINE like the x86-64 one.
const AARCH64_TRIPLE: &str = "aarch64-unknown-linux-gnu";

/// binaries/aarch64-linux: the crate for aarch64 Linux and glibc GLIBC_BASELINE with
/// cargo-zigbuild, in a target folder of its own (`aarch64/` in cargo's) so that it can run
/// beside the other builds; returns the library's path.
pub fn build_aarch64() -> Result<PathBuf> {
    ensure_rustup("target", AARCH64_TRIPLE)?;
    let target_dir = separate_target_dir("aarch64")?;
    let (library, _) = built(
        zigbuild_command(&glibc_target(AARCH64_TRIPLE))?
            .arg("--target-dir")
            .arg(&target_dir),
        "so",
    )?;
    Ok(library)
}

/// `name/` in cargo's target folder, for a build that runs beside the others.
fn separate_target_dir(name: &str) -> Result<PathBuf> {
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
        .join(name);
    std::fs::create_dir_all(&target_dir).map_err(|e| format!("{}: {e}", target_dir.display()))?;
    Ok(target_dir)
}

/// PATH with `first` in front (zig comes from the venv).
fn path_with(first: &Path) -> Result<std::ffi::OsString> {
    std::env::join_paths(
        std::iter::once(first.to_path_buf()).chain(std::env::split_paths(
            &std::env::var_os("PATH").unwrap_or_default(),
        )),
    )
    .map_err(|e| e.to_string())
}

/// The glibc the packaged library is linked against: old enough for RHEL 7 and Ubuntu 14.04
/// and everything since. A build on the developer's own Debian would need glibc ≥ 2.34.
const GLIBC_BASELINE: &str = "2.17";
const X86_64_LINUX_TRIPLE: &str = "x86_64-unknown-linux-gnu";

/// cargo-zigbuild and zig, both from .venv (scripts/requirements/build.txt); returns the tool
/// and the folder to put in front of PATH so that it finds zig.
fn zigbuild() -> Result<(PathBuf, PathBuf)> {
    crate::python::venv(&[
        crate::python::Packages::Demo,
        crate::python::Packages::Build,
    ])?;
    let bin = crate::python::bin();
    Ok((bin.join("cargo-zigbuild"), bin))
}

/// A Linux target for glibc GLIBC_BASELINE (cargo-zigbuild's `triple.version` form).
fn glibc_target(triple: &str) -> String {
    format!("{triple}.{GLIBC_BASELINE}")
}

/// `cargo zigbuild --release --lib --package brake-contact --target TARGET`, to be completed.
fn zigbuild_command(target: &str) -> Result<std::process::Command> {
    let (tool, venv_bin) = zigbuild()?;
    let mut cmd = std::process::Command::new(tool);
    cmd.current_dir(root())
        .env("PATH", path_with(&venv_bin)?)
        .args([
            "zigbuild",
            "--release",
            "--lib",
            "--package",
            "brake-contact",
            "--target",
            target,
        ]);
    Ok(cmd)
}

/// The packaged library, reading the cdylib path and the build script's OUT_DIR from cargo's
/// JSON messages.
fn build() -> Result<(PathBuf, PathBuf)> {
    built(
        &mut zigbuild_command(&glibc_target(X86_64_LINUX_TRIPLE))?,
        "so",
    )
}

/// Runs a cargo build of the library (`cargo build` or `cargo zigbuild`, to be completed with
/// the message format) and returns what [`artifacts`] finds in its messages.
fn built(build: &mut std::process::Command, extension: &str) -> Result<(PathBuf, PathBuf)> {
    let shown = format!("{build:?}");
    let output = build
        .arg("--message-format=json-render-diagnostics")
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot start {shown}: {e}"))?;
    if !output.status.success() {
        return Err(format!("{shown} failed with {}", output.status));
    }
    artifacts(&output.stdout, extension)
}

/// The library (the artifact with this extension) and the build script's OUT_DIR, from
/// cargo's JSON messages.
fn artifacts(messages: &[u8], extension: &str) -> Result<(PathBuf, PathBuf)> {
    let mut library = None;
    let mut out_dir = None;
    for line in String::from_utf8_lossy(messages).lines() {
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(line) else {
            continue;
        };
        let is_ours = msg["package_id"]
            .as_str()
            .is_some_and(|p| p.contains("brake-contact"));
        match msg["reason"].as_str() {
            Some("build-script-executed") if is_ours => {
                out_dir = msg["out_dir"].as_str().map(PathBuf::from);
            }
            Some("compiler-artifact") if is_ours => {
                if let Some(files) = msg["filenames"].as_array() {
                    library = files
                        .iter()
                        .filter_map(|f| f.as_str())
                        .find(|f| f.ends_with(&format!(".{extension}")))
                        .map(PathBuf::from)
                        .or(library);
                }
            }
            _ => {}
        }
    }
    Ok((
        library.ok_or("cargo reported no cdylib")?,
        out_dir.ok_or("cargo reported no build-script output directory")?,
    ))
}

/// What goes into the archive, each from its file.
struct Archive<'a> {
    description: &'a Path,
    /// (path in the archive, file) of each platform's library.
    binaries: &'a [(String, PathBuf)],
    resources: &'a Path,
    index: &'a Path,
    icon: &'a Path,
}

fn write_zip(path: &Path, archive: &Archive) -> Result {
    let Archive {
        description,
        binaries,
        resources,
        index,
        icon,
    } = *archive;
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, source: &Path| -> Result {
        let bytes = std::fs::read(source).map_err(|e| format!("{}: {e}", source.display()))?;
        zip.start_file(name, options).map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())
    };
    add("modelDescription.xml", description)?;
    add("model.png", icon)?;
    add("documentation/index.html", index)?;
    for (name, library) in binaries {
        add(name, library)?;
    }
    if resources.is_dir() {
        let mut entries: Vec<_> = std::fs::read_dir(resources)
            .map_err(|e| e.to_string())?
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .collect();
        entries.sort();
        for entry in entries.iter().filter(|p| p.is_file()) {
            let name = entry
                .file_name()
                .and_then(|n| n.to_str())
                .ok_or("non-UTF-8 resource name")?;
            add(&format!("resources/{name}"), entry)?;
        }
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}
