//! The lecture's opening demo, "Taylor series in practice": f(x) = sin(x)·e^(−x) and its
//! Taylor polynomials around x = π with 1, 2 and 5 terms past f(π) (degrees 1, 2 and 5),
//! logged as series over x so the viewer draws them against f. Near π they hug f; far from
//! it the low orders peel away first.
//!
//! f, its derivatives and its polynomials are [`discs::lecture`]'s, the ones `discs lecture`
//! draws in its first chapter.
//!
//! Run with `cargo run --release --example taylor_series`, then `rerun taylor_series.rrd`.

use discs::lecture::{f, taylor};
use std::f64::consts::PI;

fn main() -> anyhow::Result<()> {
    use rerun::blueprint::components::PlayState;
    use rerun::blueprint::{Blueprint, TimePanel, TimeSeriesView};
    // One plot for f and its polynomials, opened at the end so the whole curves show.
    let layout = Blueprint::new(
        TimeSeriesView::new("f and its Taylor polynomials around π").with_origin("/taylor"),
    )
    .with_time_panel(TimePanel::new().with_play_state(PlayState::Following));
    let rec = rerun::RecordingStreamBuilder::new("discs-taylor")
        .with_default_blueprint(layout)
        .save("taylor_series.rrd")?;
    let series = [
        ("f", "f(x) = sin(x)·e^(−x)", [240, 240, 240]),
        ("degree_1", "1 term", [80, 140, 240]),
        ("degree_2", "2 terms", [240, 160, 40]),
        ("degree_5", "5 terms", [90, 200, 90]),
    ];
    for (path, name, [r, g, b]) in series {
        let style = rerun::SeriesLines::new()
            .with_names([name])
            .with_colors([rerun::Color::from_rgb(r, g, b)]);
        rec.log_static(format!("taylor/{path}"), &style)?;
    }
    // x from 0 to 2π. Rerun's timelines are sequences or durations; a duration timeline
    // named "x" (shown as if in seconds) gives the time series view its whole range.
    for i in 0..=6283 {
        let x = f64::from(i) / 1000.0;
        rec.set_duration_secs("x", x);
        rec.log("taylor/f", &rerun::Scalars::single(f(x)))?;
        for n in [1, 2, 5] {
            // Clipped so a diverging polynomial does not squash the plot.
            let value = taylor(n, PI, x).clamp(-0.5, 0.5);
            rec.log(format!("taylor/degree_{n}"), &rerun::Scalars::single(value))?;
        }
    }
    for x in [PI + 0.5, PI + 1.5] {
        let errors: Vec<String> = [1, 2, 5]
            .iter()
            .map(|&n| format!("{:.1e}", (taylor(n, PI, x) - f(x)).abs()))
            .collect();
        println!(
            "at x = π + {:.1}: |error| of 1, 2, 5 terms = {}",
            x - PI,
            errors.join(", ")
        );
    }
    println!("saved taylor_series.rrd");
    Ok(())
}
