"""What a learning run leaves behind for people: the event trace, live lines, the plot.

* :mod:`.trace` — every learner event as a JSON Lines record, and the reader;
* :mod:`.console` — events as readable lines (the paper's Fig. 4), for live output;
* :mod:`.series` — the counters after each action, recounted from a trace;
* :mod:`.plot` — cumulative predictions, surprises and rules over actions, as a PNG.

The format of each is described in ``docs/reporting.md``. The plot's names
are loaded on first use, so that tracing a run never imports OpenCV.
"""

from typing import Any

from .console import EventPrinter, ProgressPrinter, format_counters, format_event
from .series import counters_from_trace
from .trace import TraceError, TraceRecord, TraceWriter, event_record, observation_data, read_trace, trace_file

__all__ = [
    "PLOT_SIZE",
    "EventPrinter",
    "ProgressPrinter",
    "TraceError",
    "TraceRecord",
    "TraceWriter",
    "counters_from_trace",
    "event_record",
    "format_counters",
    "format_event",
    "observation_data",
    "plot_trace",
    "read_trace",
    "render_plot",
    "trace_file",
    "write_plot",
]

_PLOT = frozenset({"PLOT_SIZE", "plot_trace", "render_plot", "write_plot"})


def __getattr__(name: str) -> Any:
    if name in _PLOT:
        from . import plot

        return getattr(plot, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
