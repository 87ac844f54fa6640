"""The command line of the Python tests that run the project's programs:
--NAME PATH for each program and --shared DIR, made absolute; the rest goes
to unittest."""
import argparse
import os
import subprocess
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


class VirtualDisplay:
    """An X server (Xvfb) of the tests' own, on a display it picks free (-displayfd): one for a
    whole test module, where xvfb-run per command would start one each time (and at times fails
    with status 5 cleaning its temporary folder up when several run at once)."""

    def __init__(self, screen="1024x768x24"):
        read, write = os.pipe()
        self.server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", screen, "-nolisten", "tcp"],
                                       pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write)
        with os.fdopen(read) as f:
            number = f.readline().strip()
        if not number:
            self.server.kill()
            raise RuntimeError("Xvfb did not start")
        self.env = dict(os.environ, DISPLAY=":" + number)

    def close(self):
        self.server.terminate()
        self.server.wait(timeout=30)
