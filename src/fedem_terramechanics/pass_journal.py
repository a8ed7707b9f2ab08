"""A pass's rows as they are made: appended to <csv>.partial and flushed one by one, so that a pass
killed at any moment keeps every row it answered, and a resumed pass (the simulator restarted from its
checkpoint) goes on from them.

The simulator checkpoints a lock-step run only once the controller has answered the state it stopped
at, so the journal always holds the rows up to the checkpoint; on resume, the rows from the first
state the resumed simulator publishes on are dropped and made again, exactly as the first run made
them. The final CSV is written whole at the end (pass_controller.py) and the journal removed.
"""
import os


class JournalError(Exception):
    pass


class PassJournal:
    def __init__(self, path, columns, resume=False):
        self.path = path
        self.columns = columns
        self.lines = []  # the rows as CSV text, without the newline
        self.resumed = False
        if resume and os.path.exists(path):
            self.lines = self._read()
            self.resumed = True
        self._pending_cut = self.resumed
        self._file = None
        self._rewrite()

    def _read(self):
        with open(self.path) as f:
            text = f.read()
        lines = text.split("\n")
        if not lines or lines[0] != self.columns:
            raise JournalError("%s is not a pass journal of these columns (first line %r)" %
                               (self.path, lines[0] if lines else ""))
        rows = lines[1:-1]  # the last piece has no newline: a row cut by the kill, or empty
        for k, row in enumerate(rows):
            try:
                float(row.split(",", 1)[0])
            except ValueError:
                raise JournalError("%s: row %d is not a row (%r)" % (self.path, k + 1, row[:60]))
        return rows

    def _rewrite(self):
        if self._file:
            self._file.close()
        tmp = self.path + ".tmp"
        with open(tmp, "w") as f:
            f.write(self.columns + "\n")
            for row in self.lines:
                f.write(row + "\n")
        os.replace(tmp, self.path)
        self._file = open(self.path, "a")

    @staticmethod
    def time_of(row):
        return float(row.split(",", 1)[0])

    def resume_at(self, t, driving):
        """The first state the resumed simulator publishes is at t: the rows from t on are made again.
        Refuses (JournalError) a journal that stops short of t while the wheel was already driving."""
        if not self._pending_cut:
            return
        self._pending_cut = False
        kept = [row for row in self.lines if self.time_of(row) < t]
        if driving and len(kept) >= 2:
            spacing = self.time_of(kept[-1]) - self.time_of(kept[-2])
            if t - self.time_of(kept[-1]) > 1.5 * spacing + 1e-12:
                raise JournalError("%s ends at t = %r s but the simulator resumes at t = %r s: rows are "
                                   "missing (the journal was not on disk); rerun the pass from the start"
                                   % (self.path, self.time_of(kept[-1]), t))
        elif driving and not kept and self.lines:
            raise JournalError("%s holds no row before t = %r s, where the simulator resumes" % (self.path, t))
        self.lines = kept
        self._rewrite()

    def append(self, row):
        self.lines.append(row)
        self._file.write(row + "\n")
        self._file.flush()

    def remove(self):
        if self._file:
            self._file.close()
            self._file = None
        if os.path.exists(self.path):
            os.remove(self.path)
