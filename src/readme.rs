//! Test support: the generated tables of the docs (the flag and entity tables of
//! `docs/guide.md`, the README's headline table), checked against the code or the guides
//! that generate them, and rewritten in place when `DISCS_BLESS=1` is set.

use crate::gendoc;
use std::path::PathBuf;

/// The file that holds the generated flag and entity tables, from the crate's root.
pub const GENERATED_IN: &str = "docs/guide.md";

/// The guides whose headline rows the README's headline table quotes, in its order.
pub const HEADLINES_FROM: [&str; 2] = ["docs/accuracy.md", "docs/performance.md"];

/// Held while a test reads or rewrites a committed doc, so that tests blessing in parallel
/// never read a file another is halfway through writing.
static DOCS: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// [`DOCS`], held (a test that panicked while holding it left no file half written).
fn docs_lock() -> std::sync::MutexGuard<'static, ()> {
    DOCS.lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Whether the tests rewrite stale generated docs instead of failing: `DISCS_BLESS=1`.
fn blessing() -> bool {
    std::env::var_os("DISCS_BLESS").is_some_and(|v| v == "1")
}

/// [`check_block_in`] on [`GENERATED_IN`].
pub fn check_block(name: &str, expected: &str) {
    check_block_in(GENERATED_IN, name, expected);
}

/// Check that `file`'s block between `<!-- NAME:begin -->` and `<!-- NAME:end -->` is
/// `expected`; with `DISCS_BLESS=1`, write `expected` there instead.
///
/// # Panics
/// When the block is missing or differs (and blessing is off), naming the command to fix it.
pub fn check_block_in(file: &str, name: &str, expected: &str) {
    let _docs = docs_lock();
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{file} reads: {e}"));
    let block = gendoc::block(&text, name)
        .unwrap_or_else(|| panic!("{file} has no <!-- {name}:begin/end --> markers"));
    if block == expected {
        return;
    }
    if blessing() {
        let blessed = gendoc::with_block(&text, name, expected).expect("the block is there");
        std::fs::write(&path, blessed).unwrap_or_else(|e| panic!("{file} writes: {e}"));
        return;
    }
    panic!(
        "the {name} table of {file} is stale; rerun the tests with DISCS_BLESS=1 to rewrite it.\n{file}:\n{block}\ngenerated:\n{expected}"
    );
}

/// The README's headline table says what the generated guides say: it is their headline
/// rows, in [`HEADLINES_FROM`]'s order, quoted whole.
#[test]
fn the_readme_headline_quotes_the_guides() {
    let mut table = gendoc::headline_head();
    for guide in HEADLINES_FROM {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(guide);
        let text = {
            let _docs = docs_lock();
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{guide}: {e}"))
        };
        let rows = gendoc::headline_rows(&text);
        assert!(!rows.is_empty(), "{guide} has no headline rows");
        for r in rows {
            table.push_str(&r);
            table.push('\n');
        }
    }
    check_block_in("README.md", gendoc::HEADLINE, &table);
}

/// The committed performance guide's prose is this build's: `docs/performance.md` is
/// [`crate::bench::doc::document`] of its own measured sections, so a change of the prose
/// shows here, and `DISCS_BLESS=1` rewrites the prose around the sections without measuring
/// again.
#[test]
fn the_performance_guide_is_this_builds_prose_around_its_sections() {
    use crate::bench::doc::{document, Part};
    let _docs = docs_lock();
    let file = "docs/performance.md";
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{file} reads: {e}"));
    let sections = Part::ALL.map(|p| {
        gendoc::block(&text, p.block())
            .unwrap_or_else(|| panic!("{file} has no {} section", p.block()))
            .to_owned()
    });
    let expected = document(&sections);
    if text == expected {
        return;
    }
    if blessing() {
        std::fs::write(&path, expected).unwrap_or_else(|e| panic!("{file} writes: {e}"));
        return;
    }
    let line = text
        .lines()
        .zip(expected.lines())
        .position(|(a, b)| a != b)
        .map_or_else(|| "its length".to_owned(), |k| format!("line {}", k + 1));
    panic!("the prose of {file} is stale from {line}; rerun the tests with DISCS_BLESS=1 to rewrite it");
}
