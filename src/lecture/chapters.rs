//! What the lecture's chapters are and what their texts quote: the chapters' roots and titles,
//! the assignment's tasks as chapter 4 runs them, and the figures the runs give.

/// Bounces after which chapter 2 reads the energies.
pub const BOUNCES: usize = 10;

/// The chapters, in the lecture's order: (root, tab title, the lecture's Polish heading).
pub const CHAPTERS: [(&str, &str, &str); 4] = [
    ("taylor", "1. The Taylor series", "Teoria: Szereg Taylora"),
    (
        "step",
        "2. From the series to a step",
        "Metoda Eulera · Aplikacja w animacji (odbijająca się piłka)",
    ),
    (
        "better",
        "3. Better steps",
        "Dalej: Metoda MidPoint · Metoda RK4 · Metoda Verleta",
    ),
    ("tasks", "4. The assignment", "Zadania „Dyski”"),
];

/// One run's figures: its label, largest |drift| over its frames, final drift and force
/// evaluations.
#[derive(Clone, Debug, PartialEq)]
pub struct RunFigures {
    /// The run's label (`rk4`, `mu_0.1`).
    pub label: String,
    /// Largest |relative drift| over the reported frames.
    pub largest_drift: f64,
    /// Relative drift at the last step.
    pub final_drift: f64,
    /// Force evaluations.
    pub force_evaluations: u64,
    /// Discs asleep at the end, of how many.
    pub asleep: (usize, usize),
}

/// Every figure the chapters' texts quote.
#[derive(Clone, Debug, PartialEq)]
pub struct Facts {
    /// |f − Tₙ| at π − 1 and π + 1, for each of [`super::DEGREES`].
    pub taylor_errors: [[f64; 3]; 2],
    /// The lecture loop's relative energy change after [`BOUNCES`] bounces.
    pub lecture_gain: f64,
    /// The event-exact bounce's largest |drift| over its first [`BOUNCES`] bounces.
    pub exact_drift: f64,
    /// Chapter 3: per scene (`ball`, `orbit`), each method's figures.
    pub better: Vec<(String, Vec<RunFigures>)>,
    /// Chapter 4: per task (`1. bounce`, …), each run's figures.
    pub tasks: Vec<(String, Vec<RunFigures>)>,
}

/// The assignment's tasks as chapter 4 runs them: (task, scene, restitution when not the
/// scene's own). Task 4 runs twice: elastic, and at e = 0.5, where the pile comes to rest.
pub const TASKS: [(&str, &str, Option<f64>); 6] = [
    ("1", "bounce", None),
    ("2", "discs", None),
    ("3", "drag", None),
    ("4", "collisions", None),
    ("4b", "collisions", Some(0.5)),
    ("5", "orbit", None),
];

/// Each task's colour in chapter 4's drift plot and on its box's name, no two alike: grey,
/// orange, the drag lanes' own (red, green, blue), yellow, pink and cyan.
pub const TASK_COLOURS: [Option<[u8; 3]>; 6] = [
    Some(crate::record::NEUTRAL_RGB),
    Some([230, 159, 0]),
    None,
    Some([240, 228, 66]),
    Some([204, 121, 167]),
    Some([0, 200, 200]),
];
