//! What the command line asks for, checked: the [`Action`] `main` dispatches.

use discs::integrators::Integrator;
use discs::output::Output;
use discs::record::Playback;
use discs::scenes::{Scene, SceneEntry, SceneParams};
use std::path::PathBuf;

/// What the user asked for, fully checked.
pub enum Action {
    /// Print the scene table.
    List,
    /// Write the lecture's recording.
    Lecture {
        /// Where it goes, checked.
        output: Output,
        /// The one chapter to show (1-based), or all of them.
        chapter: Option<usize>,
    },
    /// Print the scene parameters as a Markdown table.
    Flags,
    /// Print what a recording holds.
    Inspect(PathBuf),
    /// Run the benchmark at these sizes.
    Bench {
        /// Disc counts.
        sizes: Vec<usize>,
        /// The folder whose `performance.md` gets the tables, if any.
        out: Option<PathBuf>,
    },
    /// Run the long-run memory benchmark.
    BenchLongRuns {
        /// The folder whose `performance.md` gets the tables, if any.
        out: Option<PathBuf>,
    },
    /// Run the collisions scene's whole default run at these sizes.
    BenchPile {
        /// Disc counts.
        sizes: Vec<usize>,
        /// Restitutions, a row per size each.
        restitutions: Vec<f64>,
        /// Models of the collapse, a row per size and restitution each.
        models: Vec<discs::law::CollapseModel>,
        /// The folder whose `performance.md` gets the tables, if any.
        out: Option<PathBuf>,
    },
    /// Measure the settled collisions pile at these sizes, restitutions and seeds.
    BenchFidelity {
        /// Disc counts.
        sizes: Vec<usize>,
        /// Restitutions, a row per size each.
        restitutions: Vec<f64>,
        /// Seeds, a row per size and restitution each.
        seeds: Vec<u64>,
        /// Models of the collapse, a row per size, restitution and seed each; with two, the second's means
        /// are set against the first's.
        models: Vec<discs::law::CollapseModel>,
        /// The folder whose `physics.md` gets the table, if any.
        out: Option<PathBuf>,
    },
    /// Run the collisions pile here and in the rapier harness, side by side.
    BenchVsRapier {
        /// The harness's executable.
        bin: PathBuf,
        /// Disc counts.
        sizes: Vec<usize>,
        /// Restitutions, a row per size each.
        restitutions: Vec<f64>,
        /// Only the first this many seconds of each pile, on both sides (`None` for the whole
        /// run), and rapier's wall limit.
        span: discs::bench::rapier::Span,
        /// The folder whose `performance.md` gets the table, if any.
        out: Option<PathBuf>,
    },
    /// Run the accuracy lab for these integrators, writing into this folder.
    Accuracy {
        /// The output folder: an existing folder, or a path where nothing is yet.
        out: PathBuf,
        /// The integrators to include.
        integrators: Vec<Integrator>,
    },
    /// Run a scene.
    Run(Job),
    /// Print a scene file.
    PrintScene(String),
    /// Run one scene through several integrators (boxed: it carries the scene's parameters).
    Compare(Box<Comparison>),
}

/// A scene run, fully checked: its scene, where its recording goes and how it is shown.
pub struct Job {
    /// The scene, built from checked parameters (boxed: it is far larger than the other
    /// actions).
    pub scene: Box<Scene>,
    /// Where the recording goes, checked.
    pub output: Output,
    /// How the viewer starts playing it.
    pub playback: Playback,
    /// Whether to print progress and the summary.
    pub quiet: bool,
    /// Whether the summary gives each run's measured cost (for comparisons).
    pub costs: bool,
    /// Lines to print before the run (`discs resume`: which checkpoint each run goes on
    /// from, and a truncated file's note).
    pub notes: Vec<String>,
    /// For a resumed run, what the summary line says of it: where it resumed from, and any
    /// parameter it changed.
    pub resumed: Option<String>,
}

/// `discs compare`: the scene's checked parameters, the integrators, and the run settings.
pub struct Comparison {
    /// The scene to compare on.
    pub entry: &'static SceneEntry,
    /// Its parameters, the scene's defaults overridden by the flags.
    pub params: SceneParams,
    /// The integrators, in the order given.
    pub integrators: Vec<Integrator>,
    /// The time steps of a dt sweep, in seconds (empty: the scene's dt).
    pub dts_s: Vec<f64>,
    /// Where the recording goes, checked.
    pub output: Output,
    /// How the viewer starts playing it.
    pub playback: Playback,
    /// Whether to print progress and the summary.
    pub quiet: bool,
}
