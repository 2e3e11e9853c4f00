//! The integration tests, as one binary: each module below states the invariant it checks in
//! its own opening comment, and `common` holds the helpers they share. One binary links the
//! crate and the Rerun SDK once, instead of once per test file.

mod common;

mod bad_input;
mod bounce_heights;
mod cell_order;
mod collapse_cost;
mod collisions;
mod column;
mod contact_convergence;
mod contact_ledger;
mod containment;
mod convergence_order;
mod determinism;
mod disk_full;
mod docs_tables;
mod energy_drift;
mod extremes;
mod followed_paths;
mod free_fall;
mod gas_thermo;
mod golden;
mod granular;
mod ias15;
mod interruption;
mod kepler_long_run;
mod knocked_disc;
mod lab_recording;
mod lecture;
mod optimized_symplectic;
mod output_targets;
mod pile_fidelity;
mod property;
mod recording;
mod resume;
mod resume_cli;
mod rough;
mod run_reporting;
mod scene_files;
mod settling;
mod sleeping;
mod stability_limits;
mod stokes_drag;
mod sweep;
mod threads;
mod vs_rapier;
