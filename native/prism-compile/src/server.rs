//! A compile handed to the warm compile server (not yet built: never answers).

use std::ffi::OsString;

/// The compile's exit status when a warm server answered it, else None (nothing done).
pub fn answer(_inst: &crate::install::Install, _args: &[OsString]) -> Option<i32> {
    None
}
