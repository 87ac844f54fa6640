"""The command line of the Python tests that run the project's programs:
--NAME PATH for each program and --shared DIR, made absolute; the rest goes
to unittest."""
import argparse
import os
import sys
import unittest


def run(module, programs, shared=True):
    """Parses the command line into `module.ARGS` (a namespace with each of `programs` and, with
    `shared`, the shared folder) and runs the module's tests."""
    parser = argparse.ArgumentParser()
    for name in programs:
        parser.add_argument("--" + name, required=True)
    if shared:
        parser.add_argument("--shared", required=True)
    args, rest = parser.parse_known_args()
    for name in list(programs) + (["shared"] if shared else []):
        setattr(args, name, os.path.abspath(getattr(args, name)))
    module.ARGS = args
    unittest.main(module=module, argv=[sys.argv[0]] + rest, verbosity=2)
