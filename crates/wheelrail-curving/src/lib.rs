//! # wheelrail-curving
//!
//! Steady-state curving of a railway wheelset (Moas 1987, chapters 3 and 5).
#![warn(missing_docs)]
