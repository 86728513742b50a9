import sys

from swm.cli import die_with_parent, main

die_with_parent()
sys.exit(main())
