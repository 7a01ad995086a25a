//! Reads criterion's own estimates back (`<criterion home>/<group>/<function>/<value>/new/
//! estimates.json`), so a bench can publish a CSV and a plot of exactly the figures criterion
//! printed. The criterion home is found the way criterion finds it: `$CRITERION_HOME`, else
//! `$CARGO_TARGET_DIR/criterion`, else the target directory `cargo metadata` reports, else
//! `target/criterion`.

use std::path::PathBuf;
use std::process::Command;

/// criterion's output directory (see the module docs).
pub fn criterion_home() -> PathBuf {
    if let Some(home) = std::env::var_os("CRITERION_HOME") {
        return PathBuf::from(home);
    }
    if let Some(target) = std::env::var_os("CARGO_TARGET_DIR") {
        return PathBuf::from(target).join("criterion");
    }
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let metadata = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .output()
        .ok()
        .and_then(|o| serde_json::from_slice::<serde_json::Value>(&o.stdout).ok());
    match metadata
        .as_ref()
        .and_then(|m| m.get("target_directory"))
        .and_then(|t| t.as_str())
    {
        Some(t) => PathBuf::from(t).join("criterion"),
        None => PathBuf::from("target/criterion"),
    }
}

/// A median with its 95 % confidence interval, ns per iteration.
#[derive(Debug, Clone, Copy)]
pub struct Median {
    /// Point estimate, ns.
    pub ns: f64,
    /// Lower bound of the 95 % interval, ns.
    pub lo: f64,
    /// Upper bound of the 95 % interval, ns.
    pub hi: f64,
}

/// The median estimate of `group/function/value`, if criterion has measured it.
pub fn median(group: &str, function: &str, value: &str) -> Option<Median> {
    let path = criterion_home()
        .join(group)
        .join(function)
        .join(value)
        .join("new")
        .join("estimates.json");
    let text = std::fs::read_to_string(path).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    let m = v.get("median")?;
    let ci = m.get("confidence_interval")?;
    Some(Median {
        ns: m.get("point_estimate")?.as_f64()?,
        lo: ci.get("lower_bound")?.as_f64()?,
        hi: ci.get("upper_bound")?.as_f64()?,
    })
}
