"""nbgrader for a class on the one-server hub: the exchange where students' work is collected.

Install it where every student's server reads it (``/etc/jupyter/nbgrader_config.py``), then
create the exchange once, writable by all (nbgrader keeps each submission under the student's
name; the sticky bit stops one student removing another's):

    sudo mkdir -p /srv/nbgrader/exchange && sudo chmod 1777 /srv/nbgrader/exchange

The teacher's course folder is their own (``~/tp-shaders-course``, the folder that
``python -m tplib release`` fills with ``source/`` and ``release/``); their
``~/.jupyter/nbgrader_config.py`` adds ``c.CourseDirectory.root = "~/tp-shaders-course"``
and the students' list.  Then ``nbgrader release_assignment``, students fetch and submit from
JupyterLab's Assignments tab, ``nbgrader collect`` gathers the submissions.
"""
c = get_config()  # noqa: F821  (nbgrader's config loader defines it)

c.CourseDirectory.course_id = "tp-shaders"
c.Exchange.root = "/srv/nbgrader/exchange"
# each course its own folder in the exchange, should the server host another course too
c.Exchange.path_includes_course = True
