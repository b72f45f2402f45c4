"""Atomic output, run folders, and the CSV / JSON files of a run (documented in docs/formats.md).

Every writer goes through :func:`atomic_write`; a whole run folder through :func:`output_dir`.
Readers report problems as one-line :class:`InputError` naming the file, line, row and column.
"""

from gamodel.io.atomic import atomic_path, atomic_write, output_dir
from gamodel.io.jsonio import json_text, read_json, write_json
from gamodel.io.paths import check_output_dir, check_output_file, file_sha256
from gamodel.io.tables import (ASSOC_COLUMNS, DETECTION_COLUMNS, HEALTH_COLUMN, MARKER_COLUMNS,
                               Associations, Detections, MarkerTable, StateTable, read_associations,
                               read_detections, read_markers, read_states, write_associations,
                               write_detections, write_markers, write_states)

__all__ = ["atomic_path", "atomic_write", "output_dir", "check_output_dir", "check_output_file",
           "file_sha256", "json_text", "read_json", "write_json",
           "ASSOC_COLUMNS", "DETECTION_COLUMNS", "HEALTH_COLUMN", "MARKER_COLUMNS", "Associations",
           "Detections",
           "MarkerTable", "StateTable", "read_associations", "read_detections", "read_markers",
           "read_states", "write_associations", "write_detections", "write_markers", "write_states"]
