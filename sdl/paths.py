"""Where POV-Ray's own include files (colors.inc, functions.inc, ...) are installed."""
from __future__ import annotations

import os

_CANDIDATE_INCLUDE_DIRS = ["/usr/share/povray-3.7/include", "/usr/share/povray/include",
                           "/usr/local/share/povray-3.7/include"]

# Searched after the scene's folder and the +L library paths, as POV-Ray's default library path.
POVRAY_INCLUDE_DIRS = [d for d in _CANDIDATE_INCLUDE_DIRS if os.path.isdir(d)]
