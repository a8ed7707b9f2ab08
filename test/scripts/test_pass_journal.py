#!/usr/bin/env python3
"""fedem_terramechanics.pass_journal without ROS: what a killed pass keeps and a resumed one goes on from."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src"))
from fedem_terramechanics.pass_journal import JournalError, PassJournal  # noqa: E402

COLUMNS = "time_s,x_m,phase"


def row(t):
    return "%r,%r,driving" % (t, 0.01 * t)


class PassJournalTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.dir.name, "pass.csv.partial")

    def tearDown(self):
        self.dir.cleanup()

    def journal_of(self, times, cut=""):
        j = PassJournal(self.path, COLUMNS)
        for t in times:
            j.append(row(t))
        with open(self.path, "a") as f:  # a row the kill cut short
            f.write(cut)
        return j

    def test_rows_are_on_disk_as_they_come(self):
        self.journal_of([0.01, 0.02])
        with open(self.path) as f:
            self.assertEqual(f.read(), COLUMNS + "\n" + row(0.01) + "\n" + row(0.02) + "\n")

    def test_a_fresh_pass_forgets_an_old_journal(self):
        self.journal_of([0.01, 0.02])
        self.assertEqual(PassJournal(self.path, COLUMNS, resume=False).lines, [])

    def test_resume_keeps_the_rows_before_the_first_state_and_drops_a_cut_row(self):
        self.journal_of([0.01, 0.02, 0.03, 0.04], cut="0.05,0.0")
        j = PassJournal(self.path, COLUMNS, resume=True)
        self.assertTrue(j.resumed)
        self.assertEqual(len(j.lines), 4)
        j.resume_at(0.03, driving=True)  # the simulator resumed at 0.03: that row is made again
        self.assertEqual(j.lines, [row(0.01), row(0.02)])
        j.append(row(0.03))
        with open(self.path) as f:
            self.assertEqual(f.read().splitlines(), [COLUMNS, row(0.01), row(0.02), row(0.03)])

    def test_a_journal_that_stops_short_of_the_checkpoint_is_refused(self):
        self.journal_of([0.01, 0.02, 0.03])
        j = PassJournal(self.path, COLUMNS, resume=True)
        with self.assertRaisesRegex(JournalError, "rows are missing"):
            j.resume_at(0.2, driving=True)

    def test_a_file_that_is_not_a_journal_is_refused(self):
        with open(self.path, "w") as f:
            f.write("something else\n1,2\n")
        with self.assertRaisesRegex(JournalError, "not a pass journal"):
            PassJournal(self.path, COLUMNS, resume=True)
        with open(self.path, "w") as f:
            f.write(COLUMNS + "\nnot,a,row\n")
        with self.assertRaisesRegex(JournalError, "row 1 is not a row"):
            PassJournal(self.path, COLUMNS, resume=True)

    def test_remove(self):
        j = self.journal_of([0.01])
        j.remove()
        self.assertFalse(os.path.exists(self.path))


if __name__ == "__main__":
    unittest.main()
