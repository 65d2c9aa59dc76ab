//! No model file, however broken, panics `mbs`: generated mutations of the
//! example files (bytes deleted or inserted, numbers replaced by extreme
//! values, lines repeated, and values of any field of the parsed file
//! replaced by values of another type or range) are parsed, checked and
//! run briefly under `catch_unwind`. Each of the two generators runs a
//! bounded number of cases, so that the test takes seconds.

use mbs::schema::{AnalysisSpec, IntegratorSpec, TimeGrid};
use mbs::{parse, to_text, Format, ModelFile};
use proptest::prelude::*;
use serde_json::Value;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::OnceLock;

/// The example files' texts, TOML and JSON.
fn corpus() -> &'static Vec<(String, Format)> {
    static CORPUS: OnceLock<Vec<(String, Format)>> = OnceLock::new();
    CORPUS.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/models");
        let mut out = Vec::new();
        let mut names: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect();
        names.sort();
        for p in names {
            let model = mbs::read(&p).unwrap();
            out.push((to_text(&model, Format::Toml).unwrap(), Format::Toml));
            out.push((to_text(&model, Format::Json).unwrap(), Format::Json));
        }
        out
    })
}

/// Keeps a run short whatever the file asks: at most two output steps over
/// a millisecond, forward dynamics by fixed steps of 0.5 ms.
fn shorten(file: &mut ModelFile) {
    let short = |g: &mut TimeGrid| {
        g.steps = g.steps.clamp(1, 2);
        if g.start.is_finite() {
            g.end = g.start + 1e-3;
        }
    };
    for a in &mut file.analyses {
        match a {
            AnalysisSpec::Assemble { .. }
            | AnalysisSpec::Equilibrium { .. }
            | AnalysisSpec::Modes { .. } => {}
            AnalysisSpec::Campbell { speeds, .. } => speeds.truncate(2),
            AnalysisSpec::Kinematics { time, .. } | AnalysisSpec::InverseDynamics { time, .. } => {
                short(time)
            }
            AnalysisSpec::ForwardDynamics {
                time,
                integrator,
                max_step,
                ..
            } => {
                short(time);
                *integrator = IntegratorSpec::Rk4 { step: 5e-4 };
                *max_step = None;
            }
        }
    }
}

/// Parses, checks and runs `text`; a panic anywhere fails the test.
fn exercise(text: &str, format: Format) {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if let Ok(mut file) = parse(text, format) {
            let _ = mbs::check::check(&file).map(|r| r.to_string());
            let _ = to_text(&file, Format::Toml);
            let _ = to_text(&file, Format::Json);
            shorten(&mut file);
            if let Ok(results) = mbs::run::run_all(&file, &mut |_, _, _| {}) {
                let _ = mbs::output::run_files(&file, &results);
            }
        }
    }));
    assert!(outcome.is_ok(), "panic on this {format:?} file:\n{text}");
}

/// Snippets inserted into files: syntax pieces, keys, names, numbers.
const SNIPPETS: [&str; 16] = [
    "[",
    "]",
    "{",
    "}",
    ",",
    "\"",
    "=",
    "\n[[joints]]\n",
    "\n[[bodies]]\nname = \"x\"\n",
    "nan",
    "-inf",
    "1e308",
    "-0.0",
    "ground",
    "type = \"gear\"\n",
    "\u{00e9}",
];

/// Numbers that replace numbers of the file.
const NUMBERS: [&str; 12] = [
    "0",
    "-1",
    "1e308",
    "-1e308",
    "1e-320",
    "nan",
    "inf",
    "18446744073709551615",
    "-5",
    "0.5",
    "3",
    "1e12",
];

#[derive(Debug, Clone)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, usize),
    Number(usize, usize),
    RepeatLine(usize),
}

fn apply(text: &str, edit: &Edit, format: Format) -> String {
    let at = |p: usize| {
        let mut p = p % (text.len() + 1);
        while !text.is_char_boundary(p) {
            p -= 1;
        }
        p
    };
    match *edit {
        Edit::Delete(p, n) => {
            let a = at(p);
            let b = at(a + n % 40);
            format!("{}{}", &text[..a], &text[b.max(a)..])
        }
        Edit::Insert(p, k) => {
            let a = at(p);
            format!(
                "{}{}{}",
                &text[..a],
                SNIPPETS[k % SNIPPETS.len()],
                &text[a..]
            )
        }
        Edit::Number(nth, k) => {
            // The nth maximal run of digits (with sign, point and exponent).
            let bytes = text.as_bytes();
            let mut runs = Vec::new();
            let mut i = 0;
            while i < bytes.len() {
                if bytes[i].is_ascii_digit() {
                    let s = if i > 0 && bytes[i - 1] == b'-' {
                        i - 1
                    } else {
                        i
                    };
                    while i < bytes.len()
                        && (bytes[i].is_ascii_digit() || matches!(bytes[i], b'.' | b'e' | b'-'))
                    {
                        i += 1;
                    }
                    runs.push((s, i));
                } else {
                    i += 1;
                }
            }
            if runs.is_empty() {
                return text.to_string();
            }
            let (a, b) = runs[nth % runs.len()];
            let mut v = NUMBERS[k % NUMBERS.len()];
            if format == Format::Json && matches!(v, "nan" | "inf") {
                v = "1e999";
            }
            format!("{}{}{}", &text[..a], v, &text[b..])
        }
        Edit::RepeatLine(n) => {
            let lines: Vec<&str> = text.lines().collect();
            let k = n % lines.len().max(1);
            let mut out: Vec<&str> = lines.clone();
            if let Some(l) = lines.get(k) {
                out.insert(k, l);
            }
            out.join("\n")
        }
    }
}

fn edit_strategy() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), any::<usize>()).prop_map(|(p, n)| Edit::Delete(p, n)),
        (any::<usize>(), any::<usize>()).prop_map(|(p, k)| Edit::Insert(p, k)),
        (any::<usize>(), any::<usize>()).prop_map(|(n, k)| Edit::Number(n, k)),
        any::<usize>().prop_map(Edit::RepeatLine),
    ]
}

/// Every string of a JSON value (names to cross-wire references with).
fn strings(v: &Value, out: &mut Vec<String>) {
    match v {
        Value::String(s) => out.push(s.clone()),
        Value::Array(a) => a.iter().for_each(|x| strings(x, out)),
        Value::Object(o) => o.values().for_each(|x| strings(x, out)),
        _ => {}
    }
}

/// A replacement for `old` chosen by `k`, mostly of the same type so that
/// the file still parses and the checks behind the parser are reached.
fn replacement(old: &Value, k: usize, names: &[String]) -> Value {
    const NUMBERS: [f64; 10] = [0.0, -1.0, 1e300, -1e300, 1e-300, 0.5, 3.0, 1e12, -0.0, 7.0];
    if k % 11 == 0 {
        return Value::Array(vec![]);
    }
    match old {
        Value::Number(_) => Value::from(NUMBERS[k % NUMBERS.len()]),
        Value::String(_) => match k % 5 {
            0 => Value::from(""),
            1 => Value::from("ground"),
            2 => Value::from("rotation"),
            _ => Value::from(names[k % names.len().max(1)].clone()),
        },
        Value::Bool(b) => Value::Bool(!b),
        Value::Array(a) => {
            let mut a = a.clone();
            if !a.is_empty() {
                let i = k % a.len();
                if k % 2 == 0 {
                    a.remove(i);
                } else {
                    a.push(a[i].clone());
                }
            }
            Value::Array(a)
        }
        Value::Object(o) => {
            let mut o = o.clone();
            if let Some(key) = o.keys().nth(k % o.len().max(1)).cloned() {
                o.remove(&key);
            }
            Value::Object(o)
        }
        Value::Null => Value::from(0.0),
    }
}

/// The number of nodes (leaves and containers) of a JSON value.
fn count(v: &Value) -> usize {
    1 + match v {
        Value::Array(a) => a.iter().map(count).sum(),
        Value::Object(o) => o.values().map(count).sum(),
        _ => 0,
    }
}

/// Replaces node `n` (in document order, counting down) by `f(node)`.
fn set_nth(v: &mut Value, n: &mut usize, f: &dyn Fn(&Value) -> Value) -> bool {
    if *n == 0 {
        *v = f(v);
        return true;
    }
    *n -= 1;
    match v {
        Value::Array(a) => a.iter_mut().any(|x| set_nth(x, n, f)),
        Value::Object(o) => o.values_mut().any(|x| set_nth(x, n, f)),
        _ => false,
    }
}

/// The file with node number `nth` (in document order) set to value `k`.
fn with_field(text: &str, format: Format, nth: usize, k: usize) -> Option<String> {
    let file = parse(text, format).ok()?;
    let mut v = serde_json::to_value(&file).ok()?;
    let mut names = Vec::new();
    strings(&v, &mut names);
    let mut n = nth % count(&v);
    set_nth(&mut v, &mut n, &|old| replacement(old, k, &names));
    serde_json::to_string(&v).ok()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn text_mutations_never_panic(
        pick in any::<usize>(),
        edits in prop::collection::vec(edit_strategy(), 1..4),
    ) {
        let (text, format) = &corpus()[pick % corpus().len()];
        let mut t = text.clone();
        for e in &edits {
            t = apply(&t, e, *format);
        }
        exercise(&t, *format);
    }

    #[test]
    fn field_mutations_never_panic(
        pick in any::<usize>(),
        fields in prop::collection::vec((any::<usize>(), any::<usize>()), 1..3),
    ) {
        let (text, format) = &corpus()[pick % corpus().len()];
        let mut t = text.clone();
        let mut f = *format;
        for (nth, k) in &fields {
            if let Some(next) = with_field(&t, f, *nth, *k) {
                t = next;
                f = Format::Json;
            }
        }
        exercise(&t, f);
    }
}
