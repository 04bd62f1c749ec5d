# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""``python3 -m cgal_nonlocal_smoothing INPUT OUTPUT [options]``.

The command line is the nonlocal_smooth tool's own, compiled into the module: the same options,
defaults, checks, messages, exit codes (0, 1 runtime error, 2 usage error, 130 interrupted) and
file safety (the output written to a temporary file and renamed at the end, the input never
overwritten but with --in-place, an existing output only with --force). On a terminal the progress
is a tqdm bar (Debian's python3-tqdm) when tqdm is installed, and the tool's own line otherwise;
Ctrl-C stops the run and writes nothing.
"""

import sys
from typing import List, Optional, Sequence

from . import _core

NAME = "cgal_nonlocal_smoothing"
USAGE_NAME = "python3 -m cgal_nonlocal_smoothing"


class Tqdm_progress:
    """The progress of a run's stages (reading, smoothing, writing, ...), one tqdm bar a stage."""

    def __init__(self, file=None):
        from tqdm import tqdm  # optional: only a terminal run needs it

        self._tqdm = tqdm
        self._file = file
        self._bar = None

    def begin(self, stage: str) -> None:
        self.abandon()
        self._bar = self._tqdm(total=100, desc="%-9s" % stage, file=self._file or sys.stderr, leave=True,
                               bar_format="{desc} {percentage:3.0f}%|{bar}| {elapsed}{postfix}")

    def update(self, fraction: float) -> None:
        if self._bar is not None:
            percent = min(100, max(0, int(100 * fraction)))
            if percent > self._bar.n:
                self._bar.update(percent - self._bar.n)

    def end(self, ok: bool = True) -> None:
        if self._bar is None:
            return
        if ok:
            self._bar.update(100 - self._bar.n)
        else:
            self._bar.set_postfix_str("interrupted", refresh=False)
        self._bar.close()
        self._bar = None

    def abandon(self) -> None:
        if self._bar is not None:
            self._bar.leave = False
            self._bar.close()
            self._bar = None


def _progress_display(terminal: bool):
    """A tqdm bar on a terminal if tqdm is installed; None: the tool's own display (plain lines
    every 10% in a log)."""
    if not terminal:
        return None
    try:
        return Tqdm_progress()
    except ImportError:
        return None


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Runs the command line `argv` (default: sys.argv[1:]) and returns the exit code."""
    args: List[str] = list(sys.argv[1:] if argv is None else argv)
    terminal = bool(getattr(sys.stderr, "isatty", lambda: False)())
    return _core._run_command_line(args, name=NAME, usage_name=USAGE_NAME, progress=_progress_display(terminal),
                                   stderr_is_terminal=terminal)
