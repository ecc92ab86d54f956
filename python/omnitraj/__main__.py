"""`python -m omnitraj ...` runs the omnitraj command (omnitraj.cli)."""

import sys

from .cli import main

sys.exit(main())
