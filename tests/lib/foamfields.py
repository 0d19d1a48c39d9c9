"""Kept for the scripts that import it from tests/lib: the readers live in
gdf.fields (python/gdf/fields.py)."""
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "python"))
from gdf.fields import read_internal  # noqa: E402,F401
