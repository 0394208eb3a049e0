import sys

from mpsframe.cli import main

sys.exit(main())
