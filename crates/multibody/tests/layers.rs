//! The workspace's crates import their modules in layers
//! (`docs/architecture.md`): at every level of the module tree, no module
//! reaches, through its paths (`crate::`, `super::`, `self::`, a child's
//! name; doc links included), a sibling that reaches it back. Checked for
//! `multibody`, `expander` (its library and its command), `mbs` and
//! `outputs`.
//!
//! A reference is lifted to the level where its two ends part: `analysis::rank`
//! naming `analysis::singular` is an edge between those two siblings, and
//! `joint::ball` naming `model::Model` one between `joint` and `model`. A
//! name re-exported by a module (`pub use child::X`, or one glob) counts as
//! the module it comes from, so that `super::AssemblyReport` is an edge to
//! `assemble`. A module's own file and its descendants are one subtree: a
//! child naming its parent's items is no edge.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module path from the crate root (`["analysis", "rank"]`; empty: the root).
type ModPath = Vec<String>;

/// The source files of a crate: module path and text (unit tests left out).
struct Crate {
    files: BTreeMap<ModPath, String>,
}

fn ident(s: &str) -> String {
    s.chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect()
}

/// The text before a file's `#[cfg(test)] mod tests`.
fn without_tests(text: &str) -> &str {
    match text.find("#[cfg(test)]\nmod tests") {
        Some(i) => &text[..i],
        None => text,
    }
}

impl Crate {
    /// From `(path relative to the crate's source root, text)` pairs: `lib.rs`
    /// or `main.rs` the root, `a.rs` or `a/mod.rs` module `a`, `a/b.rs` `a::b`.
    fn from_texts(texts: &[(String, String)]) -> Self {
        let mut files = BTreeMap::new();
        for (path, text) in texts {
            let mut segments: Vec<String> = path
                .trim_end_matches(".rs")
                .split('/')
                .map(String::from)
                .collect();
            if segments.last().is_some_and(|s| s == "mod") {
                segments.pop();
            }
            if segments.len() == 1 && (segments[0] == "lib" || segments[0] == "main") {
                segments.clear();
            }
            files.insert(segments, without_tests(text).to_string());
        }
        Crate { files }
    }

    /// The crate whose root file is `root` (its directory holds the modules),
    /// leaving out `skip` (the commands' own crates under `bin`).
    fn read(root: &Path, skip: &[&str]) -> Self {
        fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
            for entry in std::fs::read_dir(dir).expect("source directory") {
                let path = entry.expect("directory entry").path();
                if path.is_dir() {
                    walk(&path, out);
                } else if path.extension().is_some_and(|e| e == "rs") {
                    out.push(path);
                }
            }
        }
        let dir = root.parent().expect("source directory");
        let mut paths = Vec::new();
        walk(dir, &mut paths);
        let mut texts = Vec::new();
        for path in paths {
            let relative = path
                .strip_prefix(dir)
                .expect("inside")
                .to_string_lossy()
                .replace('\\', "/");
            let top = relative.split('/').next().unwrap_or_default().to_string();
            let is_root = path == root;
            let other_root = !is_root && (relative == "lib.rs" || relative == "main.rs");
            if skip.contains(&top.as_str()) || other_root {
                continue;
            }
            let name = if is_root {
                "lib.rs".to_string()
            } else {
                relative
            };
            let text = std::fs::read_to_string(&path).expect("source file");
            texts.push((name, text));
        }
        Crate::from_texts(&texts)
    }

    fn is_module(&self, path: &[String]) -> bool {
        self.files.contains_key(path)
    }

    fn children(&self, path: &[String]) -> BTreeSet<String> {
        self.files
            .keys()
            .filter(|k| k.len() == path.len() + 1 && k.starts_with(path))
            .map(|k| k[path.len()].clone())
            .collect()
    }

    /// The paths named in the file of module `here`, made absolute.
    fn raw_references(&self, here: &[String]) -> Vec<ModPath> {
        let text = &self.files[here];
        let children = self.children(here);
        let bytes = text.as_bytes();
        let mut found = Vec::new();
        let mut i = 0;
        while i < text.len() {
            let before_ok = i == 0 || {
                let c = bytes[i - 1];
                !(c.is_ascii_alphanumeric() || c == b'_' || c == b':')
            };
            let word = ident(&text[i..]);
            if !before_ok || word.is_empty() {
                i += text[i..].chars().next().map_or(1, char::len_utf8);
                continue;
            }
            let after = &text[i + word.len()..];
            if let Some(rest_after) = after.strip_prefix("::") {
                let base: Option<ModPath> = match word.as_str() {
                    "crate" => Some(Vec::new()),
                    "self" => Some(here.to_vec()),
                    "super" => Some(here[..here.len().saturating_sub(1)].to_vec()),
                    w if children.contains(w) => {
                        let mut p = here.to_vec();
                        p.push(w.to_string());
                        Some(p)
                    }
                    _ => None,
                };
                if let Some(mut base) = base {
                    let mut rest = rest_after;
                    // `super::super::x`
                    if word == "super" {
                        while let Some(r) = rest.strip_prefix("super::") {
                            base.pop();
                            rest = r;
                        }
                    }
                    let mut paths = Vec::new();
                    tree(rest, base, &mut paths);
                    found.extend(paths);
                }
            }
            i += word.len();
        }
        found
    }

    /// The names module `module` re-exports: name -> the absolute path it
    /// comes from; and the sources of its glob re-exports.
    fn reexports(&self, module: &[String]) -> (BTreeMap<String, ModPath>, Vec<ModPath>) {
        let text = &self.files[module];
        let children = self.children(module);
        let mut names = BTreeMap::new();
        let mut globs = Vec::new();
        for statement in text.split(';') {
            // Past the comments and attributes before the statement.
            let mut s = statement.trim_start();
            while s.starts_with("//") || s.starts_with("#[") {
                s = s.find('\n').map_or("", |k| s[k + 1..].trim_start());
            }
            let s = match s.strip_prefix("pub") {
                Some(r) if r.starts_with('(') => r.find(')').map_or("", |k| &r[k + 1..]),
                Some(r) => r,
                None => continue,
            };
            let Some(s) = s.trim_start().strip_prefix("use ") else {
                continue;
            };
            let s = s.trim_start();
            let first = ident(s);
            let base: ModPath = match first.as_str() {
                "crate" => Vec::new(),
                "self" => module.to_vec(),
                "super" => module[..module.len().saturating_sub(1)].to_vec(),
                w if children.contains(w) => {
                    let mut p = module.to_vec();
                    p.push(w.to_string());
                    p
                }
                _ => continue,
            };
            let Some(rest) = s[first.len()..].strip_prefix("::") else {
                continue;
            };
            let mut leaves = Vec::new();
            leaves_of(rest, base, &mut leaves);
            for (path, alias) in leaves {
                match alias {
                    Some(name) => {
                        names.insert(name, path);
                    }
                    None => globs.push(path),
                }
            }
        }
        (names, globs)
    }

    /// The module an absolute path reaches, through re-exports.
    fn resolve(&self, path: &[String], depth: usize) -> ModPath {
        let mut k = 0;
        while k < path.len() && self.is_module(&path[..k + 1]) {
            k += 1;
        }
        let module = path[..k].to_vec();
        if k == path.len() || depth > 8 {
            return module;
        }
        let (names, globs) = self.reexports(&module);
        if let Some(source) = names.get(&path[k]) {
            return self.resolve(source, depth + 1);
        }
        if let [glob] = &globs[..] {
            let mut p = glob.clone();
            p.extend_from_slice(&path[k..]);
            return self.resolve(&p, depth + 1);
        }
        module
    }

    /// Per parent module: its children's edges (a child reaching a sibling).
    fn levels(&self) -> BTreeMap<ModPath, BTreeMap<String, BTreeSet<String>>> {
        let mut levels: BTreeMap<ModPath, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
        for module in self.files.keys() {
            if !module.is_empty() {
                let parent = module[..module.len() - 1].to_vec();
                levels
                    .entry(parent)
                    .or_default()
                    .entry(module[module.len() - 1].clone())
                    .or_default();
            }
        }
        for from in self.files.keys() {
            for raw in self.raw_references(from) {
                let to = self.resolve(&raw, 0);
                let common = from.iter().zip(&to).take_while(|(a, b)| a == b).count();
                if common == from.len() || common == to.len() {
                    continue; // the same subtree: an ancestor or a descendant
                }
                levels
                    .entry(from[..common].to_vec())
                    .or_default()
                    .entry(from[common].clone())
                    .or_default()
                    .insert(to[common].clone());
            }
        }
        levels
    }

    /// Every cycle, as `parent: a -> b -> a`.
    fn cycles(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (parent, edges) in self.levels() {
            let mut reported: BTreeSet<BTreeSet<String>> = BTreeSet::new();
            for m in edges.keys() {
                if let Some(p) = path_back(&edges, m, m, &mut BTreeSet::new()) {
                    let members: BTreeSet<String> = p.iter().cloned().collect();
                    if reported.insert(members) {
                        let under = if parent.is_empty() {
                            "crate".to_string()
                        } else {
                            parent.join("::")
                        };
                        out.push(format!("{under}: {}", p.join(" -> ")));
                    }
                }
            }
        }
        out
    }
}

/// The paths of a `use` tree or path `rest` after `base`: `a::b::C`,
/// `{a::X, b, c::{D, E}}` (every leaf's path).
fn tree(rest: &str, base: ModPath, out: &mut Vec<ModPath>) {
    let mut leaves = Vec::new();
    leaves_of(rest, base, &mut leaves);
    out.extend(leaves.into_iter().map(|(p, _)| p));
}

/// The leaves of a `use` tree: (absolute path, the name it is known by;
/// `None` for a glob).
fn leaves_of(rest: &str, mut base: ModPath, out: &mut Vec<(ModPath, Option<String>)>) {
    let mut rest = rest.trim_start();
    loop {
        if let Some(group) = rest.strip_prefix('{') {
            let mut depth = 1;
            let mut start = 0;
            for (i, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' | ',' if depth == 1 => {
                        let part = group[start..i].trim();
                        if !part.is_empty() {
                            leaves_of(part, base.clone(), out);
                        }
                        start = i + 1;
                        if c == '}' {
                            return;
                        }
                    }
                    '}' => depth -= 1,
                    _ => {}
                }
            }
            return;
        }
        if rest.starts_with('*') {
            out.push((base, None));
            return;
        }
        let name = ident(rest);
        if name.is_empty() {
            let last = base.last().cloned();
            out.push((base, last));
            return;
        }
        rest = &rest[name.len()..];
        if name != "self" {
            base.push(name.clone());
        }
        if let Some(r) = rest.strip_prefix("::") {
            rest = r;
            continue;
        }
        let alias = rest
            .trim_start()
            .strip_prefix("as ")
            .map(|a| ident(a.trim_start()))
            .unwrap_or_else(|| base.last().cloned().unwrap_or_default());
        out.push((base, Some(alias)));
        return;
    }
}

/// A path of modules from `from` back to `target`, if there is one.
fn path_back(
    edges: &BTreeMap<String, BTreeSet<String>>,
    from: &str,
    target: &str,
    seen: &mut BTreeSet<String>,
) -> Option<Vec<String>> {
    for next in edges.get(from).into_iter().flatten() {
        if next == target {
            return Some(vec![from.to_string(), next.clone()]);
        }
        if seen.insert(next.clone()) {
            if let Some(mut p) = path_back(edges, next, target, seen) {
                p.insert(0, from.to_string());
                return Some(p);
            }
        }
    }
    None
}

fn crates_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("crates")
        .to_path_buf()
}

/// The crates checked: name, root file, directories left out.
fn workspace_crates() -> Vec<(&'static str, Crate)> {
    let c = crates_dir();
    vec![
        (
            "multibody",
            Crate::read(&c.join("multibody/src/lib.rs"), &[]),
        ),
        (
            "expander",
            Crate::read(&c.join("expander/src/lib.rs"), &["bin"]),
        ),
        (
            "expander (command)",
            Crate::read(&c.join("expander/src/bin/expander/main.rs"), &[]),
        ),
        ("mbs", Crate::read(&c.join("mbs/src/lib.rs"), &["bin"])),
        ("outputs", Crate::read(&c.join("outputs/src/lib.rs"), &[])),
        (
            "animation",
            Crate::read(&c.join("animation/src/lib.rs"), &[]),
        ),
        ("python", Crate::read(&c.join("python/src/lib.rs"), &[])),
    ]
}

#[test]
fn no_module_imports_a_sibling_that_imports_it_back() {
    let mut cycles = Vec::new();
    for (name, krate) in workspace_crates() {
        assert!(
            krate.files.len() >= 5,
            "{name}: the crate's modules were found: {:?}",
            krate.files.keys()
        );
        cycles.extend(krate.cycles().into_iter().map(|c| format!("{name}, {c}")));
    }
    assert!(cycles.is_empty(), "import cycles:\n{}", cycles.join("\n"));
}

#[test]
fn the_bottom_layers_import_nothing_above_them() {
    let krate = Crate::read(&crates_dir().join("multibody/src/lib.rs"), &[]);
    let edges = krate.levels().remove(&Vec::new()).expect("top level");
    for (m, allowed) in [
        ("math", &[][..]),
        ("error", &[][..]),
        ("ids", &[][..]),
        ("kinematics", &["math"][..]),
        ("state", &["error", "ids", "kinematics", "math"][..]),
    ] {
        let extra: Vec<&String> = edges[m]
            .iter()
            .filter(|t| !allowed.contains(&t.as_str()))
            .collect();
        assert!(extra.is_empty(), "{m} imports {extra:?}");
    }
}

fn synthetic(files: &[(&str, &str)]) -> Crate {
    let texts: Vec<(String, String)> = files
        .iter()
        .map(|(p, t)| (p.to_string(), t.to_string()))
        .collect();
    Crate::from_texts(&texts)
}

#[test]
fn a_cycle_among_submodules_is_found_and_a_tree_is_not() {
    let base = [
        ("lib.rs", "pub mod a;\npub mod b;\n"),
        ("a/mod.rs", "mod x;\nmod y;\nmod z;\npub use z::Zed;\n"),
        ("a/x.rs", "use super::y::Why;\n"),
        ("b.rs", "/// [`crate::a::Zed`]\nuse crate::{a::x::Ex};\n"),
        // A test may import anything.
        (
            "a/z.rs",
            "pub struct Zed;\n#[cfg(test)]\nmod tests {\n    use crate::b::B;\n}\n",
        ),
    ];
    let tree = synthetic(&[&base[..], &[("a/y.rs", "pub struct Why;\n")]].concat());
    assert_eq!(tree.cycles(), Vec::<String>::new());
    let levels = tree.levels();
    assert_eq!(
        levels[&vec!["a".to_string()]]["x"],
        ["y".to_string()].into()
    );
    assert_eq!(levels[&Vec::new()]["b"], ["a".to_string()].into());
    // y reaches x back through a name its parent re-exports from z, which
    // reaches x: a cycle of three under `a`.
    let cyclic = synthetic(
        &[
            &base[..],
            &[
                ("a/y.rs", "use super::Zed;\n"),
                ("a/z.rs", "pub struct Zed;\nuse super::x::Ex;\n"),
            ],
        ]
        .concat(),
    );
    assert_eq!(cyclic.cycles(), vec!["a: x -> y -> z -> x".to_string()]);
    // An upward import between top-level modules, in a doc link.
    let upward = synthetic(&[&base[..], &[("a/y.rs", "//! [`crate::b`]\n")]].concat());
    assert_eq!(upward.cycles(), vec!["crate: a -> b -> a".to_string()]);
}

#[test]
fn references_are_found_in_paths_groups_children_and_doc_links() {
    let krate = synthetic(&[
        ("lib.rs", "mod a; mod b; mod c; mod d; mod e;\n"),
        (
            "a/mod.rs",
            "mod inner;\nuse crate::b::X;\nuse crate::{c::Y, d as D};\n/// [`super::e::Z`]\nfn f() { inner::g() }\n",
        ),
        ("a/inner.rs", "use super::super::b::W;\n"),
        ("b.rs", ""),
        ("c.rs", ""),
        ("d.rs", ""),
        ("e.rs", ""),
    ]);
    let a = vec!["a".to_string()];
    let found: BTreeSet<ModPath> = krate
        .raw_references(&a)
        .iter()
        .map(|p| krate.resolve(p, 0))
        .collect();
    let expected: BTreeSet<ModPath> = [
        vec!["a", "inner"],
        vec!["b"],
        vec!["c"],
        vec!["d"],
        vec!["e"],
    ]
    .iter()
    .map(|p| p.iter().map(|s| s.to_string()).collect())
    .collect();
    assert_eq!(found, expected);
    let inner: Vec<ModPath> = krate.raw_references(&["a".into(), "inner".into()]);
    assert_eq!(krate.resolve(&inner[0], 0), vec!["b".to_string()]);
}
