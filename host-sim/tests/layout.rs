//! `host-sim/README.md`'s layout table against the folders: every module file and folder of
//! `src/` (and every file of `src/experiment/`, the typed layer) has a row, and every path a row
//! names exists, so a moved, added or deleted file fails here until the table says so.

#![allow(clippy::expect_used)] // a failing test is meant to panic

use std::path::Path;

/// The first column of the layout table: every backticked name, split at the commas.
fn table_names(readme: &str) -> Vec<String> {
    readme
        .lines()
        .skip_while(|l| !l.starts_with("## Layout"))
        .skip(1)
        .take_while(|l| !l.starts_with("## "))
        .filter(|l| l.starts_with("| `"))
        .filter_map(|l| l.split('|').nth(1))
        .flat_map(|cell| {
            cell.split(',')
                .map(|n| n.trim().trim_matches('`').to_owned())
                .collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn the_layout_table_names_every_module_and_nothing_else() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).expect("README.md");
    let names = table_names(&readme);
    assert!(names.len() > 20, "layout table rows: {names:?}");
    let src = root.join("src");
    for name in &names {
        let path = src.join(name.trim_end_matches("*.rs"));
        assert!(
            path.exists(),
            "the layout table names `{name}`, which is not in src/"
        );
    }
    let covered = |entry: &str| {
        names.iter().any(|n| {
            n == entry || n.trim_end_matches('/') == entry || n.strip_suffix("*.rs") == Some(entry)
        })
    };
    let listing = |dir: &Path| -> Vec<(String, bool)> {
        let mut v: Vec<(String, bool)> = std::fs::read_dir(dir)
            .expect("src/ lists")
            .map(|e| {
                let e = e.expect("entry");
                (
                    e.file_name().to_string_lossy().into_owned(),
                    e.path().is_dir(),
                )
            })
            .collect();
        v.sort();
        v
    };
    for (name, is_dir) in listing(&src) {
        if name == "lib.rs" {
            continue; // the crate root, described by the table as a whole
        }
        let entry = if is_dir {
            format!("{name}/")
        } else {
            name.clone()
        };
        assert!(
            covered(&entry) || (is_dir && names.iter().any(|n| n.starts_with(&entry))),
            "src/{entry} has no row in host-sim/README.md's layout table"
        );
    }
    for (name, _) in listing(&src.join("experiment")) {
        if name == "mod.rs" {
            continue;
        }
        assert!(
            covered(&format!("experiment/{name}")),
            "src/experiment/{name} has no row in host-sim/README.md's layout table"
        );
    }
}
