//! Test support: the generated tables of the docs (the flag and entity tables of
//! `docs/guide.md`), checked against the code that generates them, and rewritten in place
//! when `DISCS_BLESS=1` is set.

use std::path::PathBuf;

/// The file that holds the generated tables, from the crate's root.
pub const GENERATED_IN: &str = "docs/guide.md";

/// Check that [`GENERATED_IN`]'s block between `<!-- NAME:begin -->` and `<!-- NAME:end -->`
/// is `expected`; with `DISCS_BLESS=1`, write `expected` there instead.
///
/// # Panics
/// When the block is missing or differs (and blessing is off), naming the command to fix it.
pub fn check_block(name: &str, expected: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(GENERATED_IN);
    let readme = std::fs::read_to_string(&path).expect("the guide reads");
    let (begin, end) = (
        format!("<!-- {name}:begin -->\n"),
        format!("<!-- {name}:end -->"),
    );
    let start = readme
        .find(&begin)
        .unwrap_or_else(|| panic!("{GENERATED_IN} has no {begin:?} marker"))
        + begin.len();
    let stop = start
        + readme[start..]
            .find(&end)
            .unwrap_or_else(|| panic!("{GENERATED_IN} has no {end:?} marker"));
    let block = &readme[start..stop];
    if block == expected {
        return;
    }
    if std::env::var_os("DISCS_BLESS").is_some_and(|v| v == "1") {
        let blessed = format!("{}{expected}{}", &readme[..start], &readme[stop..]);
        std::fs::write(&path, blessed).expect("the guide writes");
        return;
    }
    panic!(
        "the {name} table of {GENERATED_IN} is stale; rerun the tests with DISCS_BLESS=1 to rewrite it.\n{GENERATED_IN}:\n{block}\ngenerated:\n{expected}"
    );
}
