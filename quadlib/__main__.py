import sys

from quadlib.cli.main import main

sys.exit(main())
