//! Online backup with SQLite's backup API (`sqlite3_backup_*`): a consistent copy of the
//! database while the server runs. The whole copy is one backup step inside one read
//! transaction, so writers (in WAL mode) go on meanwhile and the copy is the database as of the
//! step's start, never a mix; a copy in several steps would restart at every commit of the
//! running server.

use std::ffi::CStr;
use std::path::Path;
use std::str::FromStr;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use libsqlite3_sys as ffi;
use sqlx::Connection;
use sqlx::sqlite::{SqliteConnectOptions, SqliteConnection};

/// What a backup copied.
#[derive(Debug, Clone, Copy)]
pub struct BackupStats {
    pub pages: i32,
    pub bytes: u64,
    pub seconds: f64,
}

/// How long the step retries while the source is locked (a checkpoint or migration).
const BUSY_FOR: Duration = Duration::from_secs(30);

/// Copies the database `source` (which a server may be using) into the new file `target`, and
/// checks the copy (`PRAGMA quick_check`). An existing `target` is not overwritten.
pub async fn backup(source: &Path, target: &Path) -> Result<BackupStats> {
    if target.exists() {
        bail!("{} exists: a backup goes to a new file", target.display());
    }
    if !source.exists() {
        bail!("no database at {}", source.display());
    }
    let started = Instant::now();
    let open = |path: &Path, create: bool| {
        SqliteConnectOptions::from_str(&format!("sqlite://{}", path.display()))
            .map(|o| o.create_if_missing(create).busy_timeout(BUSY_FOR))
    };
    let mut from = SqliteConnection::connect_with(&open(source, false)?)
        .await
        .with_context(|| format!("opening {}", source.display()))?;
    let mut to = SqliteConnection::connect_with(&open(target, true)?)
        .await
        .with_context(|| format!("creating {}", target.display()))?;
    let pages = {
        let mut src = from.lock_handle().await?;
        let mut dst = to.lock_handle().await?;
        copy(src.as_raw_handle().as_ptr(), dst.as_raw_handle().as_ptr())?
    };
    let (check,): (String,) = sqlx::query_as("PRAGMA quick_check")
        .fetch_one(&mut to)
        .await?;
    if check != "ok" {
        bail!("the copy fails SQLite's quick_check: {check}");
    }
    to.close().await?;
    from.close().await?;
    let bytes = std::fs::metadata(target)?.len();
    Ok(BackupStats {
        pages,
        bytes,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// The backup itself; returns the pages copied.
fn copy(src: *mut ffi::sqlite3, dst: *mut ffi::sqlite3) -> Result<i32> {
    let main = c"main";
    // SAFETY: both handles are open connections locked for this call (`lock_handle`), so no
    // other thread uses them; the backup object is finished before they are released.
    unsafe {
        let job = ffi::sqlite3_backup_init(dst, main.as_ptr(), src, main.as_ptr());
        if job.is_null() {
            bail!("starting the backup: {}", message(dst));
        }
        let deadline = Instant::now() + BUSY_FOR;
        let rc = loop {
            let rc = ffi::sqlite3_backup_step(job, -1);
            let busy = rc == ffi::SQLITE_BUSY || rc == ffi::SQLITE_LOCKED;
            if !busy || Instant::now() > deadline {
                break rc;
            }
            std::thread::sleep(Duration::from_millis(50));
        };
        let pages = ffi::sqlite3_backup_pagecount(job);
        ffi::sqlite3_backup_finish(job);
        if rc != ffi::SQLITE_DONE {
            bail!("copying: {} (code {rc})", message(dst));
        }
        Ok(pages)
    }
}

/// SQLite's message for the last error on a connection.
///
/// # Safety
/// `db` must be an open connection.
unsafe fn message(db: *mut ffi::sqlite3) -> String {
    // SAFETY: sqlite3_errmsg returns a NUL-terminated string owned by the connection.
    unsafe { CStr::from_ptr(ffi::sqlite3_errmsg(db)) }
        .to_string_lossy()
        .into_owned()
}
