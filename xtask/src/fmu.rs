//! Builds the cdylib in release mode and zips it with its description into an .fmu.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Stdio;

use crate::{root, Result};

use brake_contact::fmi::description::MODEL_IDENTIFIER;

/// Builds both platforms' libraries and packages target/fmu/BrakeContact.fmu: the
/// distributable unit.
pub fn package() -> Result<PathBuf> {
    let linux = build_linux()?;
    let windows = build_windows(&linux.library)?;
    let fmu = pack_distributable(&linux, &windows)?;
    pack_fmi3_distributable(&linux, &windows)?;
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
        &linux.out_dir.join("modelDescription.xml"),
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

/// target/fmu/BrakeContact.fmu from both platforms' libraries.
pub fn pack_distributable(linux: &LinuxLibrary, windows_library: &Path) -> Result<PathBuf> {
    pack(
        &linux.out_dir.join("modelDescription.xml"),
        &[
            (
                format!("binaries/linux64/{MODEL_IDENTIFIER}.so"),
                linux.library.clone(),
            ),
            (
                format!("binaries/win64/{MODEL_IDENTIFIER}.dll"),
                windows_library.to_path_buf(),
            ),
        ],
        MODEL_IDENTIFIER,
    )
}

/// target/fmu/BrakeContact-fmi3.fmu from the libraries of the FMI 2.0 unit.
pub fn pack_fmi3_distributable(linux: &LinuxLibrary, windows_library: &Path) -> Result<PathBuf> {
    pack_fmi3(&[
        ("x86_64-linux", &linux.library),
        ("x86_64-windows", windows_library),
    ])
}

/// target/fmu/BrakeContact-fmi3.fmu: the FMI 3.0 unit, with the library of each (FMI 3.0
/// platform tuple, library) in binaries/<tuple>/, the FMI 3.0 description the library crate
/// generates ([`brake_contact::fmi::description::fmi3::MODEL_DESCRIPTION`]), and the FMI 2.0
/// unit's icon, presets and page, which says which standard the archive is for.
pub fn pack_fmi3(binaries: &[(&str, &Path)]) -> Result<PathBuf> {
    use brake_contact::fmi::description::{fmi3, MODEL_DESCRIPTION};
    let target = root().join("target").join("fmu").join("fmi3");
    std::fs::create_dir_all(&target).map_err(|e| format!("{}: {e}", target.display()))?;
    let write = |name: &str, text: &str| -> Result<PathBuf> {
        let path = target.join(name);
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(path)
    };
    let description = write("modelDescription.xml", fmi3::MODEL_DESCRIPTION)?;
    let tuples: Vec<&str> = binaries.iter().map(|(tuple, _)| *tuple).collect();
    let page = crate::docs::index_html(MODEL_DESCRIPTION, &tuples)?;
    let standard = "FMI 2.0 Co-Simulation.";
    if !page.contains(standard) {
        return Err(format!(
            "the page names no {standard:?} to make the FMI 3.0 one's"
        ));
    }
    let page = page.replacen(
        standard,
        "FMI 3.0 Co-Simulation, from the description of the FMI 2.0 unit BrakeContact.fmu: the same variables, but each contact.* profile is one Float64 array of 41 values (value reference of its element 1), and time is declared (value reference 0).",
        1,
    );
    let index = write("index.html", &page)?;
    let icon = target.join("model.png");
    crate::docs::model_png(&icon)?;
    let resources = target.join("resources");
    if resources.exists() {
        std::fs::remove_dir_all(&resources).map_err(|e| format!("{}: {e}", resources.display()))?;
    }
    crate::fit::write_presets(&resources)?;
    let mut libraries = Vec::new();
    for (tuple, library) in binaries {
        let extension = match tuple.rsplit('-').next() {
            Some("linux") => "so",
            Some("windows") => "dll",
            Some("darwin") => "dylib",
            _ => return Err(format!("{tuple} is no FMI 3.0 platform tuple")),
        };
        let name = format!("binaries/{tuple}/{MODEL_IDENTIFIER}.{extension}");
        libraries.push((name, library.to_path_buf()));
    }
    let fmu = root()
        .join("target")
        .join("fmu")
        .join(format!("{MODEL_IDENTIFIER}-fmi3.fmu"));
    write_archive(
        &fmu,
        &Archive {
            description: &description,
            binaries: &libraries,
            resources: &resources,
            index: &index,
            icon: &icon,
        },
    )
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
        &out_dir.join("modelDescription.xml"),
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

/// Packages `binaries` (path in the archive, file) with the description, the documentation,
/// the icon and the presets into target/fmu/<file_stem>.fmu; returns its path.
fn pack(description: &Path, binaries: &[(String, PathBuf)], file_stem: &str) -> Result<PathBuf> {
    pack_into(
        &root().join("target").join("fmu"),
        description,
        binaries,
        file_stem,
    )
}

/// [`pack`] into `target` (with its working files: the page, the icon, the presets).
fn pack_into(
    target: &Path,
    description: &Path,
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
    let xml = std::fs::read_to_string(description)
        .map_err(|e| format!("{}: {e}", description.display()))?;
    let platforms: Vec<&str> = binaries
        .iter()
        .filter_map(|(name, _)| name.split('/').nth(1))
        .collect();
    std::fs::write(&index, crate::docs::index_html(&xml, &platforms)?)
        .map_err(|e| format!("{}: {e}", index.display()))?;
    let icon = target.join("model.png");
    crate::docs::model_png(&icon)?;
    write_archive(
        &fmu,
        &Archive {
            description,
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

/// The test-only build with `--features panic-probe`, linked exactly like the packaged one
/// (so that its unwinding is the packaged library's), copied to target/panic-probe/. It
/// shares the packaged build's target folder, and so its compiled dependencies; cargo puts
/// the packaged library back in place at the next `package()`.
pub fn panic_probe_library() -> Result<PathBuf> {
    let (built, _) = built(
        zigbuild_command(&linux_target())?.args(["--features", "panic-probe"]),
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

/// Adds the Rust standard library for a target when rustup does not have it yet.
fn ensure_rust_target(triple: &str) -> Result {
    let installed = std::process::Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map_err(|e| format!("cannot run rustup: {e}"))?;
    if String::from_utf8_lossy(&installed.stdout)
        .lines()
        .any(|l| l.trim() == triple)
    {
        return Ok(());
    }
    crate::run(std::process::Command::new("rustup").args(["target", "add", triple]))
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
    ensure_rust_target(WINDOWS_TRIPLE)?;
    let exports = exported_symbols(linux_library)?;
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
        .join("windows");
    std::fs::create_dir_all(&target_dir).map_err(|e| format!("{}: {e}", target_dir.display()))?;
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
const HOST_TRIPLE: &str = "x86_64-unknown-linux-gnu";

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

/// The Linux target, for glibc GLIBC_BASELINE (cargo-zigbuild's `triple.version` form).
fn linux_target() -> String {
    format!("{HOST_TRIPLE}.{GLIBC_BASELINE}")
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
    built(&mut zigbuild_command(&linux_target())?, "so")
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
