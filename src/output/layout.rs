//! A recording's layout: its blueprint, the bounds its 2D views open with and the plots whose
//! legends are hidden, and how it is sent along with the recording.

use rerun::{RecordingStream, RecordingStreamBuilder};

/// A recording's layout: a blueprint, and the visual bounds its 2D views open with.
pub struct Layout {
    /// The views and panels.
    pub blueprint: rerun::blueprint::Blueprint,
    /// Per 2D view, named by its origin (`/world`), the rectangle it shows:
    /// [x_min, x_max, y_min, y_max] in the view's units.
    pub bounds: Vec<(String, [f64; 4])>,
    /// The time-series views, named by their origin (`/energy`), whose legend is hidden
    /// (`PlotLegend` not visible): a legend of many series covers the data.
    pub hidden_legends: Vec<String>,
}

impl From<rerun::blueprint::Blueprint> for Layout {
    fn from(blueprint: rerun::blueprint::Blueprint) -> Self {
        Layout {
            blueprint,
            bounds: Vec::new(),
            hidden_legends: Vec::new(),
        }
    }
}

/// Send `layout` on `rec` as the active (and default) blueprint, so the viewer shows it on
/// every load, never its own. rerun 0.36.3's Rust views have no setters for their properties
/// (its Python views do), so the blueprint is rendered to messages first, each view is found
/// by its origin, and its `VisualBounds2D` (2D views) or `PlotLegend` (time series) is
/// logged into the same blueprint store, at the path the viewer reads it from
/// (`view/<id>/VisualBounds2D`), before the activation.
pub(super) fn send_layout(
    rec: &RecordingStream,
    layout: &Layout,
    app_id: &'static str,
) -> anyhow::Result<()> {
    use rerun::datatypes::{Range1D, Range2D};
    use rerun::external::re_log_types::LogMsg;
    use rerun::external::re_sdk_types::blueprint::archetypes::{PlotLegend, VisualBounds2D};
    let activation = rerun::blueprint::BlueprintActivation {
        make_active: true,
        make_default: true,
    };
    let (staging, storage) = RecordingStreamBuilder::new(app_id).memory()?;
    layout.blueprint.send(&staging, activation)?;
    staging.flush_blocking()?;
    let mut msgs = storage.take();
    let Some(LogMsg::BlueprintActivationCommand(command)) = msgs.pop() else {
        anyhow::bail!("the layout could not be prepared (no activation)");
    };
    msgs.retain(|m| *m.store_id() == command.blueprint_id);
    if !layout.bounds.is_empty() || !layout.hidden_legends.is_empty() {
        let (props, props_storage) = RecordingStreamBuilder::new(app_id)
            .recording_id(command.blueprint_id.recording_id().clone())
            .blueprint()
            .memory()?;
        props.set_time_sequence("blueprint", 0);
        let views = view_origins(&msgs);
        for (origin, [x0, x1, y0, y1]) in &layout.bounds {
            let Some((view, _)) = views.iter().find(|(_, o)| o == origin) else {
                continue;
            };
            let range = Range2D {
                x_range: Range1D([*x0, *x1]),
                y_range: Range1D([*y0, *y1]),
            };
            props.log(
                format!("{view}/VisualBounds2D"),
                &VisualBounds2D::new(range),
            )?;
        }
        for origin in &layout.hidden_legends {
            for (view, _) in views.iter().filter(|(_, o)| o == origin) {
                props.log(
                    format!("{view}/PlotLegend"),
                    &PlotLegend::new().with_visible(false),
                )?;
            }
        }
        props.flush_blocking()?;
        msgs.extend(
            props_storage
                .take()
                .into_iter()
                .filter(|m| !matches!(m, LogMsg::SetStoreInfo(_))),
        );
    }
    rec.send_blueprint(msgs, command);
    Ok(())
}

/// Each view's blueprint path (`/view/<id>`) and origin, read back from rendered blueprint
/// messages.
fn view_origins(msgs: &[rerun::external::re_log_types::LogMsg]) -> Vec<(String, String)> {
    use rerun::external::arrow::array::{Array as _, StringArray};
    use rerun::external::re_log_types::LogMsg;
    let origin = "ViewBlueprint:space_origin".into();
    let mut views = Vec::new();
    for msg in msgs {
        let LogMsg::ArrowMsg(_, arrow) = msg else {
            continue;
        };
        let Ok(chunk) = rerun::log::Chunk::from_arrow_msg(arrow) else {
            continue;
        };
        let Some(list) = chunk.components().get_array(origin) else {
            continue;
        };
        if list.is_empty() || !list.is_valid(0) {
            continue;
        }
        let values = list.value(0);
        if let Some(text) = values.as_any().downcast_ref::<StringArray>() {
            if !text.is_empty() {
                views.push((chunk.entity_path().to_string(), text.value(0).to_owned()));
            }
        }
    }
    views
}
