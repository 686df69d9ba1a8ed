"""``python -m ffcore``: the ffcore command line (see ffcore.cli)."""

import sys

from ffcore.cli import main

sys.exit(main())
