//! A small JSON-schema checker for the subset `schemars` emits (draft 2020-12): `$ref` into
//! `$defs`, `type` (one or a list), `properties` / `required` (objects are closed: a key the
//! schema does not declare is an error), `items`, `prefixItems`, `minItems` / `maxItems`,
//! `anyOf` / `oneOf` (some branch matches), `allOf`, `enum`, `const`, `minimum` / `maximum`.
//! Numbers must be finite; "integer" must be a whole number.

use serde_json::Value;
use std::collections::BTreeSet;

/// Whether `v` matches `schema` (a root schema with its `$defs`); the first mismatch found.
pub fn check(v: &Value, schema: &Value) -> Result<(), String> {
    at(v, schema, schema, "$")
}

fn resolve<'a>(s: &'a Value, root: &'a Value) -> Result<&'a Value, String> {
    match s.get("$ref").and_then(Value::as_str) {
        Some(r) => {
            let name = r
                .strip_prefix("#/$defs/")
                .ok_or_else(|| format!("unsupported $ref {r}"))?;
            let target = root["$defs"]
                .get(name)
                .ok_or_else(|| format!("no $defs/{name}"))?;
            resolve(target, root)
        }
        None => Ok(s),
    }
}

fn type_matches(v: &Value, t: &str) -> bool {
    match t {
        "null" => v.is_null(),
        "boolean" => v.is_boolean(),
        "string" => v.is_string(),
        "array" => v.is_array(),
        "object" => v.is_object(),
        "number" => v.as_f64().is_some_and(f64::is_finite),
        "integer" => v.is_i64() || v.is_u64(),
        _ => false,
    }
}

/// The keys `s` declares: its `properties` and those of its `allOf` members.
fn declared(s: &Value, root: &Value) -> Result<BTreeSet<String>, String> {
    let mut keys: BTreeSet<String> = s
        .get("properties")
        .and_then(Value::as_object)
        .map(|p| p.keys().cloned().collect())
        .unwrap_or_default();
    for m in s
        .get("allOf")
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
    {
        keys.extend(declared(resolve(m, root)?, root)?);
    }
    Ok(keys)
}

fn at(v: &Value, s: &Value, root: &Value, path: &str) -> Result<(), String> {
    if let Value::Bool(b) = s {
        return if *b {
            Ok(())
        } else {
            Err(format!("{path}: nothing matches `false`"))
        };
    }
    let s = resolve(s, root)?;
    for key in s.as_object().into_iter().flat_map(|o| o.keys()) {
        let known = [
            "$schema",
            "$defs",
            "$ref",
            "title",
            "description",
            "type",
            "properties",
            "required",
            "additionalProperties",
            "items",
            "prefixItems",
            "minItems",
            "maxItems",
            "anyOf",
            "oneOf",
            "allOf",
            "enum",
            "const",
            "minimum",
            "maximum",
            "format",
            "default",
        ];
        if !known.contains(&key.as_str()) {
            return Err(format!(
                "{path}: the checker does not know the keyword `{key}`"
            ));
        }
    }
    if let Some(t) = s.get("type") {
        let ok = match t {
            Value::String(t) => type_matches(v, t),
            Value::Array(ts) => ts
                .iter()
                .filter_map(Value::as_str)
                .any(|t| type_matches(v, t)),
            _ => false,
        };
        if !ok {
            return Err(format!("{path}: {v} is not of type {t}"));
        }
    }
    if let Some(e) = s.get("enum").and_then(Value::as_array)
        && !e.contains(v)
    {
        return Err(format!("{path}: {v} is not one of {e:?}"));
    }
    if let Some(c) = s.get("const")
        && c != v
    {
        return Err(format!("{path}: {v} is not {c}"));
    }
    if let Some(x) = v.as_f64() {
        if let Some(m) = s.get("minimum").and_then(Value::as_f64)
            && x < m
        {
            return Err(format!("{path}: {x} < minimum {m}"));
        }
        if let Some(m) = s.get("maximum").and_then(Value::as_f64)
            && x > m
        {
            return Err(format!("{path}: {x} > maximum {m}"));
        }
    }
    for key in ["anyOf", "oneOf"] {
        if let Some(bs) = s.get(key).and_then(Value::as_array) {
            let errors: Vec<String> = bs
                .iter()
                .filter_map(|b| at(v, b, root, path).err())
                .collect();
            if errors.len() == bs.len() {
                return Err(format!(
                    "{path}: no branch of {key} matches: [{}]",
                    errors.join("; ")
                ));
            }
        }
    }
    if let Some(o) = v.as_object()
        && (s.get("properties").is_some() || s.get("allOf").is_some())
    {
        let open = matches!(
            s.get("additionalProperties"),
            Some(Value::Bool(true)) | Some(Value::Object(_))
        );
        let keys = declared(s, root)?;
        if !open && let Some(k) = o.keys().find(|k| !keys.contains(*k)) {
            return Err(format!("{path}: key `{k}` is not declared by the schema"));
        }
        for r in s
            .get("required")
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
        {
            let r = r.as_str().unwrap_or_default();
            if !o.contains_key(r) {
                return Err(format!("{path}: required key `{r}` is missing"));
            }
        }
        if let Some(ps) = s.get("properties").and_then(Value::as_object) {
            for (k, ps) in ps {
                if let Some(x) = o.get(k) {
                    at(x, ps, root, &format!("{path}.{k}"))?;
                }
            }
        }
    }
    if let Some(ms) = s.get("allOf").and_then(Value::as_array) {
        // each member's own keywords, without its closedness (the keys are the union's)
        for m in ms {
            let m = resolve(m, root)?;
            let mut open = m.clone();
            if let Some(o) = open.as_object_mut() {
                o.insert("additionalProperties".into(), Value::Bool(true));
            }
            at(v, &open, root, path)?;
        }
    }
    if let Some(a) = v.as_array() {
        let n = a.len() as u64;
        if let Some(m) = s.get("minItems").and_then(Value::as_u64)
            && n < m
        {
            return Err(format!("{path}: {n} items < minItems {m}"));
        }
        if let Some(m) = s.get("maxItems").and_then(Value::as_u64)
            && n > m
        {
            return Err(format!("{path}: {n} items > maxItems {m}"));
        }
        let prefix = s.get("prefixItems").and_then(Value::as_array);
        for (i, x) in a.iter().enumerate() {
            let p = format!("{path}[{i}]");
            match prefix.and_then(|ps| ps.get(i)) {
                Some(ps) => at(x, ps, root, &p)?,
                None => {
                    if let Some(is) = s.get("items") {
                        at(x, is, root, &p)?;
                    }
                }
            }
        }
    }
    Ok(())
}

/// The output keys a schema declares, per top-level variant (its `$defs` name, or "output"):
/// dotted paths (`a.b`, `a[].c`), `?` after a key that may be absent or null.
pub fn output_keys(schema: &Value) -> Vec<(String, Vec<String>)> {
    let root = schema;
    let variants: Vec<(String, &Value)> = match schema.get("anyOf").and_then(Value::as_array) {
        Some(bs) => bs
            .iter()
            .map(|b| {
                let name = b["$ref"]
                    .as_str()
                    .map_or("output", |r| r.trim_start_matches("#/$defs/"));
                (format!("`{name}`"), b)
            })
            .collect(),
        None => vec![("output".to_string(), schema)],
    };
    variants
        .into_iter()
        .map(|(name, s)| {
            let mut keys = Vec::new();
            collect(s, root, "", &mut keys, 0);
            keys.sort();
            (name, keys)
        })
        .collect()
}

/// The object schemas `s` stands for (through `$ref`, `anyOf`, `oneOf`, `allOf`, arrays'
/// `items`), and whether it may be null.
fn objects<'a>(s: &'a Value, root: &'a Value, out: &mut Vec<&'a Value>) -> bool {
    let Ok(s) = resolve(s, root) else {
        return false;
    };
    let mut nullable = match s.get("type") {
        Some(Value::String(t)) => t == "null",
        Some(Value::Array(ts)) => ts.iter().any(|t| t == "null"),
        _ => false,
    };
    if s.get("properties").is_some() {
        out.push(s);
    }
    for key in ["anyOf", "oneOf", "allOf"] {
        for b in s.get(key).and_then(Value::as_array).into_iter().flatten() {
            nullable |= objects(b, root, out);
        }
    }
    nullable
}

fn collect(s: &Value, root: &Value, prefix: &str, keys: &mut Vec<String>, depth: usize) {
    if depth > 8 {
        return;
    }
    let mut objs = Vec::new();
    objects(s, root, &mut objs);
    let mut seen = BTreeSet::new();
    // required: by every object shape that `s` may be
    let required = |k: &str| {
        objs.iter().all(|o| {
            o.get("required")
                .and_then(Value::as_array)
                .is_some_and(|r| r.iter().any(|x| x == k))
        })
    };
    for o in &objs {
        for (k, ps) in o["properties"].as_object().into_iter().flatten() {
            if !seen.insert(k.clone()) {
                continue;
            }
            let mut inner = Vec::new();
            let nullable = objects(ps, root, &mut inner);
            let optional = nullable || !required(k);
            let path = format!("{prefix}{k}");
            keys.push(format!("{path}{}", if optional { "?" } else { "" }));
            // nested objects, and objects inside arrays (items, to any depth)
            let mut elem = resolve(ps, root).ok();
            let mut p = path.clone();
            while let Some(e) = elem {
                if let Some(items) = e.get("items") {
                    p.push_str("[]");
                    elem = resolve(items, root).ok();
                } else {
                    break;
                }
            }
            collect(ps, root, &format!("{path}."), keys, depth + 1);
            if p != path
                && let Some(e) = elem
            {
                collect(e, root, &format!("{p}."), keys, depth + 1);
            }
        }
    }
}
