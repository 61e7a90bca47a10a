//! The platforms an FMU carries a binary for, and how each is built: the host's with plain
//! `cargo build`, the others through `tools/cross.sh` (their linker, their std, `-Zbuild-std`
//! where rustup has no std for them), which `tools/toolchains.sh` equips.

use crate::workspace_root;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One platform: its Rust target and its names in the FMI standards.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The Rust target triple.
    pub target: &'static str,
    /// The folder under `binaries/` in an FMI 2.0 FMU (FMI 2.0 has no name for 64-bit ARM Linux).
    pub fmi2: Option<&'static str>,
    /// The folder under `binaries/` in an FMI 3.0 FMU (`<arch>-<os>`).
    pub fmi3: &'static str,
    windows: bool,
}

pub const PLATFORMS: [Platform; 3] = [
    Platform {
        target: "x86_64-unknown-linux-gnu",
        fmi2: Some("linux64"),
        fmi3: "x86_64-linux",
        windows: false,
    },
    Platform {
        target: "x86_64-pc-windows-gnu",
        fmi2: Some("win64"),
        fmi3: "x86_64-windows",
        windows: true,
    },
    Platform {
        target: "aarch64-unknown-linux-gnu",
        fmi2: None,
        fmi3: "aarch64-linux",
        windows: false,
    },
];

impl Platform {
    /// The folder of this platform's binary in an FMU of FMI `version`, if that version names it.
    pub fn folder(&self, version: u8) -> Option<&'static str> {
        match version {
            3 => Some(self.fmi3),
            _ => self.fmi2,
        }
    }

    /// The file cargo writes for the cdylib `crate_name` (e.g. `plant_fmi2`).
    pub fn cargo_library(&self, crate_name: &str) -> String {
        if self.windows {
            format!("{crate_name}.dll")
        } else {
            format!("lib{crate_name}.so")
        }
    }

    /// The file name of the binary in the FMU: `<modelIdentifier>.dll` or `.so`.
    pub fn fmu_library(&self, model_identifier: &str) -> String {
        let extension = if self.windows { "dll" } else { "so" };
        format!("{model_identifier}.{extension}")
    }

    /// The names of this platform, for messages: `win64, x86_64-windows`.
    pub fn names(&self) -> String {
        match self.fmi2 {
            Some(fmi2) => format!("{fmi2}, {}", self.fmi3),
            None => self.fmi3.to_string(),
        }
    }

    /// Where cargo puts this platform's libraries of `profile` (`fmu` or `debug`): the host's in
    /// target/PROFILE, the others' in target/TRIPLE/PROFILE.
    pub fn libraries(&self, target_dir: &Path, profile: &str) -> PathBuf {
        if self == host() {
            target_dir.join(profile)
        } else {
            target_dir.join(self.target).join(profile)
        }
    }

    /// The command that runs cargo SUBCOMMAND for this platform: cargo itself on the host,
    /// `tools/cross.sh cargo TRIPLE` for the others.
    pub fn cargo(&self, subcommand: &str) -> Command {
        if self == host() {
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
            let mut cmd = Command::new(cargo);
            cmd.arg(subcommand);
            cmd
        } else {
            let mut cmd = Command::new("bash");
            cmd.arg(workspace_root().join("tools/cross.sh")).args([
                "cargo",
                self.target,
                subcommand,
            ]);
            cmd
        }
    }

    /// Why this platform cannot be built here, or None when it can (`tools/cross.sh check`).
    pub fn missing(&self) -> Option<String> {
        if self == host() {
            return None;
        }
        let out = Command::new("bash")
            .arg(workspace_root().join("tools/cross.sh"))
            .args(["check", self.target])
            .output();
        match out {
            Ok(o) if o.status.success() => None,
            Ok(o) => Some(String::from_utf8_lossy(&o.stdout).trim().to_string()),
            Err(e) => Some(format!("cannot run bash tools/cross.sh: {e}")),
        }
    }
}

/// The platform this program was built for: the one plain `cargo build` builds.
pub fn host() -> &'static Platform {
    let target = if cfg!(all(target_arch = "x86_64", target_os = "windows")) {
        "x86_64-pc-windows-gnu"
    } else if cfg!(all(target_arch = "aarch64", target_os = "linux")) {
        "aarch64-unknown-linux-gnu"
    } else {
        "x86_64-unknown-linux-gnu"
    };
    PLATFORMS
        .iter()
        .find(|p| p.target == target)
        .expect("the host is in the table")
}

/// The one line that says which platforms were left out and why (None when none was).
/// `note` is what tools/toolchains.sh said it could not install, if anything.
pub fn left_out_line(left_out: &[(&Platform, String)], note: Option<&str>) -> Option<String> {
    if left_out.is_empty() {
        return None;
    }
    let what: Vec<String> = left_out
        .iter()
        .map(|(p, why)| format!("{} ({why})", p.names()))
        .collect();
    let note = note
        .map(str::trim)
        .filter(|n| !n.is_empty())
        .map(|n| format!("; {n}"))
        .unwrap_or_default();
    Some(format!(
        "fmu-pack: left out {}: the FMUs carry {} only{note}",
        what.join(", "),
        host().names()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_standards_names_and_file_names() {
        let [linux, windows, arm] = &PLATFORMS;
        assert_eq!(
            (linux.folder(2), linux.folder(3)),
            (Some("linux64"), Some("x86_64-linux"))
        );
        assert_eq!(
            (windows.folder(2), windows.folder(3)),
            (Some("win64"), Some("x86_64-windows"))
        );
        assert_eq!(
            (arm.folder(2), arm.folder(3)),
            (None, Some("aarch64-linux"))
        );
        assert_eq!(windows.cargo_library("plant_fmi2"), "plant_fmi2.dll");
        assert_eq!(arm.cargo_library("plant_fmi2"), "libplant_fmi2.so");
        assert_eq!(
            windows.fmu_library("FlexibleJointPlant"),
            "FlexibleJointPlant.dll"
        );
        assert_eq!(
            linux.fmu_library("FlexibleJointPlant"),
            "FlexibleJointPlant.so"
        );
    }

    #[test]
    fn where_cargo_puts_the_libraries() {
        let target = Path::new("t");
        assert_eq!(host().libraries(target, "fmu"), target.join("fmu"));
        let other = PLATFORMS.iter().find(|p| *p != host()).unwrap();
        assert_eq!(
            other.libraries(target, "debug"),
            target.join(other.target).join("debug")
        );
    }

    #[test]
    fn one_line_names_every_platform_left_out_and_why() {
        assert_eq!(left_out_line(&[], Some("ignored")), None);
        let others: Vec<_> = PLATFORMS.iter().filter(|p| *p != host()).collect();
        let line = left_out_line(
            &[(others[0], "no gcc".into()), (others[1], "no std".into())],
            Some("toolchains: apt-get needs root\n"),
        )
        .unwrap();
        assert!(!line.contains('\n'), "{line}");
        assert!(
            line.contains(&format!("{} (no gcc)", others[0].names())),
            "{line}"
        );
        assert!(
            line.contains(&format!("{} (no std)", others[1].names())),
            "{line}"
        );
        assert!(line.ends_with("; toolchains: apt-get needs root"), "{line}");
    }
}
