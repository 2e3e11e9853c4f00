//! Where a key sits in a scene file's text: the line an error names.

/// The 1-based line of byte `offset`.
pub(super) fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// One step of a key path: a field, or an index into an array of tables.
fn segments(key: &str) -> Vec<(&str, Option<usize>)> {
    key.split('.')
        .map(|part| match part.split_once('[') {
            Some((name, rest)) => (name, rest.trim_end_matches(']').parse().ok()),
            None => (part, None),
        })
        .collect()
}

/// The byte offset of `key` in the document: of the key itself, or of the deepest part of
/// its path that the document has.
pub(super) fn key_offset(text: &str, key: &str) -> Option<usize> {
    let doc = toml::de::DeTable::parse(text).ok()?;
    let mut table = doc.get_ref();
    let mut found = None;
    for (name, index) in segments(key) {
        let Some((k, v)) = table.iter().find(|(k, _)| k.get_ref() == name) else {
            break;
        };
        found = Some(k.span().start);
        let mut value = v;
        if let (Some(i), toml::de::DeValue::Array(items)) = (index, v.get_ref()) {
            let Some(item) = items.get(i) else { break };
            found = Some(item.span().start);
            value = item;
        }
        match value.get_ref() {
            toml::de::DeValue::Table(t) => table = t,
            _ => break,
        }
    }
    found
}

/// The key path (`run.dt_s`, `disc[1].radius_m`) whose key or value holds byte `offset`:
/// the deepest one, searching every table (a table's own span may cover only its header).
pub(super) fn key_at(text: &str, offset: usize) -> Option<String> {
    fn holds(span: std::ops::Range<usize>, offset: usize) -> bool {
        span.contains(&offset) || span.start == offset
    }
    fn walk(table: &toml::de::DeTable<'_>, offset: usize, prefix: &str) -> Option<String> {
        for (k, v) in table {
            let path = if prefix.is_empty() {
                k.get_ref().to_string()
            } else {
                format!("{prefix}.{}", k.get_ref())
            };
            let inner = match v.get_ref() {
                toml::de::DeValue::Table(t) => walk(t, offset, &path),
                toml::de::DeValue::Array(items) => {
                    items
                        .iter()
                        .enumerate()
                        .find_map(|(i, item)| match item.get_ref() {
                            toml::de::DeValue::Table(t) => {
                                let indexed = format!("{path}[{i}]");
                                walk(t, offset, &indexed)
                                    .or_else(|| holds(item.span(), offset).then_some(indexed))
                            }
                            _ => None,
                        })
                }
                _ => None,
            };
            if inner.is_some() {
                return inner;
            }
            if holds(k.span(), offset) || holds(v.span(), offset) {
                return Some(path);
            }
        }
        None
    }
    let doc = toml::de::DeTable::parse(text).ok()?;
    walk(doc.get_ref(), offset, "")
}

/// The key path (`box.collide`, `disc[0].radius_m`) that line `line` (1-based) of `text` sets,
/// read from the text alone, for a file too broken to parse: the line's `key =`, under the
/// last table header above it (`[box]`, or the n-th `[[disc]]`).
pub(super) fn key_on_line(text: &str, line: usize) -> Option<String> {
    let lines: Vec<&str> = text.lines().collect();
    let here = lines.get(line.checked_sub(1)?)?.trim();
    let key = here.split_once('=')?.0.trim();
    let bare = |k: &str| {
        !k.is_empty()
            && k.chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-' || c == '.')
    };
    if !bare(key) {
        return None;
    }
    let mut table: Option<String> = None;
    for (k, l) in lines[..line - 1].iter().enumerate().rev() {
        let l = l.trim();
        if let Some(name) = l.strip_prefix("[[").and_then(|r| r.strip_suffix("]]")) {
            let name = name.trim();
            let header = format!("[[{name}]]");
            let index = lines[..k]
                .iter()
                .filter(|x| x.trim().replace(' ', "") == header.replace(' ', ""))
                .count();
            table = Some(format!("{name}[{index}]"));
            break;
        }
        if let Some(name) = l.strip_prefix('[').and_then(|r| r.strip_suffix(']')) {
            table = Some(name.trim().to_owned());
            break;
        }
    }
    Some(match table {
        Some(t) => format!("{t}.{key}"),
        None => key.to_owned(),
    })
}
