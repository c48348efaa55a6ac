"""Set-up of the local cluster's worker processes (a Dask preload): Ctrl+C at the terminal reaches
every process of the group; the workers leave it to the runner, which cancels their tasks and
closes them."""

import signal
import threading


def dask_setup(worker):
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
