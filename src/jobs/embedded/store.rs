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
use std::panic::catch_unwind;
use std::path::Path;
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::Duration;
use uuid::Uuid;

const JOBS: TableDefinition<&[u8], &[u8]> = TableDefinition::new("jobs");
const SCENES: TableDefinition<&[u8], &[u8]> = TableDefinition::new("scenes");
const IMAGES: TableDefinition<&[u8], &[u8]> = TableDefinition::new("images");
const PROBE: TableDefinition<&[u8], &[u8]> = TableDefinition::new("probe");

/// What is kept of a job besides its scene and image.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct JobRecord {
    pub id: Uuid,
    pub owner: Option<String>,
    pub state: JobState,
    /// Milliseconds since the Unix epoch.
    pub submitted_ms: u64,
    /// When it began to render (absent in records of older versions).
    #[serde(default)]
    pub started_ms: Option<u64>,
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
        ack: Ack,
    },
    Update(JobRecord),
    Finish(JobRecord, Option<Arc<Vec<u8>>>, Option<Ack>),
    Remove(Uuid, Option<Ack>),
    /// Answered once every write before it is on disk: an error while the store cannot be
    /// written (the last write failed and none has succeeded since).
    Flush(Ack),
    /// While writes fail: write this many bytes and take them back, to learn whether a write
    /// that needs new pages would now succeed (`Writer::try_recover`).
    Probe(usize),
}

type Ack = tokio::sync::oneshot::Sender<Result<(), String>>;

/// Answers once a write is on disk (or why it could not be written).
pub type Written = tokio::sync::oneshot::Receiver<Result<(), String>>;

/// The handle the job manager writes through.
#[derive(Clone)]
pub struct Store {
    tx: mpsc::Sender<Op>,
    /// Why the last write failed, while no write has succeeded since (`/readyz` answers 503
    /// meanwhile).
    failing: Arc<Mutex<Option<String>>>,
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// How long the writer waits, while writes fail, before it tries the disk again by itself
/// (so that `/readyz` recovers once space is back even if no job is submitted).
const PROBE_INTERVAL: Duration = Duration::from_secs(1);

/// What to do with a store file that cannot be read (`--data-dir` with
/// `--move-damaged-store`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Damaged {
    /// Refuse to start, naming the file.
    Refuse,
    /// Rename it to `jobs.redb.damaged-<ms since epoch>` and start with an empty store.
    MoveAside,
}

impl Store {
    /// Open (or create) `dir/jobs.redb`, read every stored job, and start the writer.
    pub fn open(dir: &Path, damaged: Damaged) -> Result<(Store, Vec<Stored>), String> {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let path = dir.join("jobs.redb");
        let (db, stored) = match open_and_load(&path) {
            Ok(opened) => opened,
            Err(why) if damaged == Damaged::MoveAside => {
                let aside = path.with_extension(format!(
                    "redb.damaged-{}",
                    crate::jobs::unix_ms(std::time::SystemTime::now())
                ));
                std::fs::rename(&path, &aside).map_err(|e| {
                    format!("{}: {why}; moving it aside failed: {e}", path.display())
                })?;
                tracing::warn!(
                    damaged = %aside.display(),
                    "{}: {why}; moved aside, starting with an empty job store",
                    path.display()
                );
                open_and_load(&path).map_err(|e| format!("{}: {e}", path.display()))?
            }
            Err(why) => {
                return Err(format!(
                    "{}: {why}. The job store cannot be read: restore it from a backup, or \
                     start with --move-damaged-store to move it aside and begin with an empty \
                     store (its jobs are then lost)",
                    path.display()
                ));
            }
        };
        let (tx, rx) = mpsc::channel();
        let failing = Arc::new(Mutex::new(None));
        let writer = Writer {
            path,
            db: Some(db),
            failing: failing.clone(),
        };
        std::thread::Builder::new()
            .name("job-store".into())
            .spawn(move || writer.run(rx))
            .map_err(err)?;
        Ok((Store { tx, failing }, stored))
    }

    /// Why writes fail, while they do.
    pub fn failing(&self) -> Option<String> {
        self.failing.lock().ok().and_then(|f| f.clone())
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
        let _ = self.tx.send(Op::Finish(record, png, None));
    }
    /// As `finish`; the receiver answers once it is on disk.
    pub fn finish_acked(&self, record: JobRecord, png: Option<Arc<Vec<u8>>>) -> Written {
        let (ack, rx) = tokio::sync::oneshot::channel();
        let _ = self.tx.send(Op::Finish(record, png, Some(ack)));
        rx
    }
    pub fn remove(&self, id: Uuid) {
        let _ = self.tx.send(Op::Remove(id, None));
    }
    /// As `remove`; the receiver answers once it is on disk.
    pub fn remove_acked(&self, id: Uuid) -> Written {
        let (ack, rx) = tokio::sync::oneshot::channel();
        let _ = self.tx.send(Op::Remove(id, Some(ack)));
        rx
    }
    pub fn flush(&self) -> Written {
        let (ack, rx) = tokio::sync::oneshot::channel();
        let _ = self.tx.send(Op::Flush(ack));
        rx
    }
}

/// Open `path` and read its jobs. A file redb cannot read may make it panic (an assertion on
/// a damaged page): that is caught here and reported as a damaged file, like its errors.
fn open_and_load(path: &Path) -> Result<(Database, Vec<Stored>), String> {
    if std::fs::metadata(path).is_ok_and(|m| m.len() == 0) {
        // redb would take an empty file for a new store and start silently without the jobs
        // the operator expects.
        return Err("the file is empty (0 bytes), not a job store".into());
    }
    let opened = quietly(|| -> Result<_, String> {
        let db = Database::create(path).map_err(err)?;
        // Create the tables so that reading an empty store finds them.
        let w = db.begin_write().map_err(err)?;
        {
            w.open_table(JOBS).map_err(err)?;
            w.open_table(SCENES).map_err(err)?;
            w.open_table(IMAGES).map_err(err)?;
        }
        w.commit().map_err(err)?;
        let stored = load(&db)?;
        Ok((db, stored))
    });
    match opened {
        Ok(r) => r,
        Err(panic) => Err(format!(
            "the file is damaged ({})",
            super::runner::panic_message(&panic)
        )),
    }
}

thread_local! {
    static QUIET: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// `f`, its panic caught and not printed: a damaged store is reported once, as an error
/// naming the file, not as a panic message before it.
fn quietly<R>(f: impl FnOnce() -> R + std::panic::UnwindSafe) -> std::thread::Result<R> {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !QUIET.with(|q| q.get()) {
                previous(info)
            }
        }));
    });
    QUIET.with(|q| q.set(true));
    let r = catch_unwind(f);
    QUIET.with(|q| q.set(false));
    r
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
    if let Op::Probe(n) = op {
        // Copy-on-write pages: the insert needs new space as the failed write did (a commit
        // that changes nothing could succeed on a full disk).
        let w = db.begin_write().map_err(err)?;
        w.open_table(PROBE)
            .map_err(err)?
            .insert(b"probe".as_slice(), vec![0u8; *n].as_slice())
            .map_err(err)?;
        w.commit().map_err(err)?;
        let w = db.begin_write().map_err(err)?;
        w.open_table(PROBE)
            .map_err(err)?
            .remove(b"probe".as_slice())
            .map_err(err)?;
        return w.commit().map_err(err);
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
            Op::Finish(record, png, _) => {
                put(&mut jobs, record)?;
                if let Some(png) = png {
                    let mut images = w.open_table(IMAGES).map_err(err)?;
                    images
                        .insert(record.id.as_bytes().as_slice(), png.as_slice())
                        .map_err(err)?;
                }
            }
            Op::Remove(id, _) => {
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
            Op::Flush(_) | Op::Probe(_) => {}
        }
    }
    w.commit().map_err(err)
}

/// The one thread that writes the store, in the order the ops arrive.
struct Writer {
    path: std::path::PathBuf,
    /// None after a failed write: redb refuses every transaction after an I/O error until the
    /// database is opened again, so the next write (or probe) reopens it.
    db: Option<Database>,
    failing: Arc<Mutex<Option<String>>>,
}

impl Writer {
    fn run(mut self, rx: mpsc::Receiver<Op>) {
        loop {
            let op = match rx.recv_timeout(PROBE_INTERVAL) {
                Ok(op) => op,
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    self.try_recover();
                    continue;
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => return,
            };
            let result = match &op {
                // Answers for the writes before it: they failed if the store is failing now.
                Op::Flush(_) => {
                    self.try_recover();
                    match self.failing() {
                        Some(why) => Err(why),
                        None => Ok(()),
                    }
                }
                _ => self.apply(&op),
            };
            match op {
                Op::Submit { ack, .. }
                | Op::Flush(ack)
                | Op::Finish(_, _, Some(ack))
                | Op::Remove(_, Some(ack)) => {
                    let _ = ack.send(result);
                }
                _ => {}
            }
        }
    }

    fn failing(&self) -> Option<String> {
        self.failing
            .lock()
            .map(|f| f.clone())
            .unwrap_or_else(|_| Some("the store's state is unknown".into()))
    }

    fn set_failing(&self, why: Option<String>) {
        if let Ok(mut f) = self.failing.lock() {
            match (&*f, &why) {
                (None, Some(e)) => tracing::error!(error = %e, "writing the job store failed"),
                (Some(_), None) => tracing::info!("the job store is written again"),
                _ => {}
            }
            *f = why;
        }
    }

    /// The database, opened again after a failed write.
    fn db(&mut self) -> Result<&Database, String> {
        if self.db.is_none() {
            match quietly(|| Database::create(&self.path)) {
                Ok(Ok(db)) => self.db = Some(db),
                Ok(Err(e)) => return Err(format!("reopening the store: {e}")),
                Err(_) => return Err("reopening the store: it is damaged".into()),
            }
        }
        self.db.as_ref().ok_or_else(|| "the store is closed".into())
    }

    fn apply(&mut self, op: &Op) -> Result<(), String> {
        let written = self.db().and_then(|db| write(db, op));
        match written {
            // A small write (a removal, one that fits in pages the file has) can succeed on
            // a full disk: the store is well again only once `try_recover` says so.
            Ok(()) => Ok(()),
            Err(e) => {
                self.db = None;
                self.set_failing(Some(e.clone()));
                Err(e)
            }
        }
    }

    /// While writes fail: well again once the disk has `HEADROOM` free and a write of
    /// `PROBE_BYTES` (new pages, as a submit needs) succeeds.
    fn try_recover(&mut self) {
        if self.failing().is_none() {
            return;
        }
        if free_bytes(&self.path).is_some_and(|free| free < HEADROOM) {
            return;
        }
        let probed = self.db().and_then(|db| write(db, &Op::Probe(PROBE_BYTES)));
        match probed {
            Ok(()) => self.set_failing(None),
            Err(e) => {
                self.db = None;
                self.set_failing(Some(e));
            }
        }
    }
}

/// What a probe writes: the size of a large scene or image.
const PROBE_BYTES: usize = 1 << 20;

/// The free space below which a store whose writes failed stays failing (`/readyz` 503):
/// room for a few large submits, so a node is not put back in service on a disk that fills
/// again at once. A store whose writes never failed is not held to it.
const HEADROOM: u64 = 16 << 20;

/// Bytes free to this process on the filesystem of `path` (None where it cannot be told).
fn free_bytes(path: &Path) -> Option<u64> {
    #[cfg(unix)]
    {
        let dir = path.parent()?;
        let st = rustix::fs::statvfs(dir).ok()?;
        Some(st.f_bavail.saturating_mul(st.f_frsize))
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
            started_ms: None,
            finished_ms: None,
            width: 8,
            height: 6,
            error: None,
            error_code: None,
            stats: Stats::default(),
        };
        {
            let (store, stored) = Store::open(&dir, Damaged::Refuse).unwrap();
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
        let (_, stored) = Store::open(&dir, Damaged::Refuse).unwrap();
        assert_eq!(stored.len(), 2);
        let done = stored.iter().find(|s| s.record.id == id).unwrap();
        assert_eq!(done.record.state, JobState::Done);
        assert_eq!(done.png.as_deref(), Some(&[1u8, 2, 3][..]));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
