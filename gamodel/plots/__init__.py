"""Figures of a tracking run (PNG, matplotlib Agg): see :func:`plot_run` for the full set.

Every figure function takes a :class:`RunData` (from :func:`load_run` or :func:`from_memory`)
and an output path, writes one PNG atomically, returns the path, and raises
:class:`gamodel.errors.InputError` when the run lacks what the figure needs.
"""

from gamodel.plots.data import RunData, from_memory, load_run
from gamodel.plots.stick import model_figure, stick_figure

__all__ = ["RunData", "load_run", "from_memory", "stick_figure", "model_figure"]
