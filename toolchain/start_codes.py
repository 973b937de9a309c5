"""Compiled code that the processes of a one-shot compile would otherwise make again at every start,
kept like bytecode: the methods `@dataclass` generates and the programs of regular expressions.

- Every `@dataclass` class costs its module's import ~0.5-1 ms, two thirds of it `compile()` of the
  `__init__`/`__repr__`/`__eq__`/... source texts the decorator generates (31 classes on the worker's
  path of a one-shot `prism compile`: see bench/cold_compile.py --timeline). `install()` makes
  `dataclasses` take the code object of a text it has compiled before; the key is the whole generated
  text, so a class gets exactly the functions it would get without this.
- Every `re.compile` of a new pattern parses it and generates its program (~0.1-0.3 ms; ~50 patterns on
  the worker's path, most at import). `install()` makes `re` take the program (the arguments of
  `_sre.compile`: flags, code, group count and names) of a pattern it has compiled before; the key is
  the pattern and its flags, so the pattern object is exactly the one `re` would make.

Both live in one file beside the package's bytecode (`toolchain/__pycache__/start-codes.TAG-VERSION.marshal`,
TAG and VERSION: the interpreter's cache tag and exact version); what is not in it is compiled as before.
ci/bootstrap writes it (`toolchain._prime_start_codes`: an in-process compile of the bundled cube, every
default target, after the command line of a compile is parsed, installed before any of it exists), as it
writes the package's bytecode.

Only for the CPython minor version whose `dataclasses._create_fn` and `re._compiler.compile` this
reproduces (else that part does nothing), and only in processes that call it (the one-shot compile's
parent for its worker and checker, which call it too), before the classes and patterns are made.
"""
from __future__ import annotations

import marshal
import os
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))
PATH = os.path.join(_HERE, "__pycache__", f"start-codes.{sys.implementation.cache_tag}-"
                    f"{sys.version.split()[0]}.marshal")
_codes: dict[str, object] = {}  # a dataclass method's generated text -> its code
_regex: dict[tuple, tuple] = {}  # (pattern, flags) -> the arguments of _sre.compile after the pattern
_installed = False


def _original_matches(create_fn) -> bool:
    """Is `dataclasses._create_fn` the 3.11 function `_create_fn` below reproduces?"""
    code = create_fn.__code__
    return (sys.version_info[:2] == (3, 11) and code.co_varnames[:6] ==
            ("name", "args", "body", "globals", "locals", "return_type")
            and "def __create_fn__(" in repr(code.co_consts))


def install() -> bool:
    """Make `dataclasses` and `re` reuse the code compiled before (the file at PATH, if any). True if the
    dataclasses part is installed (the regular expressions' is, where this Python's `re` matches)."""
    global _installed
    if _installed:
        return True
    import dataclasses

    if not _original_matches(dataclasses._create_fn):
        return False
    try:
        with open(PATH, "rb") as f:
            loaded = marshal.load(f)
        if isinstance(loaded, dict) and isinstance(loaded.get("dataclasses"), dict):
            _codes.update(loaded["dataclasses"])
            if isinstance(loaded.get("regex"), dict):
                _regex.update(loaded["regex"])
    except (OSError, EOFError, ValueError, TypeError):
        pass  # no file yet, or a damaged one: every text is compiled, as without this
    _install_regex()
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


def _regex_original_matches(compile_fn) -> bool:
    """Is `re._compiler.compile` the 3.11 function `_install_regex` reproduces?"""
    code = compile_fn.__code__
    return (sys.version_info[:2] == (3, 11) and code.co_varnames[:6] ==
            ("p", "flags", "pattern", "code", "groupindex", "indexgroup")
            and {"_parser", "_code", "_sre", "groupdict"} <= set(code.co_names))


def _install_regex() -> None:
    """`re._compiler.compile` of CPython 3.11, the program of a (pattern, flags) compiled before looked up
    first (a bytes or str pattern; debug compiles go to the original)."""
    import _sre
    from re import _compiler, _parser

    if not _regex_original_matches(_compiler.compile):
        return
    original = _compiler.compile

    def compile(p, flags=0):
        if type(p) not in (str, bytes) or flags & _compiler.SRE_FLAG_DEBUG:
            return original(p, flags)
        key = (p, flags)
        args = _regex.get(key)
        if args is None:  # what the original does, its results kept
            parsed = _parser.parse(p, flags)
            code = _compiler._code(parsed, flags)
            groupindex = parsed.state.groupdict
            indexgroup = [None] * parsed.state.groups
            for k, i in groupindex.items():
                indexgroup[i] = k
            args = _regex[key] = (int(flags | parsed.state.flags), [int(c) for c in code],  # (plain ints:
                                  int(parsed.state.groups - 1), dict(groupindex), tuple(indexgroup))  # marshal)
        final_flags, code, groups, groupindex, indexgroup = args
        return _sre.compile(p, final_flags, list(code), groups, dict(groupindex), indexgroup)

    _compiler.compile = compile


def save() -> str:
    """Write every code compiled so far to PATH (atomically); returns PATH."""
    os.makedirs(os.path.dirname(PATH), exist_ok=True)
    tmp = f"{PATH}.tmp.{os.getpid()}"
    with open(tmp, "wb") as f:
        marshal.dump({"dataclasses": dict(_codes), "regex": dict(_regex)}, f)
    os.replace(tmp, PATH)
    return PATH
