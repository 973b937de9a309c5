"""Test backend: hangs (sleeps far past any test timeout); also starts a child to test group kill."""
import subprocess
import sys
import time

NAME = "fake_sleep"
TARGETS = ()


def render(request):
    if request.get("pidfile"):
        child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(600)"])
        with open(request["pidfile"], "w") as f:
            f.write(str(child.pid))
    time.sleep(600)
    return {}
