//! Ctrl-C during a long Rust call, and streaming output to Python files.
//!
//! Python runs signal handlers only between bytecodes, so a plan running without the GIL
//! would ignore Ctrl-C until it ended. [`interruptible`] runs the work on a scoped thread and
//! looks at Python's signals every 20 ms; on KeyboardInterrupt it asks the core to stop
//! (`search::cancel_all`, which the work sees at its next budget check), waits for it, and
//! raises the KeyboardInterrupt.

use std::sync::mpsc;
use std::time::Duration;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;

/// How often the waiting thread looks at Python's signals.
const SIGNAL_POLL: Duration = Duration::from_millis(20);

/// Runs `work` without the GIL, raising KeyboardInterrupt (after stopping the core's searches)
/// when Ctrl-C arrives meanwhile.
pub(crate) fn interruptible<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    std::thread::scope(|scope| {
        let (tx, rx) = mpsc::channel();
        let worker = scope.spawn(move || {
            let _ = tx.send(work());
        });
        let mut rx = rx;
        loop {
            // The receiver travels into the GIL-free wait and back (it is Send, not Sync).
            let (got, back) = py.detach(move || (rx.recv_timeout(SIGNAL_POLL), rx));
            rx = back;
            match got {
                Ok(value) => return Ok(value),
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    if let Err(e) = py.check_signals() {
                        footplan_core::search::cancel_all();
                        let _ = py.detach(|| worker.join());
                        return Err(e);
                    }
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => {
                    return Err(PyRuntimeError::new_err("footplan: the planning thread stopped without a result"));
                }
            }
        }
    })
}

/// An `io::Write` over a Python text file (anything with `write(str)`), in chunks: the JSON of
/// a long plan goes out piece by piece instead of as one huge string.
pub(crate) struct PyTextWriter<'py> {
    file: Bound<'py, PyAny>,
    buf: Vec<u8>,
    /// The exception the file's `write` raised (e.g. BrokenPipeError), re-raised as it was.
    error: Option<PyErr>,
}

/// Bytes gathered before one `write` call.
const CHUNK: usize = 1 << 16;

impl<'py> PyTextWriter<'py> {
    pub(crate) fn new(file: Bound<'py, PyAny>) -> Self {
        Self { file, buf: Vec::with_capacity(CHUNK), error: None }
    }

    /// The Python exception behind a failed write, else `e` as an OSError.
    pub(crate) fn into_py_err(mut self, e: std::io::Error) -> PyErr {
        self.error.take().unwrap_or_else(|| pyo3::exceptions::PyOSError::new_err(e.to_string()))
    }

    fn flush_buf(&mut self) -> std::io::Result<()> {
        if self.buf.is_empty() {
            return Ok(());
        }
        // serde_json writes UTF-8, and chunks end only at ASCII boundaries (see `write`).
        let text = std::str::from_utf8(&self.buf).map_err(std::io::Error::other)?;
        if let Err(e) = self.file.call_method1("write", (text,)) {
            let message = e.to_string();
            self.error = Some(e);
            return Err(std::io::Error::other(message));
        }
        self.buf.clear();
        Ok(())
    }
}

impl std::io::Write for PyTextWriter<'_> {
    fn write(&mut self, data: &[u8]) -> std::io::Result<usize> {
        self.buf.extend_from_slice(data);
        if self.buf.len() >= CHUNK {
            // Keep a trailing partial UTF-8 sequence for the next chunk.
            let cut = (0..self.buf.len()).rev().find(|&i| self.buf[i] < 0x80).map_or(0, |i| i + 1);
            let rest = self.buf.split_off(cut);
            self.flush_buf()?;
            self.buf = rest;
        }
        Ok(data.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.flush_buf()
    }
}
