//! A world's exact checkpoint: every f64 of its state in its own bits, so that a world
//! restored from it and stepped on ends in the same bits as the world that was never stopped
//! (REBOUND's Simulation Archive is the model; Rein & Tamayo 2017).
//!
//! A checkpoint is a run's [`RunOrigin`] and its whole [`World`], derived field by field with serde and written in
//! bincode's plain form: the discs in their storage order with their identities, the carries
//! of the compensated sums, each disc's integrator memory (IAS15's predictor), the ledger's
//! sums, the step, and the contact stage as it stands between two steps, its neighbour list,
//! grid, the TC rule's memory of recent events, the sleepers and the counters. Storing the
//! contact stage, rather than building its list again on resume, is what keeps the event
//! order, and so every bit, of the run that was never stopped; it costs the list's pairs and
//! anchor positions, about 70 bytes a disc in a pile. Only the wall-clock phase timings are
//! left out.
//!
//! A checkpoint starts with [`MAGIC`] and [`CHECKPOINT_FORMAT`]; a checkpoint of another
//! format is refused with [`CheckpointError::Format`], never read as this one.

use super::World;
use crate::energy::Energy;

/// The first bytes of every checkpoint.
pub const MAGIC: [u8; 8] = *b"discs-ck";

/// The layout of the world a checkpoint holds. Raised whenever a field of the world's state
/// is added, removed or changes type, so that a file from another build is refused rather
/// than misread.
pub const CHECKPOINT_FORMAT: u32 = 5;

/// Why a checkpoint could not be read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CheckpointError {
    /// The bytes do not start with [`MAGIC`]: not a checkpoint.
    NotACheckpoint,
    /// A checkpoint of another format, from another build.
    Format {
        /// The format the bytes carry.
        found: u32,
    },
    /// The bytes end early or do not decode as a world.
    Damaged(String),
}

impl std::fmt::Display for CheckpointError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CheckpointError::NotACheckpoint => write!(f, "not a discs checkpoint"),
            CheckpointError::Format { found } => write!(
                f,
                "a checkpoint of format {found}, written by another build of discs; this build reads format {CHECKPOINT_FORMAT}"
            ),
            CheckpointError::Damaged(why) => write!(f, "a damaged checkpoint ({why})"),
        }
    }
}

impl std::error::Error for CheckpointError {}

/// Where a run stands besides its world: what its drift is measured from, and the largest
/// drift it has shown, so that a resumed run reads the same drift and summary as the run that
/// was never stopped.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunOrigin {
    /// The run's energies at its step 0.
    pub initial_energy: Energy,
    /// The largest |drift| over its reported frames so far.
    pub max_abs_drift: f64,
}

impl RunOrigin {
    /// The origin of a run that starts at `world`: its energies now, no drift yet.
    #[must_use]
    pub fn at_start(world: &World) -> RunOrigin {
        RunOrigin {
            initial_energy: world.energy(),
            max_abs_drift: 0.0,
        }
    }
}

/// A checkpoint as written: the origin and the world, borrowed (bincode writes a reference
/// as the value, so this reads back as [`Checkpoint`]).
#[derive(serde::Serialize)]
struct Written<'a> {
    origin: &'a RunOrigin,
    world: &'a World,
}

/// A run's exact checkpoint, read back: its origin and its world.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
pub struct Checkpoint {
    /// Where the run's drift is measured from.
    pub origin: RunOrigin,
    /// The world, in every bit.
    pub world: World,
}

impl Checkpoint {
    /// The checkpoint of a run at `world` from `origin`: [`MAGIC`], [`CHECKPOINT_FORMAT`],
    /// then both.
    ///
    /// # Panics
    /// Never for a world: every field it holds serializes.
    #[must_use]
    pub fn write(world: &World, origin: &RunOrigin) -> Vec<u8> {
        let written = Written { origin, world };
        // Sized exactly first: at N = 10⁶ a checkpoint is 177 MB, and a vector grown by
        // doubling would hold twice that while it copies.
        let size = bincode::serialized_size(&written).expect("a world serializes");
        let header = MAGIC.len() + std::mem::size_of::<u32>();
        let mut bytes = Vec::with_capacity(header + usize::try_from(size).unwrap_or(0));
        bytes.extend_from_slice(&MAGIC);
        bytes.extend_from_slice(&CHECKPOINT_FORMAT.to_le_bytes());
        bincode::serialize_into(&mut bytes, &written).expect("a world serializes");
        bytes
    }

    /// The checkpoint that [`Checkpoint::write`] wrote, in every bit.
    ///
    /// # Errors
    /// [`CheckpointError`] for bytes that are not a checkpoint, one of another format, or a
    /// damaged one.
    pub fn read(bytes: &[u8]) -> Result<Checkpoint, CheckpointError> {
        let Some(rest) = bytes.strip_prefix(&MAGIC) else {
            return Err(CheckpointError::NotACheckpoint);
        };
        let Some((format, body)) = rest.split_first_chunk::<4>() else {
            return Err(CheckpointError::Damaged("it ends in its header".into()));
        };
        let found = u32::from_le_bytes(*format);
        if found != CHECKPOINT_FORMAT {
            return Err(CheckpointError::Format { found });
        }
        let mut reader = body;
        let checkpoint: Checkpoint = bincode::deserialize_from(&mut reader)
            .map_err(|e| CheckpointError::Damaged(e.to_string()))?;
        if !reader.is_empty() {
            return Err(CheckpointError::Damaged(format!(
                "{} bytes past the world",
                reader.len()
            )));
        }
        Ok(checkpoint)
    }
}

/// A part of the state that a resume which restored only the discs would lose: what the
/// guard tests leave out of a restored world, to show that the checkpoint needs it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Forgotten {
    /// Each disc's integrator memory (IAS15's predictor from its last step): cold again.
    IntegratorMemory,
    /// The contact stage between steps (its neighbour list, the TC rule's memory, the
    /// sleepers' tables, its counters): as a new stage with the same settings.
    ContactStage,
}

impl World {
    /// This world with `part` of its state as a fresh world's. For tests: a resume that
    /// restored the discs alone would give this world.
    #[must_use]
    pub fn forgetting(mut self, part: Forgotten) -> World {
        match part {
            Forgotten::IntegratorMemory => self.memory.clear(),
            Forgotten::ContactStage => {
                if let Some(c) = self.collisions.as_mut() {
                    *c = crate::contact::collide::Collisions::with_settings(c.settings);
                }
            }
        }
        self
    }
}

impl World {
    /// This world, a checkpoint's, going on under `config`'s parameters: its forces, contact
    /// law, integrator, dt and blow-up policy, and its contact stage's settings. The state
    /// keeps its shape (the same discs, box and walls), so only those may differ. Where dt or
    /// the integrator changes, the integrator's memory starts cold, and the simulated time
    /// counts the new dt from here on.
    #[must_use]
    pub fn branch(mut self, config: &World) -> World {
        if config.dt_s != self.dt_s {
            self.time_origin = (self.steps_taken, self.time_s());
        }
        if config.dt_s != self.dt_s || config.integrator != self.integrator {
            self.memory.clear();
        }
        self.forces = config.forces.clone();
        self.law = config.law;
        self.integrator = config.integrator;
        self.dt_s = config.dt_s;
        self.allow_blowup = config.allow_blowup;
        if let (Some(c), Some(new)) = (self.collisions.as_mut(), config.collisions.as_ref()) {
            c.settings = new.settings;
        }
        self
    }
}
