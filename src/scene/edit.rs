//! Setting a number at a dotted key of a scene document (`run.speed_kmh`,
//! `obstacle.0.diameter_m`), as sweeps and programs do.

/// Keys of which a table takes at most one: setting one removes the other.
const EXCLUSIVE_KEYS: &[(&str, &str)] = &[
    ("damping_ratio", "damping_ns_per_m"),
    ("stiffness_n_per_m", "spring_stiffness_n_per_m"),
];

/// The other key of an exclusive pair, at the same place as the dotted `key`
/// (`vehicle.front.damping_ratio` → `vehicle.front.damping_ns_per_m`), if `key` is one.
pub(crate) fn exclusive_sibling(key: &str) -> Option<String> {
    let (stem, leaf) = key.rsplit_once('.').unwrap_or(("", key));
    let other = EXCLUSIVE_KEYS
        .iter()
        .find_map(|&(a, b)| (leaf == a).then_some(b).or((leaf == b).then_some(a)))?;
    Some(if stem.is_empty() {
        other.to_string()
    } else {
        format!("{stem}.{other}")
    })
}

/// A key that cannot be set.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key}: {why}")]
pub struct EditError {
    /// The dotted key.
    pub key: String,
    /// Why it cannot be set, in words.
    pub why: String,
}

/// The kind of a TOML value, in words.
fn kind_of(v: &toml::Value) -> &'static str {
    match v {
        toml::Value::String(_) => "text",
        toml::Value::Integer(_) | toml::Value::Float(_) => "a number",
        toml::Value::Boolean(_) => "true/false",
        toml::Value::Datetime(_) => "a date",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
    }
}

/// Sets the number at dotted `key` in `doc`, creating missing tables (optional ones such as
/// `[initial]`; a table the format does not have is caught when the document is loaded).
/// An integral value is stored as a TOML integer, which the format also takes for real
/// numbers; a fractional one as a float.
pub(crate) fn set_number(doc: &mut toml::Table, key: &str, value: f64) -> Result<(), EditError> {
    let err = |why: String| EditError {
        key: key.to_string(),
        why,
    };
    let parts: Vec<&str> = key.split('.').collect();
    let table = table_of(doc, &parts).map_err(err)?;
    let leaf = parts[parts.len() - 1];
    if leaf.parse::<usize>().is_ok() {
        return Err(err(format!("`{key}` ends in an index; name a value")));
    }
    if let Some(existing) = table.get(leaf) {
        if !matches!(existing, toml::Value::Integer(_) | toml::Value::Float(_)) {
            return Err(err(format!(
                "`{key}` is {} in the scene, not a number",
                kind_of(existing)
            )));
        }
    }
    let integral = value.fract() == 0.0 && value.abs() < 9.0e15;
    let v = if integral {
        toml::Value::Integer(value as i64)
    } else {
        toml::Value::Float(value)
    };
    table.insert(leaf.to_string(), v);
    if let Some(other) = exclusive_sibling(leaf) {
        table.remove(&other);
    }
    Ok(())
}

/// The table that holds the last part of the dotted key `parts`: walks the tables and
/// indexed arrays of `doc`, creating missing tables. The error says why, in words.
fn table_of<'a>(doc: &'a mut toml::Table, parts: &[&str]) -> Result<&'a mut toml::Table, String> {
    let mut table = doc;
    let mut i = 0;
    while i + 1 < parts.len() {
        let part = parts[i];
        let prefix = parts[..=i].join(".");
        if part.parse::<usize>().is_ok() {
            return Err(format!("`{prefix}`: an index must follow an array name"));
        }
        let next_is_index = parts[i + 1].parse::<usize>().ok();
        if !table.contains_key(part) {
            if let Some(n) = next_is_index {
                return Err(format!(
                    "the scene has no `{prefix}` entries, so no `{prefix}.{n}`"
                ));
            }
            table.insert(part.to_string(), toml::Value::Table(toml::Table::new()));
        }
        if next_is_index.is_some() && table.get(part).is_some_and(|v| v.is_table()) {
            return Err(format!("`{prefix}` is a table, not an array"));
        }
        match table.get_mut(part).expect("present or just inserted") {
            toml::Value::Table(t) => {
                table = t;
                i += 1;
            }
            toml::Value::Array(items) => {
                let Some(n) = next_is_index else {
                    return Err(format!(
                        "`{prefix}` is an array; index it from 0, as in `{prefix}.0.{}`",
                        parts[i + 1]
                    ));
                };
                table = entry_of(items, &prefix, n)?;
                if i + 2 >= parts.len() {
                    return Err(format!("`{prefix}.{n}` is a table; name one of its values"));
                }
                i += 2;
            }
            other => return Err(format!("`{prefix}` is {}, not a table", kind_of(other))),
        }
    }
    Ok(table)
}

/// Entry `n` of the array `prefix`, which must be a table.
fn entry_of<'a>(
    items: &'a mut [toml::Value],
    prefix: &str,
    n: usize,
) -> Result<&'a mut toml::Table, String> {
    let len = items.len();
    match items.get_mut(n) {
        Some(toml::Value::Table(t)) => Ok(t),
        Some(other) => Err(format!("`{prefix}.{n}` is {}, not a table", kind_of(other))),
        None => Err(format!(
            "the scene has {len} `{prefix}` entr{} (indices from 0), so no `{prefix}.{n}`",
            if len == 1 { "y" } else { "ies" }
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_nested_and_indexed_keys() {
        let mut doc: toml::Table = "[run]\nspeed_kmh = 20\n[vehicle.front]\ndamping_ratio = 0.4\n[[obstacle]]\nkind = \"log\"\ndiameter_m = 0.4\n"
            .parse()
            .unwrap();
        set_number(&mut doc, "run.speed_kmh", 12.5).unwrap();
        set_number(&mut doc, "obstacle.0.diameter_m", 0.2).unwrap();
        set_number(&mut doc, "vehicle.front.damping_ns_per_m", 500.0).unwrap();
        set_number(&mut doc, "initial.heave_m", 0.01).unwrap();
        assert_eq!(doc["run"]["speed_kmh"].as_float(), Some(12.5));
        assert_eq!(doc["obstacle"][0]["diameter_m"].as_float(), Some(0.2));
        assert_eq!(
            doc["vehicle"]["front"]["damping_ns_per_m"].as_integer(),
            Some(500)
        );
        assert!(doc["vehicle"]["front"].get("damping_ratio").is_none());
        assert_eq!(doc["initial"]["heave_m"].as_float(), Some(0.01));
        for bad in [
            "obstacle.1.diameter_m",
            "obstacle.diameter_m",
            "obstacle.0",
            "run.speed_kmh.x",
            "obstacle.0.kind",
            "vehicle.front",
            "run.0.x",
        ] {
            let e = set_number(&mut doc, bad, 1.0).unwrap_err();
            assert!(
                matches!(e, EditError { ref key, .. } if key == bad),
                "{bad}: {e}"
            );
        }
    }
}
