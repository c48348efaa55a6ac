"""The batch's console progress: studies complete, running, failed and skipped, and the time left."""

import sys
import time


def _clock(seconds):
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}" if seconds >= 3600 \
        else f"{seconds // 60:02d}:{seconds % 60:02d}"


class Progress:
    """One line, redrawn in place on a terminal and printed when it changes elsewhere (a log file)."""

    def __init__(self, total, stream=None, enabled=True, width=24):
        self.total, self.width, self.enabled = total, width, enabled
        self.stream = stream or sys.stderr
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.started = time.monotonic()
        self.last = None

    def message(self, text):
        if self.enabled:
            self._clear()
            print(f"batch: {text}", file=self.stream, flush=True)
            self.last = None

    def update(self, complete, running, failed, skipped):
        if not self.enabled:
            return
        finished = complete + failed + skipped
        elapsed = time.monotonic() - self.started
        ran = complete + failed
        left = self.total - finished
        eta = f", ~{_clock(elapsed / ran * left)} left" if ran and left else ""
        filled = self.width * finished // max(self.total, 1)
        tasks = "task" if running == 1 else "tasks"
        line = (f"batch: [{'#' * filled}{'-' * (self.width - filled)}] {finished}/{self.total} studies: "
                f"{complete} complete, {failed} failed, {skipped} skipped, {running} {tasks} running; "
                f"{_clock(elapsed)}{eta}")
        if self.tty:
            self.stream.write("\r\033[K" + line)
            self.stream.flush()
        elif (complete, running, failed, skipped) != self.last:
            print(line, file=self.stream, flush=True)
        self.last = (complete, running, failed, skipped)

    def _clear(self):
        if self.tty and self.last is not None:
            self.stream.write("\r\033[K")

    def close(self):
        if self.enabled and self.tty and self.last is not None:
            self.stream.write("\n")
            self.stream.flush()
