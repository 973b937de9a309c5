"""Site-packages on demand: the `prism` launcher starts Python without `site` (-S), so that a compile
pays no site-packages start-up (.pth files and what they import) unless something needs a module
installed there — a command other than `compile`, or an emitter shipped outside Prism."""
from __future__ import annotations

import sys

_done = False


def ensure_site() -> None:
    """Turn site-packages on (once) when the interpreter was started without them."""
    global _done
    if sys.flags.no_site and not _done:
        import site

        site.main()
        _done = True
