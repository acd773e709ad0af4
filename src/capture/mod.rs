//! Foreign formats into the canonical table: the thesis's Arduino log, x-io and EuRoC
//! CSVs, any CSV through a column map, and live serial capture.

pub mod arduino;
pub mod columns;
pub mod interrupt;
pub mod serial;
pub mod sniff;
pub mod table;
pub mod timebase;
pub mod timing;
