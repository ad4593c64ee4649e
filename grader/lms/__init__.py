"""Learning-management systems: reading their submission downloads, writing their grade files
(and, in sibling modules, their other exchange formats).

* `grader.lms.downloads`: a Canvas "Download Submissions" zip or a Moodle "Download all
  submissions" zip becomes submissions, file records and students (the LMS's own ids).
* `grader.lms.export`: a ``results.json`` document becomes a Canvas gradebook CSV (filled
  into the instructor's own export, or a minimal import file), a Moodle grade-import CSV or
  a Blackboard Grade Center upload.

The formats follow ``research/lms-formats.md`` (which cites the platforms' code).
"""

from __future__ import annotations
