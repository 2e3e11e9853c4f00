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
    /// `entity:component` (such as `/sweep/dt/rk4/final:Points2D:positions`) → the number
    /// of instances of its last static value.
    pub static_instances: BTreeMap<String, u64>,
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
/// When the file cannot be opened, is not a valid recording, or is damaged anywhere.
pub fn read(path: &Path) -> anyhow::Result<Contents> {
    let reading = read_partial(path)?;
    match reading.damage {
        None => Ok(reading.contents),
        Some(damage) => Err(anyhow::anyhow!("{}: {damage}", path.display())),
    }
}

/// What [`read_partial`] found: the contents as far as the file reads, and its damage.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Reading {
    /// What the messages decoded before any damage hold.
    pub contents: Contents,
    /// How the file is damaged; `None` for a complete recording.
    pub damage: Option<Damage>,
}

/// How a recording is damaged: where its messages stop decoding, or its missing footer.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Damage {
    /// The file's length in bytes.
    pub bytes: u64,
    /// The messages decoded cleanly before the damage.
    pub messages: usize,
    /// What the decoder said, or that the footer is missing.
    pub reason: String,
}

impl std::fmt::Display for Damage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "truncated: {} messages of its {} bytes read cleanly, and the rest is unreadable ({}); a file cut short by a crash, a full disk or a partial copy looks like this",
            self.messages, self.bytes, self.reason
        )
    }
}

/// The error for a file whose first message does not decode, with the decoder's reason in one
/// line: its causes joined by ": ", each left out whose text the ones before it already hold
/// (the decoder's errors repeat their source in their own message).
fn not_a_recording(path: &Path, e: &anyhow::Error) -> anyhow::Error {
    let mut reason = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if !reason.contains(&text) {
            if !reason.is_empty() {
                reason.push_str(": ");
            }
            reason.push_str(&text);
        }
    }
    anyhow::Error::new(NotARecording {
        path: path.to_path_buf(),
        reason,
    })
}

/// A file that is not a recording at all: not even its first message decodes. A caller can
/// tell it from a damaged recording (`anyhow::Error::downcast_ref`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NotARecording {
    /// The file.
    pub path: std::path::PathBuf,
    /// The decoder's reason, in one line.
    pub reason: String,
}

impl std::fmt::Display for NotARecording {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} is not an .rrd recording: {}",
            self.path.display(),
            self.reason
        )
    }
}

impl std::error::Error for NotARecording {}

/// Decode the file at `path` as far as it reads: the contents of every message before the
/// first that fails to decode, and the damage, if any (a message that fails, or the missing
/// footer of a file cut short).
///
/// # Errors
/// When the file cannot be opened, or not even its first message decodes (it is not a
/// recording).
pub fn read_partial(path: &Path) -> anyhow::Result<Reading> {
    let mut contents = Contents::default();
    let damage = decode(path, |kind, chunk| contents.add(kind, chunk))?;
    Ok(Reading { contents, damage })
}

/// Decode the file at `path` as far as it reads, handing each chunk to `visit` with its
/// store's kind, and return its damage: [`read_partial`]'s reading, for any reader.
fn decode(path: &Path, mut visit: impl FnMut(StoreKind, &Chunk)) -> anyhow::Result<Option<Damage>> {
    let file =
        std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    let bytes = file.metadata()?.len();
    let messages = DecoderApp::decode_eager(std::io::BufReader::new(file))
        .map_err(|e| not_a_recording(path, &e.into()))?;
    let mut decoded = 0;
    let mut damage = None;
    for msg in messages {
        let decoded_chunk = msg.map_err(anyhow::Error::from).and_then(|msg| match msg {
            LogMsg::ArrowMsg(store, arrow) => Ok(Some((store, Chunk::from_arrow_msg(&arrow)?))),
            _ => Ok(None),
        });
        let (store, chunk) = match decoded_chunk {
            Ok(Some(pair)) => pair,
            Ok(None) => {
                decoded += 1;
                continue;
            }
            Err(e) if decoded == 0 => return Err(not_a_recording(path, &e)),
            Err(e) => {
                let reason = format!("{e:#}")
                    .lines()
                    .next()
                    .unwrap_or_default()
                    .to_owned();
                damage = Some(Damage {
                    bytes,
                    messages: decoded,
                    reason,
                });
                break;
            }
        };
        decoded += 1;
        visit(store.kind(), &chunk);
    }
    if damage.is_none() && !is_complete(path)? {
        damage = Some(Damage {
            bytes,
            messages: decoded,
            reason: "the footer that ends a complete recording is missing".to_owned(),
        });
    }
    Ok(damage)
}

/// One checkpoint a recording holds: the step and simulated time it was taken at, and its
/// bytes (`discs_engine::pipeline::world::checkpoint`).
#[derive(Clone, Debug, PartialEq)]
pub struct SavedCheckpoint {
    /// The run's step count at the checkpoint.
    pub step: u64,
    /// Its simulated time, in seconds.
    pub sim_time_s: f64,
    /// The checkpoint.
    pub bytes: Vec<u8>,
}

/// What `discs resume` reads of a recording: the scene file it stored, and each run's
/// checkpoints in step order, as far as the file reads.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Saved {
    /// The scene file ([`crate::record::Entities::SCENE_FILE`]), if the recording holds one.
    pub scene_file: Option<String>,
    /// Run label → its checkpoints, earliest first.
    pub checkpoints: BTreeMap<String, Vec<SavedCheckpoint>>,
    /// The runs' labels in the order their first checkpoints were recorded: the scene's run
    /// order.
    pub runs: Vec<String>,
    /// How the file is damaged; `None` for a complete recording.
    pub damage: Option<Damage>,
}

/// The scene file and checkpoints of the recording at `path` ([`Saved`]), from every message
/// that decodes: a truncated file gives those before the cut.
///
/// # Errors
/// When the file cannot be opened, or is not a recording at all.
pub fn read_saved(path: &Path) -> anyhow::Result<Saved> {
    let mut reader = SavedReader::new();
    let damage = decode(path, |kind, chunk| reader.add(kind, chunk))?;
    Ok(reader.finish(damage))
}

/// [`read_partial`] and [`read_saved`] of the same file, in one pass over it.
///
/// # Errors
/// As [`read_partial`].
pub fn read_partial_and_saved(path: &Path) -> anyhow::Result<(Reading, Saved)> {
    let mut contents = Contents::default();
    let mut reader = SavedReader::new();
    let damage = decode(path, |kind, chunk| {
        contents.add(kind, chunk);
        reader.add(kind, chunk);
    })?;
    let saved = reader.finish(damage.clone());
    Ok((Reading { contents, damage }, saved))
}

/// What [`read_saved`] gathers chunk by chunk.
struct SavedReader {
    saved: Saved,
    /// Each run's first row id: row ids grow in the order rows were logged, so these order
    /// the runs as the scene ran them.
    first_row: BTreeMap<String, rerun::log::RowId>,
    root: String,
    runs: String,
    scene_file: rerun::external::re_types_core::ComponentIdentifier,
    bytes: rerun::external::re_types_core::ComponentIdentifier,
    /// The timelines a checkpoint is logged at.
    step: rerun::TimelineName,
    sim_time: rerun::TimelineName,
}

impl SavedReader {
    fn new() -> Self {
        use crate::record::Entities;
        let root = Entities::origin(Entities::CHECKPOINT);
        SavedReader {
            saved: Saved::default(),
            first_row: BTreeMap::new(),
            runs: format!("{root}/"),
            root,
            scene_file: Entities::SCENE_FILE.into(),
            bytes: Entities::CHECKPOINT_BYTES.into(),
            step: rerun::TimelineName::from_static_str("step"),
            sim_time: rerun::TimelineName::from_static_str("sim_time"),
        }
    }

    /// Take the scene file or the checkpoints one decoded chunk holds.
    fn add(&mut self, kind: StoreKind, chunk: &Chunk) {
        if kind != StoreKind::Recording {
            return;
        }
        let entity = chunk.entity_path().to_string();
        if entity == self.root {
            for text in chunk.iter_component::<rerun::components::Text>(self.scene_file) {
                if let Some(t) = text.first() {
                    self.saved.scene_file = Some(t.as_str().to_owned());
                }
            }
        } else if let Some(run) = entity.strip_prefix(&self.runs) {
            let steps = chunk.iter_component_indices(self.step, self.bytes);
            let times = chunk.iter_component_indices(self.sim_time, self.bytes);
            let blobs = chunk.iter_component::<rerun::components::Blob>(self.bytes);
            let list = self.saved.checkpoints.entry(run.to_owned()).or_default();
            for (((at, row), (t, _)), blob) in steps.zip(times).zip(blobs) {
                let first = self.first_row.entry(run.to_owned()).or_insert(row);
                *first = (*first).min(row);
                if let Some(b) = blob.first() {
                    list.push(SavedCheckpoint {
                        step: u64::try_from(at.as_i64()).unwrap_or(0),
                        sim_time_s: t.as_i64() as f64 * 1e-9,
                        bytes: b.0 .0.to_vec(),
                    });
                }
            }
        }
    }

    /// The checkpoints in step order and the runs in the order they ran, with the file's
    /// damage.
    fn finish(mut self, damage: Option<Damage>) -> Saved {
        for list in self.saved.checkpoints.values_mut() {
            list.sort_by_key(|c| c.step);
        }
        let mut order: Vec<_> = self.first_row.into_iter().collect();
        order.sort_by_key(|(_, row)| *row);
        self.saved.runs = order.into_iter().map(|(run, _)| run).collect();
        self.saved.damage = damage;
        self.saved
    }
}

impl Contents {
    /// Count one decoded chunk of a store of `kind`: its entity's components, and its rows
    /// and timelines, or, static, its instances; a blueprint chunk apart.
    fn add(&mut self, kind: StoreKind, chunk: &Chunk) {
        if kind == StoreKind::Blueprint {
            self.blueprint_chunks += 1;
            self.blueprint_components
                .entry(chunk.entity_path().to_string())
                .or_default()
                .extend(
                    chunk
                        .component_descriptors()
                        .map(|d| d.component.to_string()),
                );
            return;
        }
        let entity = chunk.entity_path().to_string();
        let names = self.components.entry(entity.clone()).or_default();
        names.extend(
            chunk
                .component_descriptors()
                .map(|d| d.component.to_string()),
        );
        if chunk.is_static() {
            let components: Vec<_> = chunk.component_descriptors().map(|d| d.component).collect();
            if let Some(unit) = chunk.clone().into_unit() {
                for c in components {
                    self.static_instances
                        .insert(format!("{entity}:{c}"), unit.num_instances(c));
                }
            }
            self.static_entities.insert(entity);
        } else {
            *self.rows.entry(entity).or_default() += chunk.num_rows();
            self.timelines
                .extend(chunk.timelines().keys().map(|t| t.to_string()));
        }
    }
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
