//! Summarises the last `cargo bench` run: for every benchmark under
//! `target/criterion` (or the directory given), the median and the range
//! (min-max) of the per-iteration times of its samples, as the tables of
//! `docs/performance.md` report them.
use std::path::{Path, PathBuf};

fn samples(dir: &Path, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n == "new") {
                let file = path.join("sample.json");
                if file.is_file() {
                    found.push(file);
                }
            } else {
                samples(&path, found);
            }
        }
    }
}

fn per_iteration(file: &Path) -> Option<Vec<f64>> {
    let text = std::fs::read_to_string(file).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    let iters = v.get("iters")?.as_array()?;
    let times = v.get("times")?.as_array()?;
    let mut t: Vec<f64> = iters
        .iter()
        .zip(times)
        .filter_map(|(n, t)| Some(t.as_f64()? / n.as_f64()?))
        .collect();
    t.sort_by(f64::total_cmp);
    Some(t)
}

fn show(ns: f64) -> String {
    match ns {
        x if x >= 1e9 => format!("{:.3} s", x / 1e9),
        x if x >= 1e6 => format!("{:.3} ms", x / 1e6),
        x if x >= 1e3 => format!("{:.2} us", x / 1e3),
        x => format!("{x:.0} ns"),
    }
}

fn main() {
    let root = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("target/criterion"));
    let mut files = Vec::new();
    samples(&root, &mut files);
    files.sort();
    if files.is_empty() {
        eprintln!(
            "no benchmark samples under {} (run cargo bench first)",
            root.display()
        );
        std::process::exit(1);
    }
    println!("| benchmark | median | min - max |");
    println!("|---|---|---|");
    for file in files {
        let name = file
            .parent()
            .and_then(Path::parent)
            .and_then(|p| p.strip_prefix(&root).ok())
            .map(|p| p.display().to_string())
            .unwrap_or_default();
        match per_iteration(&file) {
            Some(t) if !t.is_empty() => {
                let median = if t.len() % 2 == 1 {
                    t[t.len() / 2]
                } else {
                    0.5 * (t[t.len() / 2 - 1] + t[t.len() / 2])
                };
                println!(
                    "| {name} | {} | {} - {} |",
                    show(median),
                    show(t[0]),
                    show(t[t.len() - 1])
                );
            }
            _ => eprintln!("{}: unreadable samples", file.display()),
        }
    }
}
