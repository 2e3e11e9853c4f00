//! The default layout of a recording: the box, the phase portrait, and the plots.

use super::Entities;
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
    layout(playback, None, Shown::Plain, false)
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
            let total = Entities::energy(&r.label, super::EnergyPart::Total);
            format!("+ {}", Entities::origin(&total))
        })
        .collect();
    let contacts = scene.runs.iter().any(|r| r.world.collisions.is_some());
    let sleeping = scene
        .runs
        .iter()
        .any(|r| r.world.collisions.as_ref().is_some_and(|c| c.sleeps()));
    let gas = scene.runs.iter().any(|r| r.world.is_metered_gas());
    let sweep = scene.runs.iter().any(|r| {
        scene
            .runs
            .first()
            .is_some_and(|f| f.world.dt_s != r.world.dt_s)
    });
    let granular = scene.runs.iter().any(|r| r.world.is_granular());
    let heights = scene
        .runs
        .iter()
        .any(|r| r.world.is_granular() && r.world.gravity_m_s2() > 0.0);
    let dissipates = scene
        .runs
        .iter()
        .any(|r| r.world.is_granular() && r.world.dissipates());
    let shown = Shown::Scene {
        phase: scene.phase,
        contacts,
        sleeping,
        gas,
        granular,
        heights,
        dissipates,
        sweep,
    };
    let many = scene.runs.len() > MAX_LEGEND_SERIES;
    let blueprint = layout(
        playback,
        (scene.runs.len() > 1).then_some(totals),
        shown,
        many,
    );
    let hidden_legends = if many {
        [Entities::ENERGY, Entities::LOG_DRIFT, Entities::DRIFT]
            .iter()
            .map(|root| Entities::origin(root))
            .collect()
    } else {
        Vec::new()
    };
    Layout {
        blueprint,
        bounds: vec![(Entities::origin(Entities::WORLD), box_bounds_m(scene))],
        hidden_legends,
    }
}

/// A plot with more series than this hides its legend, which would cover the data and still
/// not name them all; its name says how to read the colours, and each box names its run.
pub const MAX_LEGEND_SERIES: usize = 6;

/// How a plot of many runs reads its colours, in its name.
const COLOUR_KEY: &str = "colour: integrator, darker: smaller dt; each box names its run";

/// The box view's margin around the walls, as a fraction of the larger extent: room for the
/// velocity arrows of discs at the walls.
pub const BOX_MARGIN: f64 = 0.08;

/// What the box view shows: [x_min, x_max, y_min, y_max] in the view's coordinates, the box
/// (or, in a tiled recording, the grid of boxes) plus [`BOX_MARGIN`].
#[must_use]
pub fn box_bounds_m(scene: &Scene) -> [f64; 4] {
    let Some(walls) = scene.runs.first().map(|r| r.world.walls) else {
        return [0.0, 1.0, 0.0, 1.0];
    };
    let (w, h) = (walls.width_m as f32, walls.height_m as f32);
    let n = if scene.tiled { scene.runs.len() } else { 1 };
    let (mut x1, mut y1) = (w, h);
    for k in 0..n {
        let [x, y] = tile_offset_m(k, n, w, h);
        (x1, y1) = (x1.max(x + w), y1.max(y + h));
    }
    let m = BOX_MARGIN * f64::from(x1.max(y1));
    [-m, f64::from(x1) + m, -m, f64::from(y1) + m]
}

/// What a layout shows beside the plots every recording has.
#[derive(Clone, Copy, Debug)]
enum Shown {
    /// The box and the plots alone ([`blueprint`]).
    Plain,
    /// A scene's recording: the phase-space view below the box, and the speed plot sharing
    /// tabs with momentum, the contact counts (when `contacts`) and the parameters document.
    Scene {
        /// What the phase-space view plots.
        phase: Phase,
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

/// The layout, with the energy plot limited to `energy_contents` when given, showing what
/// `shown` says; the plots of `many` runs say in their names how to read the colours.
fn layout(
    playback: Playback,
    energy_contents: Option<Vec<String>>,
    shown: Shown,
    many: bool,
) -> Blueprint {
    let keyed = |name: &str| {
        if many {
            format!("{name} ({COLOUR_KEY})")
        } else {
            name.to_owned()
        }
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
            match shown {
                // A sweep shows its work-precision charts below the boxes; the phase space
                // of many runs moves to a tab.
                Shown::Scene { sweep: true, .. } => Vertical::new([
                    Spatial2DView::new("Box")
                        .with_origin(Entities::origin(Entities::WORLD))
                        .into(),
                    Horizontal::new([
                        Spatial2DView::new(
                            "log₁₀ |drift| (up: larger) against log₁₀ dt: thick final, thin largest, darker dot: smaller dt",
                        )
                        .with_origin(Entities::origin(Entities::SWEEP_DT))
                        .into(),
                        Spatial2DView::new(
                            "log₁₀ |drift| against log₁₀ force evaluations (right: costlier)",
                        )
                        .with_origin(Entities::origin(Entities::SWEEP_COST))
                        .into(),
                    ])
                    .into(),
                ])
                .with_row_shares([0.55, 0.45])
                .into(),
                Shown::Scene { phase, .. } => Vertical::new([
                    Spatial2DView::new("Box")
                        .with_origin(Entities::origin(Entities::WORLD))
                        .into(),
                    Spatial2DView::new(phase.title())
                        .with_origin(Entities::origin(Entities::PHASE))
                        .into(),
                ])
                .with_row_shares([0.65, 0.35])
                .into(),
                Shown::Plain => Spatial2DView::new("Box")
                    .with_origin(Entities::origin(Entities::WORLD))
                    .into(),
            },
            Vertical::new([
                match energy_contents {
                    Some(totals) => TimeSeriesView::new(keyed("Total energy per run (J)"))
                        .with_origin(Entities::origin(Entities::ENERGY))
                        .with_contents(totals)
                        .into(),
                    None => TimeSeriesView::new("Energy (J)")
                        .with_origin(Entities::origin(Entities::ENERGY))
                        .into(),
                },
                TimeSeriesView::new(keyed("log₁₀ |drift| (floor 1e-17: exact)"))
                    .with_origin(Entities::origin(Entities::LOG_DRIFT))
                    .into(),
                TimeSeriesView::new(keyed("Relative drift (E - E0)/|E0|"))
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
                    } => {
                        let mut tabs: Vec<ContainerLike> = vec![
                            TimeSeriesView::new("Speed (m/s)")
                                .with_origin(Entities::origin(Entities::SPEED))
                                .into(),
                            TimeSeriesView::new("Momentum (kg·m/s)")
                                .with_origin(Entities::origin(Entities::MOMENTUM))
                                .into(),
                        ];
                        let per_step = || {
                            TimeSeriesView::new("Contacts per step")
                                .with_origin(Entities::origin(Entities::CONTACTS))
                        };
                        if contacts && sleeping {
                            tabs.push(
                                Vertical::new([
                                    per_step().into(),
                                    TimeSeriesView::new("Sleeping discs")
                                        .with_origin(Entities::origin(Entities::SLEEPING))
                                        .into(),
                                ])
                                .with_name("Contacts and sleeping discs")
                                .into(),
                            );
                        } else if contacts {
                            tabs.push(per_step().into());
                        }
                        if gas {
                            // A gas opens on its thermodynamics: the first tab is the one shown.
                            tabs.insert(
                                0,
                                Horizontal::new([
                                    TimeSeriesView::new("Z = PA/(NkT): virial, walls, hard discs")
                                        .with_origin(Entities::origin(Entities::Z))
                                        .into(),
                                    BarChartView::new(
                                        "Speeds (per m/s), orange, and Maxwell–Boltzmann, grey",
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
                                Vertical::new([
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
                                        "Heights (per m, floor left), blue, and the barometric law, grey",
                                    )
                                    .with_origin(Entities::origin(Entities::HEIGHTS))
                                    .into(),
                                );
                            }
                            tabs.insert(0, Horizontal::new(views).with_name("Granular gas").into());
                        }
                        if sweep {
                            tabs.insert(
                                0,
                                BarChartView::new("Force evaluations per run, in the boxes' order")
                                    .with_origin(Entities::origin(Entities::SWEEP_EVALUATIONS))
                                    .into(),
                            );
                            tabs.push(
                                Spatial2DView::new(phase.title())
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
                    Shown::Plain => TimeSeriesView::new("Speed (m/s)")
                        .with_origin(Entities::origin(Entities::SPEED))
                        .into(),
                },
            ])
            .into(),
        ])
        .with_column_shares([0.55, 0.45]),
    )
    .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
    .with_time_panel(time_panel)
}

/// Each run's place in the grid of a tiled recording. Where the plots show their legends (at
/// most [`MAX_LEGEND_SERIES`] runs), its rank when the runs are sorted as the viewer sorts
/// their entity paths (naturally: `midpoint` before `rk4` before `semi-implicit-euler`), so
/// that the boxes and the legends list the runs in one order; with more runs, where the
/// legends are hidden, the runs' own order (a sweep's dt as given).
#[must_use]
pub fn tile_ranks(scene: &Scene) -> Vec<usize> {
    let path = |k: usize| rerun::EntityPath::from(Entities::run(&scene.runs[k].label));
    let mut order: Vec<usize> = (0..scene.runs.len()).collect();
    if scene.runs.len() <= MAX_LEGEND_SERIES {
        order.sort_by_key(|&k| path(k));
    }
    let mut ranks = vec![0; order.len()];
    for (rank, &k) in order.iter().enumerate() {
        ranks[k] = rank;
    }
    ranks
}

/// Where run `k` of `n` is drawn in a tiled recording ([`Scene::tiled`]): a grid of
/// ⌈√n⌉ columns of W×H boxes with a gap of 5% of the larger side, in the view's y-down
/// coordinates.
#[must_use]
pub fn tile_offset_m(k: usize, n: usize, w: f32, h: f32) -> [f32; 2] {
    let cols = (n as f64).sqrt().ceil().max(1.0) as usize;
    let gap = 0.05 * w.max(h);
    [(k % cols) as f32 * (w + gap), (k / cols) as f32 * (h + gap)]
}
