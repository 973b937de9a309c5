"""Compiled code for the methods `dataclasses` generates, kept like bytecode, for the one-shot compile.

Every `@dataclass` class costs its module's import ~0.5-1 ms, two thirds of it `compile()` of the
`__init__`/`__repr__`/`__eq__`/... source texts the decorator generates (31 classes, ~15-25 ms, on the
worker's path of a one-shot `prism compile`: see bench/cold_compile.py --timeline). `install()` makes
`dataclasses` take the code object of a text it has compiled before from a file beside the package's
bytecode (`toolchain/__pycache__/dataclass-codes.TAG.marshal`, TAG: the interpreter's exact version);
a text not in it is compiled as before. The key is the whole generated text, so a class gets exactly
the functions it would get without this. ci/bootstrap writes the file (
`toolchain._prime_dataclass_codes`: an in-process compile of the bundled cube creates every
class of the compile path), as it writes the package's bytecode.

Only for the CPython minor version whose `dataclasses._create_fn` this reproduces (else install() does
nothing), and only in processes that call it (the one-shot compile's worker and checker), before the
classes are made.
"""
from __future__ import annotations

import marshal
import os
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(_HERE, "__pycache__", f"dataclass-codes.{sys.implementation.cache_tag}-"
                    f"{sys.version.split()[0]}.marshal")
_codes: dict[str, object] = {}
_installed = False


def _original_matches(create_fn) -> bool:
    """Is `dataclasses._create_fn` the 3.11 function `_create_fn` below reproduces?"""
    code = create_fn.__code__
    return (sys.version_info[:2] == (3, 11) and code.co_varnames[:6] ==
            ("name", "args", "body", "globals", "locals", "return_type")
            and "def __create_fn__(" in repr(code.co_consts))


def install() -> bool:
    """Make `dataclasses` reuse the code compiled before (the file at PATH, if any). True if installed."""
    global _installed
    if _installed:
        return True
    import dataclasses

    if not _original_matches(dataclasses._create_fn):
        return False
    try:
        with open(PATH, "rb") as f:
            loaded = marshal.load(f)
        if isinstance(loaded, dict):
            _codes.update(loaded)
    except (OSError, EOFError, ValueError, TypeError):
        pass  # no file yet, or a damaged one: every text is compiled, as without this
    missing = dataclasses.MISSING

    def _create_fn(name, args, body, *, globals=None, locals=None, return_type=missing):
        # dataclasses._create_fn of CPython 3.11, the text's compiled code looked up first
        if locals is None:
            locals = {}
        return_annotation = ""
        if return_type is not missing:
            locals["_return_type"] = return_type
            return_annotation = "->_return_type"
        args = ",".join(args)
        body = "\n".join(f"  {b}" for b in body)
        txt = f" def {name}({args}){return_annotation}:\n{body}"
        local_vars = ", ".join(locals.keys())
        txt = f"def __create_fn__({local_vars}):\n{txt}\n return {name}"
        code = _codes.get(txt)
        if code is None:
            code = _codes[txt] = compile(txt, "<string>", "exec")
        ns: dict = {}
        exec(code, globals, ns)  # noqa: S102 - what dataclasses itself does with the same text
        return ns["__create_fn__"](**locals)

    dataclasses._create_fn = _create_fn
    _installed = True
    return True


def save() -> str:
    """Write every code compiled so far to PATH (atomically); returns PATH."""
    os.makedirs(os.path.dirname(PATH), exist_ok=True)
    tmp = f"{PATH}.tmp.{os.getpid()}"
    with open(tmp, "wb") as f:
        marshal.dump(dict(_codes), f)
    os.replace(tmp, PATH)
    return PATH
