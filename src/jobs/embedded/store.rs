//! Where jobs live across restarts (`--data-dir DIR`): an embedded redb database,
//! `DIR/jobs.redb`, with one record per job (its state, owner, times, error and statistics),
//! its scene as submitted, and its image once done. Writes go through one writer thread, in
//! the order the job manager makes them (it sends them under its lock), each a committed
//! (durable) transaction; a submit waits for its record to be on disk before the client is
//! told 202.

use crate::jobs::state::{ErrorCode, JobState};
use crate::render::Stats;
use redb::{Database, ReadableTable, TableDefinition};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;
use std::sync::mpsc;
use uuid::Uuid;

const JOBS: TableDefinition<&[u8], &[u8]> = TableDefinition::new("jobs");
const SCENES: TableDefinition<&[u8], &[u8]> = TableDefinition::new("scenes");
const IMAGES: TableDefinition<&[u8], &[u8]> = TableDefinition::new("images");

/// What is kept of a job besides its scene and image.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct JobRecord {
    pub id: Uuid,
    pub owner: Option<String>,
    pub state: JobState,
    /// Milliseconds since the Unix epoch.
    pub submitted_ms: u64,
    pub finished_ms: Option<u64>,
    pub width: u32,
    pub height: u32,
    pub error: Option<String>,
    pub error_code: Option<ErrorCode>,
    pub stats: Stats,
}

/// A stored job as it is read back at start-up.
pub struct Stored {
    pub record: JobRecord,
    pub scene: String,
    pub png: Option<Vec<u8>>,
}

enum Op {
    Submit {
        record: JobRecord,
        scene: Arc<str>,
        ack: tokio::sync::oneshot::Sender<Result<(), String>>,
    },
    Update(JobRecord),
    Finish(JobRecord, Option<Arc<Vec<u8>>>),
    Remove(Uuid),
    /// Answered once every write before it is on disk.
    Flush(tokio::sync::oneshot::Sender<Result<(), String>>),
}

/// Answers once a submitted job is on disk (or why it could not be written).
pub type Written = tokio::sync::oneshot::Receiver<Result<(), String>>;

/// The handle the job manager writes through.
#[derive(Clone)]
pub struct Store {
    tx: mpsc::Sender<Op>,
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

impl Store {
    /// Open (or create) `dir/jobs.redb`, read every stored job, and start the writer.
    pub fn open(dir: &Path) -> Result<(Store, Vec<Stored>), String> {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let path = dir.join("jobs.redb");
        let db = Database::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        // Create the tables so that reading an empty store finds them.
        let w = db.begin_write().map_err(err)?;
        {
            w.open_table(JOBS).map_err(err)?;
            w.open_table(SCENES).map_err(err)?;
            w.open_table(IMAGES).map_err(err)?;
        }
        w.commit().map_err(err)?;
        let stored = load(&db)?;
        let (tx, rx) = mpsc::channel();
        std::thread::Builder::new()
            .name("job-store".into())
            .spawn(move || writer(db, rx))
            .map_err(err)?;
        Ok((Store { tx }, stored))
    }

    /// Keep a new job; the receiver answers once it is on disk.
    pub fn submit(&self, record: JobRecord, scene: Arc<str>) -> Written {
        let (ack, rx) = tokio::sync::oneshot::channel();
        let _ = self.tx.send(Op::Submit { record, scene, ack });
        rx
    }
    pub fn update(&self, record: JobRecord) {
        let _ = self.tx.send(Op::Update(record));
    }
    pub fn finish(&self, record: JobRecord, png: Option<Arc<Vec<u8>>>) {
        let _ = self.tx.send(Op::Finish(record, png));
    }
    pub fn remove(&self, id: Uuid) {
        let _ = self.tx.send(Op::Remove(id));
    }
    pub fn flush(&self) -> Written {
        let (ack, rx) = tokio::sync::oneshot::channel();
        let _ = self.tx.send(Op::Flush(ack));
        rx
    }
}

fn load(db: &Database) -> Result<Vec<Stored>, String> {
    let r = db.begin_read().map_err(err)?;
    let (jobs, scenes, images) = (
        r.open_table(JOBS).map_err(err)?,
        r.open_table(SCENES).map_err(err)?,
        r.open_table(IMAGES).map_err(err)?,
    );
    let mut out = Vec::new();
    for entry in jobs.iter().map_err(err)? {
        let (k, v) = entry.map_err(err)?;
        let Ok(record) = serde_json::from_slice::<JobRecord>(v.value()) else {
            tracing::warn!("a stored job record does not parse; skipped");
            continue;
        };
        let Some(scene) = scenes.get(k.value()).map_err(err)? else {
            continue;
        };
        let scene = String::from_utf8_lossy(scene.value()).into_owned();
        let png = images
            .get(k.value())
            .map_err(err)?
            .map(|p| p.value().to_vec());
        out.push(Stored { record, scene, png });
    }
    out.sort_by_key(|s| s.record.submitted_ms);
    Ok(out)
}

fn write(db: &Database, op: &Op) -> Result<(), String> {
    if let Op::Flush(_) = op {
        return Ok(());
    }
    let w = db.begin_write().map_err(err)?;
    {
        let mut jobs = w.open_table(JOBS).map_err(err)?;
        let put = |jobs: &mut redb::Table<&[u8], &[u8]>, r: &JobRecord| -> Result<(), String> {
            let bytes = serde_json::to_vec(r).map_err(err)?;
            jobs.insert(r.id.as_bytes().as_slice(), bytes.as_slice())
                .map_err(err)?;
            Ok(())
        };
        match op {
            Op::Submit { record, scene, .. } => {
                put(&mut jobs, record)?;
                let mut scenes = w.open_table(SCENES).map_err(err)?;
                scenes
                    .insert(record.id.as_bytes().as_slice(), scene.as_bytes())
                    .map_err(err)?;
            }
            Op::Update(record) => put(&mut jobs, record)?,
            Op::Finish(record, png) => {
                put(&mut jobs, record)?;
                if let Some(png) = png {
                    let mut images = w.open_table(IMAGES).map_err(err)?;
                    images
                        .insert(record.id.as_bytes().as_slice(), png.as_slice())
                        .map_err(err)?;
                }
            }
            Op::Remove(id) => {
                let key = id.as_bytes().as_slice();
                jobs.remove(key).map_err(err)?;
                w.open_table(SCENES)
                    .map_err(err)?
                    .remove(key)
                    .map_err(err)?;
                w.open_table(IMAGES)
                    .map_err(err)?
                    .remove(key)
                    .map_err(err)?;
            }
            Op::Flush(_) => {}
        }
    }
    w.commit().map_err(err)
}

fn writer(db: Database, rx: mpsc::Receiver<Op>) {
    while let Ok(op) = rx.recv() {
        let result = write(&db, &op);
        if let Err(e) = &result {
            tracing::error!(error = %e, "writing the job store failed");
        }
        if let Op::Submit { ack, .. } | Op::Flush(ack) = op {
            let _ = ack.send(result);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn jobs_written_are_read_back_after_reopening() {
        let dir = std::env::temp_dir().join(format!("raytree-store-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let id = Uuid::new_v4();
        let rec = |state| JobRecord {
            id,
            owner: Some("alice".into()),
            state,
            submitted_ms: 1,
            finished_ms: None,
            width: 8,
            height: 6,
            error: None,
            error_code: None,
            stats: Stats::default(),
        };
        {
            let (store, stored) = Store::open(&dir).unwrap();
            assert!(stored.is_empty());
            let ack = store.submit(rec(JobState::Queued), Arc::from("{}"));
            ack.blocking_recv().unwrap().unwrap();
            store.finish(rec(JobState::Done), Some(Arc::new(vec![1, 2, 3])));
            let gone = Uuid::new_v4();
            let ack = store.submit(
                JobRecord {
                    id: gone,
                    ..rec(JobState::Queued)
                },
                Arc::from("{}"),
            );
            ack.blocking_recv().unwrap().unwrap();
            store.remove(gone);
            // The writer is done once a later submit is acknowledged.
            let last = Uuid::new_v4();
            store
                .submit(
                    JobRecord {
                        id: last,
                        ..rec(JobState::Queued)
                    },
                    Arc::from("{\"x\": 1}"),
                )
                .blocking_recv()
                .unwrap()
                .unwrap();
        }
        // The writer thread holds the database until its channel closes.
        std::thread::sleep(Duration::from_millis(100));
        let (_, stored) = Store::open(&dir).unwrap();
        assert_eq!(stored.len(), 2);
        let done = stored.iter().find(|s| s.record.id == id).unwrap();
        assert_eq!(done.record.state, JobState::Done);
        assert_eq!(done.png.as_deref(), Some(&[1u8, 2, 3][..]));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
