"""The adapters' errors (in their own module so that :mod:`.archives` and the adapters can
raise them without importing the registry)."""

from __future__ import annotations

__all__ = ["AdapterError", "LayoutNotRecognisedError"]


class AdapterError(ValueError):
    """A download matched an adapter's layout but a file in it is unusable."""


class LayoutNotRecognisedError(AdapterError):
    """The downloaded files do not have the layout the adapter expects."""
