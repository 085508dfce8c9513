"""`python -m regrasp_tamp.cli`."""

import sys

from regrasp_tamp.cli.app import main

sys.exit(main())
