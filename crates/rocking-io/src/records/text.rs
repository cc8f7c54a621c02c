//! Shared pieces of the readers, one concept a file: `decode` (bytes to text), `tokens`,
//! `number` (Fortran spellings included), `messages` (shortened tokens), `fortran_format`
//! (edit descriptors), `fixed` (fixed-width blocks), `units` (unit names in headers),
//! `time_units` (the unit of a time column) and `keys` (keyed values and case-insensitive
//! search in headers).

mod decode;
mod fixed;
mod fortran_format;
mod keys;
mod messages;
mod number;
mod time_units;
mod tokens;
mod units;

pub(crate) use decode::decode;
pub(crate) use fixed::{fixed_field, no_such_channel, FixedBlock};
pub(crate) use fortran_format::FortranFormat;
pub(crate) use keys::{collapse, contains_ci, find_ci, first_integer, starts_with_ci, value_after};
pub(crate) use messages::{short_num, shorten};
pub(crate) use number::{number, number_error, NumError};
pub(crate) use time_units::{comment_time_unit, header_time_unit, TimeUnit, TIME_UNITS_UNDERSTOOD};
pub(crate) use tokens::{column, tokens};
pub(crate) use units::units_in;
