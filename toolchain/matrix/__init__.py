"""`prism matrix`: every shader × target × renderer × frame, with reports people read and CI parses.

    plan (discover shaders + scenes, cells, --shard)       toolchain.matrix.run
      -> compile each source once (per target if that fails)
      -> render: one worker process per renderer × shader (crash/timeout isolated)
      -> golden tier per cell, cross tier per frame over every cell  toolchain.matrix.judge
      -> expectations (ci/expectations.toml)                  toolchain.matrix.expectations
      -> matrix.json, summary.md, junit.xml, index.html, speed_vs_error.png

`prism matrix merge PART...` joins shard reports: cells are united, images copied, and the cross
tier and expectations are judged again over the whole set, so merged shards equal one run.
"""
from .model import SCHEMA, STATUSES, MatrixCell  # noqa: F401
