//! What the collapse of an inelastic pile costs, for [`super::Scene::estimate`]: its
//! contacts per disc, the time each takes, and when in the fall they come.
//!
//! The figures are the e = 0.5 `collisions` pile's at the sizes `discs bench --pile` measures
//! (docs/performance.md), and its count of contacts through the run. Between and beyond those
//! sizes they are interpolated in log N: the counts and times log-linearly, extended past the
//! ends by the end segments' slopes, and the shape of the collapse in time taken from the
//! nearest size outside them. A contact of a larger pile costs more: its events reach less of
//! the cache.

use crate::world::World;

/// The shares of a collapse's contacts that [`CollapseRow::by_share_s`] gives the times of.
pub const SHARES: [f64; 9] = [0.0, 0.01, 0.10, 0.25, 0.50, 0.75, 0.90, 0.99, 1.0];

/// One measured size of the e = 0.5 `collisions` pile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollapseRow {
    /// Discs.
    pub n: f64,
    /// Contacts per disc over its whole 10 s: `discs bench --pile`'s contacts per step times
    /// its steps over N.
    pub contacts_per_disc: f64,
    /// Seconds per contact on 2 cores: `discs bench --pile`'s ns per contact.
    pub s_per_contact: f64,
    /// The simulated time, seconds, by which each of [`SHARES`] of its contacts is resolved,
    /// read from its count of contacts every 10 steps, in the default box, whose fall time is
    /// [`MEASURED_FALL_S`]; the last share is 99.9%'s time. The ignored test
    /// `collapse_rows_as_measured` in `tests/it/collapse_cost.rs` prints them, with the
    /// contacts per disc.
    pub by_share_s: [f64; SHARES.len()],
}

/// The fall time √(2H/g) of the box the rows were measured in: `collisions`' default box,
/// 10 m high, under 9.81 m/s².
pub const MEASURED_FALL_S: f64 = 1.427_843;

/// The e = 0.5 `collisions` pile at the sizes measured, smallest first: N, contacts per disc,
/// seconds per contact and the times by share ([`CollapseRow`]).
#[rustfmt::skip]
pub const COLLAPSE_ROWS: [CollapseRow; 4] = [
    row(1e3, 540.8, 1.01e-6, [0.0, 0.49, 0.81, 0.97, 1.14, 1.27, 1.39, 1.71, 2.36]),
    row(2e3, 717.2, 1.05e-6, [0.0, 0.47, 0.78, 0.95, 1.12, 1.25, 1.38, 1.70, 2.26]),
    row(1e4, 723.1, 1.31e-6, [0.0, 0.36, 0.67, 0.83, 1.01, 1.16, 1.27, 1.47, 2.14]),
    row(1e5, 617.2, 2.91e-6, [0.0, 0.24, 0.53, 0.72, 0.96, 1.13, 1.26, 1.43, 6.88]),
];

/// A [`CollapseRow`] from its fields in order.
const fn row(
    n: f64,
    contacts_per_disc: f64,
    s_per_contact: f64,
    by_share_s: [f64; SHARES.len()],
) -> CollapseRow {
    CollapseRow {
        n,
        contacts_per_disc,
        s_per_contact,
        by_share_s,
    }
}

/// Whether `world` is a pile that collapses: colliding under gravity with e < 1, so that its
/// discs fall and pile up in a burst of contacts that costs far more than its disc-steps.
pub fn collapses(world: &World) -> bool {
    world.gravity_m_s2() > 0.0 && world.collisions.is_some() && world.law.restitution < 1.0
}

/// The wall time, seconds, that a collapsing pile's contacts take from `from_s` to `to_s`
/// simulated seconds into its run: [`contacts_per_disc`] at [`s_per_contact`] each, times the
/// share of them [`share_by`] puts in that span, in units of the world's own fall time.
#[must_use]
pub fn collapse_seconds(world: &World, (from_s, to_s): (f64, f64)) -> f64 {
    let n = world.discs.len() as f64;
    let fall_s = fall_s(world);
    let share = share_by(n, to_s / fall_s) - share_by(n, from_s / fall_s);
    n * contacts_per_disc(n) * share * s_per_contact(n)
}

/// When a collapsing pile's collapse is over, simulated seconds into its run: the time by
/// which [`share_by`] reaches 1, in units of the world's own fall time.
#[must_use]
pub fn collapse_end_s(world: &World) -> f64 {
    let end_s = by_share_s(world.discs.len() as f64, SHARES.len() - 1);
    end_s / MEASURED_FALL_S * fall_s(world)
}

/// The time by which share `k` of [`SHARES`] of the collapse of a pile of `n` discs is
/// resolved, in the measured box: linear in log N between the rows around `n`, the nearest
/// row's past the ends.
fn by_share_s(n: f64, k: usize) -> f64 {
    let (lo, hi, w) = bracket(n);
    let w = w.clamp(0.0, 1.0);
    (1.0 - w) * COLLAPSE_ROWS[lo].by_share_s[k] + w * COLLAPSE_ROWS[hi].by_share_s[k]
}

/// The time a disc takes to fall `world`'s box from rest, √(2H/g), seconds: the unit of
/// time in which the rows' profiles carry over to another box or gravity.
#[must_use]
pub fn fall_s(world: &World) -> f64 {
    (2.0 * world.walls.height_m / world.gravity_m_s2()).sqrt()
}

/// The contacts per disc of the collapse of a pile of `n` discs.
#[must_use]
pub fn contacts_per_disc(n: f64) -> f64 {
    log_log(n, |r| r.contacts_per_disc)
}

/// The wall time of one contact of the collapse of a pile of `n` discs, seconds.
#[must_use]
pub fn s_per_contact(n: f64) -> f64 {
    log_log(n, |r| r.s_per_contact)
}

/// The share of the collapse's contacts of a pile of `n` discs resolved by `falls` fall
/// times into its run: piecewise linear through the nearest rows' [`CollapseRow::by_share_s`],
/// 0 before the run and 1 after its last share's time.
#[must_use]
pub fn share_by(n: f64, falls: f64) -> f64 {
    let at = |k: usize| by_share_s(n, k) / MEASURED_FALL_S;
    if falls <= at(0) {
        return 0.0;
    }
    for k in 1..SHARES.len() {
        let (t0, t1) = (at(k - 1), at(k));
        if falls < t1 {
            let f = if t1 > t0 {
                (falls - t0) / (t1 - t0)
            } else {
                1.0
            };
            return SHARES[k - 1] + f * (SHARES[k] - SHARES[k - 1]);
        }
    }
    1.0
}

/// The rows around `n` and where `n` lies between them in log N: 0 at the first, 1 at the
/// second, below 0 or above 1 past the ends of the table.
fn bracket(n: f64) -> (usize, usize, f64) {
    let last = COLLAPSE_ROWS.len() - 1;
    let hi = COLLAPSE_ROWS
        .iter()
        .position(|r| r.n >= n)
        .unwrap_or(last)
        .clamp(1, last);
    let lo = hi - 1;
    let (a, b) = (COLLAPSE_ROWS[lo].n.ln(), COLLAPSE_ROWS[hi].n.ln());
    (lo, hi, (n.max(1.0).ln() - a) / (b - a))
}

/// `field` at `n`, linear in log N and log `field` between the rows around it, extended by
/// the end segments' slopes.
fn log_log(n: f64, field: impl Fn(&CollapseRow) -> f64) -> f64 {
    let (lo, hi, w) = bracket(n);
    let (a, b) = (
        field(&COLLAPSE_ROWS[lo]).ln(),
        field(&COLLAPSE_ROWS[hi]).ln(),
    );
    ((1.0 - w) * a + w * b).exp()
}

#[cfg(test)]
mod tests {
    //! The collapse's figures are the pile table's: each row's contacts per disc and ns per
    //! contact are those `discs bench --pile` wrote into docs/performance.md (the counts
    //! within [`COUNT_TOLERANCE`], the times, which vary with the machine, within
    //! [`TIME_TOLERANCE`]), so that a regenerated table that moved fails here until the rows
    //! follow it. And the interpolation passes through every row.
    use super::*;

    /// A row's contacts per disc against the table's.
    const COUNT_TOLERANCE: f64 = 0.02;
    /// A row's time per contact against the table's.
    const TIME_TOLERANCE: f64 = 0.25;

    /// The e = 0.5 rows of the pile table in docs/performance.md: (N, contacts per disc, ns
    /// per contact).
    fn pile_table() -> Vec<(f64, f64, f64)> {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/performance.md");
        let text = std::fs::read_to_string(&path).expect("docs/performance.md reads");
        let block = crate::gendoc::block(&text, "bench-pile").expect("the pile table's block");
        let cells = |line: &str| -> Vec<String> {
            line.trim()
                .trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_owned())
                .collect()
        };
        let mut lines = block.lines().filter(|l| l.starts_with('|'));
        let header = cells(lines.next().expect("a header row"));
        let col = |name: &str| {
            header
                .iter()
                .position(|h| h == name)
                .unwrap_or_else(|| panic!("no column {name:?} in {header:?}"))
        };
        let (e, n, steps) = (col("e"), col("N"), col("steps"));
        let (per_step, ns) = (col("contacts per step"), col("ns per contact"));
        let num = |c: &str| {
            c.parse::<f64>()
                .unwrap_or_else(|_| panic!("{c:?} is a number"))
        };
        lines
            .skip(1)
            .map(cells)
            .filter(|r| r[e] == "0.5")
            .map(|r| {
                let n_discs = num(&r[n]);
                let contacts = num(&r[per_step]) * num(&r[steps]) / n_discs;
                (n_discs, contacts, num(&r[ns]))
            })
            .collect()
    }

    #[test]
    fn the_collapse_rows_are_the_pile_tables() {
        let table = pile_table();
        assert_eq!(
            table.iter().map(|r| r.0).collect::<Vec<_>>(),
            COLLAPSE_ROWS.iter().map(|r| r.n).collect::<Vec<_>>(),
            "the pile table's e = 0.5 sizes and the rows' differ"
        );
        for (row, (n, contacts, ns)) in COLLAPSE_ROWS.iter().zip(table) {
            let off = row.contacts_per_disc / contacts - 1.0;
            assert!(
                off.abs() <= COUNT_TOLERANCE,
                "N = {n}: the row has {} contacts per disc, the table {contacts:.0} ({:+.1}%, bound ±{}%)",
                row.contacts_per_disc,
                100.0 * off,
                100.0 * COUNT_TOLERANCE
            );
            let off = row.s_per_contact / (ns * 1e-9) - 1.0;
            assert!(
                off.abs() <= TIME_TOLERANCE,
                "N = {n}: the row takes {:.0} ns per contact, the table {ns} ({:+.0}%, bound ±{}%)",
                row.s_per_contact * 1e9,
                100.0 * off,
                100.0 * TIME_TOLERANCE
            );
        }
    }

    #[test]
    fn the_interpolation_passes_through_every_row() {
        for row in &COLLAPSE_ROWS {
            let (c, s) = (contacts_per_disc(row.n), s_per_contact(row.n));
            assert!(
                (c / row.contacts_per_disc - 1.0).abs() < 1e-12
                    && (s / row.s_per_contact - 1.0).abs() < 1e-12,
                "N = {}: {c} contacts per disc at {s} s, the row {} at {}",
                row.n,
                row.contacts_per_disc,
                row.s_per_contact
            );
            for (k, &t_s) in row.by_share_s.iter().enumerate().skip(1) {
                assert!(
                    t_s > row.by_share_s[k - 1],
                    "N = {}: the times by share do not rise at {t_s} s",
                    row.n
                );
                let share = share_by(row.n, t_s / MEASURED_FALL_S);
                assert!(
                    (share - SHARES[k]).abs() < 1e-9,
                    "N = {}: share {share} by {t_s} s, the row {}",
                    row.n,
                    SHARES[k]
                );
            }
        }
        assert_eq!(share_by(2e3, -1.0), 0.0, "nothing before the run");
        assert_eq!(share_by(2e3, 10.0), 1.0, "everything after the collapse");
    }
}
