//! Files written whole or not at all: output goes to a private temporary file beside
//! the destination, renamed over it only when the tool succeeds. So `-o` naming the
//! input leaves the input intact (it is read through the handle opened first), and a
//! failed run leaves the old file as it was.

use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// An output file in the making.
pub struct SafeFile {
    inner: Inner,
}

enum Inner {
    /// A regular file: a temporary beside it, renamed over it on commit.
    Replace {
        tmp: BufWriter<tempfile::NamedTempFile>,
        path: PathBuf,
    },
    /// A device or a pipe (`/dev/null`, `/dev/stdout`, a FIFO): written in place, as
    /// replacing it would replace the device node.
    Direct(BufWriter<File>),
}

/// The file mode a new file gets (0666 less the umask), or the old file's.
#[cfg(unix)]
fn mode_for(path: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt;
    if let Ok(m) = fs::metadata(path) {
        return m.permissions().mode() & 0o7777;
    }
    // SAFETY: umask only swaps the process's mask; it is set back at once.
    let mask = unsafe {
        let m = libc::umask(0o022);
        libc::umask(m);
        m
    };
    0o666 & !(mask as u32)
}

impl SafeFile {
    /// Starts writing `path`. A symbolic link is followed: its target is replaced.
    pub fn create(path: &Path) -> Result<SafeFile> {
        let cannot = |e| Error::io(format!("cannot create {}", path.display()), e);
        let target = match fs::symlink_metadata(path) {
            Ok(m) if m.file_type().is_symlink() => {
                fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
            }
            _ => path.to_path_buf(),
        };
        if let Ok(m) = fs::metadata(&target) {
            if m.is_dir() {
                return Err(cannot(io::Error::new(
                    io::ErrorKind::IsADirectory,
                    "it is a directory",
                )));
            }
            if !m.is_file() {
                let f = fs::OpenOptions::new()
                    .write(true)
                    .open(&target)
                    .map_err(cannot)?;
                return Ok(SafeFile {
                    inner: Inner::Direct(BufWriter::with_capacity(1 << 16, f)),
                });
            }
        }
        let dir = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let tmp = tempfile::Builder::new()
            .prefix(&format!(".{name}."))
            .suffix(".tmp")
            .tempfile_in(&dir)
            .map_err(cannot)?;
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let _ = tmp
                .as_file()
                .set_permissions(fs::Permissions::from_mode(mode_for(&target)));
        }
        Ok(SafeFile {
            inner: Inner::Replace {
                tmp: BufWriter::with_capacity(1 << 16, tmp),
                path: target,
            },
        })
    }

    /// Flushes and puts the file in place. Dropping a `SafeFile` without this removes
    /// the temporary and leaves the destination untouched.
    pub fn commit(self) -> Result<()> {
        match self.inner {
            Inner::Direct(mut f) => f.flush().map_err(|e| Error::io("writing output", e)),
            Inner::Replace { tmp, path } => {
                let tmp = tmp
                    .into_inner()
                    .map_err(|e| Error::io("writing output", e.into_error()))?;
                tmp.persist(&path)
                    .map(|_| ())
                    .map_err(|e| Error::io(format!("cannot replace {}", path.display()), e.error))
            }
        }
    }
}

impl Write for SafeFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match &mut self.inner {
            Inner::Replace { tmp, .. } => tmp.write(buf),
            Inner::Direct(f) => f.write(buf),
        }
    }

    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        match &mut self.inner {
            Inner::Replace { tmp, .. } => tmp.write_all(buf),
            Inner::Direct(f) => f.write_all(buf),
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        match &mut self.inner {
            Inner::Replace { tmp, .. } => tmp.flush(),
            Inner::Direct(f) => f.flush(),
        }
    }
}

/// Writes `bytes` to `path` whole or not at all.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut f = SafeFile::create(path)?;
    f.write_all(bytes)
        .map_err(|e| Error::io(format!("writing {}", path.display()), e))?;
    f.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_run_leaves_the_old_file_and_a_good_one_replaces_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        fs::write(&path, "old\n").unwrap();
        {
            let mut f = SafeFile::create(&path).unwrap();
            f.write_all(b"half").unwrap();
            // dropped without commit: a failed run
        }
        assert_eq!(fs::read_to_string(&path).unwrap(), "old\n");
        assert_eq!(
            fs::read_dir(dir.path()).unwrap().count(),
            1,
            "no temporary left"
        );
        write_file(&path, b"new\n").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "new\n");
    }

    #[cfg(unix)]
    #[test]
    fn a_link_is_followed_and_a_device_written_in_place() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.csv");
        let link = dir.path().join("link.csv");
        fs::write(&real, "old\n").unwrap();
        std::os::unix::fs::symlink(&real, &link).unwrap();
        write_file(&link, b"new\n").unwrap();
        assert!(
            fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(fs::read_to_string(&real).unwrap(), "new\n");
        write_file(Path::new("/dev/null"), b"x").unwrap();
        use std::os::unix::fs::FileTypeExt;
        assert!(
            fs::metadata("/dev/null")
                .unwrap()
                .file_type()
                .is_char_device()
        );
    }
}
