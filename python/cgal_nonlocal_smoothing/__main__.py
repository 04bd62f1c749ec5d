# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""python3 -m cgal_nonlocal_smoothing INPUT OUTPUT [options]: the nonlocal_smooth tool's command line."""

import sys

from ._command_line import main

sys.exit(main())
