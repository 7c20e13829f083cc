"""The version of kverify (one place: the package face, the CLI and checkpoints read it)."""

__version__ = "0.1.0"
