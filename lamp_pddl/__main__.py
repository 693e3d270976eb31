import sys

from lamp_pddl.cli.main import main

sys.exit(main())
