//! `discs inspect FILE`: what a recording holds, without a viewer.

/// Print the timelines, the blueprint, and every entity with its components and rows, as far
/// as the file reads.
///
/// # Errors
/// When the file cannot be read or is not a recording, and, after the summary, when it is
/// damaged or cut short (exit 1).
pub fn inspect(path: &std::path::Path) -> anyhow::Result<()> {
    let reading = discs::rrd::read_partial(path)?;
    let contents = reading.contents;
    say!(
        "timelines: {}",
        contents
            .timelines
            .iter()
            .cloned()
            .collect::<Vec<_>>()
            .join(", ")
    );
    say!("blueprint chunks: {}", contents.blueprint_chunks);
    for (entity, components) in &contents.components {
        let rows = contents.rows.get(entity).copied().unwrap_or(0);
        let kind = if contents.static_entities.contains(entity) {
            " static"
        } else {
            ""
        };
        say!(
            "{entity}{kind} ({rows} rows): {}",
            components.iter().cloned().collect::<Vec<_>>().join(", ")
        );
    }
    match reading.damage {
        None => Ok(()),
        Some(damage) => Err(anyhow::anyhow!("{}: {damage}", path.display())),
    }
}
