"""Subcommands of the `unimorph-grasp` CLI, one module each."""
