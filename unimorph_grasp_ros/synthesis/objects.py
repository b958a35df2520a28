"""Transitional alias, not part of the layout: the object set is `synthesis.catalog`.

Kept only because training/data.py (being rewritten with the model) still imports it from here; delete this file
once that import reads `..synthesis.catalog`.
"""

from .catalog import sample_cloud, scaled_mesh

__all__ = ['sample_cloud', 'scaled_mesh']
