"""Prism shader toolchain."""
