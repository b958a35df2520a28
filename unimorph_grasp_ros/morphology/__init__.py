"""Hand morphology from any URDF: loading, canonical 24-slot mapping, graph features, FK, surface points."""

from .canonical import FINGER_RANGES, NUM_SLOTS, POSE_DIM, SLOT_NAMES
from .errors import HandModelError, MalformedURDFError, MeshNotFoundError, UnsupportedHandError
from .hand import EMBEDDED_GRIPPERS, EMBEDDED_HANDS, Hand, embedded_hands_dir, load_hand
from .mapping import CanonicalMapping, load_override, map_hand

__all__ = [
    'EMBEDDED_GRIPPERS', 'EMBEDDED_HANDS', 'FINGER_RANGES', 'NUM_SLOTS', 'POSE_DIM', 'SLOT_NAMES', 'CanonicalMapping',
    'Hand', 'HandModelError', 'MalformedURDFError', 'MeshNotFoundError', 'UnsupportedHandError', 'embedded_hands_dir',
    'load_hand', 'load_override', 'map_hand',
]
