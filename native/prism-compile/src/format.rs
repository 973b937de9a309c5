//! The formats this binary shares with the Python side, from their one definition,
//! `toolchain/native_format.json` (compiled in, parsed once; Python reads the same file,
//! `toolchain/native_format.py`; the spec: docs/formats/direct-cache.md). A definition this cannot read
//! panics, which `main` turns into the Python CLI.

use serde_json::Value;
use std::sync::OnceLock;

const JSON: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/../../toolchain/native_format.json"));

pub struct Format {
    /// `cache.*`: the result cache's location and its switches.
    pub cache_dir_env: String,
    pub cache_off_env: String,
    pub cache_off_flag: String,
    pub cache_root_env: String,
    pub cache_subdir: String,
    /// `direct.*`: the entries and their key material.
    pub direct: String,
    pub direct_dir: String,
    pub key_parts: Vec<String>,
    pub key_env_prefix: String,
    pub key_env: Vec<String>,
    pub key_env_ignored: Vec<String>,
    pub coerced_lc_ctype: Vec<String>,
    pub legacy_locales: Vec<String>,
    pub tty_tag: String,
    pub entry_fields: Vec<String>,
    pub stat_fields: usize,
    pub max_entry_bytes: u64,
    /// `pack.*`
    pub pack_magic: Vec<u8>,
    pub pack_dir: String,
    pub pack_suffix: String,
    /// `output.*`: the marker of a directory Prism wrote, the temporaries' tags.
    pub marker: String,
    pub marker_text: Vec<u8>,
    pub tmp_tag: String,
    pub old_tag: String,
    pub max_source_bytes: u64,
    /// `server.*`: the compile server's address record and handshake.
    pub server_off_env: String,
    pub server_off_flag: String,
    pub user_dir_prefix: String,
    pub record_prefix: String,
    pub record_key_digits: usize,
    pub request_fields: Vec<String>,
    pub accepted: u8,
    pub answer_env: String,
}

/// The definition, parsed on first use.
pub fn get() -> &'static Format {
    static FORMAT: OnceLock<Format> = OnceLock::new();
    FORMAT.get_or_init(|| parse(JSON).expect("toolchain/native_format.json has the shape format.rs reads"))
}

fn parse(json: &str) -> Option<Format> {
    let doc: Value = serde_json::from_str(json).ok()?;
    let at = |path: &str| doc.pointer(path);
    let text = |path: &str| Some(at(path)?.as_str()?.to_owned());
    let texts = |path: &str| at(path)?.as_array()?.iter().map(|v| v.as_str().map(str::to_owned)).collect::<Option<Vec<_>>>();
    let number = |path: &str| at(path)?.as_u64();
    let accepted = text("/server/accepted")?;
    Some(Format {
        cache_dir_env: text("/cache/dir_env")?,
        cache_off_env: text("/cache/off_env")?,
        cache_off_flag: text("/cache/off_flag")?,
        cache_root_env: text("/cache/root_env")?,
        cache_subdir: text("/cache/subdir")?,
        direct: text("/direct/format")?,
        direct_dir: text("/direct/dir")?,
        key_parts: texts("/direct/key_parts")?,
        key_env_prefix: text("/direct/key_env_prefix")?,
        key_env: texts("/direct/key_env")?,
        key_env_ignored: texts("/direct/key_env_ignored")?,
        coerced_lc_ctype: texts("/direct/coerced_lc_ctype")?,
        legacy_locales: texts("/direct/legacy_locales")?,
        tty_tag: text("/direct/tty_tag")?,
        entry_fields: texts("/direct/entry_fields")?,
        stat_fields: texts("/direct/stat_fields")?.len(),
        max_entry_bytes: number("/direct/max_entry_bytes")?,
        pack_magic: text("/pack/magic")?.into_bytes(),
        pack_dir: text("/pack/dir")?,
        pack_suffix: text("/pack/suffix")?,
        marker: text("/output/marker")?,
        marker_text: text("/output/marker_text")?.into_bytes(),
        tmp_tag: text("/output/tmp_tag")?,
        old_tag: text("/output/old_tag")?,
        max_source_bytes: number("/max_source_bytes")?,
        server_off_env: text("/server/off_env")?,
        server_off_flag: text("/server/off_flag")?,
        user_dir_prefix: text("/server/user_dir_prefix")?,
        record_prefix: text("/server/record_prefix")?,
        record_key_digits: usize::try_from(number("/server/record_key_digits")?).ok()?,
        request_fields: texts("/server/request_fields")?,
        accepted: (accepted.len() == 1).then(|| accepted.as_bytes()[0])?,
        answer_env: text("/server/answer_env")?,
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_definition_reads() {
        let f = super::get();
        assert!(f.key_parts.contains(&"args".to_owned()) && f.entry_fields.contains(&"pack".to_owned()));
    }
}
