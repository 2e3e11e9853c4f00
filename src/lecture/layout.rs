//! The lecture's layout: a tab per chapter, each its views beside its text.

use super::chapters::{CHAPTERS, TASKS};
use super::curves::{
    TAYLOR_ERROR_SCALE, TAYLOR_NAME_RIGHT, TAYLOR_X_SCALE, TAYLOR_Y_CLIP, TAYLOR_Y_SCALE,
};
use crate::scenes;
use rerun::blueprint::{
    ContainerLike, Horizontal, Spatial2DView, TextDocumentView, TimeSeriesView, Vertical,
};

/// The lecture's plots, by origin: none shows its legend, which covers the curves; each
/// view's name says which colour is which.
pub const PLOTS: [&str; 5] = [
    "/step/energy",
    "/step/log_drift",
    "/better/ball/log_drift",
    "/better/orbit/log_drift",
    "/tasks",
];

/// The lecture's layout: one tab per chapter, each its views beside its text; only chapter
/// `only` (1-based) when given. Chapter 1's plots are framed to show their axes' numbers and
/// their curves' names, and chapter 2's boxes whole; no plot shows a legend ([`PLOTS`]).
#[must_use]
pub fn layout(only: Option<usize>) -> crate::output::Layout {
    let (lo, hi) = (
        -TAYLOR_Y_CLIP * TAYLOR_Y_SCALE,
        TAYLOR_Y_CLIP * TAYLOR_Y_SCALE,
    );
    let right = 3.0 * TAYLOR_X_SCALE + 2.0 * f64::from(TAYLOR_NAME_RIGHT) + 0.3;
    let bottom = 16.0 * TAYLOR_ERROR_SCALE;
    // Chapter 2's two boxes side by side, framed whole with their names above them.
    let ball = scenes::find("ball").map(|e| (e.defaults)());
    let (w, h) = ball.map_or((10.0, 10.0), |p| (p.width_m, p.height_m));
    let [x1, _] = crate::record::tile_offset_m(1, 2, w as f32, h as f32);
    let margin = crate::record::BOX_MARGIN * w.max(h);
    crate::output::Layout {
        blueprint: blueprint(only),
        bounds: vec![
            (
                "/taylor/curves".to_owned(),
                [-3.9, right, lo - 0.2, hi * 1.2],
            ),
            (
                "/taylor/errors".to_owned(),
                [-3.9, right, -0.3, bottom * 1.12],
            ),
            (
                "/step/world".to_owned(),
                [-margin, f64::from(x1) + w + margin, -margin, h + margin],
            ),
        ],
        hidden_legends: PLOTS.iter().map(|&p| p.to_owned()).collect(),
    }
}

/// The lecture's views and panels ([`layout`]).
#[must_use]
pub fn blueprint(only: Option<usize>) -> rerun::blueprint::Blueprint {
    use rerun::blueprint::components::{LoopMode, PanelState, PlayState};
    use rerun::blueprint::{Blueprint, BlueprintPanel, SelectionPanel, Tabs, TimePanel};
    let tabs: Vec<ContainerLike> = chapter_tabs()
        .into_iter()
        .enumerate()
        .filter(|(k, _)| only.is_none_or(|n| n == k + 1))
        .map(|(_, t)| t)
        .collect();
    Blueprint::new(Tabs::new(tabs))
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(
            TimePanel::new()
                .with_state(PanelState::Collapsed)
                .with_timeline("sim_time")
                .with_play_state(PlayState::Playing)
                .with_loop_mode(LoopMode::All),
        )
}

/// Every chapter's tab, in order: its views beside its text.
fn chapter_tabs() -> Vec<ContainerLike> {
    let text = |root: &str| -> ContainerLike {
        TextDocumentView::new("What it shows")
            .with_origin(format!("/{root}/text"))
            .into()
    };
    let chapter = |k: usize, views: Vec<ContainerLike>| -> ContainerLike {
        let (root, title, _) = CHAPTERS[k];
        Horizontal::new([Vertical::new(views).into(), text(root)])
            .with_column_shares([0.62, 0.38])
            .with_name(title)
            .into()
    };
    vec![
        chapter(
            0,
            vec![
                Spatial2DView::new("f and its Taylor polynomials around π")
                    .with_origin("/taylor/curves")
                    .into(),
                Spatial2DView::new("log₁₀ |f − Tₙ| (up: larger)")
                    .with_origin("/taylor/errors")
                    .into(),
            ],
        ),
        chapter(
            1,
            vec![
                Spatial2DView::new("The lecture's loop (left) and the event bounce (right)")
                    .with_origin("/step/world")
                    .into(),
                TimeSeriesView::new(
                    "Total energy (J): the lecture's loop red, the event bounce blue",
                )
                .with_origin("/step/energy")
                .into(),
                TimeSeriesView::new("log₁₀ |drift|: the lecture's loop red, the event bounce blue")
                    .with_origin("/step/log_drift")
                    .into(),
            ],
        ),
        chapter(
            2,
            vec![
                TimeSeriesView::new("Ball: log₁₀ |drift| of midpoint green, rk4 blue, verlet pink")
                    .with_origin("/better/ball/log_drift")
                    .into(),
                TimeSeriesView::new(
                    "Orbit: log₁₀ |drift| of midpoint green, rk4 blue, verlet pink",
                )
                .with_origin("/better/orbit/log_drift")
                .into(),
            ],
        ),
        chapter(
            3,
            vec![
                rerun::blueprint::Grid::new(TASKS.map(|(t, scene, _)| {
                    ContainerLike::from(
                        Spatial2DView::new(format!("Task {t}: discs {scene}"))
                            .with_origin(format!("/tasks/task_{t}/world")),
                    )
                }))
                .into(),
                TimeSeriesView::new(
                    "log₁₀ |drift| of every task, in the colour of its box's names",
                )
                .with_origin("/tasks")
                .with_contents(TASKS.map(|(t, _, _)| format!("+ /tasks/task_{t}/log_drift/**")))
                .into(),
            ],
        ),
    ]
}
