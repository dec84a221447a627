//! Writing outputs whole or not at all, the same way in every command.
//!
//! # `--out`
//!
//! - A **file** output (`--out FILE`: `frf`, `kinematics`, `objectives`, ...) is written into a
//!   temporary file beside it and renamed over it: at any instant `FILE` is absent, the complete
//!   old file or the complete new one. `--out` naming an existing folder is bad input (exit 2).
//! - A **folder** output (`--out DIR`: `study`, `optimize`, `moea`, `sweep`, `step`) is written
//!   as a set of files. `--out` naming an existing regular file (or anything not a folder) is
//!   bad input (exit 2), refused before anything is computed.
//!
//! # The guarantee for folders
//!
//! The new set is written completely into a fresh temporary folder beside `DIR` (same parent,
//! so the same file system) before anything at `DIR` changes. Then:
//!
//! - `DIR` does not exist: one rename of the temporary folder to `DIR`. At any instant `DIR`
//!   is absent or holds the complete new set.
//! - `DIR` exists: the temporary folder first receives the user's other entries of `DIR` (every
//!   name that is not one of the new set's): a hard link of each regular file (a copy where the
//!   file system refuses links), a copy of each symbolic link. Then one atomic exchange
//!   (`renameat2(RENAME_EXCHANGE)` on Linux, `renameatx_np(RENAME_SWAP)` on macOS) swaps the
//!   two folders, so that at any instant `DIR` is either the old folder (the complete old set
//!   and the user's files) or the new one (the complete new set and the same user files). A
//!   user's sub-folder cannot be linked: it is moved into the new `DIR` by one rename each
//!   right after the exchange; if the process dies between the two, the sub-folder is in the
//!   temporary folder, which a later run never deletes (see below) and names on standard error.
//!   The old folder (now the temporary one) is then deleted.
//!   Where the file system has no atomic exchange, `DIR` is renamed aside (to
//!   `.kandc-old-<pid>-<random>` beside it) and the new folder renamed in: a kill between those
//!   two renames leaves `DIR` absent and the complete old folder under that name, which no run
//!   deletes.
//!
//! A `DIR` that is a symbolic link to a folder is written through: the folder it names is the
//! target. "The set" is the files of this run: an old file of another name (e.g. a figure a newer
//! version no longer writes) is kept as one of the user's. Permissions of an existing `DIR`
//! are kept.
//!
//! # Temporary names and stale ones
//!
//! Temporary files and folders are named `.kandc-tmp-<pid>-<random>` (`<pid>` the writing
//! process). Before writing, a run removes those beside its target whose process no longer
//! exists (killed runs); a temporary folder holding a sub-folder (a user's, caught between the
//! exchange and its move) is left in place and named on standard error instead.
//!
//! # Test hooks
//!
//! `KANDC_TEST_ABORT_BEFORE_RENAME=<n>` and `KANDC_TEST_ABORT_AFTER_RENAME=<n>` make the
//! process abort (as if killed, no clean-up) right before or right after the `n`-th rename
//! (1-based; the exchange counts as one) of its output phase. They exist only for the test
//! that kills a run at every step of its output phase; nothing else reads them.

use std::collections::HashSet;
use std::ffi::OsString;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Context, anyhow};

pub(crate) use crate::encode::{check_csv, csv_records, to_csv, to_json};
use crate::failure::Failure;

/// Prefix of every temporary file or folder, followed by `<pid>-`.
const TMP_PREFIX: &str = ".kandc-tmp-";

/// One output file of a folder: its name in the folder and its contents.
pub(crate) type OutFile = (String, Vec<u8>);

/// `--out DIR` of a folder output must not name something that is not a folder (exit 2).
/// Checked before the computation, so that a bad target costs nothing.
pub(crate) fn check_folder_target(dir: &Path) -> Result<(), Failure> {
    match std::fs::metadata(dir) {
        Ok(m) if !m.is_dir() => Err(Failure::input(anyhow!(
            "--out {} exists and is not a folder (this command writes a folder of files)",
            dir.display()
        ))),
        _ => Ok(()),
    }
}

/// `--out FILE` of a file output must not name a folder (exit 2).
pub(crate) fn check_file_target(path: &Path) -> Result<(), Failure> {
    if path.is_dir() {
        return Err(Failure::input(anyhow!(
            "--out {} is a folder (this command writes one file)",
            path.display()
        )));
    }
    Ok(())
}

/// Write `text` to `out` if given (atomically, see the module doc), else to standard output.
///
/// A closed standard output (e.g. `kandc frf | head`) is not an error: the reader has all it
/// wanted.
pub(crate) fn emit(out: Option<&Path>, text: &str) -> Result<(), Failure> {
    if let Some(path) = out {
        return write_file(path, text.as_bytes());
    }
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Failure::compute(
            anyhow::Error::new(e).context("cannot write to standard output"),
        )),
        Ok(()) => Ok(()),
    }
}

/// Write `bytes` to the file `path` atomically: a temporary file beside it, then one rename.
pub(crate) fn write_file(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    check_file_target(path)?;
    let parent = parent_of(path);
    remove_stale(&parent);
    write_file_in(&parent, path, bytes).map_err(Failure::compute)
}

fn write_file_in(parent: &Path, path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let mut tmp = tempfile::Builder::new()
        .prefix(&own_prefix())
        .tempfile_in(parent)
        .with_context(|| format!("cannot create a temporary file in {}", parent.display()))?;
    tmp.write_all(bytes)
        .and_then(|()| tmp.as_file().sync_all())
        .with_context(|| format!("cannot write {}", path.display()))?;
    // A temporary file is created private (0600); an output file is an ordinary one.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))
            .with_context(|| format!("cannot set the permissions of {}", path.display()))?;
    }
    before_rename();
    tmp.persist(path)
        .with_context(|| format!("cannot write {}", path.display()))?;
    after_rename();
    Ok(())
}

/// Write `files` as the folder `dir`'s set, whole (the guarantee of the module doc).
/// Every `.csv` file is checked for non-finite numbers first ([`check_csv`]).
pub(crate) fn write_folder(dir: &Path, files: &[OutFile]) -> Result<(), Failure> {
    check_folder_target(dir)?;
    for (name, bytes) in files {
        if Path::new(name).extension().is_some_and(|e| e == "csv") {
            check_csv(name, &String::from_utf8_lossy(bytes))?;
        }
    }
    // A symbolic link to a folder: the folder it names is the target (swapping the link
    // itself would replace the link by a folder).
    let dir = match std::fs::symlink_metadata(dir) {
        Ok(m) if m.file_type().is_symlink() => std::fs::canonicalize(dir)
            .with_context(|| format!("cannot resolve {}", dir.display()))
            .map_err(Failure::compute)?,
        _ => dir.to_path_buf(),
    };
    let parent = parent_of(&dir);
    std::fs::create_dir_all(&parent)
        .with_context(|| format!("cannot create folder {}", parent.display()))
        .map_err(Failure::compute)?;
    remove_stale(&parent);
    write_folder_in(&parent, &dir, files).map_err(Failure::compute)
}

fn write_folder_in(parent: &Path, dir: &Path, files: &[OutFile]) -> anyhow::Result<()> {
    let tmp = make_temp_folder(parent)?;
    let result = fill_and_swap(&tmp, dir, files);
    if result.is_err() {
        // Ours alone (the exchange did not happen, or we would not be here with an error
        // before it); a failure to remove it is left to a later run's clean-up.
        let _ = remove_temp_folder(&tmp);
    }
    result
}

fn fill_and_swap(tmp: &Path, dir: &Path, files: &[OutFile]) -> anyhow::Result<()> {
    for (name, bytes) in files {
        let path = tmp.join(name);
        let mut f = std::fs::File::create_new(&path)
            .with_context(|| format!("cannot create {}", path.display()))?;
        f.write_all(bytes)
            .and_then(|()| f.sync_all())
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    let existing = match std::fs::symlink_metadata(dir) {
        Ok(m) => Some(m),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => {
            return Err(anyhow::Error::new(e).context(format!("cannot read {}", dir.display())));
        }
    };
    let Some(meta) = existing else {
        before_rename();
        std::fs::rename(tmp, dir)
            .with_context(|| format!("cannot move the results into {}", dir.display()))?;
        after_rename();
        return Ok(());
    };
    std::fs::set_permissions(tmp, meta.permissions())
        .with_context(|| format!("cannot set the permissions of {}", tmp.display()))?;
    let ours: HashSet<OsString> = files.iter().map(|(n, _)| OsString::from(n)).collect();
    let sub_folders = carry_user_entries(dir, tmp, &ours)?;
    swap_in(tmp, dir)?;
    for name in &sub_folders {
        before_rename();
        std::fs::rename(tmp.join(name), dir.join(name)).with_context(|| {
            format!(
                "cannot move folder {} back into {} (it is in {})",
                Path::new(name).display(),
                dir.display(),
                tmp.display()
            )
        })?;
        after_rename();
    }
    remove_temp_folder(tmp)
}

/// Link (or copy) the user's entries of `dir` (names not in `ours`) into `tmp`; returns the
/// names of the sub-folders, which are moved after the exchange.
fn carry_user_entries(
    dir: &Path,
    tmp: &Path,
    ours: &HashSet<OsString>,
) -> anyhow::Result<Vec<OsString>> {
    let mut sub_folders = Vec::new();
    let entries =
        std::fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))?;
    for entry in entries {
        let entry = entry.with_context(|| format!("cannot read {}", dir.display()))?;
        let name = entry.file_name();
        if ours.contains(&name) {
            continue;
        }
        let (from, to) = (entry.path(), tmp.join(&name));
        let kind = entry
            .file_type()
            .with_context(|| format!("cannot read {}", from.display()))?;
        if kind.is_dir() {
            sub_folders.push(name);
        } else if kind.is_symlink() {
            copy_symlink(&from, &to)?;
        } else if std::fs::hard_link(&from, &to).is_err() {
            std::fs::copy(&from, &to)
                .with_context(|| format!("cannot keep {} in the new results", from.display()))?;
        }
    }
    Ok(sub_folders)
}

#[cfg(unix)]
fn copy_symlink(from: &Path, to: &Path) -> anyhow::Result<()> {
    let target =
        std::fs::read_link(from).with_context(|| format!("cannot read {}", from.display()))?;
    std::os::unix::fs::symlink(target, to)
        .with_context(|| format!("cannot keep {} in the new results", from.display()))
}

#[cfg(not(unix))]
fn copy_symlink(from: &Path, to: &Path) -> anyhow::Result<()> {
    std::fs::copy(from, to)
        .map(|_| ())
        .with_context(|| format!("cannot keep {} in the new results", from.display()))
}

/// Make `tmp` (complete) visible at `dir` (existing): one atomic exchange where the file
/// system has it, else `dir` aside and `tmp` in. Afterwards `tmp` holds the old folder.
fn swap_in(tmp: &Path, dir: &Path) -> anyhow::Result<()> {
    before_rename();
    match exchange(tmp, dir) {
        Ok(()) => {
            after_rename();
            Ok(())
        }
        Err(e) if !exchange_unsupported(&e) => Err(anyhow::Error::new(e)
            .context(format!("cannot move the results into {}", dir.display()))),
        Err(_) => {
            let aside = parent_of(dir).join(format!(
                ".kandc-old-{}-{}",
                std::process::id(),
                tmp.file_name()
                    .and_then(|n| n.to_str())
                    .and_then(|n| n.rsplit('-').next())
                    .unwrap_or("0")
            ));
            std::fs::rename(dir, &aside)
                .with_context(|| format!("cannot move {} aside", dir.display()))?;
            after_rename();
            before_rename();
            std::fs::rename(tmp, dir)
                .with_context(|| format!("cannot move the results into {}", dir.display()))?;
            after_rename();
            before_rename();
            std::fs::rename(&aside, tmp)
                .with_context(|| format!("cannot remove the old {}", aside.display()))?;
            after_rename();
            Ok(())
        }
    }
}

#[cfg(any(target_os = "linux", target_os = "android", target_vendor = "apple"))]
fn exchange(a: &Path, b: &Path) -> std::io::Result<()> {
    use rustix::fs::{CWD, RenameFlags, renameat_with};
    renameat_with(CWD, a, CWD, b, RenameFlags::EXCHANGE).map_err(std::io::Error::from)
}

#[cfg(not(any(target_os = "linux", target_os = "android", target_vendor = "apple")))]
fn exchange(_a: &Path, _b: &Path) -> std::io::Result<()> {
    Err(std::io::Error::from(std::io::ErrorKind::Unsupported))
}

/// Whether an exchange failed because the system or file system lacks it (not for a reason
/// a plain rename would share).
fn exchange_unsupported(e: &std::io::Error) -> bool {
    #[cfg(unix)]
    {
        const EINVAL: i32 = 22;
        const ENOSYS: i32 = 38;
        const EOPNOTSUPP: i32 = 95;
        if let Some(code) = e.raw_os_error() {
            return [EINVAL, ENOSYS, EOPNOTSUPP].contains(&code);
        }
    }
    e.kind() == std::io::ErrorKind::Unsupported
}

/// A fresh `.kandc-tmp-<pid>-<random>` folder in `parent` (permissions as for any new
/// folder: 0777 less the umask).
fn make_temp_folder(parent: &Path) -> anyhow::Result<PathBuf> {
    let seed = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos());
    for attempt in 0..1000_u32 {
        let path = parent.join(format!(
            "{}{:08x}",
            own_prefix(),
            seed.wrapping_add(attempt.wrapping_mul(0x9e37_79b9))
        ));
        match std::fs::create_dir(&path) {
            Ok(()) => return Ok(path),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
            Err(e) => {
                return Err(anyhow::Error::new(e).context(format!(
                    "cannot create a temporary folder in {}",
                    parent.display()
                )));
            }
        }
    }
    Err(anyhow!(
        "cannot create a temporary folder in {}: every name tried exists",
        parent.display()
    ))
}

/// Delete a temporary folder holding only files (ours, or second links of the user's files
/// that the new folder also holds). A sub-folder in it is a user's: the folder is then left
/// and named in the error.
fn remove_temp_folder(tmp: &Path) -> anyhow::Result<()> {
    for entry in std::fs::read_dir(tmp).with_context(|| format!("cannot read {}", tmp.display()))? {
        let entry = entry.with_context(|| format!("cannot read {}", tmp.display()))?;
        if entry.file_type().is_ok_and(|t| t.is_dir()) {
            anyhow::bail!(
                "{} holds a folder ({}) that is not kandc's: left in place",
                tmp.display(),
                entry.file_name().to_string_lossy()
            );
        }
        std::fs::remove_file(entry.path())
            .with_context(|| format!("cannot remove {}", entry.path().display()))?;
    }
    std::fs::remove_dir(tmp).with_context(|| format!("cannot remove {}", tmp.display()))
}

/// Remove the temporary files and folders of killed runs in `parent` (module doc). Failures
/// are reported on standard error and do not stop the run.
pub(crate) fn remove_stale(parent: &Path) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(stale_pid) else {
            continue;
        };
        if pid == std::process::id() || process_alive(pid) {
            continue;
        }
        let path = entry.path();
        let removed = if entry.file_type().is_ok_and(|t| t.is_dir()) {
            remove_temp_folder(&path)
        } else {
            std::fs::remove_file(&path).with_context(|| format!("cannot remove {}", path.display()))
        };
        if let Err(e) = removed {
            eprintln!("warning: a killed run's temporary output: {e:#}");
        }
    }
}

/// The process id in a name `.kandc-tmp-<pid>-...`.
fn stale_pid(name: &str) -> Option<u32> {
    let rest = name.strip_prefix(TMP_PREFIX)?;
    let (pid, _) = rest.split_once('-')?;
    pid.parse().ok()
}

#[cfg(unix)]
fn process_alive(pid: u32) -> bool {
    let Some(pid) = i32::try_from(pid)
        .ok()
        .and_then(rustix::process::Pid::from_raw)
    else {
        return true;
    };
    // ESRCH: no such process. Any other answer (EPERM included) means it exists.
    !matches!(
        rustix::process::test_kill_process(pid),
        Err(rustix::io::Errno::SRCH)
    )
}

#[cfg(not(unix))]
fn process_alive(_pid: u32) -> bool {
    // Without a portable test, a temporary of another process is never treated as stale.
    true
}

fn own_prefix() -> String {
    format!("{TMP_PREFIX}{}-", std::process::id())
}

fn parent_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// The renames of the output phase so far (for the test hooks).
static RENAMES: AtomicUsize = AtomicUsize::new(0);

/// The test hooks' values (module doc), read once.
fn hook(name: &str) -> Option<usize> {
    std::env::var(name).ok()?.trim().parse().ok()
}

fn before_rename() {
    static AT: OnceLock<Option<usize>> = OnceLock::new();
    let n = RENAMES.load(Ordering::SeqCst) + 1;
    if *AT.get_or_init(|| hook("KANDC_TEST_ABORT_BEFORE_RENAME")) == Some(n) {
        std::process::abort();
    }
}

fn after_rename() {
    static AT: OnceLock<Option<usize>> = OnceLock::new();
    let n = RENAMES.fetch_add(1, Ordering::SeqCst) + 1;
    if *AT.get_or_init(|| hook("KANDC_TEST_ABORT_AFTER_RENAME")) == Some(n) {
        std::process::abort();
    }
}
