"""The formats the native front door (`native/prism-compile`) shares with the Python side, read from their
one definition, `native_format.json` beside this module (the binary compiles the same file in: src/format.rs;
the spec: docs/formats/direct-cache.md): the result cache's location, direct entries and their key material,
packs, the output directory's marker, the compile server's address record and handshake."""
from __future__ import annotations

import json
import os

with open(os.path.join(os.path.dirname(__file__), "native_format.json"), "rb") as _f:
    SPEC: dict = json.loads(_f.read())

CACHE: dict = SPEC["cache"]
DIRECT: dict = SPEC["direct"]
SERVER: dict = SPEC["server"]

DIRECT_FORMAT: str = DIRECT["format"]
PACK_MAGIC: bytes = SPEC["pack"]["magic"].encode()
PACK_DIR: str = SPEC["pack"]["dir"]
PACK_SUFFIX: str = SPEC["pack"]["suffix"]
MARKER: str = SPEC["output"]["marker"]
MARKER_TEXT: bytes = SPEC["output"]["marker_text"].encode()
TMP_TAG: str = SPEC["output"]["tmp_tag"]
OLD_TAG: str = SPEC["output"]["old_tag"]
MAX_SOURCE_BYTES: int = SPEC["max_source_bytes"]
