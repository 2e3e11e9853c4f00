//! The generated guides say what their data says: every table of `docs/accuracy.md` is the
//! table its committed CSV holds, timings left out, and the guide holds no other table but
//! its headline rows. A
//! table typed or edited by hand, or a CSV rewritten without its guide, fails here; the cure
//! is `discs accuracy --out docs`, which writes both.

use discs::lab::doc::TABLE_FILES;
use discs::table::Table;
use std::path::PathBuf;

fn docs() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs")
}

/// The guide's table for `csv`, as the lab writes it from that CSV.
fn table_from(csv: &str) -> Table {
    let text = std::fs::read_to_string(docs().join(csv))
        .unwrap_or_else(|e| panic!("docs/{csv} reads: {e}"));
    Table::parse_csv(&text).unwrap_or_else(|| panic!("docs/{csv} is not a table"))
}

#[test]
fn every_accuracy_table_is_its_csv() {
    let guide = std::fs::read_to_string(docs().join("accuracy.md")).expect("docs/accuracy.md");
    for csv in TABLE_FILES {
        let table = table_from(csv).untimed().markdown();
        assert!(
            guide.contains(&table),
            "docs/accuracy.md does not hold the table of docs/{csv}; rerun `discs accuracy --out docs`.\nfrom the CSV:\n{table}"
        );
    }
    // Beside them, only the headline table, which the README quotes.
    let headline = discs::gendoc::block(&guide, discs::gendoc::HEADLINE).unwrap_or_default();
    let count = |text: &str| text.lines().filter(|l| l.starts_with("|---")).count();
    let tables = count(&guide) - count(headline);
    assert_eq!(
        tables,
        TABLE_FILES.len(),
        "docs/accuracy.md holds {tables} tables besides its headline, and the lab writes {}",
        TABLE_FILES.len()
    );
}

#[test]
fn a_changed_cell_is_caught() {
    // The check above would catch one cell typed over: change the last cell of the first
    // row of each CSV's table, and the guide no longer holds it.
    let guide = std::fs::read_to_string(docs().join("accuracy.md")).expect("docs/accuracy.md");
    for csv in TABLE_FILES {
        let mut table = table_from(csv).untimed();
        let cell = table.rows[0].last_mut().expect("a row has cells");
        cell.push('0');
        assert!(
            !guide.contains(&table.markdown()),
            "a changed cell of docs/{csv} still matches docs/accuracy.md"
        );
    }
}
