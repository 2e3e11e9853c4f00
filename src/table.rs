//! The one writer of tables: every Markdown table `discs` prints or writes into a document is
//! a [`Table`], and every headline row a guide quotes is a [`row`]. One table, three
//! renderings: the Markdown the terminal prints (every column), the Markdown the generated
//! docs hold (without the machine's timings, so that a rerun anywhere writes them byte for
//! byte) and the CSV written beside them (every column). A committed CSV reads back with
//! [`Table::parse_csv`], which is how a test checks that a doc's table says what its CSV
//! says.

use std::fmt::Write as _;

/// The columns that hold the machine's timings: kept in the CSVs and the terminal, left out
/// of the generated docs ([`Table::untimed`]).
pub const TIMING_COLUMNS: [&str; 2] = ["ns per disc-step", "disc-steps/s"];

/// A table of text cells under named columns.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Table {
    /// The column names, in order.
    pub columns: Vec<String>,
    /// The rows, each with one cell per column.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// An empty table with these columns.
    #[must_use]
    pub fn new<S: AsRef<str>>(columns: &[S]) -> Self {
        Self {
            columns: columns.iter().map(|c| c.as_ref().to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    /// Add one row.
    ///
    /// # Panics
    /// When the row has not one cell per column: a programming error.
    pub fn push(&mut self, row: Vec<String>) {
        assert_eq!(row.len(), self.columns.len(), "one cell per column");
        self.rows.push(row);
    }

    /// The table without its [`TIMING_COLUMNS`].
    #[must_use]
    pub fn untimed(&self) -> Self {
        let keep: Vec<usize> = (0..self.columns.len())
            .filter(|&i| !TIMING_COLUMNS.contains(&self.columns[i].as_str()))
            .collect();
        let pick = |cells: &[String]| keep.iter().map(|&i| cells[i].clone()).collect();
        Self {
            columns: pick(&self.columns),
            rows: self.rows.iter().map(|r| pick(r)).collect(),
        }
    }

    /// The table as Markdown, a `|` in a cell escaped.
    #[must_use]
    pub fn markdown(&self) -> String {
        let line = |cells: &[String]| row(cells) + "\n";
        let mut md = line(&self.columns);
        let _ = writeln!(md, "|{}", "---|".repeat(self.columns.len()));
        for r in &self.rows {
            md.push_str(&line(r));
        }
        md
    }

    /// The table as CSV (RFC 4180): a cell holding a comma or a quote is quoted.
    #[must_use]
    pub fn csv(&self) -> String {
        let line = |cells: &[String]| {
            let cells: Vec<String> = cells
                .iter()
                .map(|c| {
                    if c.contains([',', '"', '\n']) {
                        format!("\"{}\"", c.replace('"', "\"\""))
                    } else {
                        c.clone()
                    }
                })
                .collect();
            cells.join(",") + "\n"
        };
        let mut csv = line(&self.columns);
        for r in &self.rows {
            csv.push_str(&line(r));
        }
        csv
    }

    /// Read back a table [`Table::csv`] wrote; `None` when it is not such a table (no
    /// header, an open quote, or a row without one cell per column).
    #[must_use]
    pub fn parse_csv(text: &str) -> Option<Self> {
        let mut lines = text.lines().map(parse_csv_line);
        let columns = lines.next()??;
        let mut table = Self::new(&columns);
        for row in lines {
            let row = row?;
            if row.len() != table.columns.len() {
                return None;
            }
            table.rows.push(row);
        }
        Some(table)
    }
}

/// `v` to `decimals` places without trailing zeros: `0.412`, `1`, not `0.41200000000000003`
/// or `1.000`.
#[must_use]
pub fn plain(v: f64, decimals: usize) -> String {
    let fixed = format!("{v:.decimals$}");
    if fixed.contains('.') {
        fixed.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        fixed
    }
}

/// One Markdown table row of `cells`, without its line break, a `|` in a cell escaped and an
/// empty cell one space wide (`| |`): the row every table of `discs` is written with, a
/// [`Table`]'s and each headline row a guide quotes.
#[must_use]
pub fn row<S: AsRef<str>>(cells: &[S]) -> String {
    let mut line = String::from("|");
    for c in cells {
        let c = c.as_ref();
        if !c.is_empty() {
            let _ = write!(line, " {}", c.replace('|', "\\|"));
        }
        line.push_str(" |");
    }
    line
}

/// One CSV line's cells; `None` on an unterminated quote.
fn parse_csv_line(line: &str) -> Option<Vec<String>> {
    let mut cells = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                cells.last_mut()?.push('"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => cells.push(String::new()),
            _ => cells.last_mut()?.push(c),
        }
    }
    (!quoted).then_some(cells)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_reads_back_from_its_csv() {
        let mut t = Table::new(&["integrator", "max |ΔE/E|, orbit 1", "ns per disc-step"]);
        t.push(vec!["rk4".into(), "say \"1e-8\", then".into(), "12".into()]);
        assert_eq!(Table::parse_csv(&t.csv()), Some(t.clone()));
        assert_eq!(
            t.untimed().markdown(),
            "| integrator | max \\|ΔE/E\\|, orbit 1 |\n|---|---|\n| rk4 | say \"1e-8\", then |\n"
        );
        // An empty cell is one space wide, and a cell's own pipe is escaped.
        assert_eq!(row(&["a", "", "b|c"]), "| a | | b\\|c |");
        assert_eq!(Table::parse_csv("a,b\n1\n"), None);
        assert_eq!(Table::parse_csv("a,\"b\n"), None);
    }
}
