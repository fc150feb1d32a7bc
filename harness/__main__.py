import sys

from harness.cli import main

# A spawned worker (multiprocessing on Windows) imports this module as __mp_main__: it must not run
# the command line again.
if __name__ == "__main__":
    sys.exit(main())
