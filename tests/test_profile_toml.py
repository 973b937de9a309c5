"""toolchain/profile_toml.py reads the target profiles' plain TOML exactly as tomllib does, and leaves every
other text (and every error) to tomllib; forked.py's channel carries what the pool and the checker send."""
from __future__ import annotations

import os
import random
import tomllib

import pytest

from tests.conftest import ROOT
from toolchain import profile_toml
from toolchain.forked import Child, channel, wait

PROFILES = sorted((ROOT / "targets").glob("*.toml"))


def strict(value):
    """`value` with its types spelled out (True == 1 and 1 == 1.0 for ==, not here)."""
    if isinstance(value, dict):
        return ("dict", tuple((k, strict(v)) for k, v in value.items()))
    if isinstance(value, list):
        return ("list", tuple(strict(v) for v in value))
    return (type(value).__name__, value)


@pytest.mark.parametrize("path", PROFILES, ids=lambda p: p.name)
def test_every_shipped_profile_is_read_as_tomllib_reads_it(path):
    text = path.read_text(encoding="utf-8")
    data = profile_toml.loads(text)
    assert data is not None, "a shipped profile left the plain subset: tomllib reads it (slower), check why"
    assert strict(data) == strict(tomllib.loads(text))


@pytest.mark.parametrize("text", [
    'a = 1\n[a]\n', 'a = {x = 1}\n[a.b]\n', 'a = 1\na = 2\n', '[a]\n[a]\n', 'a = { x = 1, }\n',  # errors
    'a.b = 1\n', '"a" = 1\n', "a = 'x'\n", 'a = "x\\ty"\n', 'a = """x"""\n', 'a = [[1]]\n', 'a = 1e3\n',
    'a = 1_000\n', 'a = 0x10\n', 'a = inf\n', 'a = 1979-05-27\n', 'a = [\n  1,\n]\n', '[[t]]\n', 'a = 01\n',
    'a = "x\x01"\n', 'a = 1\r\n',
])
def test_anything_else_is_left_to_tomllib(text):
    assert profile_toml.loads(text) is None


@pytest.mark.parametrize("text", [
    '[a.b]\n[a]\nc = 1\n', 'a = []\n', 'a = [1, "x", true, 0.5,]\n', 'a = {}\n', 'a = -0\n', 'a = +1.5\n',
    'a="x#y" # c\n', 'a = true#c\n', '[ a . b ]\nx=1\n', 'a = ""\n', 'a = { y = "up" , z = 1 }\n', '\n# only\n',
])
def test_the_subset_reads_as_tomllib(text):
    assert strict(profile_toml.loads(text)) == strict(tomllib.loads(text))


def test_edited_profiles_read_as_tomllib_or_are_left_to_it():
    """Random edits of the shipped profiles: whatever the subset reader accepts, tomllib reads the same."""
    rng = random.Random(20)
    texts = [p.read_text(encoding="utf-8") for p in PROFILES]
    pieces = ['"', "'", "=", "[", "]", "{", "}", ",", "#", ".", " ", "\t", "\n", "\\", "0", "1", "+", "-", "_",
              "e", "true", "inf", '"""', "[[", "x.y", '""', "1979-05-27", "\u00e9", "0.5", "00", "1."]
    accepted = 0
    for _ in range(3000):
        lines = rng.choice(texts).split("\n")
        for _ in range(rng.randint(1, 3)):
            k = rng.randrange(len(lines))
            j = rng.randrange(len(lines[k]) + 1)
            lines[k] = lines[k][:j] + rng.choice(pieces) + lines[k][j + rng.randint(0, 1):]
        text = "\n".join(lines)
        data = profile_toml.loads(text)
        if data is not None:
            accepted += 1
            assert strict(data) == strict(tomllib.loads(text)), text
    assert accepted > 300


def _echo(conn) -> None:
    while True:
        item = conn.recv()
        if item is None:  # (as the pool's workers: a stop message, since the child holds the other end too)
            return
        if item == "fail":
            raise RuntimeError("asked to fail")
        conn.send(item)


def test_a_channel_carries_large_objects_both_ways_and_a_child_exits():
    parent, child = channel()
    proc = Child(_echo, (child,))
    child.close()
    try:
        big = {"files": {f"f{i}": os.urandom(1 << 16) for i in range(40)}}  # ~2.6 MB: more than a pipe holds
        parent.send(big)
        assert wait([parent], timeout=30) == [parent] and parent.recv() == big
        parent.send(None)
        proc.join(timeout=30)
        assert proc.exitcode == 0 and wait([proc.sentinel], timeout=0) == [proc.sentinel]
    finally:
        proc.kill()
        parent.close()
    parent, child = channel()
    proc = Child(_echo, (child,))
    child.close()
    try:
        parent.send("fail")  # an exception in the child: exit status 1
        proc.join(timeout=30)
        assert proc.exitcode == 1
    finally:
        proc.kill()
        parent.close()
