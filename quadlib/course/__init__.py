"""What serves only the notebooks: ``selfcheck`` (the exercises' checks) and ``experiments`` (the
course's long runs, each remade by a ``quadlib`` subcommand and saved under ``data/``).

The course uses the library; the library never imports the course.
"""
