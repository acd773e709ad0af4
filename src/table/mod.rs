//! Streaming CSV tables: the reader, the writer and the number formats they share.
//!
//! Tools read with [`TableReader`] (columns found by header name, one reused record,
//! errors that name line, column and value) and write with [`TableWriter`]
//! (shortest round-trip floats, one reused line buffer).

mod ahead;
pub mod columns;
pub mod fastload;
pub mod filter;
mod fixed;
pub mod gaps;
pub mod header;
pub mod imu;
pub mod layout;
pub mod number;
mod reader;
pub mod records;
mod scan;
pub mod shortest;
mod splitter;
pub mod summary;
mod whitespace;
mod writer;

pub use number::{parse_f64, write_f64};
pub use reader::{Delimiter, ReadOptions, TableReader};
pub use whitespace::WhitespaceToComma;
pub use writer::{MAX_PRECISION, TableWriter, take_dropped_failure};
