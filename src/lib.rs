//! rapidvc: a virtual controller for industrial robots that runs ABB RAPID programs.
//!
//! The pipeline and the layer rules are described in `ARCHITECTURE.md`.

pub mod cli;
pub mod controller;
pub mod exec;
pub mod kinematics;
pub mod mobile;
pub mod motion;
pub mod pendant;
pub mod rapid;
pub mod robot;
pub mod trace;
