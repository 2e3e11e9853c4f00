//! `discs inspect FILE`: what a recording holds, without a viewer.

use super::failure::Failure;
use discs::error::InputError;

/// Print the timelines, the blueprint, and every entity with its components and rows, as far
/// as the file reads.
///
/// # Errors
/// [`Failure::Input`] (exit 2) when the file is missing or is not a recording at all;
/// [`Failure::Run`] (exit 1) when it cannot be read, and, after the summary, when it is
/// damaged or cut short.
pub fn inspect(path: &std::path::Path) -> Result<(), Failure> {
    if !path.is_file() {
        return Err(InputError::at(
            path.display().to_string(),
            "no such file: give the path of an .rrd recording",
        )
        .into());
    }
    let (reading, saved) = discs::rrd::read_partial_and_saved(path).map_err(|e| {
        match e.downcast_ref::<discs::rrd::NotARecording>() {
            Some(not) => Failure::Input(InputError::at(
                path.display().to_string(),
                format!("not an .rrd recording: {}", not.reason),
            )),
            None => Failure::Run(e),
        }
    })?;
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
    for run in &saved.runs {
        let list = &saved.checkpoints[run];
        let steps: Vec<String> = list.iter().map(|c| c.step.to_string()).collect();
        let last = list.last().map_or(0.0, |c| c.sim_time_s);
        say!(
            "checkpoints of {run}: step {}; `discs resume {}` goes on from the last, at {last:.3} s",
            steps.join(", "),
            path.display()
        );
    }
    match reading.damage {
        None => Ok(()),
        Some(damage) => Err(Failure::Run(anyhow::anyhow!(
            "{}: {damage}",
            path.display()
        ))),
    }
}
