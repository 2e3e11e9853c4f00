//! Generated blocks in Markdown files: the text between `<!-- NAME:begin -->` and
//! `<!-- NAME:end -->`, which a command or a test writes and nothing else edits. The README's
//! headline table is made of the headline rows of the generated guides ([`headline_rows`]).

/// The markers of block `name`.
fn markers(name: &str) -> (String, String) {
    (
        format!("<!-- {name}:begin -->\n"),
        format!("<!-- {name}:end -->"),
    )
}

/// The byte range of block `name`'s content in `text`, when both markers are there.
fn range(text: &str, name: &str) -> Option<std::ops::Range<usize>> {
    let (begin, end) = markers(name);
    let start = text.find(&begin)? + begin.len();
    let stop = start + text[start..].find(&end)?;
    Some(start..stop)
}

/// Block `name`'s content in `text`.
#[must_use]
pub fn block<'a>(text: &'a str, name: &str) -> Option<&'a str> {
    range(text, name).map(|r| &text[r])
}

/// `text` with block `name`'s content replaced by `content`; `None` when the block is not
/// there.
#[must_use]
pub fn with_block(text: &str, name: &str, content: &str) -> Option<String> {
    let r = range(text, name)?;
    Some(format!("{}{content}{}", &text[..r.start], &text[r.end..]))
}

/// Block `name` with its markers, holding `content`.
#[must_use]
pub fn wrapped(name: &str, content: &str) -> String {
    let (begin, end) = markers(name);
    format!("{begin}{content}{end}\n")
}

/// The name of the blocks that hold a guide's headline rows.
pub const HEADLINE: &str = "headline";

/// The heading of every headline table, the README's and each guide's: its header row and
/// separator line, from [`crate::table::Table`].
#[must_use]
pub fn headline_head() -> String {
    crate::table::Table::new(&["figure", "value", "made by"]).markdown()
}

/// A headline table of `rows` (each a whole `| … |` line), wrapped as a [`HEADLINE`] block.
#[must_use]
pub fn headline(rows: &[String]) -> String {
    let mut t = headline_head();
    for r in rows {
        t.push_str(r);
        t.push('\n');
    }
    wrapped(HEADLINE, &t)
}

/// The rows of every [`HEADLINE`] block in `text`, in order, without their headings.
#[must_use]
pub fn headline_rows(text: &str) -> Vec<String> {
    let (begin, end) = markers(HEADLINE);
    let head = headline_head();
    let mut rows = Vec::new();
    let mut rest = text;
    while let Some(at) = rest.find(&begin) {
        let after = &rest[at + begin.len()..];
        let Some(stop) = after.find(&end) else { break };
        rows.extend(
            after[..stop]
                .lines()
                .filter(|l| l.starts_with("| ") && !head.contains(*l))
                .map(str::to_owned),
        );
        rest = &after[stop..];
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_are_found_replaced_and_collected() {
        let text = format!(
            "intro\n{}middle\n{}end\n",
            wrapped("gas", "old\n"),
            headline(&["| a | 1 | `x` |".to_owned()])
        );
        assert_eq!(block(&text, "gas"), Some("old\n"));
        let new = with_block(&text, "gas", "new\n").expect("the block is there");
        assert_eq!(block(&new, "gas"), Some("new\n"));
        assert!(new.starts_with("intro\n") && new.ends_with("end\n"));
        assert_eq!(with_block(&text, "pile", "x"), None);
        let twice = format!("{text}{}", headline(&["| b | 2 | `y` |".to_owned()]));
        assert_eq!(
            headline_rows(&twice),
            ["| a | 1 | `x` |", "| b | 2 | `y` |"]
        );
    }
}
