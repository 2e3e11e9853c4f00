//! `performance.md`, the performance guide, written by `discs bench --out DIR`. Each part of
//! the benchmark (the gas, `--pile`, `--long-runs`) writes its own section, its tables with
//! the machine and the date they were measured on, and keeps the sections it did not run;
//! the prose around them is this module's, rewritten each time. The committed
//! `docs/performance.md` is what [`Part::COMMANDS`] write into `docs`.

use crate::gendoc;
use std::path::Path;

/// A part of the benchmark, with its own section of `performance.md`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// `discs bench`: the gas at growing N.
    Gas,
    /// `discs bench --pile`: the `collisions` scene's whole run.
    Pile,
    /// `discs bench --vs-rapier BIN`: the pile here and in rapier2d-f64, side by side.
    VsRapier,
    /// `discs bench --vs-rapier BIN --duration S`: the first seconds of piles too large for
    /// rapier's whole run.
    VsRapierFirst,
    /// `discs bench --long-runs`: memory through long recorded runs.
    LongRuns,
}

impl Part {
    /// Every part, in the guide's order.
    pub const ALL: [Part; 5] = [
        Part::Gas,
        Part::Pile,
        Part::VsRapier,
        Part::VsRapierFirst,
        Part::LongRuns,
    ];

    /// The commands that write the committed `docs/performance.md`, one per part (the rapier
    /// harness built first: [`RAPIER_BUILD`]).
    pub const COMMANDS: [&'static str; 5] = [
        "cargo run --release -- bench --out docs",
        "cargo run --release -- bench --pile --sizes 1000,2000,10000,100000 --out docs",
        "cargo run --release -- bench --vs-rapier comparisons/rapier/target/release/discs-vs-rapier --out docs",
        "cargo run --release -- bench --vs-rapier comparisons/rapier/target/release/discs-vs-rapier --sizes 10000,100000 --duration 1 --rapier-limit 1200 --out docs",
        "cargo run --release -- bench --long-runs --out docs",
    ];

    /// The name of the part's block in `performance.md`.
    #[must_use]
    pub fn block(self) -> &'static str {
        match self {
            Part::Gas => "bench-gas",
            Part::Pile => "bench-pile",
            Part::VsRapier => "bench-vs-rapier",
            Part::VsRapierFirst => "bench-vs-rapier-first",
            Part::LongRuns => "bench-long-runs",
        }
    }

    /// The command that fills the part's section, for a section not measured yet.
    fn command(self) -> &'static str {
        match self {
            Part::Gas => "discs bench --out DIR",
            Part::Pile => "discs bench --pile --out DIR",
            Part::VsRapier => "discs bench --vs-rapier BIN --out DIR",
            Part::VsRapierFirst => {
                "discs bench --vs-rapier BIN --sizes N --duration S [--rapier-limit W] --out DIR"
            }
            Part::LongRuns => "discs bench --long-runs --out DIR",
        }
    }
}

/// The machine, as the guide names it: the CPU model, the threads this process may use and
/// the memory, as far as the system tells them.
#[must_use]
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_owned())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_owned());
    let threads = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
    let memory = std::fs::read_to_string("/proc/meminfo").ok().and_then(|t| {
        let kib: f64 = t
            .lines()
            .find(|l| l.starts_with("MemTotal:"))?
            .split_whitespace()
            .nth(1)?
            .parse()
            .ok()?;
        Some(format!(", {:.0} GiB", kib / 1024.0 / 1024.0))
    });
    format!(
        "{cpu}, {threads} thread{}{}, {}",
        if threads == 1 { "" } else { "s" },
        memory.unwrap_or_default(),
        std::env::consts::OS
    )
}

/// Today's date (UTC), `YYYY-MM-DD`, from the system clock.
#[must_use]
pub fn today() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let (y, m, d) = civil_from_days((secs / 86_400) as i64);
    format!("{y:04}-{m:02}-{d:02}")
}

/// The proleptic Gregorian date of `days` since 1970-01-01 (Howard Hinnant's algorithm).
fn civil_from_days(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

/// The line that opens a measured section: where, when and by what command.
#[must_use]
pub fn measured_by(command: &str) -> String {
    format!(
        "Measured on {} on {}, by `{command}`.\n\n",
        machine(),
        today()
    )
}

/// Write `content` as `part`'s section of `dir/performance.md`, keeping the other parts'
/// sections of the file already there, and the prose of this build.
///
/// # Errors
/// When the file cannot be read (other than missing) or written.
pub fn write(dir: &Path, part: Part, content: &str) -> anyhow::Result<()> {
    let path = dir.join("performance.md");
    let old = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => anyhow::bail!("cannot read {}: {e}", path.display()),
    };
    let sections = Part::ALL.map(|p| {
        if p == part {
            content.to_owned()
        } else {
            gendoc::block(&old, p.block()).map_or_else(
                || format!("Not measured yet: `{}` writes this section.\n", p.command()),
                str::to_owned,
            )
        }
    });
    std::fs::write(&path, document(&sections))
        .map_err(|e| anyhow::anyhow!("cannot write {}: {e}", path.display()))
}

/// How the rapier harness is built, once, before `--vs-rapier` (its own Cargo project, which
/// this crate never builds).
pub const RAPIER_BUILD: &str =
    "cargo build --release --locked --manifest-path comparisons/rapier/Cargo.toml";

/// The whole guide around the sections' contents, in [`Part::ALL`]'s order, a section at a
/// time.
#[must_use]
pub fn document(sections: &[String; 5]) -> String {
    let [gas, pile, rapier, rapier_first, long] = sections.each_ref().map(|s| s.as_str());
    let parts = Parts {
        commands: Part::COMMANDS.join("\n"),
        gas: gendoc::wrapped(Part::Gas.block(), gas),
        pile: gendoc::wrapped(Part::Pile.block(), pile),
        rapier: gendoc::wrapped(Part::VsRapier.block(), rapier),
        rapier_first: gendoc::wrapped(Part::VsRapierFirst.block(), rapier_first),
        long: gendoc::wrapped(Part::LongRuns.block(), long),
    };
    [
        section_intro(&parts),
        section_gas(&parts),
        section_pile(&parts),
        section_rapier(&parts),
        section_long_runs(&parts),
    ]
    .concat()
}

/// The guide's generated blocks, each wrapped, and the commands that write them.
struct Parts {
    commands: String,
    gas: String,
    pile: String,
    rapier: String,
    rapier_first: String,
    long: String,
}

/// The guide's intro section.
fn section_intro(parts: &Parts) -> String {
    let Parts { commands, .. } = parts;
    format!(
        r"# Performance

Speed and memory, `discs bench`; the [README](../README.md) is the front page. This file is
written by the benchmark itself: `discs bench --out DIR` writes its part into
`DIR/performance.md`, with the machine and the date, and keeps the other parts. This copy is
what these write into `docs`, the rapier harness built first:

```sh
{RAPIER_BUILD}
{commands}
```

Every figure below is a timing of this machine, so a rerun elsewhere gives other figures; the
columns that are not timings (contacts, list builds, drift, the bit-identical check) are the
same anywhere.
"
    )
}

/// The guide's gas section.
fn section_gas(parts: &Parts) -> String {
    let Parts { gas, .. } = parts;
    let max_arrow_discs = crate::scenes::MAX_ARROW_DISCS;
    format!(
        r"
## The gas at growing N: `discs bench`

This runs the `gas` scene (15% area fraction, dt = 1 ms, no forces, e = 1) with logging off,
in two layouts. Each size is timed three times on all threads and three times on one thread,
from the same warmed-up state (10⁷ disc-steps, at least 50 steps per run), and the fastest run
of each is reported, since on a shared machine noise only ever slows a run down. All six runs
must end bit-identical. `--sizes` picks the disc counts (default 10³ … 10⁶).

- **The same gas, more of it.** The box side grows as 10 m·√(N/1000), so the disc sizes, the
  density and each disc's collision rate stay those of N = 10³. This layout shows whether
  the cost is O(N): its time per disc-step stays flat exactly when it is. Any row can be run
  as a scene, for example `discs gas --n 1000000 --width 316.2 --height 316.2` for N = 10⁶.
- **`discs gas --n N` as it runs.** The 10 m box, with radii shrinking as 1/√N to keep 15% of
  it covered. Radii shrink while speeds stay put, so each disc collides √N times more often
  per step, and a disc-step is more work at larger N.

{gas}
The time split is integration / broadphase (neighbour-list upkeep, builds and pair tests) /
impulses and position fixes. *Steps per list build* is how long the neighbour list lasts.
*Peak memory* is the VmHWM while measuring that size. It is reset before each size, and
includes the warmed-up world, the copy each timed run works on and the process's baseline.
The logging line times the same gas logged every 10 steps against the run unlogged; the
positions, as f32, are the only per-frame data, since radii and colours are static, and above
{max_arrow_discs} discs no velocity arrows are logged.

Above 16,384 discs a world with collisions keeps its discs stored in the grid's cell order,
re-sorted every 16 steps, so that building the list and testing pairs read memory nearly in
sequence; a world with collisions under forces does so from 4,097 discs (`REORDER_ABOVE` in
`crates/discs-engine/src/pipeline/world/mod.rs`). Each disc keeps its identity (`Discs::id`), which the recorder and blow-up
reports use (`crates/discs-engine/src/contact/collide/broadphase_tests.rs`). The skin of the neighbour list is `SKIN_PER_RADIUS`
in `crates/discs-engine/src/contact/collide/settings.rs`; `bench --sizes 100000` is the run to time a change of it with.
"
    )
}

/// The guide's pile section.
fn section_pile(parts: &Parts) -> String {
    let Parts { pile, .. } = parts;
    let hold = crate::law::HOLD_AFTER_EVENTS;
    format!(
        r"
## A pile under gravity: `discs bench --pile`

This times the `collisions` scene (gravity, Verlet, dt = 1 ms) over its whole default 10 s at
each of `--sizes` (default 200 and 10⁴) and each of `--restitution` (default 1 and 0.5), with
logging off: contacts, list builds, sleep and drift included. An e = 1 pile never settles and
never sleeps; an e = 0.5 pile collapses in its first seconds and then sleeps, so its rate *in
its second half*, from 5 s on, is the rate of a pile at rest.

{pile}
*Listed pairs per disc* is the neighbour list's length over N at the end of the run. *Paths
out of reach* counts the paths that left the list's reach over the whole run, where the
contact stage searched the grid for their partners (see the physics guide): first the
integrate stage's paths, in steps that kept the list, then the paths contacts set. *ns per
contact* is the contact stage's time over the contacts it resolved; the next column is the
speed the run would reach if integration and the broadphase cost nothing, 10⁹ / (ns per
contact × contacts per disc-step). *Of it, pushes* is the part of the drift that position
corrections put there; it reads 0 when every contact is resolved exactly.

*Of them, in the first half* is the share of the run's contacts resolved in its first 5 s.
An e = 0.5 pile resolves nearly all of its contacts in its collapse, the first 1–2 s, as the
falling discs pile up on the floor, and its second half, asleep, runs an order of magnitude
faster. The contact stage's column therefore bounds the whole run: at this many contacts, even
free integration and a free broadphase would not run these piles faster than it says.

*Events per disc-step* counts, for each disc the event stage followed in a step, the
contacts and wall bounces it had in that step, and gives their median, 99th percentile and
largest over the run. A disc caught in a collapse can have well over a hundred in one step,
each one slower than the last. The model of the collapse (the first column, `--model`; see
the physics guide) turns a busy disc's contacts elastic, and holds a disc at rest for the
rest of a step once it has had {hold} events in it, so that none has more.
The model's wake speed (`+wake:W`, in sleep speeds) sets how hard a falling disc must strike
a sleeping one to wake it: each woken disc settles, and pays its events, again.

*Against a sleeping disc* is the share of the contacts in which one disc slept, an obstacle
at rest; *wall bounces per step* counts the bounces the event stage resolved (the integrate
stage's own bounces, of discs the event stage never followed, are not events). Together they are the
events in which a disc strikes a support at rest, the only ones that a closed form for a disc
settling on its support could stand for; the rest are contacts between awake discs.
*Settling on it* is the share of the contacts in which the striker settled on the sleeping
disc, held at rest at the impact in place of its bounce series (the physics guide's
*settle*); those are counted neither as elastic nor at the rest speed.
"
    )
}

/// The guide's rapier section.
fn section_rapier(parts: &Parts) -> String {
    let Parts {
        rapier,
        rapier_first,
        ..
    } = parts;
    format!(
        r"
## Beside rapier: `discs bench --vs-rapier BIN`

This runs the same e = 0.5 piles in rapier2d-f64 and here. `comparisons/rapier/` is the
harness, a separate Cargo project that this crate and its tests never build; `{RAPIER_BUILD}`
builds it. For each of `--sizes` (default 10³, 2·10³, 10⁴) and `--restitution` (default 0.5)
the benchmark writes the `collisions` pile as a scene file with every disc listed (what
`discs collisions --n N --restitution E --print-discs` prints), runs the harness on it (rapier
with its defaults: sleeping on, frictionless, the walls as fixed boxes), and runs the same
file here as `discs run FILE` does, logging on to a recording in the temporary folder. Each
side is timed over its whole 10 s: rapier's steps, and this side's whole recorded run. Each
side runs three times, in turns, and its fastest run is reported, since on a shared machine
noise only ever slows a run down; this side's three runs must end in the same bits.

{rapier}
*E_kin + E_pot change* is what each run ends with against its start: the losses of the
inelastic contacts, and any error. Rapier keeps no ledger of what it dissipates, so its change
cannot be split into the two; this side's *drift* is the ledger's balance, E_kin + E_pot +
E_diss against the start, which is the integrator's error alone. *Discs against rapier* is
rapier's wall time over this side's.

A pile of 10⁵ discs takes rapier too long for its whole run, so `--duration S` runs only the
first S seconds of each pile, on both sides in the same way, into the table below. Where even
those take rapier too long, `--rapier-limit W` stops its run after W seconds of wall time;
both sides then cover only the steps it took, and its row says that it stopped. At these
sizes a run takes minutes, over which a shared machine's noise averages out, so each side
runs once. Rapier's peak memory is its process's resident high-water mark (VmHWM). The last
column is an extrapolation, not a measurement: rapier's wall time times the whole run's
length over the seconds it simulated, as if each later second cost what the first ones did.
A pile whose whole run is in the table above shows how far that is off: its later seconds,
once its discs sleep, cost rapier less than its first.

{rapier_first}"
    )
}

/// The guide's long runs section.
fn section_long_runs(parts: &Parts) -> String {
    let Parts { long, .. } = parts;
    format!(
        r"
## Long runs: `discs bench --long-runs`

This records one run of 10⁷ steps of `bounce`, logged every 100 steps, and samples the
process's resident memory (VmRSS) as the run passes each checkpoint. It then records `gas` at
N = 10⁶ for 100 steps logged every 10, and reports that run's peak.

{long}
Neither the loop nor the stream holds the run, so resident memory levels off once rerun's
batching and writer threads have filled their buffers. The one thing that grows is the footer
index rerun's file sink keeps, one small entry per chunk written; `scripts/rss.sh
target/release/discs bounce --duration 100000 --log-every 100 --save /tmp/long.rrd --quiet`
follows it over a 10⁸-step run. Rerun's `write_footer: false` would remove it; the footer stays,
since rerun warns that a file without it is much slower to access at random and that some of
its tools may not read it.
"
    )
}

/// The integrate / broadphase / contacts split as percentages.
pub fn split_cell(split: [f64; 3]) -> String {
    format!(
        "{:.0}% / {:.0}% / {:.0}%",
        100.0 * split[0],
        100.0 * split[1],
        100.0 * split[2]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_are_the_calendar_s() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
        assert_eq!(civil_from_days(20_808), (2026, 12, 21));
    }

    #[test]
    fn a_part_keeps_the_other_parts() {
        let dir = std::env::temp_dir().join(format!("discs-perfdoc-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("a temporary folder");
        write(&dir, Part::Pile, "pile table\n").expect("writes");
        write(&dir, Part::Gas, "gas table\n").expect("writes");
        let text = std::fs::read_to_string(dir.join("performance.md")).expect("reads");
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(gendoc::block(&text, "bench-gas"), Some("gas table\n"));
        assert_eq!(gendoc::block(&text, "bench-pile"), Some("pile table\n"));
        assert!(gendoc::block(&text, "bench-long-runs")
            .is_some_and(|b| b.starts_with("Not measured yet")));
    }
}
