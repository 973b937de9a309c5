"""Test backend: dies with SIGABRT mid-request (like a driver assertion)."""
import os
import sys

NAME = "fake_abort"
TARGETS = ()


def probe():
    return {"renderer": NAME}


def render(request):
    sys.stderr.write("fake_abort: about to abort in the driver\n")
    sys.stderr.flush()
    os.abort()
