"""Standard-library modules that other standard modules import but a one-shot compile never uses, loaded
on first use instead of at import.

`dataclasses` imports `inspect` (~10 ms: ast, dis, tokenize, linecache) for one call, the signature it
puts in the docstring of a class that has none, and `copy` for `asdict`/`astuple`; `urllib.parse`
(which `pathlib` imports) imports `ipaddress` (~2 ms) to check bracketed host names. None of these
runs while compiling a shader. `defer()` puts each not yet imported module in `sys.modules` as the
real module object, found but not executed: `import inspect` binds it at no cost, and the first
attribute it lacks (PEP 562's module `__getattr__`) executes it in place, so every importer holds the
one real module, complete, from then on. The one-shot compile's worker and checker call it before
their imports (`toolchain.start_codes.install`); nothing else does.
"""
from __future__ import annotations

import _thread
import sys

UNUSED = ("inspect", "copy", "ipaddress")  # of the stdlib modules of the compile path: see above


def defer(names: tuple[str, ...] = UNUSED) -> list[str]:
    """Defer executing each of `names` (not imported yet) to its first use; returns those deferred."""
    from importlib.machinery import PathFinder
    from importlib.util import module_from_spec

    deferred = []
    for name in names:
        if name in sys.modules or "." in name:
            continue
        spec = PathFinder.find_spec(name)
        if spec is None or spec.loader is None or not hasattr(spec.loader, "exec_module"):
            continue
        module = module_from_spec(spec)
        module.__getattr__ = _loader_of(module, spec)
        sys.modules[name] = module
        deferred.append(name)
    return deferred


def _loader_of(module, spec):
    lock = _thread.RLock()  # (another thread asking meanwhile waits for the execution to finish)

    def __getattr__(attr: str):
        # the first attribute the empty module lacks: execute the module in place, then answer
        with lock:
            if module.__dict__.get("__getattr__") is __getattr__:
                del module.__dict__["__getattr__"]
                sys.modules[spec.name] = module
                try:
                    spec.loader.exec_module(module)
                except BaseException:
                    sys.modules.pop(spec.name, None)
                    raise
        try:
            return module.__dict__[attr]
        except KeyError:
            raise AttributeError(f"module {spec.name!r} has no attribute {attr!r}") from None

    __getattr__.deferred = True
    return __getattr__


def executed(name: str) -> bool:
    """Whether module `name` is imported and executed (not merely deferred)."""
    module = sys.modules.get(name)
    return module is not None and not getattr(module.__dict__.get("__getattr__"), "deferred", False)
