//! Parameter paths: every numeric value of the parameter file addressed by
//! its TOML path (`bodies.piston.mass_kg`, `bodies.rod.inertia_kgm2[2]`,
//! `operation.speed_rpm`), for design studies that vary, differentiate or
//! optimise them.
//!
//! The paths are read off the TOML form of the parameters, so a field added
//! to a table is addressable without being listed here; its unit comes from
//! its name's suffix (a field without a known suffix fails a test). The
//! limits of a path are what [`ExpanderParams::validate`] says when the value
//! is pushed far below and far above its default: the limits live in one
//! place, the validation.

use super::ExpanderParams;
use crate::error::ParamError;
use toml::Value;

/// Kind of value at a path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueKind {
    /// A real number: continuous, may be differentiated.
    Real,
    /// A count (pistons, steps): varied by integer values only.
    Integer,
}

/// One addressable parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterPath {
    /// TOML path, array elements as `name[k]`.
    pub path: String,
    /// SI unit (`1` for dimensionless values).
    pub unit: &'static str,
    /// Value in the defaults; `None` where the default is absent (derived or no steam).
    pub default: Option<f64>,
    /// What an absent value means, for the listing.
    pub absent_means: Option<&'static str>,
    /// Real or integer.
    pub kind: ValueKind,
    /// The limits as the validation states them, one sentence each.
    pub limits: Vec<String>,
}

/// Values that may be absent from a parameter file, with what absence means.
const OPTIONAL: [(&str, &str); 2] = [
    (
        "geometry.cylinder_radius_m",
        "derived: y_cyl = R (1 + cos alpha) / 2",
    ),
    ("operation.filling_deg", "\"none\": no steam"),
];

/// Unit of a field from its name's suffix (longest suffix first), `None`
/// for a name without one.
pub fn unit_of(field: &str) -> Option<&'static str> {
    const SUFFIXES: [(&str, &str); 15] = [
        ("_kgm2", "kg m^2"),
        ("_nm_s", "N m s"),
        ("_mps2", "m/s^2"),
        ("_mps", "m/s"),
        ("_kg", "kg"),
        ("_j", "J"),
        ("_nm", "N m"),
        ("_pa", "Pa"),
        ("_rpm", "rpm"),
        ("_deg", "deg"),
        ("_m", "m"),
        ("_n", "N"),
        ("_ratio", "1"),
        ("_fraction", "1"),
        ("_factor", "1"),
    ];
    const DIMENSIONLESS: [&str; 7] = [
        "kappa",
        "friction_coefficient",
        "piston_count",
        "steps_per_revolution",
        "revolutions",
        "rtol",
        "count",
    ];
    let name = field.split('[').next().unwrap_or(field);
    let leaf = name.rsplit('.').next().unwrap_or(name);
    if DIMENSIONLESS.contains(&leaf) || leaf.starts_with("mu_") || leaf.ends_with("_count") {
        return Some("1");
    }
    SUFFIXES
        .iter()
        .find(|(s, _)| leaf.ends_with(s))
        .map(|&(_, u)| u)
}

/// The parameters as a TOML table.
fn to_table(p: &ExpanderParams) -> Result<toml::Table, ParamError> {
    toml::Table::try_from(p).map_err(|e| ParamError::Serialize(e.to_string()))
}

/// Every numeric leaf of a table, with its value (keys in alphabetical order).
fn leaves(table: &toml::Table, prefix: &str, out: &mut Vec<(String, Value)>) {
    for (key, value) in table {
        let path = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        match value {
            Value::Table(t) => leaves(t, &path, out),
            Value::Array(items) => {
                for (k, item) in items.iter().enumerate() {
                    match item {
                        Value::Table(t) => leaves(t, &format!("{path}[{k}]"), out),
                        v @ (Value::Float(_) | Value::Integer(_)) => {
                            out.push((format!("{path}[{k}]"), v.clone()))
                        }
                        _ => {}
                    }
                }
            }
            v @ (Value::Float(_) | Value::Integer(_)) => out.push((path, v.clone())),
            // A word in place of a number (filling "none") is an optional value.
            Value::String(_) if OPTIONAL.iter().any(|(o, _)| *o == path) => {
                out.push((path, value.clone()))
            }
            _ => {}
        }
    }
}

/// One segment of a path: a key, and an array index if it has one.
fn segments(path: &str) -> Option<Vec<(&str, Option<usize>)>> {
    path.split('.')
        .map(|s| match s.split_once('[') {
            None => (!s.is_empty()).then_some((s, None)),
            Some((key, rest)) => {
                let index = canonical_index(rest.strip_suffix(']')?)?;
                (!key.is_empty()).then_some((key, Some(index)))
            }
        })
        .collect()
}

/// An array index written as the paths are listed: decimal digits without
/// a sign or a leading zero, so that one value has one path (`[0]`, never
/// `[00]` or `[+0]`, which would vary it twice under two names).
fn canonical_index(text: &str) -> Option<usize> {
    let digits = !text.is_empty() && text.bytes().all(|b| b.is_ascii_digit());
    let canonical = digits && (text == "0" || !text.starts_with('0'));
    canonical.then(|| text.parse().ok()).flatten()
}

/// `path` with every index written canonically (`[007]` as `[7]`), if
/// that differs from `path`.
fn with_canonical_indices(path: &str) -> Option<String> {
    let mut out = String::new();
    let mut rest = path;
    while let Some((head, tail)) = rest.split_once('[') {
        let (index, after) = tail.split_once(']')?;
        let k: usize = index.trim().trim_start_matches('+').parse().ok()?;
        out.push_str(&format!("{head}[{k}]"));
        rest = after;
    }
    out.push_str(rest);
    (out != path).then_some(out)
}

/// The value slot at `path` in `table` (created for an absent optional value).
fn slot<'t>(table: &'t mut toml::Table, path: &str) -> Option<&'t mut Value> {
    let segs = segments(path)?;
    let (last, parents) = segs.split_last()?;
    let mut cur = table;
    for &(key, index) in parents {
        let v = cur.get_mut(key)?;
        let v = match index {
            None => v,
            Some(k) => v.as_array_mut()?.get_mut(k)?,
        };
        cur = v.as_table_mut()?;
    }
    let (key, index) = *last;
    if !cur.contains_key(key) && index.is_none() && OPTIONAL.iter().any(|(o, _)| *o == path) {
        cur.insert(key.to_string(), Value::Float(f64::NAN));
    }
    let v = cur.get_mut(key)?;
    match index {
        None => Some(v),
        Some(k) => v.as_array_mut()?.get_mut(k),
    }
}

impl ExpanderParams {
    /// Every addressable path of these parameters (alphabetical, optional
    /// values included), without limits: see [`parameter_paths`] for those.
    pub fn paths(&self) -> Result<Vec<String>, ParamError> {
        let mut out = Vec::new();
        leaves(&to_table(self)?, "", &mut out);
        let mut paths: Vec<String> = out.into_iter().map(|(p, _)| p).collect();
        for (o, _) in OPTIONAL {
            if !paths.iter().any(|p| p == o) {
                paths.push(o.to_string());
            }
        }
        paths.sort();
        Ok(paths)
    }

    /// The value at `path`; `None` for an absent optional value (a derived
    /// cylinder radius, no steam).
    pub fn get(&self, path: &str) -> Result<Option<f64>, ParamError> {
        let mut table = to_table(self)?;
        self.check_path(&mut table, path)?;
        match slot(&mut table, path) {
            Some(Value::Float(x)) if x.is_nan() => Ok(None),
            Some(Value::Float(x)) => Ok(Some(*x)),
            Some(Value::Integer(i)) => Ok(Some(*i as f64)),
            _ => Ok(None),
        }
    }

    /// Whether the value at `path` is a real number or a count (an error
    /// naming the nearest path for an unknown one).
    pub fn kind_of(&self, path: &str) -> Result<ValueKind, ParamError> {
        let mut table = to_table(self)?;
        self.check_path(&mut table, path)?;
        Ok(match slot(&mut table, path) {
            Some(Value::Integer(_)) => ValueKind::Integer,
            _ => ValueKind::Real,
        })
    }

    /// These parameters with `value` at `path`, validated: the error names
    /// the path (unknown, with the nearest valid one; not an integer where
    /// one is needed; or a limit broken).
    pub fn with(&self, path: &str, value: f64) -> Result<Self, ParamError> {
        self.with_all(&[(path, value)])
    }

    /// These parameters with every `(path, value)` set, validated once.
    pub fn with_all<S: AsRef<str>>(&self, values: &[(S, f64)]) -> Result<Self, ParamError> {
        let mut table = to_table(self)?;
        for (path, value) in values {
            let path = path.as_ref();
            self.check_path(&mut table, path)?;
            let invalid = |limit: &str| ParamError::invalid(path, *value, limit);
            let Some(v) = slot(&mut table, path) else {
                return Err(self.unknown(path));
            };
            *v = match v {
                Value::Integer(_) => {
                    let integral = value.fract() == 0.0 && value.abs() < 9.0e15;
                    if !integral {
                        return Err(invalid("a whole number"));
                    }
                    Value::Integer(*value as i64)
                }
                _ => Value::Float(*value),
            };
        }
        // Straight from the table: no text in between.
        let p: Self = table
            .try_into()
            .map_err(|e: toml::de::Error| ParamError::Parse(e.to_string()))?;
        p.validate()?;
        Ok(p)
    }

    /// `Ok` if `path` is one of [`ExpanderParams::paths`]: a numeric leaf
    /// of `table` (these parameters as a table), or an optional value
    /// (present or not); else the error suggesting the nearest one.
    fn check_path(&self, table: &mut toml::Table, path: &str) -> Result<(), ParamError> {
        let known = match slot(table, path) {
            Some(Value::Float(_) | Value::Integer(_)) => true,
            Some(Value::String(_)) => OPTIONAL.iter().any(|(o, _)| *o == path),
            _ => false,
        };
        if known {
            Ok(())
        } else {
            Err(self.unknown(path))
        }
    }

    fn unknown(&self, path: &str) -> ParamError {
        let known = self.paths().unwrap_or_default();
        let fail = |nearest: Option<String>, note: Option<String>| ParamError::UnknownPath {
            path: path.to_string(),
            nearest,
            note,
        };
        if path.trim().is_empty() {
            return fail(None, None);
        }
        if let Some(canonical) = with_canonical_indices(path).filter(|c| known.contains(c)) {
            return fail(
                None,
                Some(format!(
                    "an index is written without a sign or leading zeros: `{canonical}`"
                )),
            );
        }
        // A counterweight that these parameters do not have.
        if let Some(rest) = path.strip_prefix("bodies.counterweights[") {
            let count = self.bodies.counterweights.len();
            let index = rest
                .split_once(']')
                .and_then(|(k, _)| k.parse::<usize>().ok());
            if index.is_some_and(|k| k >= count) {
                let have = match count {
                    0 => "these parameters have no counterweights".to_string(),
                    1 => "these parameters have 1 counterweight, [0]".to_string(),
                    n => format!(
                        "these parameters have {n} counterweights, [0] to [{}]",
                        n - 1
                    ),
                };
                return fail(
                    None,
                    Some(format!(
                        "{have}; add them with `--counterweights K` (optimize) or \
                         `[[bodies.counterweights]]` tables in the parameter file"
                    )),
                );
            }
        }
        let nearest = known
            .iter()
            .min_by_key(|p| strsim::levenshtein(p, path))
            .cloned();
        fail(nearest, None)
    }
}

/// Every path of the defaults with its unit, default and limits.
pub fn parameter_paths() -> Result<Vec<ParameterPath>, ParamError> {
    let base = ExpanderParams::default();
    let mut out = Vec::new();
    let mut values = Vec::new();
    leaves(&to_table(&base)?, "", &mut values);
    for (o, _) in OPTIONAL {
        if !values.iter().any(|(p, _)| p == o) {
            values.push((o.to_string(), Value::String(String::new())));
        }
    }
    values.sort_by(|a, b| a.0.cmp(&b.0));
    for (path, value) in values {
        let (default, kind) = match value {
            Value::Integer(i) => (Some(i as f64), ValueKind::Integer),
            Value::Float(x) => (Some(x), ValueKind::Real),
            _ => (None, ValueKind::Real),
        };
        let unit = unit_of(&path).ok_or_else(|| ParamError::UnknownUnit(path.clone()))?;
        let absent_means = OPTIONAL.iter().find(|(o, _)| *o == path).map(|o| o.1);
        let probes: &[f64] = match kind {
            ValueKind::Integer => &[0.0, 1e15],
            ValueKind::Real => &[-1e300, 0.0, 1e300],
        };
        let mut limits: Vec<String> = Vec::new();
        for &probe in probes {
            if let Err(ParamError::Invalid {
                parameter, limit, ..
            }) = base.with(&path, probe)
            {
                if parameter == path && !limits.contains(&limit) {
                    limits.push(limit);
                }
            }
        }
        out.push(ParameterPath {
            path,
            unit,
            default,
            absent_means,
            kind,
            limits,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_has_a_unit_and_reads_back_what_was_set() {
        let all = parameter_paths().unwrap();
        assert!(all.len() >= 34, "{}", all.len());
        let base = ExpanderParams::default();
        for p in &all {
            // a value 1 % above or below the default (or a valid value for an absent one)
            let candidates = match (p.default, p.kind) {
                (Some(d), ValueKind::Integer) => [d + 1.0, d + 1.0],
                (Some(d), ValueKind::Real) if d != 0.0 => [d * 1.01, d * 0.99],
                (Some(_), ValueKind::Real) => [1e-3, 1e-3],
                (None, _) if p.path.starts_with("geometry") => [0.06, 0.06],
                (None, _) => [30.0, 30.0],
            };
            let (x, q) = candidates
                .iter()
                .find_map(|&x| base.with(&p.path, x).ok().map(|q| (x, q)))
                .unwrap_or_else(|| panic!("{}: no valid value near the default", p.path));
            assert_eq!(q.get(&p.path).unwrap(), Some(x), "{}", p.path);
            // and nothing else changed
            for other in all.iter().filter(|o| o.path != p.path) {
                assert_eq!(
                    q.get(&other.path).unwrap(),
                    base.get(&other.path).unwrap(),
                    "{} after setting {}",
                    other.path,
                    p.path
                );
            }
        }
    }

    #[test]
    fn known_paths_reach_the_fields() {
        let base = ExpanderParams::default();
        let q = base.with("bodies.rod.inertia_kgm2[2]", 4e-5).unwrap();
        assert_eq!(q.bodies.rod.inertia_kgm2, [0.754e-3, 0.754e-3, 4e-5]);
        let q = base.with("geometry.cylinder_radius_m", 0.058).unwrap();
        assert_eq!(q.geometry.cylinder_radius_m, Some(0.058));
        let q = base.with("operation.speed_rpm", 3000.0).unwrap();
        assert_eq!(q.operation.speed_rpm, 3000.0);
        assert_eq!(base.get("geometry.cylinder_radius_m").unwrap(), None);
        let none = ExpanderParams::from_toml_str("[operation]\nfilling_deg = \"none\"").unwrap();
        assert_eq!(none.get("operation.filling_deg").unwrap(), None);
        assert_eq!(
            none.with("operation.filling_deg", 45.0)
                .unwrap()
                .operation
                .filling_deg,
            Some(45.0)
        );
    }

    #[test]
    fn bad_paths_and_values_name_the_path() {
        let base = ExpanderParams::default();
        let e = base.with("bodies.piston.mas_kg", 1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown parameter `bodies.piston.mas_kg`; did you mean `bodies.piston.mass_kg`?"
        );
        for bad in [
            "",
            "operation",
            "operation.",
            "bodies.rod.inertia_kgm2[3]",
            "bodies.rod.inertia_kgm2[x]",
            "bodies.rod.inertia_kgm2",
            "free_running.brake.kind",
        ] {
            match base.with(bad, 1.0) {
                Err(ParamError::UnknownPath { path, .. }) => assert_eq!(path, bad),
                other => panic!("{bad}: {other:?}"),
            }
        }
        // one value, one path: no signs or leading zeros in an index
        for alias in [
            "bodies.rod.inertia_kgm2[00]",
            "bodies.rod.inertia_kgm2[+0]",
            "bodies.rod.inertia_kgm2[01]",
        ] {
            let e = base.with(alias, 1e-3).unwrap_err().to_string();
            assert!(
                e.contains("without a sign or leading zeros"),
                "{alias}: {e}"
            );
            assert!(base.get(alias).is_err(), "{alias}");
        }
        // no suggestion that does not fit: an empty path, a missing counterweight
        let e = base.with("", 1.0).unwrap_err().to_string();
        assert_eq!(
            e,
            "the parameter path is empty: give one of `expander params --list`"
        );
        let e = base
            .with("bodies.counterweights[0].mass_kg", 1.0)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("these parameters have no counterweights") && !e.contains("did you mean"),
            "{e}"
        );
        let e = base.with("geometry.piston_count", 2.5).unwrap_err();
        assert!(e.to_string().contains("whole number"), "{e}");
        let e = base.with("geometry.tilt_deg", f64::NAN).unwrap_err();
        assert!(e.to_string().contains("geometry.tilt_deg"), "{e}");
        let e = base.with("geometry.tilt_deg", 95.0).unwrap_err();
        assert!(e.to_string().contains("geometry.tilt_deg"), "{e}");
    }

    /// Each listed limit is the validation's: a value just inside the
    /// stated numeric bounds passes, the probe outside fails naming the path.
    #[test]
    fn listed_limits_are_the_validation_limits() {
        let all = parameter_paths().unwrap();
        let by = |p: &str| all.iter().find(|x| x.path == p).unwrap();
        assert_eq!(by("steam.kappa").limits.len(), 1);
        assert!(by("steam.kappa").limits[0].contains("5/3"));
        assert!(by("geometry.tilt_deg").limits[0].contains("90"));
        assert!(by("operation.steps_per_revolution").limits[0].contains("[4, 1000000]"));
        assert_eq!(by("operation.speed_rpm").unit, "rpm");
        assert_eq!(by("bodies.shaft.inertia_kgm2[0]").unit, "kg m^2");
        assert_eq!(by("geometry.piston_count").kind, ValueKind::Integer);
        let base = ExpanderParams::default();
        for p in &all {
            assert_eq!(base.kind_of(&p.path).unwrap(), p.kind, "{}", p.path);
        }
        // every path that can break a limit says which
        for p in &all {
            assert!(!p.limits.is_empty(), "{} lists no limit", p.path);
        }
    }

    #[test]
    fn units_follow_the_suffix() {
        assert_eq!(unit_of("a.b.mass_kg"), Some("kg"));
        assert_eq!(unit_of("x.inertia_kgm2[1]"), Some("kg m^2"));
        assert_eq!(unit_of("x.torque_nm"), Some("N m"));
        assert_eq!(unit_of("x.coefficient_nm_s"), Some("N m s"));
        assert_eq!(unit_of("x.skirt_length_m"), Some("m"));
        assert_eq!(unit_of("x.mu_static"), Some("1"));
        assert_eq!(unit_of("x.weird"), None);
    }
}
