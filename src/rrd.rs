//! Read a `.rrd` recording back with rerun's own decoder, to check what it holds.

use anyhow::Context as _;
use rerun::external::re_log_encoding::DecoderApp;
use rerun::external::re_log_types::{LogMsg, StoreKind};
use rerun::log::Chunk;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// What a recording holds, recording store only (the blueprint store is counted separately).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Contents {
    /// Entity path → component names (such as `Points2D:positions`) logged to it.
    pub components: BTreeMap<String, BTreeSet<String>>,
    /// Entity path → number of temporal rows logged to it.
    pub rows: BTreeMap<String, usize>,
    /// Entity paths that hold static data.
    pub static_entities: BTreeSet<String>,
    /// Timeline names.
    pub timelines: BTreeSet<String>,
    /// Chunks in the blueprint store (the default layout); 0 means none was sent.
    pub blueprint_chunks: usize,
    /// Entity paths of the blueprint store (`/view/<id>/VisualBounds2D`, …), with the
    /// components logged to each.
    pub blueprint_components: BTreeMap<String, BTreeSet<String>>,
}

/// Decode every message of the file at `path`.
///
/// # Errors
/// When the file cannot be opened or is not a valid recording.
pub fn read(path: &Path) -> anyhow::Result<Contents> {
    let file =
        std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    let messages = DecoderApp::decode_eager(std::io::BufReader::new(file))
        .with_context(|| format!("{} is not an .rrd recording", path.display()))?;
    let mut contents = Contents::default();
    for msg in messages {
        let LogMsg::ArrowMsg(store, arrow) = msg? else {
            continue;
        };
        let chunk = Chunk::from_arrow_msg(&arrow)?;
        if store.kind() == StoreKind::Blueprint {
            contents.blueprint_chunks += 1;
            contents
                .blueprint_components
                .entry(chunk.entity_path().to_string())
                .or_default()
                .extend(
                    chunk
                        .component_descriptors()
                        .map(|d| d.component.to_string()),
                );
            continue;
        }
        let entity = chunk.entity_path().to_string();
        let names = contents.components.entry(entity.clone()).or_default();
        names.extend(
            chunk
                .component_descriptors()
                .map(|d| d.component.to_string()),
        );
        if chunk.is_static() {
            contents.static_entities.insert(entity);
        } else {
            *contents.rows.entry(entity).or_default() += chunk.num_rows();
            contents
                .timelines
                .extend(chunk.timelines().keys().map(|t| t.to_string()));
        }
    }
    Ok(contents)
}

/// Whether the file at `path` ends with a complete RRD stream footer: the last thing rerun's
/// file sink writes when its stream is dropped. A recording cut short by a full disk or a
/// write error has none. Reads only the last few bytes, so it is cheap for any file size.
///
/// # Errors
/// When the file cannot be opened or read.
pub fn is_complete(path: &Path) -> anyhow::Result<bool> {
    use rerun::external::re_log_encoding::rrd::{Decodable as _, StreamFooter};
    use std::io::{Read as _, Seek as _, SeekFrom};
    let mut file =
        std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    let len = file.metadata()?.len();
    let tail = StreamFooter::ENCODED_SIZE_BYTES as u64;
    if len < tail {
        return Ok(false);
    }
    file.seek(SeekFrom::Start(len - tail))?;
    let mut bytes = vec![0; StreamFooter::ENCODED_SIZE_BYTES];
    file.read_exact(&mut bytes)?;
    Ok(StreamFooter::from_rrd_bytes(&bytes).is_ok())
}
