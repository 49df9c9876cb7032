"""The old path of the operator-side streaming loop (plugins import ``make_source`` and ``paced_frames`` from
here); it lives in :mod:`orca.api.publish`."""

from orca.api.publish import Publisher, make_source, paced_frames

__all__ = ["Publisher", "make_source", "paced_frames"]
