"""python3 -m hunt [--import MODULE]... COMMAND ... (hunt/cli.py)."""
import sys

from .cli import main

sys.exit(main())
