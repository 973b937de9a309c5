"""The options every command that reports diagnostics shares (`--errfmt`, `--color`)."""
from __future__ import annotations

ERRFMT_HELP = ("how errors are printed: gcc (FILE:LINE:COL: error: MSG, default), msvc "
               "(FILE(LINE,COL): error: MSG) or json (one JSON document on stderr: "
               "{\"diagnostics\": [{file, line, col, message, severity}], \"summary\": …})")
COLOR_HELP = ("gcc/msvc on a terminal: colour and the source line with a caret under the column. "
              "auto (default: a terminal, colour unless NO_COLOR is set), always (also when piped), "
              "never (one plain line per diagnostic)")


def add_diagnostic_options(p) -> None:
    """Add `--errfmt` and `--color` to a subcommand's parser."""
    p.add_argument("--errfmt", choices=["gcc", "msvc", "json"], default="gcc", help=ERRFMT_HELP)
    p.add_argument("--color", choices=["auto", "always", "never"], default="auto", help=COLOR_HELP)
