//! The model crate's layers (`shared/src/lib.rs`): each top-level folder may use only itself and
//! the folders below it. This reads every `crate::` and `super::` path in `shared/src` (comments
//! aside) and fails on an edge from a lower layer to a higher one, naming the file and line.

use std::path::{Path, PathBuf};

/// Bottom to top, as `lib.rs` lists them.
const LAYERS: [&str; 11] = [
    "base",
    "vessel",
    "environment",
    "thrust",
    "estimates",
    "control",
    "allocation",
    "plant",
    "simulation",
    "capability",
    "work",
];

fn rank(layer: &str) -> Option<usize> {
    LAYERS.iter().position(|l| *l == layer)
}

/// An upward edge: where, from which layer, to which.
#[derive(Debug, PartialEq)]
struct Violation {
    line: usize,
    from: String,
    to: String,
}

/// The code of a line without its comment (`//` outside a string literal; the character
/// literal `'"'` opens no string).
fn code_of(line: &str) -> &str {
    let mut in_string = false;
    let mut previous = ' ';
    for (i, c) in line.char_indices() {
        let char_literal = !in_string && previous == '\'' && line[i + 1..].starts_with('\'');
        match c {
            '"' if previous != '\\' && !char_literal => in_string = !in_string,
            '/' if !in_string && previous == '/' => return &line[..i - 1],
            _ => {}
        }
        previous = c;
    }
    line
}

/// The top-level modules a line's paths name, given the module path of its file (`["plant",
/// "hull"]` for `plant/hull.rs`; `["plant"]` for `plant/mod.rs`).
fn targets(code: &str, module: &[String]) -> Vec<String> {
    let mut found = vec![];
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    for (at, _) in code.match_indices("crate::") {
        // a path such as `dpcap_crate::x` is not this crate
        let before = code[..at].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
            continue;
        }
        let rest = &code[at + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let group = group.split('}').next().unwrap_or("");
            found.extend(group.split(',').map(|item| ident(item.trim())));
        } else {
            found.push(ident(rest));
        }
    }
    for (at, _) in code.match_indices("super::") {
        let before = code[..at].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
            continue;
        }
        let mut rest = &code[at..];
        let mut depth = 0;
        while let Some(r) = rest.strip_prefix("super::") {
            depth += 1;
            rest = r;
        }
        // `super` of a module k levels deep, `depth` times, leaves module[..k - depth]
        let kept = module.len().saturating_sub(depth);
        found.push(match kept {
            0 => ident(rest),
            _ => module[0].clone(),
        });
    }
    found.retain(|t| !t.is_empty() && t != "self");
    found
}

/// Every upward edge in one file's text.
fn violations(text: &str, module: &[String]) -> Vec<Violation> {
    let Some(from_rank) = module.first().and_then(|m| rank(m)) else {
        return vec![];
    };
    let mut found = vec![];
    for (i, line) in text.lines().enumerate() {
        for to in targets(code_of(line), module) {
            if rank(&to).is_some_and(|r| r > from_rank) {
                found.push(Violation {
                    line: i + 1,
                    from: module[0].clone(),
                    to,
                });
            }
        }
    }
    found
}

fn rust_files(dir: &Path, files: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("shared/src is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            rust_files(&path, files);
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
}

/// The module path of a file under `src`: `plant/hull.rs` is `plant::hull`, `plant/mod.rs` is
/// `plant`, `lib.rs` the root (empty).
fn module_of(relative: &Path) -> Vec<String> {
    let mut parts: Vec<String> = relative
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
        parts.pop();
    }
    parts
}

#[test]
fn no_layer_of_the_model_crate_uses_a_layer_above_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = vec![];
    rust_files(&src, &mut files);
    files.sort();
    let mut report = vec![];
    for file in &files {
        let relative = file.strip_prefix(&src).expect("under src");
        let module = module_of(relative);
        if let Some(top) = module.first() {
            assert!(
                rank(top).is_some(),
                "shared/src/{} is in no layer: add '{top}' to LAYERS here and to lib.rs's list",
                relative.display()
            );
        }
        let text = std::fs::read_to_string(file).expect("a source file is readable");
        for v in violations(&text, &module) {
            report.push(format!(
                "shared/src/{}:{}: {} (layer {}) uses {} (layer {})",
                relative.display(),
                v.line,
                v.from,
                rank(&v.from).unwrap_or(0) + 1,
                v.to,
                rank(&v.to).unwrap_or(0) + 1
            ));
        }
    }
    assert!(
        report.is_empty(),
        "upward edges between the layers:\n{}",
        report.join("\n")
    );
}

#[test]
fn lib_rs_lists_the_layers_bottom_to_top_and_declares_each() {
    let lib = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs"))
        .expect("lib.rs");
    // the crate doc's numbered list, "//! 3. [`environment`]: ..."
    let listed: Vec<&str> = lib
        .lines()
        .filter_map(|l| {
            l.strip_prefix("//! ")?
                .split_once(". [`")?
                .1
                .split_once('`')
        })
        .map(|(name, _)| name)
        .collect();
    assert_eq!(listed, LAYERS, "lib.rs's list of layers");
    let mut declared: Vec<&str> = lib
        .lines()
        .filter_map(|l| l.strip_prefix("pub mod "))
        .map(|l| l.trim_end_matches(';'))
        .collect();
    declared.sort();
    let mut layers = LAYERS.to_vec();
    layers.sort();
    assert_eq!(declared, layers, "lib.rs's modules");
}

#[test]
fn the_check_finds_an_upward_use_and_passes_a_downward_one() {
    let plant = vec!["plant".to_string(), "hull".to_string()];
    let upward = "use crate::base::units::GRAVITY;\nuse crate::simulation::runner::simulate;\n";
    assert_eq!(
        violations(upward, &plant),
        vec![Violation {
            line: 2,
            from: "plant".into(),
            to: "simulation".into()
        }]
    );
    // grouped, inline, and through `super::super` from a nested module
    let grouped = "use crate::{vessel::Vessel, work::items::WorkItem};";
    assert_eq!(violations(grouped, &plant).len(), 1);
    let inline = "    let x = crate::capability::level1::capability::level1(v, &o);";
    assert_eq!(violations(inline, &plant).len(), 1);
    let nested = vec!["plant".into(), "hull".into(), "strips".into()];
    assert!(violations("use super::super::Plant;", &nested).is_empty());
    let root = vec!["plant".to_string()];
    assert_eq!(violations("use super::work::items;", &root).len(), 1);
    // comments and strings are not edges; neither is another crate's `crate::`
    let prose =
        "// see crate::work::sweep\nlet s = \"a // b\"; // crate::work\nuse dpcap_crate::work;";
    assert!(violations(prose, &plant).is_empty());
    // a '"' character literal does not hide the rest of its line
    let quote = "if c == '\"' { s = \"a // b\"; crate::work::items::x() }";
    assert_eq!(violations(quote, &plant).len(), 1);
    assert!(violations("use crate::vessel::Vessel;", &plant).is_empty());
}

/// The model's own tests are the quick inner loop: their build holds no service crate.
#[test]
fn the_model_crate_and_its_tests_depend_on_no_service_crate() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml");
    let out = std::process::Command::new(cargo)
        .args(["tree", "--offline", "--locked", "-e", "normal,dev,build"])
        .args([
            "--prefix",
            "none",
            "--format",
            "{p}",
            "--features",
            "parallel",
            "--manifest-path",
        ])
        .arg(&manifest)
        .output()
        .expect("cargo tree runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let tree = String::from_utf8_lossy(&out.stdout);
    assert!(tree.lines().any(|l| l.starts_with("clarabel ")), "{tree}");
    let service: Vec<&str> = tree
        .lines()
        .filter(|l| {
            ["axum ", "sqlx ", "zenoh ", "tokio "]
                .iter()
                .any(|c| l.starts_with(c))
        })
        .collect();
    assert!(
        service.is_empty(),
        "the model's test build pulls in {service:?}"
    );
}
