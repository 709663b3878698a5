"""The student's side: what a student writes and what answers it.

* :mod:`.answers` — where each exercise's blank is, its listing, hints in steps, PASS/FAIL;
* :mod:`.predictions` — a guess typed before a picture, held against the measurement after;
* :mod:`.checks` — the check of each question, Q1-Q12, by part;
* :mod:`.verdicts` — what a check returns; :mod:`.tries` — how fast a check may be tried again;
* :mod:`.blocks` — what fills the shaders' exercise blocks (the student's own lines once they
  passed); :mod:`.key` — the reader of the teacher's key, where it is installed.
"""
