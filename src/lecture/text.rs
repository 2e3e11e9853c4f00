//! The chapters' texts, their numbers from the runs they show.

use super::chapters::{Facts, BOUNCES, CHAPTERS};

/// `3.6e-6`: a figure as the texts quote it.
#[must_use]
pub fn figure(x: f64) -> String {
    format!("{x:.2e}")
}

/// Chapter `k`'s text (0-based), from the figures.
#[must_use]
pub fn text(k: usize, facts: &Facts) -> String {
    let (_, title, polish) = CHAPTERS[k];
    let body = match k {
        0 => taylor_text(facts),
        1 => step_text(facts),
        2 => better_text(facts),
        _ => tasks_text(facts),
    };
    format!("# {title}\n\n*{polish}*\n\n{body}\n")
}

/// Chapter 1's text: the series, and its polynomials' errors one unit from π.
fn taylor_text(facts: &Facts) -> String {
    let [minus, plus] = facts.taylor_errors;
    let mut table = crate::table::Table::new(&["x", "1 term", "2 terms", "5 terms"]);
    for (x, errors) in [("π − 1", minus), ("π + 1", plus)] {
        let mut row = vec![x.to_owned()];
        row.extend(errors.iter().map(|&e| figure(e)));
        table.push(row);
    }
    let table = table.markdown();
    format!(
        "The lecture starts from Taylor's expansion: a smooth f near x₀ is a polynomial in \
(x − x₀), f(x₀ + h) = f(x₀) + f′(x₀)·h + f″(x₀)·h²/2 + …, and a few terms already do.\n\n\
Here f(x) = sin(x)·e^(−x), expanded around π with 1, 2 and 5 terms past f(π). Top: f \
(grey) and the polynomials; below: their error |f − Tₙ|, log₁₀. \"The near neighbourhood \
need not be so near\": one unit from π the errors are\n\n\
{table}\n\
Each term more wins a factor; the error dips to round-off only at π itself.\n\n\
**Try next:** `cargo run --release --example taylor_series`."
    )
}

/// Chapter 2's text: the lecture's loop as a cut series, beside the event bounce.
fn step_text(facts: &Facts) -> String {
    format!(
        "Cut the series after the first term and it becomes a step: with a = g, \
p(t₀ + dt) = p(t₀) + v·dt + g·dt²/2 + …, and dropping dt² gives explicit Euler, a first-order \
method. The lecture's algorithm:\n\n\
1. set the position y(0) and the velocity v(0);\n\
2. loop:\n\
3. y = y + v·dt;\n\
4. v = v + g·dt;\n\
5. if y < R, v = −v (the bounce);\n\
6. draw the ball;\n\
7. back to 2.\n\n\
and its code:\n\n```\ny = y + v*dt;\nv = v + g*dt;\nif (y < RADIUS) v = -v;\n```\n\n\
Left box: that loop (dt = 0.01 s). Right box: Verlet with the bounce located in time \
(`--walls exact`), from the same drop. After {BOUNCES} bounces the lecture loop's energy \
has changed by **{}** of its start: Euler's drift and the flip at the end of the step \
both add energy. The event bounce's largest drift over the same bounces is **{}**: \
round-off. Watch the left ball climb higher at every bounce.\n\n\
**Try next:** `discs compare ball --dt 0.01,0.005,0.0025`.",
        figure(facts.lecture_gain),
        figure(facts.exact_drift)
    )
}

/// Chapter 3's text: midpoint, RK4 and Verlet, and what each costs.
fn better_text(facts: &Facts) -> String {
    let mut table =
        crate::table::Table::new(&["scene", "method", "largest |drift|", "force evaluations"]);
    for (scene, runs) in &facts.better {
        for r in runs {
            table.push(vec![
                scene.to_string(),
                r.label.clone(),
                figure(r.largest_drift),
                r.force_evaluations.to_string(),
            ]);
        }
    }
    let rows = table.markdown();
    format!(
        "More of the series per step buys accuracy. Midpoint takes a half step to \
evaluate the force in the middle (second order), RK4 four evaluations per step (fourth \
order), and Verlet, x(t + dt) = x + v·dt + a·dt²/2 with the velocity from the average of \
the old and new accelerations, is second order and symplectic: its energy error stays \
bounded instead of growing. On the ball, under constant gravity, the path is a parabola \
and all three are exact: only round-off shows. On the orbit each method's error shows its \
order:\n\n{rows}\n\
The cost is the column on the right: RK4 pays four force evaluations per step.\n\n\
**Try next:** `discs compare orbit --dt 0.002,0.001,0.0005`."
    )
}

/// Chapter 4's text: each task's run and its final drift.
fn tasks_text(facts: &Facts) -> String {
    let about = [
        ("task_1", "Task 1, one disc that bounces off the walls and never sticks out past them (`discs bounce`)."),
        ("task_2", "Task 2, N discs with random positions, velocities, masses, sizes and colours (`discs discs`)."),
        ("task_3", "Task 3, Stokes drag F = −6πμRv at several viscosities: each lane falls to its own terminal speed (`discs drag`)."),
        ("task_4", "Task 4, collisions between discs, elastic: a hot gas under gravity that never settles (`discs collisions`)."),
        ("task_4b", "Task 4 with e = 0.5: the pile settles and its discs fall asleep (`discs collisions --restitution 0.5`)."),
        ("task_5", "Task 5, an inverse-square pull toward the centre of the box (`discs orbit`)."),
    ];
    let mut list = String::new();
    for (task, runs) in &facts.tasks {
        let what = about.iter().find(|(t, _)| t == task).map_or("", |(_, w)| w);
        let drifts: Vec<String> = runs
            .iter()
            .map(|r| {
                let asleep = match r.asleep {
                    (0, _) => String::new(),
                    (k, n) => format!(" ({k} of {n} discs asleep)"),
                };
                format!("{} {}{asleep}", r.label, figure(r.final_drift))
            })
            .collect();
        list.push_str(&format!(
            "- **{task}**: {what} Final drift: {}.\n",
            drifts.join(", ")
        ));
    }
    format!(
        "The assignment, \"Dyski\", in five tasks, each a short run here with its final \
energy drift (E − E0)/|E0|, the ledger counting what drag, inelastic contacts and sleeping \
take:\n\n{list}\n\
**Try next:** any task at your own settings, e.g. `discs collisions --n 2000 --restitution 0.5`."
    )
}
