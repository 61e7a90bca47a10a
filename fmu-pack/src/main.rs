//! fmu-pack: builds each FMU's cdylib and packs one `.fmu` per model and FMI version (the plant
//! Model Exchange and Co-Simulation, the controller Co-Simulation).
//!
//! ```text
//! cargo run --release -p fmu-pack [-- --out DIR] [--debug] [--skip-build]
//! ```

mod docs;
mod header;
mod package;

use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md;

/// One FMU: its model description and the crate that builds its library.
pub(crate) struct Fmu {
    description: &'static ModelDescription,
    /// The cargo package of its cdylib, and the library's file name in target/.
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
        library: "libplant_fmi2.so",
        bench_only: false,
        version: 2,
    },
    Fmu {
        description: &md::flexible_joint_controller::DESCRIPTION,
        package: "controller-fmi2",
        library: "libcontroller_fmi2.so",
        bench_only: false,
        version: 2,
    },
    Fmu {
        description: &md::pass_through::DESCRIPTION,
        package: "pass-through-fmu",
        library: "libpass_through_fmu.so",
        bench_only: true,
        version: 2,
    },
    Fmu {
        description: &md::flexible_joint_plant::DESCRIPTION,
        package: "plant-fmi3",
        library: "libplant_fmi3.so",
        bench_only: false,
        version: 3,
    },
    Fmu {
        description: &md::flexible_joint_controller::DESCRIPTION,
        package: "controller-fmi3",
        library: "libcontroller_fmi3.so",
        bench_only: false,
        version: 3,
    },
];

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str = "\
fmu-pack: build the flexible-joint libraries and pack their FMI 2.0 and FMI 3.0 FMUs

Usage: cargo run --release -p fmu-pack -- [OPTIONS]

Options:
  --out DIR      where to write the .fmu files and include/ (default: dist/ in the repository)
  --debug        pack the debug builds of the libraries instead of the `fmu` profile's
                 (the release build without debug information)
  --skip-build   do not run cargo build; pack the library already in target/
  --write-sources  rewrite what the declarations of modelDescription/ give in the sources (the
                 README's variable tables, docs/units.md,
                 parameters/controller/paper-literal.ssv) and stop
  -h, --help     print this help

Writes:
  DIR/<modelIdentifier>.fmu      FMI 2.0, for FlexibleJointPlant and FlexibleJointController:
                                 modelDescription.xml at the root, binaries/linux64/<modelIdentifier>.so,
                                 documentation/
  DIR/fmi3/<modelIdentifier>.fmu the same models in FMI 3.0: binaries/x86_64-linux/<modelIdentifier>.so
  DIR/bench/PassThrough.fmu      a trivial model from the same FMI layer, for measuring masters
  DIR/FlexibleJointLoop.ssp      the closed loop as an SSP 1.0 package (the FMI 2.0 FMUs, connections,
                                 parameters)
  DIR/include/flexible_joint_fmi2.h, flexible_joint_fmi3.h
                                 the C headers of the exported FMI APIs (cbindgen)

Environment: CARGO (the cargo to build with; default `cargo`), CARGO_TARGET_DIR.";

struct Options {
    out: PathBuf,
    release: bool,
    build: bool,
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

/// Builds the cdylib of every FMU, in the `fmu` profile (the release build without debug
/// information) or, with `--debug`, the dev profile.
fn build_libraries(release: bool) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(workspace_root()).args(["build", "--lib"]);
    for fmu in &FMUS {
        cmd.args(["-p", fmu.package]);
    }
    if release {
        cmd.args(["--profile", "fmu"]);
    }
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run '{cargo}' (is the Rust toolchain installed?): {e}"))?;
    if !status.success() {
        return Err(format!("cargo build failed ({status})"));
    }
    Ok(())
}

fn run(opts: &Options) -> Result<(), String> {
    if opts.write_sources {
        for (path, text) in docs::sources()? {
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
        return Ok(());
    }
    if opts.build {
        build_libraries(opts.release)?;
    }
    let libraries = target_dir().join(if opts.release { "fmu" } else { "debug" });
    std::fs::create_dir_all(&opts.out)
        .map_err(|e| format!("cannot create {}: {e}", opts.out.display()))?;
    let headers = [
        header::write_header(&opts.out, 2)?,
        header::write_header(&opts.out, 3)?,
    ];
    for fmu in package::pack(&opts.out, &libraries)? {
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
