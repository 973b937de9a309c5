"""Subcommands of `prism` (one module each)."""
