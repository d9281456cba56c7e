//! The RAPID checker: name resolution, types, aggregates and built-in signatures.

pub mod builtins;
pub mod names;
pub mod types;
