"""The CLI's subcommands, one module each: ``add_arguments(parser)`` and ``run(args) -> exit code``.

``sensorsim.cli`` builds the parser and dispatches; these modules parse nothing themselves and
hold no algorithm: they call the sensor layer, the job runner and the writers.
"""
