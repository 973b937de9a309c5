"""A reader for the plain TOML the target profiles are written in, ~10x cheaper than `tomllib` (whose
import and parse were ~9 ms of every `prism compile`'s start, before its worker forks).

`loads(text)` returns exactly what `tomllib.loads(text)` returns for text in this subset, else None
(the caller then uses tomllib, which also words any error): comments, `[table]` / `[table.sub]` headers
of bare keys, and `key = value` lines of a bare key and one value, which is a basic string without
escapes, a decimal integer, a plain decimal float, true/false, or a one-line array or inline table of
those. Anything else (escapes, literal or multi-line strings, dotted or quoted keys, dates, exponents,
underscores in numbers, a redefined key or table, control characters) is left to tomllib."""
from __future__ import annotations

_BARE = frozenset("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-")
_DIGITS = frozenset("0123456789")
_WS = " \t"


class _Inline(dict):
    """An inline table while reading (complete as written: no header may add to it)."""


class _Unsupported(Exception):
    """Outside the subset: tomllib reads this text."""


def _bare(key: str) -> str:
    if not key or not _BARE.issuperset(key):
        raise _Unsupported
    return key


def _number(word: str):
    sign = word[:1] in "+-" and word[:1] or ""
    body = word[len(sign):]
    whole, dot, frac = body.partition(".")
    if not whole or not _DIGITS.issuperset(whole) or (len(whole) > 1 and whole[0] == "0"):
        raise _Unsupported
    if not dot:
        return int(word)
    if not frac or not _DIGITS.issuperset(frac):
        raise _Unsupported
    return float(word)


def _scalar(text: str, i: int):
    """(value, index after it) of the string, number or boolean at `text[i]`."""
    if text.startswith('"', i):
        end = text.find('"', i + 1)
        if end < 0 or text.startswith('"""', i):  # unterminated or multi-line: tomllib's
            raise _Unsupported
        value = text[i + 1:end]
        if "\\" in value:
            raise _Unsupported
        return value, end + 1
    j = i
    while j < len(text) and text[j] not in ",]} \t#":
        j += 1
    word = text[i:j]
    if word == "true":
        return True, j
    if word == "false":
        return False, j
    return _number(word), j


def _skip_ws(text: str, i: int) -> int:
    while i < len(text) and text[i] in _WS:
        i += 1
    return i


def _value(text: str, i: int):
    """(value, index after it) at `text[i]`: a scalar, a one-line array of scalars, or an inline table
    of bare keys to scalars."""
    if text.startswith("[", i):
        out, i = [], _skip_ws(text, i + 1)
        while not text.startswith("]", i):
            v, i = _scalar(text, i)
            out.append(v)
            i = _skip_ws(text, i)
            if text.startswith(",", i):
                i = _skip_ws(text, i + 1)
            elif not text.startswith("]", i):
                raise _Unsupported
        return out, i + 1
    if text.startswith("{", i):
        table: dict = _Inline()
        i = _skip_ws(text, i + 1)
        if text.startswith("}", i):
            return table, i + 1
        while True:
            eq = text.find("=", i)
            if eq < 0:
                raise _Unsupported
            key = _bare(text[i:eq].strip(_WS))
            if key in table:
                raise _Unsupported
            table[key], i = _scalar(text, _skip_ws(text, eq + 1))
            i = _skip_ws(text, i)
            if text.startswith("}", i):
                return table, i + 1
            if not text.startswith(",", i):
                raise _Unsupported
            i = _skip_ws(text, i + 1)
    return _scalar(text, i)


def _line_end(text: str, i: int) -> None:
    """Only whitespace or a comment may follow a value or a header."""
    i = _skip_ws(text, i)
    if i < len(text) and text[i] != "#":
        raise _Unsupported


_CONTROL = [chr(c) for c in (*range(0x20), 0x7F) if chr(c) not in "\t\n"]  # tomllib refuses these


def loads(text: str) -> dict | None:
    """`tomllib.loads(text)` for text in the subset this module reads; None for any other text."""
    if any(c in text for c in _CONTROL):
        return None
    try:
        root: dict = {}
        current = root
        headers: set[tuple[str, ...]] = set()
        for raw in text.split("\n"):
            line = raw.strip(_WS)
            if not line or line[0] == "#":
                continue
            if line[0] == "[":
                end = line.find("]")
                if end < 0 or line.startswith("[["):
                    raise _Unsupported
                path = tuple(_bare(k.strip(_WS)) for k in line[1:end].split("."))
                _line_end(line, end + 1)
                if path in headers:
                    raise _Unsupported
                headers.add(path)
                current = root
                for k in path:
                    current = current.setdefault(k, {})
                    if type(current) is not dict:  # a value, or an inline table
                        raise _Unsupported
                continue
            eq = line.find("=")
            if eq < 0:
                raise _Unsupported
            key = _bare(line[:eq].strip(_WS))
            if key in current:
                raise _Unsupported
            value, i = _value(line, _skip_ws(line, eq + 1))
            _line_end(line, i)
            current[key] = value
    except (_Unsupported, ValueError):
        return None
    return _plain(root)


def _plain(table: dict) -> dict:
    """`table` with every inline table a plain dict again (as tomllib returns them)."""
    return {k: _plain(v) if isinstance(v, dict) else v for k, v in table.items()}
