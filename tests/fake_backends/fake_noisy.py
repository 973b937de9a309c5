"""Test backend: writes junk to fd 1 (as native drivers sometimes do) and then returns a result."""
import os

NAME = "fake_noisy"
TARGETS = ()


def render(request):
    os.write(1, b"junk from a native library\n")
    print("and from Python print()")
    return {"echo": request.get("value")}
