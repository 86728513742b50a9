"""`python -m swm`: ask to die with the parent first, then run the verb (swm.cli)."""

import ctypes
import os
import signal
import sys

PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def die_with_parent() -> None:
    """On Linux, have the kernel SIGKILL this process when the one that started it dies. A
    job's shell killed on its own then takes its verb along: otherwise the orphaned verb
    would write its outputs after Snakemake has failed the job, cleaned up and dropped its
    incomplete marker, and a later run would take them as finished. Done before importing
    swm.cli (a tenth of a second of imports), so the unguarded start is as short as it can be."""
    if not sys.platform.startswith("linux"):
        return
    parent = os.getppid()
    if ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL) == 0 and os.getppid() != parent:
        os.kill(os.getpid(), signal.SIGKILL)  # the parent died before the request took effect


die_with_parent()

from swm.cli import main  # noqa: E402  (after the request above, on purpose)

sys.exit(main())
