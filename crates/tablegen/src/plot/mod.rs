//! Line plots of a table's quantities against one of its axes, as SVG or PNG.
//!
//! The work is split by responsibility:
//!
//! - [`figure`]: what is drawn, independent of the backend ([`Figure`], [`Curve`]);
//! - [`select`]: which data a plot shows: the curves picked from a [`Table`](crate::Table)
//!   by a [`PlotRequest`] (x axis, quantities, series axis, fixed axes), each point with
//!   the kind of its row ([`PointKind`], from the table's `status` column);
//! - [`format`]: the text of a plot: axis labels, tick labels, numbers with units in
//!   titles and legends, ranges and logarithmic ticks, fitting long labels into the space;
//! - [`style`]: the colour, marker and dash of each curve;
//! - [`render`]: drawing a [`Figure`] with plotters to SVG or PNG bytes, with the bundled
//!   font (`assets/fonts/DejaVuSans.ttf`); [`glyphs`] draws the text of bitmaps.
//!
//! ```
//! use std::path::Path;
//! use tablegen::plot::{figure, render, ImageFormat, PlotRequest};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tables/golden/lund_thomsen_ld05.h5");
//! let table = tablegen::io::read_hdf5_table(Path::new(path)).unwrap();
//! let request = PlotRequest::new("sommerfeld", &["kxx"]);
//! let fig = figure(&table, &request).unwrap();
//! let svg = render(&fig, ImageFormat::Svg).unwrap();
//! assert!(String::from_utf8(svg).unwrap().contains("stiffness kxx C / W [-]"));
//! ```

pub mod figure;
pub mod format;
mod glyphs;
pub mod render;
pub mod select;
pub mod style;

pub use figure::{Curve, Figure, PlotError, PointKind, Summary, MAX_SIDE, MIN_SIDE};
pub use render::{render, ImageFormat};
pub use select::{figure, PlotRequest};
