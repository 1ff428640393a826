"""The smplicit-fit command line: argument parsing, progress display, and turning results into files."""
