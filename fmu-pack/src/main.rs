//! fmu-pack: builds each FMU's cdylib for every platform it can build here and packs one `.fmu`
//! per model and FMI version (the plant Model Exchange and Co-Simulation, the controller
//! Co-Simulation), with a binary per platform.
//!
//! ```text
//! cargo run --release -p fmu-pack [-- --out DIR] [--debug] [--skip-build] [--host-only]
//! ```

mod docs;
mod header;
mod package;
mod platforms;

use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md;

/// One FMU: its model description and the crate that builds its library.
pub(crate) struct Fmu {
    description: &'static ModelDescription,
    /// The cargo package of its cdylib, and the library's crate name (`lib<name>.so`,
    /// `<name>.dll` in target/).
    package: &'static str,
    library: &'static str,
    /// A model for measurements only (it goes into `dist/bench/`).
    bench_only: bool,
    /// The FMI version of the library: 2 (`dist/`) or 3 (`dist/fmi3/`).
    version: u8,
}

pub(crate) const FMUS: [Fmu; 5] = [
    Fmu {
        description: &md::flexible_joint_plant::DESCRIPTION,
        package: "plant-fmi2",
        library: "plant_fmi2",
        bench_only: false,
        version: 2,
    },
    Fmu {
        description: &md::flexible_joint_controller::DESCRIPTION,
        package: "controller-fmi2",
        library: "controller_fmi2",
        bench_only: false,
        version: 2,
    },
    Fmu {
        description: &md::pass_through::DESCRIPTION,
        package: "pass-through-fmu",
        library: "pass_through_fmu",
        bench_only: true,
        version: 2,
    },
    Fmu {
        description: &md::flexible_joint_plant::DESCRIPTION,
        package: "plant-fmi3",
        library: "plant_fmi3",
        bench_only: false,
        version: 3,
    },
    Fmu {
        description: &md::flexible_joint_controller::DESCRIPTION,
        package: "controller-fmi3",
        library: "controller_fmi3",
        bench_only: false,
        version: 3,
    },
];

use platforms::{Platform, PLATFORMS};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "\
fmu-pack: build the flexible-joint libraries and pack their FMI 2.0 and FMI 3.0 FMUs

Usage: cargo run --release -p fmu-pack -- [OPTIONS]

Options:
  --out DIR      where to write the .fmu files and include/ (default: dist/ in the repository)
  --debug        pack the debug builds of the libraries instead of the `fmu` profile's
                 (the release build without debug information)
  --skip-build   do not run cargo build; pack the libraries already in target/ (the host's, and
                 every other platform's that is there)
  --host-only    build and pack the host's platform only (x86_64 Linux: linux64, x86_64-linux)
  --write-sources  rewrite what the declarations of modelDescription/ give in the sources (the
                 README's variable tables, docs/units.md,
                 parameters/controller/paper-literal.ssv) and stop
  -h, --help     print this help

Platforms: the host's with cargo, and Windows x86_64 (x86_64-pc-windows-gnu) and Linux aarch64
(aarch64-unknown-linux-gnu) through tools/cross.sh where their toolchains are installed
(tools/toolchains.sh installs them); a platform that cannot be built is left out, and one line
says which and why.

Writes:
  DIR/<modelIdentifier>.fmu      FMI 2.0, for FlexibleJointPlant and FlexibleJointController:
                                 modelDescription.xml at the root, binaries/linux64/<modelIdentifier>.so,
                                 binaries/win64/<modelIdentifier>.dll, documentation/
  DIR/fmi3/<modelIdentifier>.fmu the same models in FMI 3.0: binaries/x86_64-linux/<modelIdentifier>.so,
                                 binaries/aarch64-linux/<modelIdentifier>.so,
                                 binaries/x86_64-windows/<modelIdentifier>.dll
  DIR/bench/PassThrough.fmu      a trivial model from the same FMI layer, for measuring masters
  DIR/FlexibleJointLoop.ssp      the closed loop as an SSP 1.0 package (the FMI 2.0 FMUs, connections,
                                 parameters)
  DIR/include/flexible_joint_fmi2.h, flexible_joint_fmi3.h
                                 the C headers of the exported FMI APIs (cbindgen)

Environment: CARGO (the cargo to build with; default `cargo`), CARGO_TARGET_DIR,
FMU_PACK_TOOLCHAINS_NOTE (what tools/toolchains.sh could not install, for the line on the
platforms left out).";

struct Options {
    out: PathBuf,
    release: bool,
    build: bool,
    /// Build and pack the host's platform only.
    host_only: bool,
    /// Rewrite the generated sources and stop.
    write_sources: bool,
}

pub(crate) fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-pack sits in the workspace")
        .to_path_buf()
}

fn parse_args() -> Result<Option<Options>, String> {
    let mut opts = Options {
        out: workspace_root().join("dist"),
        release: true,
        build: true,
        host_only: false,
        write_sources: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "-h" | "--help" => return Ok(None),
            "--out" => {
                opts.out = PathBuf::from(args.next().ok_or("--out needs a directory")?);
            }
            "--debug" => opts.release = false,
            "--skip-build" => opts.build = false,
            "--host-only" => opts.host_only = true,
            "--write-sources" => opts.write_sources = true,
            other => return Err(format!("unknown option '{other}' (see --help)")),
        }
    }
    Ok(Some(opts))
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target"))
}

/// Builds the cdylib of every FMU for `platform`, in the `fmu` profile (the release build
/// without debug information) or, with `--debug`, the dev profile.
fn build_libraries(platform: &Platform, release: bool) -> Result<(), String> {
    let mut cmd = platform.cargo("build");
    cmd.current_dir(workspace_root()).arg("--lib");
    for fmu in &FMUS {
        cmd.args(["-p", fmu.package]);
    }
    if release {
        cmd.args(["--profile", "fmu"]);
    }
    let program = cmd.get_program().to_string_lossy().into_owned();
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run '{program}' (is the Rust toolchain installed?): {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build for {} failed ({status})",
            platform.target
        ));
    }
    Ok(())
}

/// Builds (unless `--skip-build`) and finds the libraries of every platform: the host's, which
/// must be there, and each other one that can be built here (`--skip-build`: whose libraries
/// are all in target/). Returns the platforms with their library folders, and those left out
/// with the reason.
#[allow(clippy::type_complexity)]
fn libraries(
    opts: &Options,
) -> Result<
    (
        Vec<(&'static Platform, PathBuf)>,
        Vec<(&'static Platform, String)>,
    ),
    String,
> {
    let profile = if opts.release { "fmu" } else { "debug" };
    let (mut built, mut left_out) = (Vec::new(), Vec::new());
    let host = platforms::host();
    for platform in std::iter::once(host).chain(PLATFORMS.iter().filter(|p| *p != host)) {
        if opts.host_only && platform != host {
            continue;
        }
        let dir = platform.libraries(&target_dir(), profile);
        if opts.build {
            if let Some(why) = platform.missing() {
                left_out.push((platform, why));
                continue;
            }
            build_libraries(platform, opts.release)?;
        } else if platform != host {
            let absent = FMUS
                .iter()
                .map(|f| dir.join(platform.cargo_library(f.library)))
                .find(|f| !f.is_file());
            if let Some(absent) = absent {
                left_out.push((
                    platform,
                    format!("--skip-build and no {}", absent.display()),
                ));
                continue;
            }
        }
        built.push((platform, dir));
    }
    Ok((built, left_out))
}

fn run(opts: &Options) -> Result<(), String> {
    if opts.write_sources {
        for (path, text) in docs::sources()? {
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
        return Ok(());
    }
    let (built, left_out) = libraries(opts)?;
    let note = std::env::var("FMU_PACK_TOOLCHAINS_NOTE").ok();
    if let Some(line) = platforms::left_out_line(&left_out, note.as_deref()) {
        println!("{line}");
    }
    std::fs::create_dir_all(&opts.out)
        .map_err(|e| format!("cannot create {}: {e}", opts.out.display()))?;
    let headers = [
        header::write_header(&opts.out, 2)?,
        header::write_header(&opts.out, 3)?,
    ];
    for fmu in package::pack(&opts.out, &built)? {
        println!("wrote {}", fmu.display());
    }
    println!("wrote {}", package::pack_ssp(&opts.out)?.display());
    for header in headers {
        println!("wrote {}", header.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match parse_args() {
        Ok(None) => {
            println!("{USAGE}");
            ExitCode::SUCCESS
        }
        Ok(Some(opts)) => match run(&opts) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("fmu-pack: error: {e}");
                ExitCode::FAILURE
            }
        },
        Err(e) => {
            eprintln!("fmu-pack: error: {e}");
            ExitCode::from(2)
        }
    }
}
