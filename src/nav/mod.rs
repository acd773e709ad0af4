//! Navigation: strapdown integration and levelling.

pub mod strapdown;
