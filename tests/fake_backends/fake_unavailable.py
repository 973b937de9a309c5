"""Test backend: reports itself unavailable."""
from toolchain.render.backends import RendererUnavailable

NAME = "fake_unavailable"
TARGETS = ()


def render(request):
    raise RendererUnavailable("renderer fake_unavailable unavailable: install libfake0")
