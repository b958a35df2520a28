"""Errors a caller can act on: every message says what is wrong with the hand and where."""


class HandModelError(ValueError):
    """Base class: the hand description cannot be used."""


class MalformedURDFError(HandModelError):
    """The URDF is not valid XML or breaks URDF rules (missing links, cycles, bad numbers)."""


class MeshNotFoundError(HandModelError):
    """A mesh referenced by the URDF cannot be found on the search path."""


class MeshTooLargeError(HandModelError):
    """A mesh the URDF references is larger than the node accepts (file size or triangle count)."""


class UnsupportedHandError(HandModelError):
    """The URDF is valid but cannot be mapped onto the canonical 24-slot layout."""
