//! Sweep plans, parallel evaluation and HDF5/CSV bearing tables.
//!
//! Data flows one way: TOML config -> validated plan -> parallel evaluation of the
//! equilibrium points -> [`table::Table`] -> writers ([`io`]).

pub mod accuracy;
pub mod actuation;
pub mod assemble;
pub mod compare;
pub mod interp;
pub mod io;
pub mod limits;
pub mod merge;
pub mod number;
pub mod plot;
pub mod read;
pub mod ross;
pub mod table;

pub use table::{Axis, FlatTable, Quantity, Table};
pub mod config;
pub mod family;
pub mod row;
pub mod sweep;
pub mod whirl;

pub use config::{parse, ConfigError, Plan};
pub use sweep::{run, SweepResult};
