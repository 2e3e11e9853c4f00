//! Not a lecture topic: a bit-level fingerprint of every scene's final state
//! ([`discs::fingerprint`]), for checking that a reshaping of the code changes no result.
//! `cargo test` holds it to `tests/golden/fingerprint.txt`; run it to see the lines:
//!
//! ```sh
//! cargo run --release --example fingerprint > after.txt
//! diff tests/golden/fingerprint.txt after.txt    # empty: nothing moved
//! ```

fn main() -> anyhow::Result<()> {
    for line in discs::fingerprint::lines()? {
        println!("{line}");
    }
    Ok(())
}
