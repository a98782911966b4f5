"""The single source of the sbl version string."""

__version__ = "0.1.0"
