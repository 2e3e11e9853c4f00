//! `discs compare <scene>`: one scene through several integrators, from the same start, in
//! one recording.

use super::failure::Failure;
use crate::cli::{Comparison, Job};

/// Build the comparison from its checked parameters and run it like a scene.
///
/// # Errors
/// [`Failure::Input`] when the scene rejects its parameters or the list is empty; otherwise
/// as [`super::run::run`].
pub fn compare(c: Comparison) -> Result<(), Failure> {
    let mut scene = discs::scenes::compare(c.entry, &c.params, &c.integrators, &c.dts_s)?;
    // The scene the runs share, for `discs resume`: its runs come from their checkpoints.
    scene.scene_file = discs::scenes::file::SceneFile::of_builtin(c.entry, &c.params)
        .and_then(|f| f.to_toml(&format!("discs compare {} --print-scene", c.entry.name)))
        .ok();
    super::run::run(Job {
        scene: Box::new(scene),
        output: c.output,
        playback: c.playback,
        quiet: c.quiet,
        costs: true,
        notes: Vec::new(),
        resumed: None,
    })?;
    Ok(())
}
