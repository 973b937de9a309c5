//! An unchanged compile answered from the result cache's direct entries (not yet built: always a miss).

use std::ffi::OsString;

/// The exit status when this compile was answered from the cache, else None (nothing written).
pub fn answer(_inst: &crate::install::Install, _args: &[OsString]) -> Option<i32> {
    None
}
