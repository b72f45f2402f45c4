"""Checks shared by the tests of bad input: one-line errors that name the file and line."""

from __future__ import annotations

import pytest

from gamodel.errors import InputError


def assert_one_line(err, path, line, message) -> None:
    """``err`` is one line, starts with ``path:line:`` (``path:`` when line is None) and says
    ``message``."""
    text = str(err)
    assert "\n" not in text and message in text, text
    assert text.startswith(f"{path}:{line}:" if line else f"{path}:"), text


def assert_unreadable(reader, tmp_path, text_bytes: bytes, match: str) -> None:
    """``reader`` refuses a missing file and one that is not UTF-8 with ``match`` in the error."""
    with pytest.raises(InputError, match=match):
        reader(tmp_path / "missing.file")
    bad = tmp_path / "not_utf8.file"
    bad.write_bytes(text_bytes)
    with pytest.raises(InputError, match=match):
        reader(bad)


def assert_rejects(reader, path, line, message) -> None:
    """``reader(path)`` raises one one-line InputError at ``path:line:`` saying ``message``."""
    with pytest.raises(InputError) as info:
        reader(path)
    assert_one_line(info.value, path, line, message)
