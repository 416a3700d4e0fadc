//! PyO3 bindings of footplan: conversion and delegation only, no logic.
use pyo3::prelude::*;

/// The compiled core of the `footplan` Python package.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
