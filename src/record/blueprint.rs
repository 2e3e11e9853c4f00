//! The default layout of a recording: the box, the phase portrait, and the plots.

use super::entities::Entities;
use crate::output::Layout;
use crate::scenes::{Phase, Scene};
use rerun::blueprint::{
    BarChartView, Blueprint, ContainerLike, Horizontal, Spatial2DView, Tabs, TextDocumentView,
    TimeSeriesView, Vertical,
};

/// How the viewer starts playing a recording.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Playback {
    /// Play on the `sim_time` timeline at real speed from the start, looping. The default.
    #[default]
    FromStart,
    /// Follow the newest data: a finished file opens at its last frame, with the whole
    /// curves drawn; a live run is watched as it is computed.
    AtEnd,
}

/// The default layout: the box on the left, energy, drift and speed plots on the right, the
/// side panels collapsed, playing on `sim_time`.
#[must_use]
pub fn blueprint(playback: Playback) -> Blueprint {
    layout(playback, None, Shown::Plain, 1, "Box".to_owned())
}

/// [`blueprint`] for `scene`, with its phase-space view below the box, and the box view
/// pinned to the box (or the grid of boxes) plus a margin of [`BOX_MARGIN`], so its framing
/// never changes between loads. With several runs (a viscosity sweep, `discs compare`), the
/// energy plot shows each run's total only, in the run's colour, so the legend stays readable;
/// the kinetic, potential and dissipated series stay in the recording (`energy/<run>/…`, one
/// click away in the viewer's entity tree).
#[must_use]
pub fn scene_blueprint(playback: Playback, scene: &Scene) -> Layout {
    let totals: Vec<String> = scene
        .runs
        .iter()
        .map(|r| {
            let total = Entities::energy(&r.label, super::entities::EnergyPart::Total);
            format!("+ {}", Entities::origin(&total))
        })
        .collect();
    let contacts = scene.runs.iter().any(|r| r.world.collisions.is_some());
    let sleeping = scene.runs.iter().any(|r| r.world.sleeps());
    let gas = scene.runs.iter().any(|r| r.world.is_metered_gas());
    let sweep = sweeps_dt(scene);
    let granular = scene.runs.iter().any(|r| r.world.is_granular());
    let heights = scene
        .runs
        .iter()
        .any(|r| r.world.is_granular() && r.world.gravity_m_s2() > 0.0);
    let dissipates = scene
        .runs
        .iter()
        .any(|r| r.world.is_granular() && r.world.dissipates());
    let terminal = scene
        .runs
        .iter()
        .any(|r| r.world.terminal_speed_m_s().is_some());
    let shown = Shown::Scene {
        phase: phase_name(scene),
        terminal,
        contacts,
        sleeping,
        gas,
        granular,
        heights,
        dissipates,
        sweep,
    };
    let runs = scene.runs.len();
    let blueprint = layout(
        playback,
        (runs > 1).then_some(totals),
        shown,
        runs,
        box_name(scene),
    );
    Layout {
        blueprint,
        bounds: vec![(Entities::origin(Entities::WORLD), box_bounds_m(scene))],
        hidden_legends: PLOTS.iter().map(|root| Entities::origin(root)).collect(),
    }
}

/// Every plot of a scene's recording. None shows its legend, which covers the data: each
/// view's name says which colour is which series, and with several runs each run's curves
/// take its discs' colour, and the box names each run in it.
pub const PLOTS: [&str; 12] = [
    Entities::ENERGY,
    Entities::LOG_DRIFT,
    Entities::DRIFT,
    Entities::SPEED,
    Entities::MOMENTUM,
    Entities::CONTACTS,
    Entities::SLEEPING,
    Entities::Z,
    Entities::BOLTZMANN_H,
    Entities::GRANULAR_TEMPERATURE,
    Entities::DISSIPATION,
    Entities::HEIGHTS,
];

/// With more runs than this, the runs are a sweep's grid, and the boxes list them in the
/// runs' own order rather than by name ([`tile_ranks`]).
pub const MAX_NAMED_ORDER_RUNS: usize = 6;

/// How the plots of a sweep read their colours, in their names.
const SWEEP_KEY: &str = "colour: integrator, darker: smaller dt";

/// How much the phase-space view scales disc 0's velocity, so that its portrait fills the
/// wide view rather than standing in it as a thin stroke: the view keeps one scale on both
/// axes, and a pile's fall spans 10 m of height but ±14 m/s. Under gravity, with v_y against
/// y, the largest speed expected (the fastest disc's, plus a fall through the whole box) is
/// drawn at 1/[`PHASE_ASPECT`] of the box's height, rounded down to 1, 2 or 5 times a power
/// of ten; a factor within [0.5, 2] is taken as 1, and so is every portrait without a fall.
#[must_use]
pub fn phase_scale(scene: &Scene) -> f64 {
    let (Some(v_m_s), Some(run)) = (fall_speed_m_s(scene), scene.runs.first()) else {
        // Without a fall, a trail's speeds and positions are of one size (an orbit's oval).
        return 1.0;
    };
    let h = run.world.walls.height_m;
    let raw = h / (2.0 * PHASE_ASPECT * v_m_s);
    if (0.5..=2.0).contains(&raw) {
        return 1.0;
    }
    let decade = 10f64.powf(raw.log10().floor());
    let mantissa = [5.0, 2.0, 1.0]
        .into_iter()
        .find(|&m| m * decade <= raw)
        .unwrap_or(1.0);
    mantissa * decade
}

/// The fall's largest speed, m/s: the fastest disc's, plus a fall through the whole box, for
/// a v_y against y portrait under gravity ([`phase_scale`]); `None` for any other.
fn fall_speed_m_s(scene: &Scene) -> Option<f64> {
    let world = &scene.runs.first()?.world;
    let g = world.gravity_m_s2();
    if scene.phase != Phase::Vertical || g <= 0.0 {
        return None;
    }
    let fastest = world
        .discs
        .vel_m_s
        .iter()
        .map(|v| v.length_squared())
        .fold(0.0, f64::max);
    let v_m_s = (fastest + 2.0 * g * world.walls.height_m).sqrt();
    (v_m_s > 0.0 && world.walls.height_m > 0.0).then_some(v_m_s)
}

/// The phase-space view's width over its height, about, at 1400×800 and 1920×1080: what
/// [`phase_scale`] aims the portrait at.
pub const PHASE_ASPECT: f64 = 3.0;

/// The phase-space view's name: [`Phase::title`], with the velocity's scale when it is not 1.
fn phase_name(scene: &Scene) -> String {
    let k = phase_scale(scene);
    if k == 1.0 {
        scene.phase.title().to_owned()
    } else {
        scene
            .phase
            .title()
            .replacen(" (m/s)", &format!(" (m/s) × {k}"), 1)
    }
}

/// The box view's name: `Box`; for a dt sweep, how its grid reads; and when the runs have
/// more than [`crate::scenes::MAX_ARROW_DISCS`] discs, that their velocity arrows are not drawn.
fn box_name(scene: &Scene) -> String {
    let mut name = "Box".to_owned();
    if let (true, Some(per)) = (scene.tiled, Grid::of(scene).per_column) {
        let dts: Vec<String> = scene
            .runs
            .iter()
            .take(per)
            .map(|r| format!("{}", r.world.dt_s))
            .collect();
        name.push_str(&format!(
            ": a column per integrator, rows dt {} s",
            dts.join(", ")
        ));
    }
    if scene
        .runs
        .iter()
        .any(|r| r.world.discs.len() > crate::scenes::MAX_ARROW_DISCS)
    {
        name.push_str(&format!(
            " (no velocity arrows above {} discs)",
            crate::scenes::MAX_ARROW_DISCS
        ));
    }
    name
}

/// The energy plot of one run, its series named by colour ([`super::EnergyPart::color`]).
const ENERGY_KEY: &str = "Energy (J): total grey, kinetic orange, potential blue, dissipated pink";

/// The box view's margin around the walls, as a fraction of the larger extent: room for the
/// velocity arrows of discs at the walls, and for the names above the boxes.
pub const BOX_MARGIN: f64 = 0.14;

/// What the box view shows: [x_min, x_max, y_min, y_max] in the view's coordinates, the box
/// (or, in a tiled recording, the grid of boxes) plus [`BOX_MARGIN`].
#[must_use]
pub fn box_bounds_m(scene: &Scene) -> [f64; 4] {
    let Some(walls) = scene.runs.first().map(|r| r.world.walls) else {
        return [0.0, 1.0, 0.0, 1.0];
    };
    let (w, h) = (walls.width_m as f32, walls.height_m as f32);
    let n = if scene.tiled { scene.runs.len() } else { 1 };
    let grid = Grid::of(scene);
    let (mut x1, mut y1) = (w, h);
    for k in 0..n {
        let [x, y] = grid.offset_m(k, w, h);
        (x1, y1) = (x1.max(x + w), y1.max(y + h));
    }
    let m = BOX_MARGIN * f64::from(x1.max(y1));
    [-m, f64::from(x1) + m, -m, f64::from(y1) + m]
}

/// What a layout shows beside the plots every recording has.
#[derive(Clone, Debug)]
enum Shown {
    /// The box and the plots alone ([`blueprint`]).
    Plain,
    /// A scene's recording: the phase-space view below the box, and the speed plot sharing
    /// tabs with momentum, the contact counts (when `contacts`) and the parameters document.
    Scene {
        /// The phase-space view's name: what it plots ([`phase_name`]).
        phase: String,
        /// Whether any run has a terminal speed (drag), plotted beside the mean speed.
        terminal: bool,
        /// Whether any run has collisions, so that a contacts plot has data.
        contacts: bool,
        /// Whether any run's discs may sleep, so that the sleeping count has data, beside
        /// the contacts.
        sleeping: bool,
        /// Whether any run is a force-free colliding one, whose gas is metered
        /// ([`crate::thermo`]), so that the thermodynamics tab has data.
        gas: bool,
        /// Whether any run is a granular gas ([`crate::world::World::is_granular`]), so that the granular
        /// tab has data.
        granular: bool,
        /// Whether a granular run falls, so that the height histogram has data.
        heights: bool,
        /// Whether a granular run can dissipate, so that the dissipation rate has data.
        dissipates: bool,
        /// Whether the runs sweep dt (`discs compare --dt A,B,…`), so that the
        /// work-precision charts have data ([`crate::sweep`]).
        sweep: bool,
    },
}

/// The layout of `runs` runs, with the energy plot limited to `energy_contents` when given,
/// showing what `shown` says. Each plot's name says which colour is which series: with one
/// run, each series has its own colour; with several, each run's curves take its discs'
/// colour, and a sweep's names say how its shades read.
fn layout(
    playback: Playback,
    energy_contents: Option<Vec<String>>,
    shown: Shown,
    runs: usize,
    box_name: String,
) -> Blueprint {
    let keyed = |name: &str| match runs {
        0 | 1 => name.to_owned(),
        n if n <= MAX_NAMED_ORDER_RUNS => format!("{name}, per run in its colour"),
        _ => format!("{name} ({SWEEP_KEY})"),
    };
    let (contacts_shown, terminal_shown, gas_shown, granular_shown) = match &shown {
        Shown::Scene {
            contacts,
            terminal,
            gas,
            granular,
            ..
        } => (*contacts, *terminal, *gas, *granular),
        Shown::Plain => (false, false, false, false),
    };
    let drift_name = if contacts_shown {
        keyed("Relative drift (E - E0)/|E0|; dim: contact correction")
    } else {
        keyed("Relative drift (E - E0)/|E0|")
    };
    let speed_name = if terminal_shown {
        keyed("Mean speed (m/s); dim: terminal speed")
    } else {
        keyed("Mean speed (m/s)")
    };
    use rerun::blueprint::components::{LoopMode, PanelState, PlayState};
    use rerun::blueprint::{BlueprintPanel, SelectionPanel, TimePanel};
    let time_panel = TimePanel::new()
        .with_state(PanelState::Collapsed)
        .with_timeline("sim_time")
        .with_playback_speed(1.0);
    let time_panel = match playback {
        Playback::FromStart => time_panel
            .with_play_state(PlayState::Playing)
            .with_loop_mode(LoopMode::All),
        Playback::AtEnd => time_panel.with_play_state(PlayState::Following),
    };
    Blueprint::new(
        Horizontal::new([
            match &shown {
                // A sweep shows its work-precision charts below the boxes; the phase space
                // of many runs moves to a tab.
                Shown::Scene { sweep: true, .. } => Vertical::new([
                    Spatial2DView::new(box_name.as_str())
                        .with_origin(Entities::origin(Entities::WORLD))
                        .into(),
                    Horizontal::new([
                        Spatial2DView::new(
                            "|drift| against dt: thick final, thin largest",
                        )
                        .with_origin(Entities::origin(Entities::SWEEP_DT))
                        .into(),
                        Spatial2DView::new(
                            "|drift| against force evaluations",
                        )
                        .with_origin(Entities::origin(Entities::SWEEP_COST))
                        .into(),
                    ])
                    .into(),
                ])
                .with_row_shares([0.55, 0.45])
                .into(),
                Shown::Scene { phase, .. } => Vertical::new([
                    Spatial2DView::new(box_name.as_str())
                        .with_origin(Entities::origin(Entities::WORLD))
                        .into(),
                    Spatial2DView::new(phase.as_str())
                        .with_origin(Entities::origin(Entities::PHASE))
                        .into(),
                ])
                .with_row_shares([0.65, 0.35])
                .into(),
                Shown::Plain => Spatial2DView::new(box_name.as_str())
                    .with_origin(Entities::origin(Entities::WORLD))
                    .into(),
            },
            Vertical::new([
                match energy_contents {
                    Some(totals) => TimeSeriesView::new(keyed("Total energy (J)"))
                        .with_origin(Entities::origin(Entities::ENERGY))
                        .with_contents(totals)
                        .into(),
                    None => TimeSeriesView::new(ENERGY_KEY)
                        .with_origin(Entities::origin(Entities::ENERGY))
                        .into(),
                },
                TimeSeriesView::new(keyed("log₁₀ |drift| (floor 1e-17: exact)"))
                    .with_origin(Entities::origin(Entities::LOG_DRIFT))
                    .into(),
                TimeSeriesView::new(drift_name)
                    .with_origin(Entities::origin(Entities::DRIFT))
                    .into(),
                match shown {
                    // A scene's recording: the other series and the parameters, one tab away.
                    Shown::Scene {
                        contacts,
                        sleeping,
                        gas,
                        granular,
                        heights,
                        dissipates,
                        sweep,
                        phase,
                        ..
                    } => {
                        let mut tabs: Vec<ContainerLike> = vec![
                            TimeSeriesView::new(speed_name)
                                .with_origin(Entities::origin(Entities::SPEED))
                                .into(),
                            TimeSeriesView::new(keyed("p (kg·m/s): x bright, y dim"))
                                .with_origin(Entities::origin(Entities::MOMENTUM))
                                .into(),
                        ];
                        let per_step = || {
                            TimeSeriesView::new(keyed("Contacts per step"))
                                .with_origin(Entities::origin(Entities::CONTACTS))
                        };
                        if contacts && sleeping {
                            tabs.push(
                                Vertical::new([
                                    per_step().into(),
                                    TimeSeriesView::new(keyed("Sleeping discs"))
                                        .with_origin(Entities::origin(Entities::SLEEPING))
                                        .into(),
                                ])
                                .with_name("Contacts, sleep")
                                .into(),
                            );
                        } else if contacts {
                            tabs.push(per_step().into());
                        }
                        if gas {
                            // A gas opens on its thermodynamics: the first tab is the one shown.
                            tabs.insert(
                                0,
                                Vertical::new([
                                    TimeSeriesView::new(
                                        "Z = PA/(NkT): virial green, walls red, hard-disc law grey",
                                    )
                                        .with_origin(Entities::origin(Entities::Z))
                                        .into(),
                                    Spatial2DView::new(
                                        "Speeds (fraction of discs per m/s): measured orange, Maxwell–Boltzmann grey",
                                    )
                                    .with_origin(Entities::origin(Entities::SPEEDS))
                                    .into(),
                                ])
                                .with_name("Thermodynamics")
                                .into(),
                            );
                            tabs.insert(
                                1,
                                TimeSeriesView::new(
                                    "Boltzmann's H of v·√(m/kT): falls to −ln 2π − 1 = −2.84",
                                )
                                .with_origin(Entities::origin(Entities::BOLTZMANN_H))
                                .into(),
                            );
                        }
                        if granular {
                            // A granular run opens on its temperature, its dissipation and,
                            // under gravity, its heights.
                            let temperature: ContainerLike =
                                TimeSeriesView::new("Granular temperature (J)")
                                    .with_origin(Entities::origin(Entities::GRANULAR_TEMPERATURE))
                                    .into();
                            let mut views: Vec<ContainerLike> = vec![if dissipates {
                                Horizontal::new([
                                    temperature,
                                    TimeSeriesView::new("Dissipation rate (W)")
                                        .with_origin(Entities::origin(Entities::DISSIPATION))
                                        .into(),
                                ])
                                .into()
                            } else {
                                temperature
                            }];
                            if heights {
                                views.push(
                                    BarChartView::new(
                                        "Heights (fraction of discs per m, floor left); grey: the barometric law while the discs move",
                                    )
                                    .with_origin(Entities::origin(Entities::HEIGHTS))
                                    .into(),
                                );
                            }
                            // The heights below, across the column, so that their name fits.
                            tabs.insert(0, Vertical::new(views).with_name("Granular gas").into());
                        }
                        if sweep {
                            tabs.push(
                                Spatial2DView::new(phase.as_str())
                                    .with_origin(Entities::origin(Entities::PHASE))
                                    .into(),
                            );
                        }
                        tabs.push(
                            TextDocumentView::new("Parameters")
                                .with_origin(Entities::origin(Entities::PARAMETERS))
                                .into(),
                        );
                        Tabs::new(tabs).into()
                    }
                    Shown::Plain => TimeSeriesView::new("Mean speed (m/s)")
                        .with_origin(Entities::origin(Entities::SPEED))
                        .into(),
                },
            ])
            .with_row_shares(if gas_shown || granular_shown {
                // A gas's thermodynamics take half the column: Z and the speeds need room, as
                // a granular run's temperature, dissipation and heights do.
                [0.17, 0.17, 0.16, 0.5]
            } else {
                [0.25; 4]
            })
            .into(),
        ])
        .with_column_shares([0.55, 0.45]),
    )
    .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
    .with_time_panel(time_panel)
}

/// Each run's place in the grid of a tiled recording. With at most [`MAX_NAMED_ORDER_RUNS`]
/// runs, its rank when the runs are sorted as the viewer sorts their entity paths
/// (naturally: `midpoint` before `rk4` before `semi-implicit-euler`), so that the boxes and
/// the viewer's entity tree list the runs in one order; with more, the runs' own order (a
/// sweep's dt as given).
#[must_use]
pub fn tile_ranks(scene: &Scene) -> Vec<usize> {
    let path = |k: usize| rerun::EntityPath::from(Entities::run(&scene.runs[k].label));
    let mut order: Vec<usize> = (0..scene.runs.len()).collect();
    if scene.runs.len() <= MAX_NAMED_ORDER_RUNS {
        order.sort_by_key(|&k| path(k));
    }
    let mut ranks = vec![0; order.len()];
    for (rank, &k) in order.iter().enumerate() {
        ranks[k] = rank;
    }
    ranks
}

/// Where run `k` of `n` is drawn in a tiled recording ([`Scene::tiled`]): a grid of W×H
/// boxes ([`Grid::square`]), in the view's y-down coordinates.
#[must_use]
pub fn tile_offset_m(k: usize, n: usize, w: f32, h: f32) -> [f32; 2] {
    Grid::square(n).offset_m(k, w, h)
}

/// Whether `scene`'s runs sweep dt (`discs compare --dt A,B,…`): not all run at the first's.
fn sweeps_dt(scene: &Scene) -> bool {
    scene
        .runs
        .first()
        .is_some_and(|first| scene.runs.iter().any(|r| r.world.dt_s != first.world.dt_s))
}

/// The grid of a tiled recording's boxes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// Boxes per row.
    pub columns: usize,
    /// For a dt sweep, the runs of each integrator: a column each, one row per dt, the
    /// column named once above its top box and its boxes not. `None`: a row-major grid, each
    /// box named above it.
    pub per_column: Option<usize>,
}

/// The gap between two boxes, as a fraction of the larger side.
const TILE_GAP: f32 = 0.05;
/// The gap between two rows whose boxes are each named, as a fraction of the larger side:
/// room for the names of the lower row.
const NAMED_ROW_GAP: f32 = 0.18;

impl Grid {
    /// ⌈√n⌉ columns, row-major, each box named above it; up to three boxes in one row, so
    /// that no name sits between two rows of small boxes.
    #[must_use]
    pub fn square(n: usize) -> Self {
        Grid {
            columns: if n <= 3 {
                n.max(1)
            } else {
                (n as f64).sqrt().ceil() as usize
            },
            per_column: None,
        }
    }

    /// The grid of `scene`'s boxes: a dt sweep's one column per integrator and one row per
    /// dt, so that only the top row is named and no name runs into another; else
    /// [`Grid::square`].
    #[must_use]
    pub fn of(scene: &Scene) -> Self {
        let n = scene.runs.len();
        let Some(first) = scene.runs.first() else {
            return Self::square(n);
        };
        let per = scene
            .runs
            .iter()
            .take_while(|r| r.world.integrator == first.world.integrator)
            .count();
        if sweeps_dt(scene) && per > 1 && n.is_multiple_of(per) {
            Grid {
                columns: n / per,
                per_column: Some(per),
            }
        } else {
            Self::square(n)
        }
    }

    /// Whether box `k` carries a name: every box, or a sweep's top row.
    #[must_use]
    pub fn named(self, k: usize) -> bool {
        self.per_column.is_none_or(|per| k.is_multiple_of(per))
    }

    /// Where box `k` goes, for W×H boxes, in the view's y-down coordinates.
    #[must_use]
    pub fn offset_m(self, k: usize, w: f32, h: f32) -> [f32; 2] {
        let side = w.max(h);
        let (column, row, row_gap) = match self.per_column {
            Some(per) => (k / per, k % per, TILE_GAP),
            None => (k % self.columns, k / self.columns, NAMED_ROW_GAP),
        };
        [
            column as f32 * (w + TILE_GAP * side),
            row as f32 * (h + row_gap * side),
        ]
    }
}
